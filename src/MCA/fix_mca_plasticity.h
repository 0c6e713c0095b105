/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS: fix mca/plasticity, von Mises plasticity of each
   automaton by Wilkins radial return (spec section 4, eq. 8).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(mca/plasticity,FixMCAPlasticity);
// clang-format on
#else

#ifndef LMP_FIX_MCA_PLASTICITY_H
#define LMP_FIX_MCA_PLASTICITY_H

#include "atom.h"
#include "fix.h"
#include "mca_kernel.h"
#include "mca_plastic.h"
#include "pair_mca.h"
#include "update.h"

#include <vector>

namespace LAMMPS_NS {

class FixMCAPlasticity : public Fix {
 public:
  FixMCAPlasticity(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  double compute_scalar() override;
  double compute_vector(int) override;

  // Called by pair mca between its elastic trial pass and its force pass (spec section 3,
  // step 3): begin_return() once, then return_atom() for every owned automaton. trial: the
  // automaton's trial stress tensor (xx yy zz xy xz yz, 2D with the plane-strain zz),
  // returned in place where it yields; srow: its row of the pair's per-automaton store, whose
  // eps_pl, w_pl and dw columns are updated; seq: on entry the von Mises stress of the trial
  // tensor (pair mca computes it for every automaton in a loop of its own: short loop bodies
  // overlap the square roots), on return that of the returned tensor.
  // Returns M = sigma_pl / sigma_eq (1 where elastic or outside the group).
  void begin_return()
  {
    nyield = 0;
    nyield_step = update->ntimestep;
  }
  inline double return_atom(int i, double *trial, double *srow, double &seq);

 private:
  class PairMCA *pair;
  double yield_override, hardening_override;    // < 0: not given
  int extrapolate;                              // tabulated curves past their last point
  std::vector<MCA_NS::ResponseCurve> curve;     // per atom type
  std::vector<int> plastic;                     // per atom type: 1 if the curve applies
  std::vector<double> threeG;                   // per atom type
  int nyield;                                   // owned automata that yielded this step
  bigint nyield_step;                           // step of that count
};

/* ----------------------------------------------------------------------
   eq. (8): D = dev(trial), sigma_eq = sqrt(3/2 D:D); where sigma_eq > sigma_pl(eps_pl):
   d eps_pl from sigma_eq - 3G d eps_pl = sigma_pl(eps_pl + d eps_pl) (exact on each linear
   piece of the curve), M = sigma_pl(eps_pl + d eps_pl) / sigma_eq, the deviator scaled by M;
   dw = area under the curve over the increment (J/m^3)
------------------------------------------------------------------------- */

inline double FixMCAPlasticity::return_atom(int i, double *st, double *srow, double &seq)
{
  srow[PairMCA::S_DW] = 0.0;
  const int t = atom->type[i];
  if (!plastic[t] || !(atom->mask[i] & groupbit)) return 1.0;
  const double epl = srow[PairMCA::S_EPL];
  const MCA_NS::ResponseCurve &c = curve[t];
  if (!(seq > c.stress(epl))) return 1.0;
  const double depl = c.plastic_increment(seq, epl, threeG[t]);
  const double m = c.stress(epl + depl) / seq;
  const double sm = MCA_NS::tensor_mean(st);
  for (int k = 0; k < 3; k++) st[k] = (st[k] - sm) * m + sm;
  for (int k = 3; k < 6; k++) st[k] *= m;
  seq = MCA_NS::von_mises(st);
  const double dw = c.work(epl, epl + depl);
  srow[PairMCA::S_EPL] = epl + depl;
  srow[PairMCA::S_DW] = dw;
  srow[PairMCA::S_WPL] += dw;
  nyield++;
  return m;
}

}    // namespace LAMMPS_NS

#endif
#endif
