// libFuzzer harness for the argument parsers of the MCA styles: pair_style mca, pair_coeff,
// fix mca/plasticity, fix mca/bond, fix rigid-tool, compute mca/atom, compute mca/porosity,
// compute mca/energy, fix mca/thermal.
//
// An input is one command line: its first byte picks the command, the rest (to the first
// newline) are its arguments. The command runs on a small 2D system (two plates and a tool,
// every other MCA style at its defaults), then "run 0" initialises and sets the system up.
// Each step must either succeed or end with a LAMMPS error (LAMMPSException); anything else
// (a crash, an uncaught C++ exception, an ASan or UBSan report, a leak, a hang) is a finding,
// and so is a run that succeeds with a non-finite force or position ("accepted nonsense").
//
// The MCA sources are compiled into the harness (instrumented for coverage) and registered
// in a plain LAMMPS (liblammps_plain, no MCA inside) as the plugin would register them.
//   build: tests/fuzz/CMakeLists.txt (clang++ -fsanitize=fuzzer,address,undefined)
//   run:   fuzz_styles -dict=styles.dict corpus_out/ tests/fuzz/corpus_styles/
#include "atom.h"
#include "compute.h"
#include "compute_mca_atom.h"
#include "compute_mca_energy.h"
#include "compute_mca_porosity.h"
#include "exceptions.h"
#include "fix.h"
#include "fix_mca_bond.h"
#include "fix_mca_plasticity.h"
#include "fix_mca_thermal.h"
#include "fix_rigid_tool.h"
#include "force.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "pair_mca.h"

#include <mpi.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

using namespace LAMMPS_NS;

static LAMMPS *lmp = nullptr;
static std::string potential;

extern "C" const char *__asan_default_options()
{
  return "leak_check_at_exit=0";
}

template <class T> static Pair *pair_creator(LAMMPS *l)
{
  return new T(l);
}
template <class T> static Fix *fix_creator(LAMMPS *l, int narg, char **arg)
{
  return new T(l, narg, arg);
}
template <class T> static Compute *compute_creator(LAMMPS *l, int narg, char **arg)
{
  return new T(l, narg, arg);
}

// the MCA styles in this LAMMPS instance's style maps (made anew by every clear)
static void register_styles()
{
  (*lmp->force->pair_map)["mca"] = &pair_creator<PairMCA>;
  (*lmp->modify->fix_map)["mca/plasticity"] = &fix_creator<FixMCAPlasticity>;
  (*lmp->modify->fix_map)["mca/bond"] = &fix_creator<FixMCABond>;
  (*lmp->modify->fix_map)["rigid-tool"] = &fix_creator<FixRigidTool>;
  (*lmp->modify->fix_map)["mca/thermal"] = &fix_creator<FixMCAThermal>;
  (*lmp->modify->compute_map)["mca/atom"] = &compute_creator<ComputeMCAAtom>;
  (*lmp->modify->compute_map)["mca/porosity"] = &compute_creator<ComputeMCAPorosity>;
  (*lmp->modify->compute_map)["mca/energy"] = &compute_creator<ComputeMCAEnergy>;
}

extern "C" int LLVMFuzzerInitialize(int *argc, char ***argv)
{
  MPI_Init(argc, argv);
  const char *args[] = {"fuzz", "-nocite", "-log", "none", "-screen", "none"};
  lmp = new LAMMPS(6, const_cast<char **>(args), MPI_COMM_SELF);
  const char *dir = std::getenv("MCA_FUZZ_POTENTIAL");
  potential = dir ? dir : "duralumin.mca";
  return 0;
}

static void run_input(const uint8_t *data, size_t size);

// one valid run before the fuzzing: Open MPI's collectives allocate their buffers at first
// use and keep them, which the per-input leak check would otherwise report
static void warm_up()
{
  static bool done = false;
  if (done) return;
  done = true;
  const uint8_t valid[] = "\x05seq";
  run_input(valid, sizeof(valid) - 1);
}

static void require(bool ok)
{
  if (!ok) std::abort();    // a run that succeeded with a non-finite state
}

