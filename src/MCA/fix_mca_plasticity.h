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

#include "fix.h"
#include "mca_plastic.h"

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
  // step 3): eq. (8) for every owned automaton of the group. trial: each automaton's trial
  // stress tensor (xx yy zz xy xz yz, 2D with the plane-strain zz), returned in place;
  // M: sigma_pl / sigma_eq (1 where elastic); store: the pair's per-automaton store, whose
  // eps_pl, w_pl and dw columns are updated.
  void radial_return(int nlocal, double **trial, double *M, double **store);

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

}    // namespace LAMMPS_NS

#endif
#endif
