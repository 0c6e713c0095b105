/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS: PlasticModel, von Mises plasticity of the automata:
   the response curve sigma_pl(eps_pl), the Wilkins radial return (8) and the
   pair correction rule (doc/Howto_mca.rst, "Plasticity").

   The curve is piecewise linear through points (eps_k, sigma_k), eps_0 = 0, with
   a given slope past the last point. A bilinear curve (yield Y, hardening H) is
   the single point (0, Y) with tail slope H; a table ends flat (tail slope 0) or
   extrapolates its last segment. For a piecewise-linear curve the return below
   is exact: it solves sigma_eq - 3G d eps_pl = sigma_pl(eps_pl + d eps_pl).
------------------------------------------------------------------------- */

#ifndef LMP_MCA_PLASTIC_H
#define LMP_MCA_PLASTIC_H

#include "mca_kernel.h"
#include "mca_store.h"

#include <cstddef>
#include <vector>

namespace LAMMPS_NS {
namespace MCA_NS {

  class ResponseCurve {
   public:
    ResponseCurve() = default;
    // bilinear: yield stress Y (Pa), hardening modulus H (Pa)
    static ResponseCurve bilinear(double Y, double H)
    {
      ResponseCurve c;
      c.eps = {0.0};
      c.sig = {Y};
      c.tail = H;
      return c;
    }
    // table of (eps_pl, sigma) pairs, eps_pl[0] = 0, increasing; extrapolate: the last
    // segment's slope continues past the last point, else the curve ends flat
    static ResponseCurve table(const std::vector<double> &pairs, bool extrapolate)
    {
      ResponseCurve c;
      for (std::size_t k = 0; k + 1 < pairs.size(); k += 2) {
        c.eps.push_back(pairs[k]);
        c.sig.push_back(pairs[k + 1]);
      }
      const std::size_t n = c.eps.size();
      c.tail = (extrapolate && n > 1)
          ? (c.sig[n - 1] - c.sig[n - 2]) / (c.eps[n - 1] - c.eps[n - 2])
          : 0.0;
      return c;
    }

    bool plastic() const { return !eps.empty(); }
    double initial_yield() const { return sig.empty() ? 0.0 : sig[0]; }

    // sigma_pl(e), Pa
    double stress(double e) const
    {
      const int k = segment(e);
      return sig[k] + slope(k) * (e - eps[k]);
    }

    // the plastic strain increment of the radial return: d eps_pl with
    // seq - 3G d eps_pl = sigma_pl(e0 + d eps_pl), for a trial state seq > sigma_pl(e0)
    double plastic_increment(double seq, double e0, double threeG) const
    {
      int k = segment(e0);
      double ec = e0, sc = stress(e0);
      for (;;) {
        const double H = slope(k);
        const double de = (seq - threeG * (ec - e0) - sc) / (threeG + H);
        const bool last = (k + 1 == static_cast<int>(eps.size()));
        if (last || ec + de <= eps[k + 1]) return ec + de - e0;
        ec = eps[k + 1];
        sc = sig[k + 1];
        ++k;
      }
    }

    // plastic work per volume of the increment e0 -> e1: the area under the curve (J/m^3)
    double work(double e0, double e1) const
    {
      double w = 0.0, ec = e0;
      int k = segment(e0);
      while (ec < e1) {
        const bool last = (k + 1 == static_cast<int>(eps.size()));
        const double eend = (last || e1 < eps[k + 1]) ? e1 : eps[k + 1];
        w += 0.5 * (stress_in(k, ec) + stress_in(k, eend)) * (eend - ec);
        ec = eend;
        ++k;
      }
      return w;
    }

   private:
    std::vector<double> eps, sig;    // points of the curve
    double tail = 0.0;               // slope past the last point (Pa)

    int segment(double e) const
    {
      int k = 0;
      const int n = static_cast<int>(eps.size());
      while (k + 1 < n && e >= eps[k + 1]) ++k;
      return k;
    }
    double slope(int k) const
    {
      return (k + 1 < static_cast<int>(eps.size())) ? (sig[k + 1] - sig[k]) / (eps[k + 1] - eps[k])
                                                    : tail;
    }
    double stress_in(int k, double e) const { return sig[k] + slope(k) * (e - eps[k]); }
  };

