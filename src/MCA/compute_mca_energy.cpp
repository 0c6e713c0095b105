/* ----------------------------------------------------------------------
   MCA package for LAMMPS: compute mca/energy (doc/compute_mca_energy.rst).
   compute ID group mca/energy

   [1] stored elastic energy of pair mca (J, all automata: its pair and mean-stress parts),
   [2] plastic dissipation (the spring energy the plastic corrections removed), [3] Coulomb
   slip work, [4] released link energy (fracture less bonding), [5] viscous traction work,
   [6] the sum of [2]-[5] (J, the automata of the group: each pair's dissipation is shared by
   its two automata)
------------------------------------------------------------------------- */

#include "compute_mca_energy.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "pair_mca.h"
#include "update.h"

#include <mpi.h>

using namespace LAMMPS_NS;
using namespace MCA_NS;

ComputeMCAEnergy::ComputeMCAEnergy(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pair(nullptr)
{
  if (narg != 3)
    error->all(FLERR, "Compute mca/energy takes no arguments (compute ID group mca/energy)");
  vector_flag = 1;
  size_vector = 6;
  extvector = 1;
  peflag = 1;    // [1] needs the pair's energy tallied on the step
  timeflag = 1;
  vector = values;
}

void ComputeMCAEnergy::init()
{
  pair = dynamic_cast<PairMCA *>(force->pair_match("^mca", 0));
  if (!pair) error->all(FLERR, "Compute mca/energy requires pair_style mca");
}

void ComputeMCAEnergy::compute_vector()
{
  invoked_vector = update->ntimestep;
  if (update->eflag_global != invoked_vector)
    error->all(FLERR,
               "Compute mca/energy: energy was not tallied on step {} (use it on thermo "
               "steps or with a fix that requests energy)",
               update->ntimestep);
  double mine[6] = {pair->eng_vdwl, 0.0, 0.0, 0.0, 0.0, 0.0};
  double **w = pair->dissipation();
  const int *mask = atom->mask;
  if (w)
    for (int i = 0; i < atom->nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      const double v = pair->cell_volume(i);
      for (int c = 0; c < NDISSIPATION; c++) mine[1 + c] += v * w[i][c];
    }
  mine[5] = mine[1] + mine[2] + mine[3] + mine[4];
  MPI_Allreduce(mine, values, 6, MPI_DOUBLE, MPI_SUM, world);
}
