# MCA tests: GoogleTest (Debian's) + ctest. Tests drive LAMMPS through its C++ API and the
# library interface, serially and under mpirun -np 2 / -np 4.
find_package(GTest REQUIRED)
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(yaml-cpp REQUIRED)

set(MCA_TEST_DEFS MCA_REPO_DIR="${PROJECT_SOURCE_DIR}" MCA_BINARY_DIR="${CMAKE_BINARY_DIR}")
function(mca_test_executable name)
  add_executable(${name} main.cpp ${ARGN})
  target_include_directories(${name} PRIVATE ${LAMMPS_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/lammps/styles
    ${PROJECT_SOURCE_DIR}/src/MCA
    ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE ${MCA_TEST_DEFS} LAMMPS_SMALLBIG)
  target_compile_options(${name} PRIVATE -Wall -Wextra ${MCA_SANITIZE_FLAGS})
  target_link_libraries(${name} PRIVATE lammps GTest::gtest MPI::MPI_CXX yaml-cpp)
endfunction()

mca_test_executable(test_mca test_elastic.cpp test_contact.cpp test_conservation.cpp
  test_errors.cpp test_material.cpp test_plasticity.cpp test_bond.cpp)
mca_test_executable(test_tool test_tool.cpp)
mca_test_executable(test_parallel test_parallel.cpp)
mca_test_executable(test_force_styles test_force_styles.cpp)
mca_test_executable(test_reliability test_reliability.cpp)
mca_test_executable(test_energy test_energy.cpp)
mca_test_executable(test_thermal test_thermal.cpp)

find_program(MPIEXEC_EXE NAMES mpiexec mpirun REQUIRED)
set(MPI_RUN ${MPIEXEC_EXE} --oversubscribe --allow-run-as-root)
set(MCA_TEST_ENV OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  OMPI_MCA_btl_vader_single_copy_mechanism=none OMPI_MCA_rmaps_base_oversubscribe=1
  OMP_NUM_THREADS=1 OMPI_MCA_mpi_yield_when_idle=1 LAMMPS_POTENTIALS=${PROJECT_SOURCE_DIR}/potentials)

add_test(NAME mca_unit COMMAND test_mca)
add_test(NAME mca_tool COMMAND test_tool)
add_test(NAME mca_energy COMMAND test_energy)
add_test(NAME mca_thermal COMMAND test_thermal)
# the 3D weld's invariance tests are long runs: in the normal suite, not under the sanitizer
# (their code paths, the 3D pair and a tool program, are under it in ParallelTool.* and
# Dim/Parallel.*): 1 rank newton on/off in mca_parallel_np1, 1 and 2 ranks in
# mca_parallel_np2; 4 ranks by hand (mpirun -np 4 test_parallel
# --gtest_filter=ParallelFSW3D.*), as 4 ranks on the suite's 2 cores take long
if(MCA_SANITIZE)
  set(_np1 "-ParallelFSW3D.*")
  set(_np2 "-ParallelFSW3D.*")
  add_test(NAME mca_restart COMMAND test_reliability --gtest_filter=Restart.*-Restart.fsw3d*)
else()
  set(_np1 "*")
  set(_np2 "*")
  add_test(NAME mca_restart COMMAND test_reliability --gtest_filter=Restart.*)
endif()
set(_np4 "-ParallelFSW3D.*")
if(NOT MCA_SANITIZE)
  # memory growth is not measurable under ASan: its quarantine keeps every freed block (the
  # FSW deck's equal-style variables allocate in LAMMPS's Variable each step); the pair and
  # the fixes themselves allocate nothing in steady state (heaptrack, bench/README.md)
  add_test(NAME mca_long_run COMMAND test_reliability --gtest_filter=LongRun.*)
endif()
add_test(NAME mca_parallel_np1 COMMAND test_parallel --gtest_filter=${_np1})
add_test(NAME mca_parallel_np2 COMMAND ${MPI_RUN} -np 2 $<TARGET_FILE:test_parallel>
  --gtest_filter=${_np2})
# (a hang ends as a failure, not as the CI's time limit)
set_tests_properties(mca_parallel_np2 PROPERTIES TIMEOUT 1800)
add_test(NAME mca_parallel_np4 COMMAND ${MPI_RUN} -np 4 $<TARGET_FILE:test_parallel>
  --gtest_filter=${_np4})
file(GLOB MCA_YAML ${CMAKE_CURRENT_SOURCE_DIR}/force-styles/*.yaml)
foreach(_y ${MCA_YAML})
  get_filename_component(_n ${_y} NAME_WE)
  add_test(NAME force_style_${_n} COMMAND test_force_styles ${_y})
  add_test(NAME force_style_${_n}_np2 COMMAND ${MPI_RUN} -np 2 $<TARGET_FILE:test_force_styles> ${_y})
endforeach()

# LAMMPS's own force-style tester (unittest/force-styles of the LAMMPS tree: test_pair_style
# with its YAML reader and writer) on pair mca, inputs and references in lammps-force-styles/
# (doc/Howto_mca.rst, "Validation", says which of its checks apply to a history pair)
set(_fs ${LAMMPS_SOURCE_DIR}/unittest/force-styles)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBYAML REQUIRED IMPORTED_TARGET yaml-0.1)
add_library(lammps_style_tests STATIC ${_fs}/yaml_writer.cpp ${_fs}/error_stats.cpp
  ${_fs}/test_config_reader.cpp ${_fs}/test_main.cpp)
target_compile_definitions(lammps_style_tests PRIVATE
  TEST_INPUT_FOLDER=${CMAKE_CURRENT_SOURCE_DIR}/lammps-force-styles)
target_include_directories(lammps_style_tests PUBLIC ${_fs} ${LAMMPS_SOURCE_DIR}/src)
target_link_libraries(lammps_style_tests PUBLIC lammps GTest::gmock PkgConfig::LIBYAML MPI::MPI_CXX)
add_executable(lammps_test_pair_style ${_fs}/test_pair_style.cpp)
target_link_libraries(lammps_test_pair_style PRIVATE lammps_style_tests)
file(GLOB MCA_LAMMPS_YAML ${CMAKE_CURRENT_SOURCE_DIR}/lammps-force-styles/*.yaml)
foreach(_y ${MCA_LAMMPS_YAML})
  get_filename_component(_n ${_y} NAME_WE)
  add_test(NAME lammps_test_pair_style_${_n} COMMAND lammps_test_pair_style ${_y}
    -d ${CMAKE_CURRENT_SOURCE_DIR}/lammps-force-styles WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()

# the Python module runs a deck
find_package(Python3 COMPONENTS Interpreter)
add_test(NAME mca_python COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_python.py)
set(_pyenv "PYTHONPATH=${CMAKE_BINARY_DIR}/python;MCA_REPO_DIR=${PROJECT_SOURCE_DIR}")
if(MCA_SANITIZE)
  # python3 itself is not instrumented: the ASan runtime must be loaded first, and the
  # interpreter's own allocations are not ours to leak-check
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
    OUTPUT_VARIABLE _asan OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND _pyenv "LD_PRELOAD=${_asan}" "ASAN_OPTIONS=detect_leaks=0")
endif()
set_tests_properties(mca_python PROPERTIES ENVIRONMENT "${_pyenv}")

# the MCA sources' own compile options (set in the top directory for the lammps target of a
# subdirectory) reach liblammps's MCA objects: in the sanitizer build pair mca is
# instrumented (the LAMMPS core is not, so the ASan references come from MCA code); with the
# x86-64-v4 clones on, liblammps holds them
if(MCA_SANITIZE)
  add_test(NAME mca_build_flags COMMAND sh -c "nm -u \"$1\" | grep -q __asan_report_load8"
    sh $<TARGET_FILE:lammps>)
elseif(MCA_ISA_CLONES AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64"
       AND CMAKE_SYSTEM_NAME STREQUAL "Linux")    # the guard of MCA_HOT_LOOP, mca_kernel.h
  add_test(NAME mca_build_flags COMMAND sh -c
    "nm -C \"$1\" | grep -q 'PairMCA::motion_pass<3>(.*) .clone .arch_x86_64_v4.'"
    sh $<TARGET_FILE:lammps>)
endif()

# the plugin in a plain LAMMPS (no MCA compiled in): plugin load and LAMMPS_PLUGIN_PATH
if(MCA_PLAIN_LAMMPS AND MCA_BUILD_PLUGIN)
  add_test(NAME mca_plugin COMMAND ${CMAKE_COMMAND} -DLMP=${MCA_PLAIN_LMP} -DREF_LMP=$<TARGET_FILE:lmp>
    -DPLUGIN=$<TARGET_FILE:mcaplugin> -DREPO=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/plugin
    -P ${CMAKE_CURRENT_SOURCE_DIR}/plugin_test.cmake)
endif()

# fuzz harness of the material-file parser (clang++ with libFuzzer; tests/fuzz/README.md):
# a short run in the suite, the long runs by hand
if(MCA_FUZZ)
  find_program(MCA_CLANGXX NAMES clang++ clang++-19 clang++-16 clang++-14)
  set(_ok FALSE)
  if(MCA_CLANGXX)
    file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe.cpp
      "#include <cstdint>\n#include <cstddef>\nextern \"C\" int LLVMFuzzerTestOneInput(const uint8_t *, size_t) { return 0; }\n")
    execute_process(COMMAND ${MCA_CLANGXX} -fsanitize=fuzzer,address,undefined
      ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe.cpp -o ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe
      RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
    if(_rc EQUAL 0)
      set(_ok TRUE)
    endif()
  endif()
  if(NOT _ok)
    message(FATAL_ERROR "MCA: the fuzz harness needs clang++ with libFuzzer (Debian: apt-get "
      "install clang libclang-rt-14-dev, or tools/mca deps); configure with -DMCA_FUZZ=OFF to "
      "build without it")
  endif()
  include(ExternalProject)
  # the style-parser harness runs in the plain LAMMPS of the plugin test
  set(_plainlib "")
  set(_plaindep "")
  if(MCA_PLAIN_LMP)
    set(_plainlib ${CMAKE_BINARY_DIR}/plain/liblammps_plain.so)
    set(_plaindep lammps-plain)
  endif()
  ExternalProject_Add(mca-fuzz
    SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/fuzz
    BINARY_DIR ${CMAKE_CURRENT_BINARY_DIR}/fuzz
    CMAKE_ARGS -DCMAKE_CXX_COMPILER=${MCA_CLANGXX} -DCMAKE_BUILD_TYPE=Release
      -DLAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR} -DMCA_SOURCE_DIR=${PROJECT_SOURCE_DIR}/src/MCA
      -DLAMMPS_LIBRARY=$<TARGET_FILE:lammps> -DLAMMPS_PLAIN_LIBRARY=${_plainlib}
    INSTALL_COMMAND ""
    BUILD_ALWAYS ON
    DEPENDS lammps ${_plaindep})
  set(_fz ${CMAKE_CURRENT_BINARY_DIR}/fuzz)
  set(MCA_FUZZ_RUNS 200000 CACHE STRING "executions of the fuzz harness in the test suite")
  add_test(NAME fuzz_material COMMAND sh -c "rm -rf corpus && mkdir corpus && exec ./fuzz_material \
    -runs=${MCA_FUZZ_RUNS} -seed=1 -max_len=4096 -timeout=10 \
    -dict=${CMAKE_CURRENT_SOURCE_DIR}/fuzz/material.dict corpus ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus"
    WORKING_DIRECTORY ${_fz})
  set_tests_properties(fuzz_material PROPERTIES ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizer/lsan.supp:print_suppressions=0")
  if(MCA_PLAIN_LMP)
    set(MCA_FUZZ_STYLE_SECONDS 60 CACHE STRING "seconds of the style-parser fuzz run in the suite")
    add_test(NAME fuzz_styles COMMAND sh -c "rm -rf corpus_styles && mkdir corpus_styles && exec \
      ./fuzz_styles -max_total_time=${MCA_FUZZ_STYLE_SECONDS} -seed=1 -max_len=512 -timeout=10 \
      -dict=${CMAKE_CURRENT_SOURCE_DIR}/fuzz/styles.dict corpus_styles \
      ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus_styles"
      WORKING_DIRECTORY ${_fz})
    set_tests_properties(fuzz_styles PROPERTIES ENVIRONMENT
      "MCA_FUZZ_POTENTIAL=${PROJECT_SOURCE_DIR}/potentials/duralumin.mca;OMPI_MCA_mca_base_component_disable_dlclose=1;ASAN_OPTIONS=fast_unwind_on_malloc=0;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizer/lsan.supp:print_suppressions=0")
  endif()
endif()

# the documentation builds with Sphinx without a warning (doc/conf.py; python3-sphinx)
if(NOT MCA_SANITIZE)
  add_test(NAME doc_sphinx COMMAND /usr/bin/python3 -m sphinx -W --keep-going -q -b html
    ${PROJECT_SOURCE_DIR}/doc ${CMAKE_CURRENT_BINARY_DIR}/doc-html)
endif()

# the examples run as shipped and check themselves
foreach(_ex elastic plasticity fracture bonding)
  add_test(NAME example_${_ex} COMMAND ${CMAKE_COMMAND} -DLMP=$<TARGET_FILE:lmp>
    -DDIR=${PROJECT_SOURCE_DIR}/examples/${_ex} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/example_${_ex}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/example_test.cmake)
endforeach()

# the quick FSW decks: run as shipped, RESULT lines against stored references
add_test(NAME example_fsw_quick COMMAND ${CMAKE_COMMAND} -DLMP=$<TARGET_FILE:lmp>
  -DREPO=${PROJECT_SOURCE_DIR} -DEXAMPLE=fsw -DDECK=in.fsw
  "-DFILES=fsw.png;fsw.dump;mixing.dat;tool.dat"
  -DREF=${CMAKE_CURRENT_SOURCE_DIR}/data/fsw_quick_ref.txt
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}/example_fsw_quick -P ${CMAKE_CURRENT_SOURCE_DIR}/fsw_quick_test.cmake)
if(NOT MCA_SANITIZE)
  add_test(NAME example_fsw3d_quick COMMAND ${CMAKE_COMMAND} -DLMP=$<TARGET_FILE:lmp>
    -DREPO=${PROJECT_SOURCE_DIR} -DEXAMPLE=fsw3d -DDECK=in.fsw3d
    "-DFILES=section_x.png;section_y.png;top.png;fsw3d.dump;tool.dat"
    -DREF=${CMAKE_CURRENT_SOURCE_DIR}/data/fsw3d_quick_ref.txt
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/example_fsw3d_quick
    -P ${CMAKE_CURRENT_SOURCE_DIR}/fsw_quick_test.cmake)
endif()
# force control of the 3D deck (-var force): the small deck of the invariance tests with a
# target axial force of 4 kN; the traverse's mean axial force is the target (the law has no
# steady error) and the energy balance closes
add_test(NAME example_fsw3d_force_control COMMAND ${CMAKE_COMMAND} -DLMP=$<TARGET_FILE:lmp>
  -DREPO=${PROJECT_SOURCE_DIR} -DEXAMPLE=fsw3d -DDECK=in.fsw3d
  "-DARGS=-var t1 1 -var t2 0.5 -var T 1.5e-3 -var Rpin 1.0e-3 -var Rsh 2.0e-3 -var Lx 8.0e-3 -var Wp 4.0e-3 -var xt 3.5e-3 -var travel 0.3e-3 -var vpl 5.0 -var vrt 10.0 -var tdwell 0.05e-3 -var tspin 0.02e-3 -var force 4000"
  "-DFILES=tool.dat" -DREF=${CMAKE_CURRENT_SOURCE_DIR}/data/fsw3d_force_ref.txt
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}/example_fsw3d_force
  -P ${CMAKE_CURRENT_SOURCE_DIR}/fsw_quick_test.cmake)

# the 3D deck's own input checks (doc/bad_input.rst): each stops with its message before any run
# (deck logic only, no package code: not under the sanitizer, where LAMMPS's quit leaves its
# allocations to the leak checker)
if(NOT MCA_SANITIZE)
set(_fsw3d_bad
  "d@0@0 < d <= T/2"
  "travel@0@vtrans = 0.8, travel = 0: both > 0"
  "vpl@-1@vpl, vrt, tspin > 0 and tdwell >= 0"
  "Rsh@1e-3@tool: 0 < Rtip <= Rpin < Rsh and Hsh >= d"
  "xt@3e-3@the shoulder leaves the plates"
  "ligament@2.5e-3@is less than one lattice plane"
  "depth@2e-3@0 <= depth <= T/2, ligament >= 0"
  "ms@0.5@ms >= 1, 0 <= pre <= 1"
  "force@-1@force = -1: >= 0 [(]N. 0: position control[)]"
  "flats@2@in.tool3d: flats = 2: 0 [(]a round pin[)] or 3 [(]three flats[)]")
foreach(_case ${_fsw3d_bad})
  string(REPLACE "@" ";" _c "${_case}")
  list(GET _c 0 _var)
  list(GET _c 1 _val)
  list(GET _c 2 _msg)
  add_test(NAME example_fsw3d_bad_${_var} COMMAND $<TARGET_FILE:lmp> -in in.fsw3d -log none
    -var quick 1 -var ${_var} ${_val} -var pot ${PROJECT_SOURCE_DIR}/potentials/duralumin.mca
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/examples/fsw3d)
  set_tests_properties(example_fsw3d_bad_${_var} PROPERTIES PASS_REGULAR_EXPRESSION
    "ERROR: in.fsw3d: [^\n]*${_msg}|ERROR: ${_msg}")
endforeach()
endif()

# V11: the Table 1 trend as ensembles (3 regimes x 3 replicas at the coarse geometry, two
# jobs: about 6 minutes on 2 cores); an ensemble, so not under the sanitizer
if(NOT MCA_SANITIZE)
  add_test(NAME example_fsw_trend COMMAND /usr/bin/python3
    ${CMAKE_CURRENT_SOURCE_DIR}/fsw_trend_test.py ${CMAKE_CURRENT_BINARY_DIR}/fsw_trend)
  set_tests_properties(example_fsw_trend PROPERTIES ENVIRONMENT "${_pyenv}" PROCESSORS 2)
endif()

# the bonding example's control: elastic pressing welds nothing and carries no tension
add_test(NAME example_bonding_control COMMAND $<TARGET_FILE:lmp> -in in.weld2d -log none
  -var press 0.002 -var shear 0.0 -var out ${CMAKE_CURRENT_BINARY_DIR}/weld2d_control.dat
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/examples/bonding)
set_tests_properties(example_bonding_control PROPERTIES
  PASS_REGULAR_EXPRESSION "CHECK unwelded 1.00000 no_tension 0.99[0-9]+")

get_property(_tests DIRECTORY PROPERTY TESTS)
foreach(_t ${_tests})
  get_test_property(${_t} ENVIRONMENT _env)
  if(NOT _env)
    set(_env "")
  endif()
  set_tests_properties(${_t} PROPERTIES ENVIRONMENT "${MCA_TEST_ENV};${_env}" TIMEOUT 1500)
endforeach()
