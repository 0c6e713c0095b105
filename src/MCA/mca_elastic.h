/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS: ElasticLaw, the hypoelastic pair law of eqs. (5)-(6)
   with its per-type tables, the contact point and the stored elastic energies
   (doc/Howto_mca.rst, "The pair law").
------------------------------------------------------------------------- */

#ifndef LMP_MCA_ELASTIC_H
#define LMP_MCA_ELASTIC_H

#include "mca_kernel.h"
#include "mca_material.h"
#include "mca_store.h"

#include <vector>

namespace LAMMPS_NS {
namespace MCA_NS {

  // Pair stiffness and weights of the pair law (5)-(6), a = 2G, d = diameter:
  //   d sigma = kt dr + wa B_a + wb B_b,   d tau = kt dl,
  //   kt = 2 a_a a_b / (a_b d_a + a_a d_b),   wa = a_b d_a / (...),   wb = a_a d_b / (...)
  struct PairLaw {
    double kt;        // stiffness per area per length (Pa/m)
    double wa, wb;    // weights of the mean-stress terms, wa + wb = 1
  };

  inline PairLaw pair_law(double aa, double ab, double da, double db)
  {
    const double inv = 1.0 / (ab * da + aa * db);
    return {2.0 * aa * ab * inv, ab * da * inv, aa * db * inv};
  }

  // contact point: q = d/2 (1 + eps) from the strain split of the record h, scaled so that
  // q_a + q_b = r exactly (the torques then conserve angular momentum)
  inline void contact_arms(const double *h, double ra, double rb, double r, double &qa, double &qb)
  {
    const double pa = ra * (1.0 + h[H_EPSA]);
    const double pb = rb * (1.0 + h[H_EPSB]);
    const double s = r / (pa + pb);
    qa = pa * s;
    qb = pb * s;
  }

  // the normal traction of a record's two parts per face area (the contact part carries
  // compression only), and the fraction of the face that carries none (the contact part of
  // a stretched pair): the face's share of its automata's tensor (7) and ligament
  inline double record_normal(const double *h)
  {
    const double k = h[H_KLINK], s = h[H_SIGMA];
    return k * s + (1.0 - k) * (s < 0.0 ? s : 0.0);
  }
  inline double record_lost(const double *h)
  {
    return (h[H_SIGMA] > 0.0 && h[H_KLINK] < 1.0) ? 1.0 - h[H_KLINK] : 0.0;
  }

  class ElasticLaw {
   public:
    // per-type moduli from the type -> material map (index 1..ntypes)
    void set_types(const std::vector<const Material *> &type_mat)
    {
      const size_t n = type_mat.size();
      twoG.assign(n, 0.0);
      inv2G.assign(n, 0.0);
      lam.assign(n, 0.0);
      bulk.assign(n, 0.0);
      shear.assign(n, 0.0);
      rigid.assign(n, 0);
      cmean.assign(n, 0.0);
      nu_zz.assign(n, 0.0);
      for (size_t t = 1; t < n; t++) {
        const Material &m = *type_mat[t];
        twoG[t] = 2.0 * m.G;
        inv2G[t] = 1.0 / twoG[t];
        lam[t] = m.lambda();
        bulk[t] = m.K;
        shear[t] = m.G;
        rigid[t] = m.rigid ? 1 : 0;
        // the rigid tool carries no mean-stress part and no plane-strain sigma_zz
        cmean[t] = m.rigid ? 0.0 : m.lambda() / m.K;
        nu_zz[t] = m.rigid ? 0.0 : 0.5 * m.lambda() / (m.lambda() + m.G);
      }
      // the core's modulus of a type pair: the two half cells' P-wave moduli K + 4G/3 in series
      core_mod.assign(n * n, 0.0);
      for (size_t ta = 1; ta < n; ta++)
        for (size_t tb = 1; tb < n; tb++) {
          const double ma = bulk[ta] + 4.0 * shear[ta] / 3.0, mb = bulk[tb] + 4.0 * shear[tb] / 3.0;
          core_mod[ta * n + tb] = 2.0 * ma * mb / (ma + mb);
        }
      ncore = n;
    }

