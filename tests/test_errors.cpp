// Bad input for pair_style mca and compute mca/atom: each is a clear LAMMPS error naming the
// offending item (doc/bad_input.rst).
#include "mca_test.h"

#include "atom.h"
#include "force.h"
#include "pair.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>

using namespace mca_test;

namespace {

const double D = 1.0e-3;
std::string elastic()
{
  return repo_dir() + "/tests/data/elastic.mca";
}

// the message of the first failing command of a deck, "" if none failed
std::string deck_error(const std::string &deck)
{
  Sim sim(MPI_COMM_SELF);
  return sim.error_of(deck);
}

std::string write_file(const std::string &name, const std::string &text)
{
  const std::string path = std::string(MCA_BINARY_DIR) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

const std::string good_block = hex_block_2d(6, 6, D);
const std::string run_deck = "fix 1 all nve/sphere\nfix 2 all enforce2d\ntimestep 1.0e-8\nrun 0";

}    // namespace

#define EXPECT_ERROR(deck, ...)                                              \
  do {                                                                       \
    const std::string msg_ = deck_error(deck);                               \
    print_error(msg_);                                                       \
    ASSERT_FALSE(msg_.empty()) << "expected an error";                       \
    for (const std::string &want_ : {__VA_ARGS__})                           \
      EXPECT_NE(msg_.find(want_), std::string::npos) << "message: " << msg_; \
  } while (0)

TEST(BadInput, good_deck_runs)
{
  EXPECT_EQ(deck_error(good_block + "pair_style mca\npair_coeff * * " + elastic() + " NU33 NU33\n" +
                       run_deck),
            "");
}

TEST(BadInput, wrong_atom_style)
{
  EXPECT_ERROR("units si\ndimension 2\nboundary s s p\natom_style atomic\nlattice hex 0.001\n"
               "region box block 0 4 0 4 -0.5 0.5\ncreate_box 2 box\ncreate_atoms 1 box\n"
               "mass * 1.0\npair_style mca\npair_coeff * * " +
                   elastic() + " NU33 NU33\nrun 0",
               "Pair style mca requires atom_style sphere");
}

TEST(BadInput, missing_comm_modify_vel)
{
  std::string deck = good_block;
  deck.replace(deck.find("comm_modify vel yes"), 19, "comm_modify vel no");
  EXPECT_ERROR(deck + "pair_style mca\npair_coeff * * " + elastic() + " NU33 NU33\n" + run_deck,
               "comm_modify vel yes");
}

TEST(BadInput, units_not_si)
{
  std::string deck = good_block;
  deck.replace(deck.find("units si"), 8, "units metal");
  // the material file's UNITS tag is checked first, the pair's own check at init
  EXPECT_ERROR(deck + "pair_style mca\npair_coeff * * " + elastic() + " NU33 NU33\n" + run_deck,
               "requires si units");
}

TEST(BadInput, type_without_material)
{
  EXPECT_ERROR(good_block + "pair_style mca\npair_coeff * * " + elastic() + " NU33\n",
               "Pair coeff mca", "2 material names");
}

TEST(BadInput, unknown_material)
{
  EXPECT_ERROR(good_block + "pair_style mca\npair_coeff * * " + elastic() + " NU33 STEEL\n",
               "type 2", "STEEL");
}

TEST(BadInput, material_value_out_of_range)
{
  const std::string f = write_file("bad_nu.mca",
                                   "# DATE: 2026-12-13 UNITS: si\n"
                                   "material X\n E 7e10\n nu 0.6\n density 2700\nend\n");
  EXPECT_ERROR(good_block + "pair_style mca\npair_coeff * * " + f + " X X\n", "material X",
               "nu = 0.6", "0 < nu < 0.5");
}

TEST(BadInput, material_file_wrong_units)
{
  const std::string f = write_file("bad_units.mca",
                                   "# DATE: 2026-12-13 UNITS: metal\n"
                                   "material X\n E 7e10\n nu 0.3\n density 2700\nend\n");
  EXPECT_ERROR(good_block + "pair_style mca\npair_coeff * * " + f + " X X\n", "units");
}

TEST(BadInput, zero_radius)
{
  EXPECT_ERROR(good_block + "set atom 3 diameter 0.0\npair_style mca\npair_coeff * * " + elastic() +
                   " NU33 NU33\n" + run_deck,
               "atom 3", "radius 0", "> 0");
}

TEST(BadInput, overlapping_packing)
{
  // diameter twice the lattice spacing: 18 neighbours within link_tol
  EXPECT_ERROR(good_block + "set type 1 diameter 0.002\npair_style mca\npair_coeff * * " +
                   elastic() + " NU33 NU33\n" + run_deck,
               "cannot detect the packing", "18");
  EXPECT_ERROR(good_block +
                   "set type 1 diameter 0.002\npair_style mca packing hex\npair_coeff * * " +
                   elastic() + " NU33 NU33\n" + run_deck,
               "automata overlap", "18");
}

TEST(BadInput, packing_dimension_mismatch)
{
  EXPECT_ERROR(good_block + "pair_style mca packing fcc\n", "packing fcc is 3D");
}

TEST(BadInput, pair_style_keywords)
{
  EXPECT_ERROR(good_block + "pair_style mca shape cube\n", "unknown keyword shape");
  EXPECT_ERROR(good_block + "pair_style mca mass_scale -2\n", "mass_scale", "> 0");
  EXPECT_ERROR(good_block + "pair_style mca link_tol 0.9\n", "link_tol", "0 <= T < 0.5");
  EXPECT_ERROR(good_block + "pair_style mca cutoff 1.01\n", "cutoff", "1 + link_tol");
  EXPECT_ERROR(good_block + "pair_style mca core 1.0\n", "core 1.0 out of range", "0 <= s < 1");
  EXPECT_ERROR(good_block + "pair_style mca core -0.1\n", "core -0.1 out of range", "0 <= s < 1");
}

TEST(BadInput, timestep_beyond_stable_estimate)
{
  // d / c_p = 1e-3 / 6195 = 1.6e-7 s for NU33
  EXPECT_ERROR(good_block + "pair_style mca\npair_coeff * * " + elastic() +
                   " NU33 NU33\nfix 1 all nve/sphere\nfix 2 all enforce2d\ntimestep 1.0e-6\nrun 0",
               "timestep", "exceeds the stable estimate");
}

TEST(BadInput, missing_interface_when_materials_touch)
{
  const std::string f = write_file("no_ifc.mca",
                                   "# DATE: 2026-12-13 UNITS: si\n"
                                   "material A\n E 7e10\n nu 0.3\n density 2700\nend\n"
                                   "material B\n E 7e10\n nu 0.3\n density 2700\nend\n");
  // two halves of different materials pressed together: the first contact needs A B
  EXPECT_ERROR(good_block +
                   "region rup block INF INF 0.0025 INF INF INF units box\n"
                   "set region rup type 2\npair_style mca packing hex\npair_coeff * * " +
                   f +
                   " A B\nvariable vy atom -(y-0.0025)/abs(y-0.0025)\n"
                   "velocity all set 0.0 v_vy NULL units box\n" +
                   run_deck + "\nrun 100",
               "no interface block", "A B");
}

TEST(BadInput, compute_without_pair)
{
  EXPECT_ERROR(good_block + "pair_style zero 0.001\npair_coeff * *\ncompute c all mca/atom seq\n" +
                   run_deck,
               "requires pair_style mca");
  EXPECT_ERROR(good_block + "compute c all mca/atom stress\n", "unknown name stress");
  EXPECT_ERROR(good_block + "pair_style zero 0.001\npair_coeff * *\ncompute e all mca/energy\n" +
                   run_deck,
               "Compute mca/energy requires pair_style mca");
  EXPECT_ERROR(good_block + "compute e all mca/energy all\n",
               "Compute mca/energy takes no arguments");
}

// dt above 0.25 of the stable estimate: a warning (not an error), and extract() gives it
TEST(TimeStep, warning_above_safe_fraction_and_extract)
{
  const std::string log = std::string(MCA_BINARY_DIR) + "/dt_warning.log";
  Sim sim(MPI_COMM_SELF);
  // d / c_p = 1.614e-7 s for NU33 with d = 1 mm; 5e-8 s is 0.31 of it
  sim.cmd(
      "log " + log + "\n" + good_block + "pair_style mca\npair_coeff * * " + elastic() +
      " NU33 NU33\nfix 1 all nve/sphere\nfix 2 all enforce2d\ntimestep 5.0e-8\nrun 0\nlog none");
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("WARNING: Pair style mca: timestep 5e-08 s is above 0.25 of the stable "
                      "estimate"),
            std::string::npos);
  int dim = -1;
  auto *dtc = static_cast<double *>(sim.lmp->force->pair->extract("dt_stable", dim));
  ASSERT_NE(dtc, nullptr);
  EXPECT_EQ(dim, 0);
  const double G = 72.0e9 / (2 * 1.33), K = 72.0e9 / (3 * (1 - 0.66));
  EXPECT_NEAR(*dtc, 1.0e-3 / std::sqrt((K + 4 * G / 3) / 2780.0), 1e-12 * *dtc);
  auto *shear = static_cast<double *>(sim.lmp->force->pair->extract("shear", dim));
  ASSERT_NE(shear, nullptr);
  EXPECT_EQ(dim, 1);
  EXPECT_DOUBLE_EQ(shear[1], G);
}

