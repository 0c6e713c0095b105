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

PairMCA::HeatArrays PairMCA::heat_arrays(const double *T, double *q, int ts, double *surf,
                                         double *csum) const
{
  return {T,
          q,
          surf,
          csum,
          ts,
          atom->type,
          atom->mask,
          atom->radius,
          &thermal_law,
          thermal_groupbit == 1 ? 0 : thermal_groupbit,    // (group all: bit 1)
          force->newton_pair ? INT_MAX : atom->nlocal,
          cell.face};
}

/* ----------------------------------------------------------------------
   eq. (13) for the pairs of this step with the temperatures T: the current state of their
   records (heat_flow: between steps; the fix's setup and periodic stability checks)
------------------------------------------------------------------------- */

template <int D> void PairMCA::heat_pass(const double *T, double *q, double *surf, double *csum)
{
  const HeatArrays H = heat_arrays(T, q, 1, surf, csum);
  const PairStreams<D> ap = pairs<D>();
  for (size_t k = 0; k < nactive; k++) conduct_pair<D>(H, ap[k]);
  if (force->newton_pair)
    reverse(
        CommStage().add(q, 1).add_if(surf != nullptr, surf, 3).add_if(csum != nullptr, csum, 1));
}

template void PairMCA::heat_pass<2>(const double *, double *, double *, double *);
template void PairMCA::heat_pass<3>(const double *, double *, double *, double *);