    // The core of an automaton: below s = r / r0 = s_core a pair is pressed apart by the normal
    // stress -M (s_core - s), a conservative force of the distance alone (energy
    // S0 r0 M (s_core - s)^2 / 2). The incremental law keeps no memory of a compression that
    // plastic relaxation or a contact's stress-free start has erased, so without it automata
    // can be pushed into each other at little pressure (doc/Howto_mca.rst, "Energy"). Off at
    // s_core = 0.
    void set_core(double s) { core_s = s; }
    double core() const { return core_s; }
    MCA_ALWAYS_INLINE double core_stress(int ta, int tb, double s) const
    {
      return (s < core_s) ? -core_mod[ta * ncore + tb] * (core_s - s) : 0.0;
    }
    double core_energy(int ta, int tb, double S0, double r0, double s) const
    {
      const double ds = core_s - s;
      return (s < core_s) ? 0.5 * S0 * r0 * core_mod[ta * ncore + tb] * ds * ds : 0.0;
    }

    // When every type has one radius (the usual packing) the law of each type pair is a
    // table lookup instead of a division per pair and step (same arithmetic, same results).
    // uniform: the radii are uniform per type and cannot change; maxrad: per type (1..n)
    void set_law_table(bool uniform, const double *maxrad)
    {
      const int n = static_cast<int>(twoG.size());
      uniform_radius = uniform;
      stride = n;
      law_tab.assign(static_cast<size_t>(n) * n, PairLaw{0.0, 0.0, 0.0});
      if (!uniform) return;
      for (int ta = 1; ta < n; ta++)
        for (int tb = 1; tb < n; tb++)
          law_tab[ta * stride + tb] =
              pair_law(twoG[ta], twoG[tb], 2.0 * maxrad[ta], 2.0 * maxrad[tb]);
    }

    bool uniform() const { return uniform_radius; }

    // the coefficients of the pair law of a pair (table or from the radii)
    PairLaw law(int ta, int tb, double ra, double rb) const
    {
      return uniform_radius ? law_tab[ta * stride + tb]
                            : pair_law(twoG[ta], twoG[tb], 2.0 * ra, 2.0 * rb);
    }

    // eq. (5), the normal interaction: the elongation increment dr is split between the
    // automata with the stress continuous across the face,
    //   d sigma = (2 a_a a_b dr + a_b d_a B_a + a_a d_b B_b) / (a_b d_a + a_a d_b),
    //   d eps_a = (d sigma - B_a) / a_a   (likewise b),
    // with the current-step mean-stress terms B = (K - 2G/3) d theta of both automata
    MCA_ALWAYS_INLINE void normal_step(double *h, const PairLaw &law, int ta, int tb, double dr,
                                       double dtheta_a, double dtheta_b) const
    {
      const double Ba = lam[ta] * dtheta_a, Bb = lam[tb] * dtheta_b;
      const double dsig = law.kt * dr + law.wa * Ba + law.wb * Bb;
      h[H_EPSA] += (dsig - Ba) * inv2G[ta];
      h[H_EPSB] += (dsig - Bb) * inv2G[tb];
      h[H_SIGMA] += dsig;
    }

    // eq. (6), the tangential interaction: d tau = kt dl, dl = v_t dt, of the parts that carry a
    // traction (linked while k_link > 0, contact while k_link < 1); 2D: along t = z x n.
    // In 3D tau follows the contact plane and turns with the pair's spin about n (twist);
    // in 2D the component along t turns with the pair by itself.
    template <int D>
    MCA_ALWAYS_INLINE static void tangential_step(double *h, const PairLaw &law, const double *n,
                                                  const double *vt, double twist, double dt)
    {
      double *taul = &h[H_TAUL], *tauc = &h[h_tauc<D>()];
      const double klink = h[H_KLINK];
      const bool linked = klink > 0.0, contact = klink < 1.0;
      if (D == 3) {
        if (linked) rotate_tangential<3>(taul, n, twist);
        if (contact) rotate_tangential<3>(tauc, n, twist);
      }
      if (D == 2) {
        const double dls = -(vt[0] * dt) * n[1] + (vt[1] * dt) * n[0];    // dl . t
        if (linked) taul[0] += law.kt * dls;
        if (contact) tauc[0] += law.kt * dls;
      } else {
        if (linked)
          for (int d = 0; d < 3; d++) taul[d] += law.kt * (vt[d] * dt);
        if (contact)
          for (int d = 0; d < 3; d++) tauc[d] += law.kt * (vt[d] * dt);
      }
    }

