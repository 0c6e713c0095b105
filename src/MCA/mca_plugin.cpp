/* ----------------------------------------------------------------------
   MCA package for LAMMPS: plugin registration (plugin load mcaplugin.so).
------------------------------------------------------------------------- */

#include "lammpsplugin.h"
#include "version.h"

#include "compute_mca_atom.h"
#include "fix_mca_bond.h"
#include "fix_mca_plasticity.h"
#include "pair_mca.h"

using namespace LAMMPS_NS;

static Pair *pair_mca_creator(LAMMPS *lmp)
{
  return new PairMCA(lmp);
}

static Compute *compute_mca_atom_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new ComputeMCAAtom(lmp, argc, argv);
}

static Fix *fix_mca_plasticity_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixMCAPlasticity(lmp, argc, argv);
}

static Fix *fix_mca_bond_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixMCABond(lmp, argc, argv);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  lammpsplugin_t plugin;
  auto register_plugin = (lammpsplugin_regfunc) regfunc;

  plugin.version = LAMMPS_VERSION;
  plugin.style = "pair";
  plugin.name = "mca";
  plugin.info = "MCA pair style: movable cellular automata";
  plugin.author = "MCA package developers";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_mca_creator;
  plugin.handle = handle;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "compute";
  plugin.name = "mca/atom";
  plugin.info = "MCA per-automaton output";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_mca_atom_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "mca/plasticity";
  plugin.info = "MCA von Mises plasticity (Wilkins radial return)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_mca_plasticity_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "mca/bond";
  plugin.info = "MCA fracture and bonding of pairs";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_mca_bond_creator;
  (*register_plugin)(&plugin, lmp);
}