// automata created after the first run would have no per-automaton state: a clear error
TEST(BadInput, automata_added_after_first_run)
{
  EXPECT_ERROR(
      good_block + "pair_style mca\npair_coeff * * " + elastic() + " NU33 NU33\n" + run_deck +
          "\ncreate_atoms 1 single 0.0025 0.0021 0.0 units box\nset type 1 diameter 0.001\nrun 0",
      "automata were added after the first run", "create all automata before");
}

// fix mca/plasticity: bad keywords and values, a fix without the pair, two fixes
TEST(BadInput, fix_mca_plasticity)
{
  const std::string plastic = repo_dir() + "/tests/data/plastic.mca";
  const std::string pair = "pair_style mca\npair_coeff * * " + plastic + " BILIN BILIN\n";
  EXPECT_ERROR(good_block + "pair_style zero 0.001\npair_coeff * *\nfix p all mca/plasticity\n" +
                   run_deck,
               "Fix mca/plasticity requires pair_style mca");
  EXPECT_ERROR(good_block + pair + "fix p all mca/plasticity yield -1e8\n",
               "yield -1e8 out of range", "valid: > 0 Pa");
  EXPECT_ERROR(good_block + pair + "fix p all mca/plasticity yield 1e8 hardening -5\n",
               "hardening -5 out of range", "valid: >= 0 Pa");
  EXPECT_ERROR(good_block + pair + "fix p all mca/plasticity hardening 1e9\n",
               "hardening needs yield");
  EXPECT_ERROR(good_block + pair + "fix p all mca/plasticity curve_end up\n",
               "curve_end up unknown", "valid: flat extrapolate");
  EXPECT_ERROR(good_block + pair + "fix p all mca/plasticity yield\n", "yield needs a value");
  EXPECT_ERROR(good_block + pair + "fix p all mca/plasticity strength 1\n",
               "unknown keyword strength", "valid: yield hardening curve_end");
  EXPECT_ERROR(good_block + pair + "fix p all mca/plasticity\nfix q all mca/plasticity\n" +
                   run_deck,
               "only one such fix");
}