    // Stored elastic energy, a function of the current state: each pair's springs (pair_energy)
    // less their mean-stress part, plus each automaton's mean-stress part (automaton_energy)
    // from its current mean stress sigma_m. In a uniform elastic field (sigma_m = K theta, the
    // pair law sigma = 2G eps_nn + (K - 2G/3) theta) the sum is G e:e + K theta^2 / 2 per volume
    // exactly, by the closure identity of the faces (doc/Howto_mca.rst, "Energy").
    //
    // One pair (J): S0 [k (sigma - sB)^2 + (1 - k) sc (sc - 2 sB) + k |tau_l|^2 +
    // (1 - k) |tau_c|^2] / (2 kt), sc = min(sigma, 0) the contact part's normal stress,
    // sB = wa c_a sigma_m,a + wb c_b sigma_m,b the pair's mean-stress part,
    // c = (K - 2G/3) / K. The contact part's normal term is continuous as it opens and zero
    // when a contact forms or separates (sc = 0); S0: the face area; ma, mb: the automata's
    // mean stresses
    template <int D>
    double pair_energy(const double *h, const PairLaw &law, double S0, int ta, int tb, double ma,
                       double mb) const
    {
      constexpr int DT = ntangential<D>();
      const double klink = h[H_KLINK];
      const double sigma = h[H_SIGMA];
      const double sB = law.wa * cmean[ta] * ma + law.wb * cmean[tb] * mb;
      const double ss = sigma - sB;
      const double sc = sigma < 0.0 ? sigma : 0.0;
      return S0 *
          (klink * (ss * ss + dot<DT>(&h[H_TAUL], &h[H_TAUL])) +
           (1.0 - klink) * (sc * (sc - 2.0 * sB) + dot<DT>(&h[h_tauc<D>()], &h[h_tauc<D>()]))) /
          (2.0 * law.kt);
    }

    // pair_energy at the automata's mean stresses ma0, mb0 less that at ma1, mb1 (the same
    // record): with d = sB1 - sB0 the change of the mean-stress part, in closed form
    // S0 d [k (2 (sigma - sB0) - d) + 2 (1 - k) sc] / (2 kt); the tangential terms cancel
    double mean_shift_energy(const double *h, const PairLaw &law, double S0, int ta, int tb,
                             double ma0, double mb0, double ma1, double mb1) const
    {
      const double klink = h[H_KLINK];
      const double sigma = h[H_SIGMA];
      const double sc = sigma < 0.0 ? sigma : 0.0;
      const double sB0 = law.wa * cmean[ta] * ma0 + law.wb * cmean[tb] * mb0;
      const double d = law.wa * cmean[ta] * (ma1 - ma0) + law.wb * cmean[tb] * (mb1 - mb0);
      return S0 * d * (klink * (2.0 * (sigma - sB0) - d) + 2.0 * (1.0 - klink) * sc) /
          (2.0 * law.kt);
    }

    // mean-stress energy of an automaton of volume Omega and mean stress sigma_m:
    // Omega (K - 2G/3) theta^2 / 2 with theta = sigma_m / K (none for the rigid tool)
    double automaton_energy(double omega, int t, double sm) const
    {
      const double theta = sm / bulk[t];
      return rigid[t] ? 0.0 : 0.5 * omega * lam[t] * theta * theta;
    }

    // 2D plane strain (eps_zz = 0): sigma_zz = nu (sigma_xx + sigma_yy) + its plastic part zp
    double sigma_zz(int t, double sxx, double syy, double zp) const
    {
      return nu_zz[t] * (sxx + syy) + zp;
    }

    // per type (1..ntypes): 2G, 1/(2G), K - 2G/3, K, G, rigid (the tool); the mean-stress
    // fraction c = (K - 2G/3)/K of the pair law and the plane-strain Poisson ratio nu =
    // (K - 2G/3) / (2 (K + G/3)) (both 0 for the tool)
    std::vector<double> twoG, inv2G, lam, bulk, shear, cmean, nu_zz;
    std::vector<int> rigid;

   private:
    std::vector<double> core_mod;    // per type pair (ta * ncore + tb)
    size_t ncore = 0;
    double core_s = 0.0;
    std::vector<PairLaw> law_tab;
    int stride = 0;
    bool uniform_radius = false;
  };

}    // namespace MCA_NS
}    // namespace LAMMPS_NS

#endif
