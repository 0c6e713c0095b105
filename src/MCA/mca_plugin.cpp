/* ----------------------------------------------------------------------
   MCA package for LAMMPS: plugin registration (plugin load mcaplugin.so).
------------------------------------------------------------------------- */

#include "lammpsplugin.h"
#include "version.h"

#include "compute_mca_atom.h"
#include "compute_mca_energy.h"
#include "compute_mca_porosity.h"
#include "fix_mca_bond.h"
#include "fix_mca_plasticity.h"
#include "fix_mca_thermal.h"
#include "fix_rigid_tool.h"
#include "pair_mca.h"

using namespace LAMMPS_NS;

namespace {
Pair *pair_mca_creator(LAMMPS *lmp)
{
  return new PairMCA(lmp);
}

// fixes and computes share one constructor signature
template <class T> T *creator(LAMMPS *lmp, int argc, char **argv)
{
  return new T(lmp, argc, argv);
}

void add(lammpsplugin_regfunc reg, void *lmp, void *handle, const char *style, const char *name,
         const char *info, void *factory, bool v1)
{
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.style = style;
  plugin.name = name;
  plugin.info = info;
  plugin.author = "MCA package developers";
  if (v1)
    plugin.creator.v1 = (lammpsplugin_factory1 *) factory;
  else
    plugin.creator.v2 = (lammpsplugin_factory2 *) factory;
  plugin.handle = handle;
  (*reg)(&plugin, lmp);
}
}    // namespace

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto reg = (lammpsplugin_regfunc) regfunc;
  add(reg, lmp, handle, "pair", "mca", "MCA pair style: movable cellular automata",
      (void *) &pair_mca_creator, true);
  add(reg, lmp, handle, "compute", "mca/atom", "MCA per-automaton output",
      (void *) &creator<ComputeMCAAtom>, false);
  add(reg, lmp, handle, "compute", "mca/energy", "MCA stored energy and dissipation",
      (void *) &creator<ComputeMCAEnergy>, false);
  add(reg, lmp, handle, "compute", "mca/porosity", "MCA porosity and crack content of a region",
      (void *) &creator<ComputeMCAPorosity>, false);
  add(reg, lmp, handle, "fix", "mca/plasticity", "MCA von Mises plasticity (Wilkins radial return)",
      (void *) &creator<FixMCAPlasticity>, false);
  add(reg, lmp, handle, "fix", "mca/bond", "MCA fracture and bonding of pairs",
      (void *) &creator<FixMCABond>, false);
  add(reg, lmp, handle, "fix", "mca/thermal", "MCA heat: conduction, dissipation heat, softening",
      (void *) &creator<FixMCAThermal>, false);
  add(reg, lmp, handle, "fix", "rigid-tool", "MCA rigid rotating and translating tool",
      (void *) &creator<FixRigidTool>, false);
}