// a group that leaves out plastic automata: they stay elastic, with a warning that says so
TEST(BadInput, fix_mca_plasticity_group_warning)
{
  const std::string log = std::string(MCA_BINARY_DIR) + "/plastic_warning.log";
  Sim sim(MPI_COMM_SELF);
  sim.cmd("log " + log + "\n" + good_block + "pair_style mca\npair_coeff * * " + repo_dir() +
          "/tests/data/plastic.mca BILIN BILIN\nregion half block INF 0.003 INF INF INF INF units "
          "box\ngroup half region half\nfix p half mca/plasticity\n" +
          run_deck + "\nlog none");
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("automata of plastic materials are outside group half; they stay elastic"),
            std::string::npos);
}

// plasticity on the simple cubic packing: a warning that its free faces yield early
// (doc/Howto_mca.rst, "Energy"); none on fcc
TEST(BadInput, plasticity_on_simple_cubic_warns)
{
  for (const std::string lat : {"sc", "fcc"}) {
    const std::string log = std::string(MCA_BINARY_DIR) + "/sc_warning.log";
    Sim sim(MPI_COMM_SELF);
    const double a = (lat == "sc") ? 1.0e-3 : 1.0e-3 * std::sqrt(2.0);
    sim.cmd("log " + log +
            "\nunits si\nboundary s s s\natom_style sphere\natom_modify map array\n"
            "comm_modify vel yes\nlattice " +
            lat + " " + num(a) +
            "\nregion box block 0 4 0 4 0 4\ncreate_box 1 box\ncreate_atoms 1 box\n"
            "set type 1 diameter 1.0e-3\nneighbor 1.0e-4 bin\npair_style mca\npair_coeff * * " +
            repo_dir() +
            "/tests/data/plastic.mca BILIN\nfix p all mca/plasticity\nfix 1 all nve/sphere\n"
            "timestep 1.0e-8\nrun 0\nlog none");
    std::ifstream in(log);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const bool warned = text.find("plasticity on the simple cubic packing") != std::string::npos;
    EXPECT_EQ(warned, lat == "sc") << lat;
  }
}

