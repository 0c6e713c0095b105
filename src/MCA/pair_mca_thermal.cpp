/* ----------------------------------------------------------------------
   MCA package for LAMMPS: pair mca, the heat flow of the pairs (eq. 13,
   ThermalModel::conductance) for fix mca/thermal.
------------------------------------------------------------------------- */

#include "pair_mca_inline.h"

#include "atom.h"
#include "domain.h"
#include "force.h"

using namespace LAMMPS_NS;
using namespace MCA_NS;

void PairMCA::heat_flow(double *T, double *q, double *surf, double *csum)
{
  if (domain->dimension == 2)
    heat_pass<2>(T, q, surf, csum);
  else
    heat_pass<3>(T, q, surf, csum);
}

/* ----------------------------------------------------------------------
   each pair of this step between two automata that take heat (in the group, of a thermal
   material) conducts C (T_b - T_a) from b to a; owned automata only with newton off (the
   pair is on both ranks), owned and ghost with newton on (then summed to the owners)
------------------------------------------------------------------------- */

template <int D> void PairMCA::heat_pass(const double *T, double *q, double *surf, double *csum)
{
  const int nforced = force->newton_pair ? INT_MAX : atom->nlocal;
  const int *type = atom->type, *mask = atom->mask;
  const double *radius = atom->radius;
  const PairStreams<D> ap = pairs<D>();
  const int gb = thermal_groupbit;
  for (size_t k = 0; k < nactive; k++) {
    const ActivePair<D> p = ap[k];
    const int a = p.a, b = p.b, ta = type[a], tb = type[b];
    const double ra = radius[a], rb = radius[b];
    const double S0 = cell.face_area(ra + rb);
    const double klink = p.h[H_KLINK], sigma = p.h[H_SIGMA];
    if (surf) {
      const double w = S0 * (klink + (klink < 1.0 && sigma < 0.0 ? 1.0 - klink : 0.0));
      for (int d = 0; d < D; d++) {
        if (a < nforced) surf[3 * a + d] += w * p.n[d];
        if (b < nforced) surf[3 * b + d] -= w * p.n[d];
      }
    }
    if (!(mask[a] & gb) || !(mask[b] & gb) || !thermal_law.is_thermal(ta) ||
        !thermal_law.is_thermal(tb))
      continue;
    const double c = thermal_law.conductance(ta, tb, S0, ra, rb, klink, sigma);
    const double flow = c * (T[b] - T[a]);
    if (a < nforced) q[a] += flow;
    if (b < nforced) q[b] -= flow;
    if (csum) {
      if (a < nforced) csum[a] += c;
      if (b < nforced) csum[b] += c;
    }
  }
  if (force->newton_pair)
    reverse(
        CommStage().add(q, 1).add_if(surf != nullptr, surf, 3).add_if(csum != nullptr, csum, 1));
}

template void PairMCA::heat_pass<2>(const double *, double *, double *, double *);
template void PairMCA::heat_pass<3>(const double *, double *, double *, double *);
