/* ----------------------------------------------------------------------
   MCA package for LAMMPS: compute mca/porosity (doc/compute_mca_porosity.rst).
   compute ID group mca/porosity region R [resolution h]

   Porosity the way one measures it on a picture of the weld: sample the region on a
   grid of spacing h, finer than the automata; a sample point is solid if it lies within
   the covering radius of some automaton's cell (d / sqrt(3) for the 2D hexagonal cell,
   so a perfect packing gives 0). Crack content: unlinked (contact) area over all pair
   area of the automata in the region.
------------------------------------------------------------------------- */

#include "compute_mca_porosity.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "pair_mca.h"
#include "region.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mpi.h>

using namespace LAMMPS_NS;
using namespace MCA_NS;

static constexpr double BIG = 1.0e300;
// sample points of one evaluation: every evaluation visits each of them; 1e7 cover a 3D weld
// zone at 1/5 of a 0.25 mm automaton, and a finer grid is a typo more often than a need
static constexpr double MAX_POINTS = 1.0e7;

/* ---------------------------------------------------------------------- */

ComputeMCAPorosity::ComputeMCAPorosity(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), region(nullptr), pair(nullptr), h(0.0), h_given(0), warned_empty(0)
{
  if (narg < 5 || strcmp(arg[3], "region") != 0)
    error->all(FLERR,
               "Compute mca/porosity: usage compute ID group mca/porosity region R "
               "[resolution h]");
  region_id = arg[4];
  if (!domain->get_region_by_id(region_id))
    error->all(FLERR, "Compute mca/porosity: region {} does not exist", region_id);
  int iarg = 5;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "resolution") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "Compute mca/porosity: resolution needs a value");
      h = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(h > 0.0) || !std::isfinite(h))
        error->all(FLERR, "Compute mca/porosity: resolution {} out of range (valid: h > 0 m)",
                   arg[iarg + 1]);
      h_given = 1;
      iarg += 2;
    } else {
      error->all(FLERR, "Compute mca/porosity: unknown keyword {} (valid: resolution)", arg[iarg]);
    }
  }
  vector_flag = 1;
  size_vector = 3;
  extvector = 0;
  vector = new double[3];
}

ComputeMCAPorosity::~ComputeMCAPorosity()
{
  delete[] vector;
}

void ComputeMCAPorosity::init()
{
  pair = dynamic_cast<PairMCA *>(force->pair_match("^mca", 0));
  if (!pair) error->all(FLERR, "Compute mca/porosity requires pair_style mca");
  region = domain->get_region_by_id(region_id);
  if (!region) error->all(FLERR, "Compute mca/porosity: region {} does not exist", region_id);
  if (!h_given) {
    // default: a fifth of the smallest automaton of the group
    double dmin = BIG, all;
    for (int i = 0; i < atom->nlocal; i++)
      if (atom->mask[i] & groupbit) dmin = std::min(dmin, 2.0 * atom->radius[i]);
    MPI_Allreduce(&dmin, &all, 1, MPI_DOUBLE, MPI_MIN, world);
    if (!(all < BIG))
      error->all(FLERR, "Compute mca/porosity: group {} is empty", group->names[igroup]);
    h = 0.2 * all;
  }
  // the grid must fit a run: at most MAX_POINTS sample points over the region's bounding box
  // (the box where the region has none), each visited at every evaluation
  double lo[3], hi[3];
  for (int k = 0; k < 3; k++) {
    lo[k] = domain->boxlo[k];
    hi[k] = domain->boxhi[k];
  }
  clamp_to_region(lo, hi);
  double npoints = 1.0;
  for (int k = 0; k < domain->dimension; k++) npoints *= std::max(hi[k] - lo[k], 0.0) / h + 1.0;
  if (!(npoints <= MAX_POINTS))
    error->all(FLERR,
               "Compute mca/porosity: resolution {} m gives {:.3g} sample points in region {} "
               "(valid: at most {:.0e}; a coarser h)",
               h, npoints, region_id, MAX_POINTS);
}