// fix mca/bond: the fix without the pair, its arguments, two fixes, and the material-file
// values it uses (doc/bad_input.rst): each error names the material or pair and the key
TEST(BadInput, fix_mca_bond)
{
  const std::string plastic = repo_dir() + "/tests/data/plastic.mca";
  const std::string pair = "pair_style mca\npair_coeff * * " + plastic + " FRAC FRAC\n";
  EXPECT_ERROR(good_block + "pair_style zero 0.001\npair_coeff * *\nfix b all mca/bond\n" +
                   run_deck,
               "Fix mca/bond requires pair_style mca");
  EXPECT_ERROR(good_block + pair + "fix b all mca/bond strength 1\n", "Fix mca/bond",
               "unknown keyword strength");
  EXPECT_ERROR(good_block + pair + "group half id 1:10\nfix b half mca/bond\n", "Fix mca/bond",
               "group must be all");
  EXPECT_ERROR(good_block + pair + "fix b all mca/bond\nfix c all mca/bond\n" + run_deck,
               "Fix mca/bond", "only one such fix");
  const std::string head =
      "# DATE: 2026-12-13 UNITS: si\nmaterial X\n E 7e10\n nu 0.3\n density 2700\n";
  const struct {
    const char *name, *text, *want1, *want2;
  } cases[] = {
      {"bad_st.mca", " sigma_t 0\n sigma_c 4e8\n eps_max 0.1\nend\n", "sigma_t = 0",
       "valid: sigma_t > 0 Pa"},
      {"bad_sc.mca", " sigma_t 2e8\n sigma_c -4e8\n eps_max 0.1\nend\n", "sigma_c = -400000000",
       "valid: sigma_c > 0 Pa"},
      {"bad_em.mca", " sigma_t 2e8\n sigma_c 4e8\n eps_max 0\nend\n", "eps_max = 0",
       "valid: eps_max > 0"},
      {"bad_some.mca", " sigma_t 2e8\nend\n", "material X", "all of sigma_t, sigma_c, eps_max"},
      {"bad_smin.mca",
       "end\ninterface X X\n sigma_link_min 6e8\n sigma_link_max 1.5e8\n W_min 3e7\n W_max "
       "3e6\nend\n",
       "interface X X", "sigma_link_max = 150000000 must be >= sigma_link_min = 600000000"},
      {"bad_w.mca",
       "end\ninterface X X\n sigma_link_min 1.5e8\n sigma_link_max 6e8\n W_min 3e6\n W_max "
       "3e7\nend\n",
       "interface X X", "W_max = 30000000 must be <= W_min = 3000000"},
      {"bad_w0.mca",
       "end\ninterface X X\n sigma_link_min 1.5e8\n sigma_link_max 6e8\n W_min 0\n W_max 0\nend\n",
       "interface X X", "valid: > 0 J/m^3"},
  };
  for (const auto &c : cases) {
    const std::string f = write_file(c.name, head + c.text);
    EXPECT_ERROR(good_block + "pair_style mca\npair_coeff * * " + f + " X X\n", c.want1, c.want2);
  }
}

