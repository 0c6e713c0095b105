/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS: ContactLaw, the unlinked (contact) part of a pair:
   compression only, dry Coulomb friction, viscous traction; and the traction
   force of a pair from its linked and contact parts (doc/Howto_mca.rst,
   "Contact").
------------------------------------------------------------------------- */

#ifndef LMP_MCA_CONTACT_H
#define LMP_MCA_CONTACT_H

#include "mca_kernel.h"
#include "mca_material.h"
#include "mca_store.h"

#include <vector>

namespace LAMMPS_NS {
namespace MCA_NS {

  class ContactLaw {
   public:
    // per type pair (1..ntypes): the interface block of their materials, or none
    void set_types(int ntypes, const std::vector<const Interface *> &type_ifc)
    {
      stride = ntypes + 1;
      const size_t n = static_cast<size_t>(stride) * stride;
      mu.assign(n, 0.0);
      eta.assign(n, 0.0);
      has_interface.assign(n, 0);
      link_initial.assign(n, 0);
      viscous = false;
      for (size_t k = 0; k < n; k++)
        if (const Interface *f = type_ifc[k]) {
          has_interface[k] = 1;
          mu[k] = f->mu;
          eta[k] = f->eta;
          viscous = viscous || f->eta > 0.0;
          link_initial[k] = f->link_initial ? 1 : 0;
        }
    }

    bool interface(int ta, int tb) const { return has_interface[ta * stride + tb] != 0; }
    // pairs of types ta, tb start linked where they touch at the first run
    bool links_initially(int ta, int tb) const
    {
      return ta == tb || link_initial[ta * stride + tb] != 0;
    }
    double viscosity(int ta, int tb) const { return eta[ta * stride + tb]; }

    // the contact part of record h: no tension where the pair is unlinked, then the Coulomb
    // limit |tau_c| <= mu |sigma| of the compressive part; true if it slipped
    template <int D> bool limit(double *h, int ta, int tb) const
    {
      if (!(h[H_KLINK] > 0.0) && h[H_SIGMA] > 0.0) h[H_SIGMA] = 0.0;
      return coulomb_limit<ntangential<D>()>(&h[h_tauc<D>()], compressive(h[H_SIGMA]),
                                             mu[ta * stride + tb]);
    }

    // Coulomb slip work (J) of a contact part that slipped in a step, from its trial traction
    // tau_tr (before the limit) and the returned one in record h: the spring energy the return
    // removed less half the work of the traction it removed over the step's tangential
    // displacement dl = v_t dt (2D: along t), which the trapezoidal rule of the integrator
    // counts as work done (modification_work); S0: the face area, kt: the pair stiffness.
    // Steady slip at tau: S0 (1 - k) tau |dl|
    template <int D>
    static double slip_work(const double *h, const double *tau_tr, double S0, double kt,
                            const double *n, const double *vt, double dt)
    {
      constexpr int DT = ntangential<D>();
      const double *tau = &h[h_tauc<D>()];
      double dl[3];
      if (D == 2)
        dl[0] = -(vt[0] * dt) * n[1] + (vt[1] * dt) * n[0];
      else
        for (int d = 0; d < 3; d++) dl[d] = vt[d] * dt;
      double e = 0.0, w = 0.0;
      for (int d = 0; d < DT; d++) {
        e += tau_tr[d] * tau_tr[d] - tau[d] * tau[d];
        w += dl[d] * (tau_tr[d] - tau[d]);
      }
      return S0 * (1.0 - h[H_KLINK]) * (e / (2.0 * kt) - 0.5 * w);
    }

    // viscous traction work of a contact part over a step dt (J): S0 (1 - k) eta |v_t|^2 dt,
    // the power of the force's viscous term (force) against the contact-point velocity
    template <int D>
    static double viscous_work(const double *h, double S0, const double *n, const double *vt,
                               double visc, double dt)
    {
      double v2;
      if (D == 2) {
        const double vts = -vt[0] * n[1] + vt[1] * n[0];
        v2 = vts * vts;
      } else {
        v2 = dot<3>(vt, vt);
      }
      return S0 * (1.0 - h[H_KLINK]) * visc * v2 * dt;
    }
    bool any_viscous() const { return viscous; }

    // The force on a of one pair, F = S (sigma n + tau): the linked part on S0 k_link, the
    // contact part on S0 (1 - k_link) with no tension and the viscous traction eta v_t.
    // S0: face area; n: unit normal a -> b; vt: contact-point tangential velocity; visc_of():
    // the pair's viscous coefficient (vt and visc_of are used only where k_link < 1, so a fully
    // linked pair reads neither: in the hot loop visc_of() gathers the automata's types)
    template <int D, class Viscosity>
    MCA_ALWAYS_INLINE static void force(const double *h, double S0, const double *n,
                                        const double *vt, Viscosity &&visc_of, double *F)
    {
      const double klink = h[H_KLINK];
      const double sigma = h[H_SIGMA];
      const double *taul = &h[H_TAUL], *tauc = &h[h_tauc<D>()];
      if (D == 2) {
        // tangential traction along t = z x n = (-n_y, n_x)
        double sn = sigma, ts = taul[0];
        if (klink < 1.0) {
          const double visc = visc_of();
          const double vts = -vt[0] * n[1] + vt[1] * n[0];
          sn = klink * sigma + (1.0 - klink) * compressive(sigma);
          ts = klink * taul[0] + (1.0 - klink) * (tauc[0] + visc * vts);
        }
        F[0] = S0 * (sn * n[0] - ts * n[1]);
        F[1] = S0 * (sn * n[1] + ts * n[0]);
        F[2] = 0.0;
      } else if (klink == 1.0) {
        for (int d = 0; d < 3; d++) F[d] = S0 * (sigma * n[d] + taul[d]);
      } else {
        const double visc = visc_of();
        const double sn = klink * sigma + (1.0 - klink) * compressive(sigma);
        for (int d = 0; d < 3; d++)
          F[d] = S0 * (sn * n[d] + klink * taul[d] + (1.0 - klink) * (tauc[d] + visc * vt[d]));
      }
    }

   private:
    // the compressive part min(s, 0)
    static double compressive(double s) { return s < 0.0 ? s : 0.0; }
    int stride = 0;
    std::vector<double> mu, eta;    // Coulomb coefficient, viscous friction (Pa s/m)
    std::vector<int> has_interface, link_initial;
    bool viscous = false;    // some interface has eta > 0
  };

}    // namespace MCA_NS
}    // namespace LAMMPS_NS

#endif
