/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS: the response curve sigma_pl(eps_pl) of an automaton
   and the Wilkins radial return of spec section 4, eq. (8).

   The curve is piecewise linear through points (eps_k, sigma_k), eps_0 = 0, with
   a given slope past the last point. A bilinear curve (yield Y, hardening H) is
   the single point (0, Y) with tail slope H; a table ends flat (tail slope 0) or
   extrapolates its last segment. For a piecewise-linear curve the return below
   is exact: it solves sigma_eq - 3G d eps_pl = sigma_pl(eps_pl + d eps_pl).
------------------------------------------------------------------------- */

#ifndef LMP_MCA_PLASTIC_H
#define LMP_MCA_PLASTIC_H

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

    // eq. (8): plastic strain increment of a trial state with von Mises stress seq > sigma_pl(e0)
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

}    // namespace MCA_NS
}    // namespace LAMMPS_NS

#endif