// the system: a 2D hex block of D16T plates (types 1, 2) with a tool disk (type 3)
static void make_system()
{
  lmp->input->one("clear");
  register_styles();
  for (const char *c :
       {"units si", "dimension 2", "boundary s s p", "atom_style sphere", "atom_modify map array",
        "comm_modify vel yes", "neighbor 1.0e-4 bin", "lattice hex 0.5e-3",
        "region box block 0 0.006 0 0.004 -0.25e-3 0.25e-3 units box", "create_box 3 box",
        "create_atoms 1 box", "region low block INF INF INF 0.002 INF INF units box",
        "set region low type 2", "region disk cylinder z 0.003 0.002 0.0008 INF INF units box",
        "set region disk type 3", "set type * diameter 0.5e-3", "group plates type 1 2",
        "group tool type 3", "timestep 1.0e-8"})
    lmp->input->one(c);
}

static const char *const pair_default = "pair_style mca";
static std::string coeff_default()
{
  return "pair_coeff * * " + potential + " D16T D16T Tool";
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  warm_up();
  run_input(data, size);
  return 0;
}

static void run_input(const uint8_t *data, size_t size)
{
  if (size < 1) return;
  std::string args;
  for (size_t k = 1; k < size && data[k] != '\n' && args.size() < 400; ++k) {
    const char c = static_cast<char>(data[k]);
    // the LAMMPS input line's own syntax (variables, continuation, comments, quotes) is not
    // what is fuzzed here: the styles' parsers are
    if (c == '$' || c == '&' || c == '#' || c == '"' || c == '\'' || c == '\0') continue;
    args += c;
  }
  const int which = data[0] % 9;
  try {
    make_system();
    lmp->input->one(which == 0 ? std::string("pair_style mca ") + args : pair_default);
    lmp->input->one(which == 1 ? "pair_coeff " + args : coeff_default());
    if (which == 2) lmp->input->one("fix p plates mca/plasticity " + args);
    if (which == 3) lmp->input->one("fix b all mca/bond " + args);
    if (which == 4) lmp->input->one("fix t tool rigid-tool " + args);
    if (which == 5) lmp->input->one("compute c all mca/atom " + args);
    if (which == 6) lmp->input->one("compute c plates mca/porosity " + args);
    if (which == 7) lmp->input->one("compute c plates mca/energy " + args);
    if (which == 8) {
      lmp->input->one("fix tp all property/atom temperature heatflow ghost yes");
      lmp->input->one("fix h all mca/thermal " + args);
    }
    lmp->input->one("fix nve all nve/sphere");
    lmp->input->one("run 0 post no");
  } catch (LAMMPSException &) {
    return;    // a clear LAMMPS error: the expected outcome for bad input
  }
  Atom *atom = lmp->atom;
  for (int i = 0; i < atom->nlocal; i++)
    for (int d = 0; d < 3; d++)
      require(std::isfinite(atom->f[i][d]) && std::isfinite(atom->x[i][d]));
  // what the accepted style then reports is finite (and a porosity a fraction)
  try {
    if (which == 4 || which == 8) {
      Fix *f = lmp->modify->get_fix_by_id(which == 4 ? "t" : "h");
      for (int k = 0; k < f->size_vector; k++) require(std::isfinite(f->compute_vector(k)));
      if (which == 8)    // and every temperature
        for (int i = 0; i < atom->nlocal; i++) require(std::isfinite(atom->temperature[i]));
    } else if (which == 5) {
      Compute *c = lmp->modify->get_compute_by_id("c");
      c->compute_peratom();
      for (int i = 0; i < atom->nlocal; i++)
        if (c->size_peratom_cols == 0)
          require(std::isfinite(c->vector_atom[i]));
        else
          for (int k = 0; k < c->size_peratom_cols; k++)
            require(std::isfinite(c->array_atom[i][k]));
    } else if (which == 6 || which == 7) {
      Compute *c = lmp->modify->get_compute_by_id("c");
      c->compute_vector();
      if (which == 6) require(c->vector[0] >= 0.0 && c->vector[0] <= 1.0);    // a fraction
      for (int k = 0; k < c->size_vector; k++) require(std::isfinite(c->vector[k]));
    }
  } catch (LAMMPSException &) {
    return;
  }
  return;
}