void ComputeMCAPorosity::clamp_to_region(double *lo, double *hi) const
{
  if (!region->bboxflag || region->dynamic_check()) return;
  const double elo[3] = {region->extent_xlo, region->extent_ylo, region->extent_zlo};
  const double ehi[3] = {region->extent_xhi, region->extent_yhi, region->extent_zhi};
  for (int k = 0; k < domain->dimension; k++) {
    lo[k] = std::max(lo[k], elo[k]);
    hi[k] = std::min(hi[k], ehi[k]);
  }
}

/* ----------------------------------------------------------------------
   this rank's sample points: a global grid (k + 1/2) h from the box corner, each point
   sampled by the rank whose subdomain holds it; owned and ghost automata binned by the
   largest covering radius
------------------------------------------------------------------------- */

void ComputeMCAPorosity::sample(double &nvoid, double &ntotal)
{
  const int dim = domain->dimension;
  double **x = atom->x;
  int *mask = atom->mask;
  const int nall = atom->nlocal + atom->nghost;
  double rmax = 0.0;
  for (int i = 0; i < nall; i++)
    if (mask[i] & groupbit) rmax = std::max(rmax, pair->cell_cover(i));
  double lo[3], hi[3];
  for (int k = 0; k < 3; k++) {
    lo[k] = domain->sublo[k];
    hi[k] = domain->subhi[k];
  }
  clamp_to_region(lo, hi);
  // grid index ranges of points p = boxlo + (k + 1/2) h with lo <= p < hi
  long kmin[3] = {0, 0, 0}, kmax[3] = {0, 0, 0};    // kmax exclusive
  for (int k = 0; k < dim; k++) {
    kmin[k] = static_cast<long>(std::ceil((lo[k] - domain->boxlo[k]) / h - 0.5));
    kmax[k] = static_cast<long>(std::ceil((hi[k] - domain->boxlo[k]) / h - 0.5));
    if (kmax[k] < kmin[k]) kmax[k] = kmin[k];
  }
  if (dim == 2) kmax[2] = 1;
  nvoid = ntotal = 0.0;
  if (kmax[0] == kmin[0] || kmax[1] == kmin[1]) return;    // no sample point here
  if (rmax <= 0.0) rmax = h;    // no automata near: empty bins, every point is void
  // bins of size rmax over [lo - rmax, hi + rmax]
  int nb[3] = {1, 1, 1};
  double blo[3];
  for (int k = 0; k < dim; k++) {
    blo[k] = lo[k] - rmax;
    nb[k] = std::max(1, static_cast<int>((hi[k] - lo[k] + 2.0 * rmax) / rmax));
  }
  const double binv[3] = {nb[0] / (hi[0] - lo[0] + 2.0 * rmax),
                          nb[1] / (hi[1] - lo[1] + 2.0 * rmax),
                          dim == 3 ? nb[2] / (hi[2] - lo[2] + 2.0 * rmax) : 0.0};
  bin_head.assign(static_cast<size_t>(nb[0]) * nb[1] * nb[2], -1);
  bin_next.assign(nall, -1);
  auto bin_of = [&](const double *p, int *c) {
    for (int k = 0; k < 3; k++) {
      c[k] = (k < dim) ? static_cast<int>(std::floor((p[k] - blo[k]) * binv[k])) : 0;
      if (c[k] < 0 || c[k] >= nb[k]) return false;
    }
    return true;
  };
  for (int i = 0; i < nall; i++) {
    if (!(mask[i] & groupbit)) continue;
    int c[3];
    if (!bin_of(x[i], c)) continue;
    const size_t b = (static_cast<size_t>(c[2]) * nb[1] + c[1]) * nb[0] + c[0];
    bin_next[i] = bin_head[b];
    bin_head[b] = i;
  }
  const double zmid = 0.5 * (domain->boxlo[2] + domain->boxhi[2]);
  for (long a = kmin[0]; a < kmax[0]; a++)
    for (long b = kmin[1]; b < kmax[1]; b++)
      for (long cz = kmin[2]; cz < kmax[2]; cz++) {
        const double p[3] = {domain->boxlo[0] + (a + 0.5) * h, domain->boxlo[1] + (b + 0.5) * h,
                             dim == 2 ? zmid : domain->boxlo[2] + (cz + 0.5) * h};
        if (!region->match(p[0], p[1], p[2])) continue;
        ntotal += 1.0;
        int c[3] = {0, 0, 0};    // the point's bin (points lie inside the binned range)
        for (int k = 0; k < dim; k++)
          c[k] = std::min(nb[k] - 1, std::max(0, static_cast<int>((p[k] - blo[k]) * binv[k])));
        bool solid = false;
        const int zr = (dim == 3) ? 1 : 0;
        for (int i2 = std::max(0, c[2] - zr); i2 <= std::min(nb[2] - 1, c[2] + zr) && !solid; i2++)
          for (int i1 = std::max(0, c[1] - 1); i1 <= std::min(nb[1] - 1, c[1] + 1) && !solid; i1++)
            for (int i0 = std::max(0, c[0] - 1); i0 <= std::min(nb[0] - 1, c[0] + 1) && !solid;
                 i0++)
              for (int j = bin_head[(static_cast<size_t>(i2) * nb[1] + i1) * nb[0] + i0]; j >= 0;
                   j = bin_next[j]) {
                const double dx = p[0] - x[j][0], dy = p[1] - x[j][1];
                const double dz = (dim == 3) ? p[2] - x[j][2] : 0.0;
                const double rc = pair->cell_cover(j);
                if (dx * dx + dy * dy + dz * dz <= rc * rc) {
                  solid = true;
                  break;
                }
              }
        if (!solid) nvoid += 1.0;
      }
}

