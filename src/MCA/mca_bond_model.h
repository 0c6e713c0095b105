/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS: BondModel, the link kinetics of a pair: Drucker-Prager
   fracture (9) with kinetic debonding, bonding of compressed pairs by plastic
   work (10)-(12), the link setting of a record and the exact per-automaton bound
   that lets pair mca skip pairs that cannot break (doc/Howto_mca.rst,
   "Fracture and bonding").
------------------------------------------------------------------------- */

#ifndef LMP_MCA_BOND_MODEL_H
#define LMP_MCA_BOND_MODEL_H

#include "mca_kernel.h"
#include "mca_material.h"
#include "mca_store.h"

#include <cmath>
#include <vector>

namespace LAMMPS_NS {
namespace MCA_NS {

  class BondModel {
   public:
    // per type pair parameters
    struct PairParams {
      int breakable = 0;           // 1: linked pairs can fracture
      double A = 0.0;              // a = sigma_c / sigma_t
      double sigma_c = 0.0;        // Pa
      double inv_eps_max = 0.0;    // 1 / eps_max
      int bondable = 0;            // 1: compressed pairs can bond (interface has the bonding keys)
      double smin = 0.0, smax = 0.0;    // Pa, sigma_link_min, sigma_link_max
      double Wmin = 0.0, Wmax = 0.0;    // J/m^3
    };
    // one automaton's share of a pair's kinetics: its returned trial tensor (6 components),
    // that tensor's von Mises stress and mean, and its plastic work increment of the step
    struct AtomShare {
      const double *s;
      double seq, mean, dw;
    };
    // kinetics(): the pair fractures (its debonding needs the automata's equivalent strain
    // increments, which pair mca makes once all pairs are corrected, then calls debond())
    static constexpr double FRACTURES = -1.0;

    // per type pair from the types' materials (1..ntypes) and their interfaces (index
    // ta * (ntypes + 1) + tb, null where none): a link is as strong as its weaker non-rigid
    // material (a material without strengths is unbreakable, a rigid body never breaks)
    void set_types(const std::vector<const Material *> &type_mat,
                   const std::vector<const Interface *> &type_ifc)
    {
      ntypes = static_cast<int>(type_mat.size()) - 1;
      const int n = ntypes + 1;
      params.assign(static_cast<size_t>(n) * n, PairParams());
      for (int i = 1; i <= ntypes; i++)
        for (int j = 1; j <= ntypes; j++) {
          PairParams &p = params[i * n + j];
          const Material &mi = *type_mat[i], &mj = *type_mat[j];
          if (mi.rigid && mj.rigid) continue;
          const Material *weak = nullptr;
          for (const Material *m : {&mi, &mj}) {
            if (m->rigid || !(m->sigma_t > 0.0)) continue;
            if (!weak || m->sigma_t < weak->sigma_t) weak = m;
          }
          if (weak) {
            p.breakable = 1;
            p.A = weak->sigma_c / weak->sigma_t;
            p.sigma_c = weak->sigma_c;
            p.inv_eps_max = 1.0 / weak->eps_max;
          }
          const Interface *f = type_ifc[i * n + j];
          if (f && f->bonding) {
            p.bondable = 1;
            p.smin = f->sigma_link_min;
            p.smax = f->sigma_link_max;
            p.Wmin = f->W_min;
            p.Wmax = f->W_max;
          }
        }
      // an automaton of type i is a or b of its pairs: both orders of each type pair
      share_bounds.assign(n, {});
      for (int i = 1; i <= ntypes; i++)
        for (int j = 1; j <= ntypes; j++)
          for (const PairParams *p : {&params[i * n + j], &params[j * n + i]})
            if (p->breakable)
              share_bounds[i].push_back(
                  {0.25 * (p->A + 1.0), 0.75 * (p->A - 1.0), 0.5 * p->sigma_c});
    }

    const PairParams &pair_params(int ta, int tb) const { return params[ta * (ntypes + 1) + tb]; }