  class PlasticModel {
   public:
    // per type (index 1..ntypes): the response curve and 3G; a type without a curve is elastic
    void set_types(const std::vector<ResponseCurve> &curves, const std::vector<double> &shear)
    {
      curve = curves;
      threeG.assign(shear.size(), 0.0);
      plastic.assign(curves.size(), 0);
      for (size_t t = 0; t < curves.size(); t++) {
        plastic[t] = curve[t].plastic() ? 1 : 0;
        threeG[t] = 3.0 * shear[t];
      }
    }
    bool is_plastic(int t) const { return plastic[t] != 0; }
    const ResponseCurve &response(int t) const { return curve[t]; }

    void begin_step(long long step)
    {
      nyield = 0;
      nyield_step = step;
    }

    // eq. (8), Wilkins radial return of an automaton of type t: D = dev(trial),
    // sigma_eq = sqrt(3/2 D:D); where sigma_eq > sigma_pl(eps_pl): d eps_pl from
    // sigma_eq - 3G d eps_pl = sigma_pl(eps_pl + d eps_pl) (exact on each linear piece of the
    // curve), M = sigma_pl(eps_pl + d eps_pl) / sigma_eq, the deviator scaled by M in place;
    // dw = area under the curve over the increment (J/m^3). srow: the automaton's store row
    // (its eps_pl, w_pl and dw are updated); seq: the von Mises stress of the trial tensor on
    // entry, of the returned one on return; active: the automaton may yield (in the group);
    // soft: the thermal softening factor f of the curve, f sigma_pl (ThermalModel, eq. 14;
    // the return with the curve f sigma_pl is the return of seq / f with 3G / f on the curve,
    // and at f = 1 the same arithmetic as without). Returns M (1 where elastic).
    inline double radial_return(int t, bool active, double *st, double *srow, double &seq,
                                double soft)
    {
      srow[S_DW] = 0.0;
      if (!plastic[t] || !active) return 1.0;
      const double epl = srow[S_EPL];
      const ResponseCurve &c = curve[t];
      if (!(seq > soft * c.stress(epl))) return 1.0;
      // at the melting point (f = 0) the deviator relaxes completely, with no work on the curve
      const double depl = soft > 0.0 ? c.plastic_increment(seq / soft, epl, threeG[t] / soft)
                                     : seq / threeG[t];
      const double m = soft * c.stress(epl + depl) / seq;
      const double sm = tensor_mean(st);
      for (int k = 0; k < 3; k++) st[k] = (st[k] - sm) * m + sm;
      for (int k = 3; k < 6; k++) st[k] *= m;
      seq = von_mises(st);
      const double dw = soft * c.work(epl, epl + depl);
      srow[S_EPL] = epl + depl;
      srow[S_DW] = dw;
      srow[S_WPL] += dw;
      nyield++;
      return m;
    }

    // The pair correction rule of the radial return: both automata's corrections of the
    // shared record h, averaged so that sigma_ij = sigma_ji (the "mean rule"):
    //   sigma' = [(sigma - sm_a) M_a + sm_a + (sigma - sm_b) M_b + sm_b] / 2
    //   tau'   = tau (M_a + M_b) / 2
    // (Ma, Mb: the automata's factors M; sa, sb: their trial mean stresses)
    template <int D>
    static void pair_correction(double *h, double Ma, double Mb, double sa, double sb)
    {
      const double s = h[H_SIGMA];
      h[H_SIGMA] = 0.5 * ((s - sa) * Ma + sa + (s - sb) * Mb + sb);
      const double m = 0.5 * (Ma + Mb);
      for (int d = 0; d < ntangential<D>(); d++) {
        h[H_TAUL + d] *= m;
        h[h_tauc<D>() + d] *= m;
      }
    }

    int nyield = 0;    // automata of this rank that yielded in step nyield_step
    long long nyield_step = -1;

   private:
    std::vector<ResponseCurve> curve;
    std::vector<int> plastic;
    std::vector<double> threeG;
  };

}    // namespace MCA_NS
}    // namespace LAMMPS_NS

#endif