/* ----------------------------------------------------------------------
   [1] void fraction (0-1), [2] crack content (0-1), [3] automata of the group in the region
------------------------------------------------------------------------- */

void ComputeMCAPorosity::compute_vector()
{
  invoked_vector = update->ntimestep;
  region->prematch();
  double nvoid, ntotal;
  sample(nvoid, ntotal);

  double **s = pair->current_store();
  double **x = atom->x;
  int *mask = atom->mask;
  double mine[5] = {nvoid, ntotal, 0.0, 0.0, 0.0}, all[5];
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit) || !region->match(x[i][0], x[i][1], x[i][2])) continue;
    mine[2] += 1.0;
    if (s) {
      mine[3] += s[i][S_PAIRAREA] - s[i][S_AREA];
      mine[4] += s[i][S_PAIRAREA];
    }
  }
  MPI_Allreduce(mine, all, 5, MPI_DOUBLE, MPI_SUM, world);
  if (all[1] == 0.0)
    error->all(FLERR,
               "Compute mca/porosity {}: region {} holds no sample point (zero volume, or "
               "smaller than the resolution h = {} m)",
               id, region_id, h);
  // no automaton of the group in the region: all void, a state a weld can reach (a tunnel
  // behind the tool); said once, as it may also be a misplaced region or a wrong group
  if (all[2] == 0.0 && !warned_empty && comm->me == 0)
    error->warning(FLERR,
                   "Compute mca/porosity {}: region {} holds no automata of group {} at step "
                   "{}: void fraction {} (check the region and the group if that is not meant)",
                   id, region_id, group->names[igroup], update->ntimestep, all[0] / all[1]);
  if (all[2] == 0.0) warned_empty = 1;
  vector[0] = all[0] / all[1];
  vector[1] = (all[4] > 0.0) ? all[3] / all[4] : 0.0;
  vector[2] = all[2];
}