// fix mca/thermal: the fix without the pair or the temperature property, its arguments, a
// material of the group without heat keys, a time step beyond the conduction limit
TEST(BadInput, fix_mca_thermal)
{
  const std::string thermal = repo_dir() + "/tests/data/thermal.mca";
  const std::string prop = "fix tp all property/atom temperature heatflow ghost yes\n";
  const std::string pair = "pair_style mca\npair_coeff * * " + thermal + " AL AL\n";
  EXPECT_ERROR(good_block + prop +
                   "pair_style zero 0.001\npair_coeff * *\nfix t all mca/thermal\n" + run_deck,
               "Fix mca/thermal requires pair_style mca");
  EXPECT_ERROR(good_block + pair + "fix t all mca/thermal\n" + run_deck,
               "Fix mca/thermal requires the per-atom temperature property",
               "fix ID all property/atom temperature");
  EXPECT_ERROR(good_block + prop + pair + "fix t all mca/thermal T0 -5\n",
               "Fix mca/thermal: T0 (K) -5 out of range (valid: > 0)");
  EXPECT_ERROR(good_block + prop + pair + "fix t all mca/thermal boundary all -1 300\n",
               "boundary h (W/m^2/K) -1 out of range (valid: >= 0)");
  EXPECT_ERROR(good_block + prop + pair + "fix t all mca/thermal boundary none 10 300\n",
               "Fix mca/thermal: boundary group none does not exist");
  EXPECT_ERROR(good_block + prop + pair + "fix t all mca/thermal boundary all 10\n",
               "Fix mca/thermal: keyword boundary needs 3 values");
  EXPECT_ERROR(good_block + prop + pair + "fix t all mca/thermal fixed all 0\n",
               "fixed T (K) 0 out of range (valid: > 0)");
  EXPECT_ERROR(good_block + prop + pair + "fix t all mca/thermal plastic maybe\n",
               "Fix mca/thermal: plastic maybe unknown (valid: yes no)");
  EXPECT_ERROR(good_block + prop + pair + "fix t all mca/thermal softening 1\n",
               "Fix mca/thermal: softening 1 unknown (valid: yes no)");
  EXPECT_ERROR(good_block + prop + pair + "fix t all mca/thermal radiation yes\n",
               "Fix mca/thermal: unknown keyword radiation",
               "valid: T0 boundary fixed plastic friction fracture viscous softening");
  EXPECT_ERROR(good_block + prop + pair + "fix t all mca/thermal\nfix u all mca/thermal\n" +
                   run_deck,
               "Fix mca/thermal: only one such fix");
  EXPECT_ERROR(good_block + prop + pair +
                   "fix t all mca/thermal\nfix h all heat/flow constant "
                   "900\n" +
                   run_deck,
               "Fix mca/thermal and fix heat/flow would both integrate the temperature");
  EXPECT_ERROR(good_block + prop + "pair_style mca\npair_coeff * * " + thermal +
                   " AL COLD\nset type 2 type 2\nset group all type/fraction 2 0.5 1\n"
                   "fix t all mca/thermal\n" +
                   run_deck,
               "Fix mca/thermal: material COLD (atom type 2) in group all has no conductivity");
  // with mass scaling the mechanical step can be far beyond the conduction limit
  EXPECT_ERROR(good_block + prop + "pair_style mca mass_scale 1e12\npair_coeff * * " + thermal +
                   " AL AL\nfix t all mca/thermal\nfix 2 all enforce2d\ntimestep 0.1\nrun 0",
               "Fix mca/thermal: time step 0.1 s exceeds the conduction limit",
               "reduce the time step, the conductivity or the contact_conductance");
}