    // eq. (9), its criterion: Drucker-Prager on the pair tensor sigma^ij = (sigma^i + sigma^j)/2:
    // phi = 0.5 (a+1) sigma_eq + 1.5 (a-1) sigma_mean - sigma_c > 0. A stretched, partly linked
    // pair (0 < k_link < 1, sigma > 0) carries its load on the ligament S0 k_link alone (the
    // contact part takes no tension): the criterion sees the pair tensor with the traction on
    // the pair's own face replaced by the ligament's, the record's sigma n + tau_l
    // (ligament_tensor; finite as k_link -> 0). A fully linked or compressed pair: the pair
    // tensor. h: the record; n: its unit normal (3 components)
    template <int D>
    static bool fractures(const PairParams &p, const double *h, const double *n, const AtomShare &a,
                          const AtomShare &b)
    {
      const double klink = h[H_KLINK];
      double s[6];
      if (klink < 1.0 && h[H_SIGMA] > 0.0) {
        for (int k = 0; k < 6; k++) s[k] = 0.5 * (a.s[k] + b.s[k]);
        ligament_tensor<D>(h, n, s);
      } else {
        // the von Mises stress is a norm of the deviator: seq(sa + sb) <= seq(sa) + seq(sb), so
        // phi <= phi_max below; the pair tensor is needed only where phi_max is not clearly
        // negative (the margin covers the round-off of phi_max)
        const double t1 = 0.25 * (p.A + 1.0) * (a.seq + b.seq);
        const double t2 = 0.75 * (p.A - 1.0) * (a.mean + b.mean);
        const double phi_max = t1 + t2 - p.sigma_c;
        if (!(phi_max > -1.0e-12 * (t1 + std::fabs(t2) + p.sigma_c))) return false;
        for (int k = 0; k < 6; k++) s[k] = 0.5 * (a.s[k] + b.s[k]);
      }
      const double phi =
          0.5 * (p.A + 1.0) * von_mises(s) + 1.5 * (p.A - 1.0) * tensor_mean(s) - p.sigma_c;
      return phi > 0.0;
    }

    // s (xx yy zz xy xz yz) with its traction on the plane n replaced by the ligament's
    // t = sigma n + tau_l of record h: s + d (x) n + n (x) d - (d.n) n (x) n, d = t - s n, so
    // that the result has traction t on n and keeps s on every plane normal to n
    template <int D> static void ligament_tensor(const double *h, const double *n, double *s)
    {
      double t[3];
      if (D == 2) {    // tau_l along t = z x n = (-n_y, n_x)
        t[0] = h[H_SIGMA] * n[0] - h[H_TAUL] * n[1];
        t[1] = h[H_SIGMA] * n[1] + h[H_TAUL] * n[0];
        t[2] = 0.0;
      } else {
        for (int k = 0; k < 3; k++) t[k] = h[H_SIGMA] * n[k] + h[H_TAUL + k];
      }
      const double sn[3] = {s[0] * n[0] + s[3] * n[1] + s[4] * n[2],
                            s[3] * n[0] + s[1] * n[1] + s[5] * n[2],
                            s[4] * n[0] + s[5] * n[1] + s[2] * n[2]};
      const double d[3] = {t[0] - sn[0], t[1] - sn[1], t[2] - sn[2]};
      const double dn = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
      // (i, j) of xx yy zz xy xz yz
      static constexpr int I[6] = {0, 1, 2, 0, 0, 1}, J[6] = {0, 1, 2, 1, 2, 2};
      for (int k = 0; k < 6; k++)
        s[k] += d[I[k]] * n[J[k]] + n[I[k]] * d[J[k]] - dn * n[I[k]] * n[J[k]];
    }

