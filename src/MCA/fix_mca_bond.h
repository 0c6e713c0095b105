/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS: fix mca/bond, fracture of linked pairs (Drucker-
   Prager criterion, kinetic debonding) and bonding of compressed contact pairs
   driven by plastic work (spec section 4, eqs. 9-12).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(mca/bond,FixMCABond);
// clang-format on
#else

#ifndef LMP_FIX_MCA_BOND_H
#define LMP_FIX_MCA_BOND_H

#include "fix.h"

#include <cmath>

#include <vector>

namespace LAMMPS_NS {

class FixMCABond : public Fix {
 public:
  FixMCABond(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  // per type pair parameters (set by init from the pair's materials and interfaces)
  struct PairParams {
    int breakable;         // 1: linked pairs can fracture
    double A;              // a = sigma_c / sigma_t
    double sigma_c;        // Pa
    double inv_eps_max;    // 1 / eps_max
    int bondable;          // 1: compressed pairs can bond (interface has the bonding keys)
    double smin, smax;     // Pa, sigma_link_min, sigma_link_max
    double Wmin, Wmax;     // J/m^3
  };

  // one automaton's share of a pair's kinetics: its returned trial tensor (6), that tensor's
  // von Mises stress and mean, and its plastic work increment of the step
  struct AtomShare {
    const double *s;
    double seq, mean, dw;
  };
  // Called by pair mca in its correction pass for one pair (canonical record h): the eq. (9)
  // fracture test with the pair tensor (sa + sb)/2, then eqs. (10)-(12) bonding with the
  // plastic work increments dwa + dwb. Returns the new k_link, or FRACTURES when the pair
  // fractures: its kinetic debonding needs the automata's equivalent strain increments,
  // which pair mca has once all pairs are corrected (its fracture pass), and calls debond().
  // count: 1 if this rank counts the pair's events (each pair is counted once)
  static constexpr double FRACTURES = -1.0;
  inline double kinetics(double klink, double sigma, int ta, int tb, const AtomShare &a,
                         const AtomShare &b, int count);
  // eq. (9), kinetic debonding of a pair that fractures: k_link -= (da + db)/2 / eps_max
  inline double debond(double klink, int ta, int tb, double da, double db, int count);
  // eq. (9) for a fully linked pair (k_link = 1, so scale 1/2): phi_max = g_a + g_b with each
  // automaton's share g = (A+1)/4 seq + 3(A-1)/4 mean - sigma_c/2 (seq, mean: its von Mises
  // stress and mean stress). False when that share is clearly negative for every breakable
  // partner type: a fully linked pair of two automata for which it is false cannot pass the
  // test of kinetics() (the margin 1e-9 of the scale exceeds that test's 1e-12), so pair mca
  // skips such pairs' kinetics exactly
  inline bool may_break(int t, double seq, double mean) const;
  void begin_step();    // before the pair's force pass of a step
  void end_step();      // after it: this rank's totals (summed over ranks when asked)

 private:
  class PairMCA *pair;
  int ntypes;
  std::vector<PairParams> params;    // (ntypes + 1)^2
  struct ShareBound {
    double alpha, beta, half_sc;    // (A+1)/4, 3(A-1)/4, sigma_c/2 of one breakable type pair
  };
  std::vector<std::vector<ShareBound>> share_bounds;    // per type: its breakable type pairs
  int nbroken, nformed;                                 // this rank, this step
  double broken_mine, formed_mine;    // this rank, cumulative (rank 0: with the restart's)
  // the events of the last step ([0], [1]) or in total ([2], [3]), summed over the ranks
  // (collective; only output asks, so there is no reduction every step)
  double events_all(int n);
};

/* ---------------------------------------------------------------------- */

inline double FixMCABond::kinetics(double klink, double sigma, int ta, int tb, const AtomShare &a,
                                   const AtomShare &b, int count)
{
  const PairParams &p = params[ta * (ntypes + 1) + tb];
  if (klink > 0.0 && p.breakable) {
    // eq. (9): Drucker-Prager on the pair tensor; kinetic debonding while phi > 0.
    // A stretched pair (sigma > 0) carries its load on the ligament S0 k_link alone (the
    // contact part takes no tension): the criterion sees the ligament stress, the pair
    // tensor / k_link. A compressed pair shares the load with its contact part: nominal.
    const double scale = (sigma > 0.0) ? 0.5 / klink : 0.5;
    // the von Mises stress is a norm of the deviator: seq(sa + sb) <= seq(sa) + seq(sb), so
    // phi <= phi_max below; the pair tensor is needed only where phi_max is not clearly
    // negative (the margin covers the round-off of phi_max)
    const double t1 = 0.5 * (p.A + 1.0) * scale * (a.seq + b.seq);
    const double t2 = 1.5 * (p.A - 1.0) * scale * (a.mean + b.mean);
    const double phi_max = t1 + t2 - p.sigma_c;
    if (phi_max > -1.0e-12 * (t1 + std::fabs(t2) + p.sigma_c)) {
      double s[6];
      for (int k = 0; k < 6; k++) s[k] = scale * (a.s[k] + b.s[k]);
      const double m = (s[0] + s[1] + s[2]) / 3.0;
      const double dxx = s[0] - m, dyy = s[1] - m, dzz = s[2] - m;
      const double seq = std::sqrt(1.5 * (dxx * dxx + dyy * dyy + dzz * dzz) +
                                   3.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]));
      const double phi = 0.5 * (p.A + 1.0) * seq + 1.5 * (p.A - 1.0) * m - p.sigma_c;
      if (phi > 0.0) return FRACTURES;
    }
  }
  if (klink < 1.0 && p.bondable && -sigma >= p.smin) {
    // eqs. (10)-(12): W interpolated between (smin, Wmin) and (smax, Wmax), clamped
    double W = p.Wmax;
    if (p.smax > p.smin) {
      W = p.Wmin + (p.Wmax - p.Wmin) * (-sigma - p.smin) / (p.smax - p.smin);
      W = (W < p.Wmax) ? p.Wmax : ((W > p.Wmin) ? p.Wmin : W);
    }
    const double dk = (a.dw + b.dw) / W;
    if (dk > 0.0) {
      if (klink == 0.0) nformed += count;
      klink = (klink + dk > 1.0) ? 1.0 : klink + dk;
    }
  }
  return klink;
}

inline double FixMCABond::debond(double klink, int ta, int tb, double da, double db, int count)
{
  klink -= 0.5 * (da + db) * params[ta * (ntypes + 1) + tb].inv_eps_max;
  if (klink <= 0.0) {
    klink = 0.0;
    nbroken += count;
  }
  return klink;
}

inline bool FixMCABond::may_break(int t, double seq, double mean) const
{
  for (const ShareBound &b : share_bounds[t]) {
    const double x = b.alpha * seq, y = b.beta * mean;
    if (x + y - b.half_sc > -1.0e-9 * (x + std::fabs(y) + b.half_sc)) return true;
  }
  return false;
}

}    // namespace LAMMPS_NS

#endif
#endif