// automata at or above T_melt: a warning that the model is solid-state (once), and their count
TEST(BadInput, fix_mca_thermal_melting_warning)
{
  const std::string log = std::string(MCA_BINARY_DIR) + "/melting_warning.log";
  Sim sim(MPI_COMM_SELF);
  sim.cmd("log " + log + "\n" + good_block +
          "fix tp all property/atom temperature heatflow ghost yes\npair_style mca\n"
          "pair_coeff * * " +
          repo_dir() +
          "/tests/data/thermal.mca ALJC ALJC\nregion half block INF 0.003 INF INF INF INF units "
          "box\nset region half temperature 800\nfix t all mca/thermal T0 300\n" +
          run_deck + "\nlog none");
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("automata are at or above T_melt of their material at step 0"),
            std::string::npos);
  const double n = sim.eval("f_t[11]");
  std::printf("[ melting ] %g automata at or above T_melt, of %g\n", n, sim.eval("count(all)"));
  EXPECT_GT(n, 0.0);
  EXPECT_LT(n, sim.eval("count(all)"));
}

// a NaN or infinity appearing during a run (here put into one automaton's velocity, or its
// spin) ends the run at once with an error naming the automaton and the step
TEST(BadInput, non_finite_state_during_run)
{
  for (const char *what : {"v", "omega"}) {
    Sim sim(MPI_COMM_SELF);
    sim.cmd(good_block + "pair_style mca\npair_coeff * * " + elastic() + " NU33 NU33\n" + run_deck +
            "\nrun 10");
    auto *lmp = sim.lmp;
    const int i = lmp->atom->map(7);
    ASSERT_GE(i, 0);
    if (std::string(what) == "v")
      lmp->atom->v[i][0] = std::nan("");
    else
      lmp->atom->omega[i][2] = HUGE_VAL;
    const std::string msg = sim.error_of("run 5");
    print_error(msg);
    EXPECT_NE(msg.find("automaton 7 has a non-finite state at step 11"), std::string::npos)
        << what << ": " << msg;
  }
  // the same run without the fault goes on
  Sim sim(MPI_COMM_SELF);
  sim.cmd(good_block + "pair_style mca\npair_coeff * * " + elastic() + " NU33 NU33\n" + run_deck +
          "\nrun 10\nrun 5");
}

