/* ----------------------------------------------------------------------
   MCA package for LAMMPS: fix mca/bond (spec sections 4 and 8).
   fix ID group mca/bond

   The fix holds the fracture and bonding parameters per type pair and the
   global output; pair mca calls kinetics() in its correction pass, after the
   plastic correction (spec section 3, step 4), for every pair that may change
   (may_break(), PairMCA::mark_hot()).
------------------------------------------------------------------------- */

#include "fix_mca_bond.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "pair_mca.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <mpi.h>

using namespace LAMMPS_NS;
using namespace MCA_NS;

/* ---------------------------------------------------------------------- */

FixMCABond::FixMCABond(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), pair(nullptr), ntypes(0), nbroken(0), nformed(0), broken_mine(0.0),
    formed_mine(0.0)
{
  if (narg > 3) error->all(FLERR, "Fix mca/bond: unknown keyword {} (this fix takes none)", arg[3]);
  if (strcmp(arg[1], "all") != 0)
    error->all(FLERR,
               "Fix mca/bond: the group must be all (links between groups are pairs "
               "of the pair style; use the material file to make pairs unbreakable)");
  vector_flag = 1;
  size_vector = 6;
  global_freq = 1;
  extvector = 1;
  restart_global = 1;
}

int FixMCABond::setmask()
{
  return 0;    // no integrator hooks: pair mca calls kinetics()
}

/* ----------------------------------------------------------------------
   per type pair: strengths of the weaker non-rigid material (a rigid one has none),
   bonding from the interface block
------------------------------------------------------------------------- */

void FixMCABond::init()
{
  pair = dynamic_cast<PairMCA *>(force->pair_match("^mca", 0));
  if (!pair) error->all(FLERR, "Fix mca/bond requires pair_style mca");
  if (modify->get_fix_by_style("^mca/bond").size() > 1)
    error->all(FLERR, "Fix mca/bond: only one such fix may be defined");
  // eq. (9) needs the equivalent strain increments only of the automata of pairs that fracture:
  // pair mca makes those on demand (FixMCABond::FRACTURES)

  ntypes = atom->ntypes;
  params.assign((ntypes + 1) * (ntypes + 1), PairParams());
  for (int i = 1; i <= ntypes; i++)
    for (int j = 1; j <= ntypes; j++) {
      PairParams &p = params[i * (ntypes + 1) + j];
      p = PairParams();
      const Material &mi = pair->type_material(i), &mj = pair->type_material(j);
      if (mi.rigid && mj.rigid) continue;    // one rigid body: never links or breaks
      const Material *weak = nullptr;
      for (const Material *m : {&mi, &mj}) {
        if (m->rigid || !(m->sigma_t > 0.0)) continue;
        if (!weak || m->sigma_t < weak->sigma_t) weak = m;
      }
      // the link is as strong as its weaker material (a material without strengths is
      // unbreakable, so a pair of two such materials is too)
      if (weak) {
        p.breakable = 1;
        p.A = weak->sigma_c / weak->sigma_t;
        p.sigma_c = weak->sigma_c;
        p.inv_eps_max = 1.0 / weak->eps_max;
      }
      const Interface *f = pair->type_interface(i, j);
      if (f && f->bonding) {
        p.bondable = 1;
        p.smin = f->sigma_link_min;
        p.smax = f->sigma_link_max;
        p.Wmin = f->W_min;
        p.Wmax = f->W_max;
      }
    }
  // an automaton of type i is a or b of its pairs: both orders of each type pair
  share_bounds.assign(ntypes + 1, {});
  for (int i = 1; i <= ntypes; i++)
    for (int j = 1; j <= ntypes; j++)
      for (const PairParams *p : {&params[i * (ntypes + 1) + j], &params[j * (ntypes + 1) + i]})
        if (p->breakable)
          share_bounds[i].push_back({0.25 * (p->A + 1.0), 0.75 * (p->A - 1.0), 0.5 * p->sigma_c});
}

/* ---------------------------------------------------------------------- */

void FixMCABond::begin_step()
{
  nbroken = nformed = 0;
}

// after the pair's force pass of a step: this rank's totals
void FixMCABond::end_step()
{
  broken_mine += nbroken;
  formed_mine += nformed;
}

double FixMCABond::events_all(int n)
{
  const double mine[4] = {static_cast<double>(nbroken), static_cast<double>(nformed), broken_mine,
                          formed_mine};
  double all = 0.0;
  MPI_Allreduce(&mine[n], &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

/* ----------------------------------------------------------------------
   [1] broken this step, [2] formed this step, [3] broken in total, [4] formed in
   total, [5] linked pairs now, [6] linked area now (m^2)
------------------------------------------------------------------------- */

double FixMCABond::compute_vector(int n)
{
  if (n < 4) return events_all(n);
  double **s = pair ? pair->current_store() : nullptr;
  double mine = 0.0, all = 0.0;
  if (s)
    for (int i = 0; i < atom->nlocal; i++)
      mine += 0.5 * s[i][n == 4 ? PairMCA::S_NLINK : PairMCA::S_AREA];
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

/* ---------------------------------------------------------------------- */

void FixMCABond::write_restart(FILE *fp)
{
  double list[2] = {events_all(2), events_all(3)};    // collective: every rank
  if (comm->me == 0) {
    int size = 2 * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 2, fp);
  }
}

void FixMCABond::restart(char *buf)
{
  auto *list = reinterpret_cast<double *>(buf);
  // the totals before the restart count as rank 0's
  broken_mine = (comm->me == 0) ? list[0] : 0.0;
  formed_mine = (comm->me == 0) ? list[1] : 0.0;
}