    // eqs. (10)-(12), bonding of a compressed pair: -sigma >= sigma_link_min gains
    // d k_link = (dw_a + dw_b) / W, W interpolated between (sigma_link_min, W_min) and
    // (sigma_link_max, W_max) and clamped to [W_max, W_min]; returns the new k_link
    double bond(const PairParams &p, double klink, double sigma, double dwa, double dwb, int count)
    {
      if (!(klink < 1.0 && p.bondable && -sigma >= p.smin)) return klink;
      double W = p.Wmax;
      if (p.smax > p.smin) {
        W = p.Wmin + (p.Wmax - p.Wmin) * (-sigma - p.smin) / (p.smax - p.smin);
        W = (W < p.Wmax) ? p.Wmax : ((W > p.Wmin) ? p.Wmin : W);
      }
      const double dk = (dwa + dwb) / W;
      if (dk > 0.0) {
        if (klink == 0.0) nformed += count;
        klink = (klink + dk > 1.0) ? 1.0 : klink + dk;
      }
      return klink;
    }

    // The link kinetics of one pair in pair mca's correction pass: the fracture test (9),
    // then bonding (10)-(12). Returns the new k_link, or FRACTURES. h: the record, n: its unit
    // normal (3 components); count: 1 if this rank counts the pair's events (each pair is
    // counted once)
    template <int D>
    double kinetics(const double *h, const double *n, int ta, int tb, const AtomShare &a,
                    const AtomShare &b, int count)
    {
      const PairParams &p = pair_params(ta, tb);
      const double klink = h[H_KLINK];
      if (klink > 0.0 && p.breakable && fractures<D>(p, h, n, a, b)) return FRACTURES;
      return bond(p, klink, h[H_SIGMA], a.dw, b.dw, count);
    }

    // eq. (9), its kinetics: the debonding of a pair that fractures,
    // k_link -= (da + db)/2 / eps_max, da, db: the automata's equivalent strain increments
    double debond(double klink, int ta, int tb, double da, double db, int count)
    {
      klink -= 0.5 * (da + db) * pair_params(ta, tb).inv_eps_max;
      if (klink <= 0.0) {
        klink = 0.0;
        nbroken += count;
      }
      return klink;
    }

    // A bound of fractures() for a fully linked pair (the pair tensor):
    // phi_max = g_a + g_b with each automaton's share g = (A+1)/4 seq + 3(A-1)/4 mean -
    // sigma_c/2. False when that share is clearly negative for every breakable partner type:
    // a fully linked pair of two automata for which it is false cannot pass fractures() (the
    // margin 1e-9 of the scale exceeds that test's 1e-12), so pair mca skips such pairs
    // exactly
    bool may_break(int t, double seq, double mean) const
    {
      for (const ShareBound &b : share_bounds[t]) {
        const double x = b.alpha * seq, y = b.beta * mean;
        if (x + y - b.half_sc > -1.0e-9 * (x + std::fabs(y) + b.half_sc)) return true;
      }
      return false;
    }

    // a record's new link fraction k1: the part that appears starts stress-free (the linked
    // traction when a contact bonds, the contact traction when a full link starts to break)
    template <int D> static void set_link(double *h, double k1)
    {
      const double k0 = h[H_KLINK];
      if (k0 == 0.0)
        for (int d = 0; d < ntangential<D>(); d++) h[H_TAUL + d] = 0.0;
      if (k0 == 1.0)
        for (int d = 0; d < ntangential<D>(); d++) h[h_tauc<D>() + d] = 0.0;
      h[H_KLINK] = k1;
    }

    // events of this rank: this step's, and in total (rank 0's total starts from a restart's)
    void begin_step() { nbroken = nformed = 0; }
    void end_step()
    {
      broken_total += nbroken;
      formed_total += nformed;
    }
    int nbroken = 0, nformed = 0;
    double broken_total = 0.0, formed_total = 0.0;

   private:
    int ntypes = 0;
    std::vector<PairParams> params;    // (ntypes + 1)^2
    struct ShareBound {
      double alpha, beta, half_sc;    // (A+1)/4, 3(A-1)/4, sigma_c/2 of one breakable type pair
    };
    std::vector<std::vector<ShareBound>> share_bounds;    // per type: its breakable type pairs
  };

}    // namespace MCA_NS
}    // namespace LAMMPS_NS

#endif