// write_data keeps no pair history: a warning when links are live; a deck that continues
// from the data file gets its links back from the initial-link rule (doc/pair_mca.rst)
TEST(DataFile, write_data_warns_and_links_are_remade)
{
  const std::string log = std::string(MCA_BINARY_DIR) + "/write_data.log";
  const std::string data = std::string(MCA_BINARY_DIR) + "/links.data";
  const std::string pair = "pair_style mca\npair_coeff * * " + elastic() + " NU33 NU33\n";
  double nlinks = 0.0;
  {
    Sim sim(MPI_COMM_SELF);
    sim.cmd("log " + log + "\n" + good_block + pair +
            "compute a all mca/atom nlink\n"
            "compute n all reduce sum c_a\nthermo_style custom step c_n\n" +
            run_deck + "\nrun 10\nwrite_data " + data + "\nlog none");
    nlinks = sim.eval("c_n");
    std::ifstream in(log);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("WARNING: Pair style mca: write_data keeps no pair history: the " +
                        std::to_string(static_cast<long>(nlinks / 2)) + " live links"),
              std::string::npos);
    EXPECT_NE(text.find("use write_restart to keep them"), std::string::npos);
  }
  ASSERT_GT(nlinks, 0.0);
  Sim sim(MPI_COMM_SELF);
  sim.cmd(
      "units si\ndimension 2\nboundary s s p\natom_style sphere\natom_modify map array\n"
      "comm_modify vel yes\nread_data " +
      data + "\n" + pair +
      "compute a all mca/atom nlink\ncompute n all reduce sum c_a\nthermo_style custom step c_n\n" +
      run_deck);
  EXPECT_EQ(sim.eval("c_n"), nlinks);
}

// write_data before the first run (no links yet) says nothing
TEST(DataFile, write_data_without_links_is_silent)
{
  const std::string log = std::string(MCA_BINARY_DIR) + "/write_data0.log";
  Sim sim(MPI_COMM_SELF);
  sim.cmd("log " + log + "\n" + good_block + "pair_style mca\npair_coeff * * " + elastic() +
          " NU33 NU33\nwrite_data " + std::string(MCA_BINARY_DIR) + "/nolinks.data\nlog none");
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.find("write_data keeps no pair history"), std::string::npos);
}

// a restart of an older pair mca format (format 1: history records with an orientation mark,
// its pair section began with the packing, >= 0) is refused with the reason, not misread
TEST(Restart, older_pair_format_is_a_clear_error)
{
  const std::string file = std::string(MCA_BINARY_DIR) + "/format.restart";
  const std::string pair = "pair_style mca\npair_coeff * * " + elastic() + " NU33 NU33\n";
  {
    Sim sim(MPI_COMM_SELF);
    sim.cmd(good_block + pair + run_deck + "\nwrite_restart " + file);
  }
  EXPECT_EQ(deck_error("read_restart " + file + "\n" + run_deck), "");
  // the pair section: the style name "mca" with its terminating zero, then the format (-5)
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  int format = -5;
  const std::string key = std::string("mca", 4) + std::string(reinterpret_cast<char *>(&format), 4);
  const size_t at = bytes.find(key);
  ASSERT_NE(at, std::string::npos) << "no pair mca section of format 5 in " << file;
  ASSERT_EQ(bytes.find(key, at + 1), std::string::npos);
  // format 4 is format 5 without the core setting (the fifth of the settings' doubles, after
  // the format and three ints, then four doubles): it is read, as a run without the core
  {
    std::string old = bytes;
    format = -4;
    old.replace(at + 4, 4, std::string(reinterpret_cast<char *>(&format), 4));
    old.erase(at + 4 + 16 + 32, 8);
    std::ofstream(file, std::ios::binary) << old;
    EXPECT_EQ(deck_error("read_restart " + file + "\n" + run_deck), "");
  }
  // format 3 (the tallies in the state store) and format 2 (an accumulated volumetric strain)
  for (format = -3; format <= -2; format++) {
    bytes.replace(at + 4, 4, std::string(reinterpret_cast<char *>(&format), 4));
    std::ofstream(file, std::ios::binary) << bytes;
    const std::string which = "restart format " + std::to_string(-format);
    EXPECT_ERROR("read_restart " + file, "Pair style mca", which.c_str(),
                 "reads formats 4 and 5 only");
  }
  format = 0;    // as format 1 began: the packing (AUTO)
  bytes.replace(at + 4, 4, std::string(reinterpret_cast<char *>(&format), 4));
  std::ofstream(file, std::ios::binary) << bytes;
  EXPECT_ERROR("read_restart " + file, "Pair style mca", "restart format 1",
               "reads formats 4 and 5 only");
}
