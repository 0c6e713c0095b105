# Load mcaplugin.so into a plain LAMMPS (no MCA compiled in) with `plugin load` and through
# LAMMPS_PLUGIN_PATH, and run a small deck through it.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(_deck "units si
dimension 2
boundary s s p
atom_style sphere
comm_modify vel yes
neighbor 1.0e-4 bin
lattice hex 0.001
region box block 0 8 0 8 -0.5 0.5
create_box 1 box
create_atoms 1 box
set type 1 diameter 0.001
pair_style mca
pair_coeff * * ${REPO}/potentials/duralumin.mca D16T
fix p all mca/plasticity yield 1.0e6
fix b all mca/bond
compute s all mca/atom nlink
compute n all reduce sum c_s
fix 1 all nve/sphere
fix 2 all enforce2d
variable vy atom -100.0*(y-0.004)
velocity all set 0.0 v_vy 0.0 units box
timestep 1.0e-8
thermo_style custom step pe c_n
run 20
print \"LINKS $(c_n) PE $(pe) WPL $(f_p) LINKED $(f_b[5])\"
")
file(WRITE ${WORK}/in.explicit "plugin load ${PLUGIN}\n${_deck}")
file(WRITE ${WORK}/in.path "${_deck}")

# the host has no MCA of its own
execute_process(COMMAND ${LMP} -h OUTPUT_VARIABLE _help)
if(_help MATCHES "mca/atom")
  message(FATAL_ERROR "the plugin host ${LMP} already has MCA compiled in")
endif()

# reference: the same deck on the LAMMPS with MCA compiled in
execute_process(COMMAND ${REF_LMP} -in in.path -log none WORKING_DIRECTORY ${WORK}
  RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
if(NOT _rc EQUAL 0 OR NOT _out MATCHES "LINKS ([0-9]+) PE ([-0-9.e+]+) WPL ([-0-9.e+]+) LINKED ([0-9]+)")
  message(FATAL_ERROR "reference run failed:\n${_out}\n${_err}")
endif()
set(_ref "${CMAKE_MATCH_0}")
if(NOT CMAKE_MATCH_1 GREATER 100 OR NOT CMAKE_MATCH_2 GREATER 0)
  message(FATAL_ERROR "reference run: no links or no elastic energy: ${_ref}")
endif()
if(NOT CMAKE_MATCH_4 GREATER 100)
  message(FATAL_ERROR "reference run: no linked pairs reported by fix mca/bond: ${_ref}")
endif()
if(NOT CMAKE_MATCH_3 GREATER 0)
  message(FATAL_ERROR "reference run: no plastic work (fix mca/plasticity): ${_ref}")
endif()

foreach(_mode explicit path)
  if(_mode STREQUAL "path")
    get_filename_component(_dir ${PLUGIN} DIRECTORY)
    set(ENV{LAMMPS_PLUGIN_PATH} ${_dir})
  else()
    unset(ENV{LAMMPS_PLUGIN_PATH})
  endif()
  execute_process(COMMAND ${LMP} -in in.${_mode} -log none WORKING_DIRECTORY ${WORK}
    RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "plugin (${_mode}) failed:\n${_out}\n${_err}")
  endif()
  if(NOT _out MATCHES "LINKS ([0-9]+) PE ([-0-9.e+]+) WPL ([-0-9.e+]+) LINKED ([0-9]+)")
    message(FATAL_ERROR "plugin (${_mode}): no result line:\n${_out}")
  endif()
  # same code, same deck: the same numbers as the compiled-in MCA
  if(NOT CMAKE_MATCH_0 STREQUAL _ref)
    message(FATAL_ERROR "plugin (${_mode}): '${CMAKE_MATCH_0}' differs from compiled-in '${_ref}'")
  endif()
  message(STATUS "plugin (${_mode}): ${CMAKE_MATCH_0}")
endforeach()
