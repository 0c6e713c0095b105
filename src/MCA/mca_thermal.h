/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS: ThermalModel, heat in the automata (doc/Howto_mca.rst,
   "Heat"): the conductance of a pair (13), the heat capacity of an automaton, the
   heat from each dissipation channel and the Johnson-Cook softening of the flow
   stress (14).
------------------------------------------------------------------------- */

#ifndef LMP_MCA_THERMAL_H
#define LMP_MCA_THERMAL_H

#include "mca_material.h"
#include "mca_store.h"

#include <cmath>
#include <vector>

namespace LAMMPS_NS {
namespace MCA_NS {

  class ThermalModel {
   public:
    // per type (index 1..ntypes) the material, per type pair (ta * (ntypes + 1) + tb) the
    // interface (or null); soften: the materials' Johnson-Cook softening applies
    void set_types(const std::vector<const Material *> &type_mat,
                   const std::vector<const Interface *> &type_ifc, bool soften)
    {
      const size_t n = type_mat.size();
      stride = static_cast<int>(n);
      thermal.assign(n, 0);
      inv_kappa.assign(n, 0.0);
      rho_c.assign(n, 0.0);
      beta.assign(n, 0.0);
      soft.assign(n, 0);
      T_ref.assign(n, 0.0);
      inv_range.assign(n, 0.0);
      jc_m.assign(n, 0.0);
      T_melt.assign(n, 0.0);
      for (size_t t = 1; t < n; t++) {
        const Material &m = *type_mat[t];
        thermal[t] = m.thermal() ? 1 : 0;
        if (!thermal[t]) continue;
        inv_kappa[t] = 1.0 / m.conductivity;
        rho_c[t] = m.density * m.heat_capacity;
        beta[t] = m.taylor_quinney;
        soft[t] = (soften && m.softens()) ? 1 : 0;
        T_ref[t] = m.T_ref;
        inv_range[t] = m.softens() ? 1.0 / (m.T_melt - m.T_ref) : 0.0;
        jc_m[t] = m.jc_m;
        T_melt[t] = m.softens() ? m.T_melt : 0.0;
      }
      hc.assign(n * n, 0.0);
      for (size_t k = 0; k < type_ifc.size() && k < n * n; k++)
        if (type_ifc[k]) hc[k] = type_ifc[k]->contact_conductance;
    }

    // When every type has one radius (maxrad, per type), the conductances' coefficients of each
    // type pair are a table (the same values as conductance(), no division per pair and step);
    // face: S0 / (ra + rb)^2 of the packing
    void set_table(bool uniform, const double *maxrad, double face)
    {
      const size_t n = thermal.size();
      uniform_radius = uniform;
      clink.assign(n * n, 0.0);
      ccontact.assign(n * n, 0.0);
      if (!uniform) return;
      for (size_t ta = 1; ta < n; ta++)
        for (size_t tb = 1; tb < n; tb++) {
          if (!thermal[ta] || !thermal[tb]) continue;
          const double ra = maxrad[ta], rb = maxrad[tb], S0 = face * (ra + rb) * (ra + rb);
          clink[ta * n + tb] = conductance(ta, tb, S0, ra, rb, 1.0, 0.0);
          ccontact[ta * n + tb] = conductance(ta, tb, S0, ra, rb, 0.0, -1.0);
        }
    }

    // eq. (13) of a pair of automata of types ta, tb and radii ra, rb with the link fraction k
    // and normal stress sigma (0 where either type takes no heat); face as in set_table
    double pair_conductance(int ta, int tb, double ra, double rb, double face, double k,
                            double sigma) const
    {
      if (uniform_radius) {
        const size_t t = static_cast<size_t>(ta) * thermal.size() + tb;
        return k * clink[t] + (k < 1.0 && sigma < 0.0 ? (1.0 - k) * ccontact[t] : 0.0);
      }
      if (!thermal[ta] || !thermal[tb]) return 0.0;
      return conductance(ta, tb, face * (ra + rb) * (ra + rb), ra, rb, k, sigma);
    }

    bool is_thermal(int t) const { return thermal[t] != 0; }

    // eq. (13), the conductance (W/K) of a pair whose linked part is the fraction k of its
    // face S0: the linked part conducts through the two half-cells in series (their radii
    // ra, rb: the cells' own lengths, which a squeezed pair does not shorten), the contact
    // part while closed (sigma < 0) through the interface's contact conductance. For a perfect
    // packing (r = ra + rb, q = r/2) the closure identity sum S0 q n (x) n = Omega I gives
    // Fourier's law with the materials' conductivity.
    double conductance(int ta, int tb, double S0, double ra, double rb, double k,
                       double sigma) const
    {
      double c = 0.0;
      if (k > 0.0) c = k * S0 / (ra * inv_kappa[ta] + rb * inv_kappa[tb]);
      if (k < 1.0 && sigma < 0.0) c += (1.0 - k) * S0 * hc[ta * stride + tb];
      return c;
    }

    // heat capacity (J/K) of an automaton of volume omega (the material's physical density:
    // mass scaling does not change the thermal time scales)
    double capacity(int t, double omega) const { return rho_c[t] * omega; }

    // the heat (J) of one step's dissipation w (J per channel, Dissipation) of an automaton
    // of type t; on: the channels that heat (1) or not (0). The plastic work's fraction
    // 1 - beta stays in the material as stored cold work (cold).
    double heat(int t, const double *w, const int *on, double &cold) const
    {
      const double wpl = on[W_PLAS] ? w[W_PLAS] : 0.0;
      cold = on[W_PLAS] ? (1.0 - beta[t]) * w[W_PLAS] : 0.0;
      return beta[t] * wpl + (on[W_FRIC] ? w[W_FRIC] : 0.0) + (on[W_FRAC] ? w[W_FRAC] : 0.0) +
          (on[W_VISC] ? w[W_VISC] : 0.0);
    }

    // the melting temperature of type t (K), 0 where the material has none
    double melting(int t) const { return T_melt[t]; }

    // eq. (14), the Johnson-Cook factor of the flow stress at temperature T:
    // 1 - T*^m, T* = (T - T_ref) / (T_melt - T_ref) clamped to [0, 1]; 1 without softening
    double softening(int t, double T) const
    {
      if (!soft[t]) return 1.0;
      const double ts = (T - T_ref[t]) * inv_range[t];
      if (!(ts > 0.0)) return 1.0;
      if (ts >= 1.0) return 0.0;
      return 1.0 - std::pow(ts, jc_m[t]);
    }

   private:
    int stride = 0;
    bool uniform_radius = false;
    std::vector<int> thermal, soft;
    std::vector<double> inv_kappa, rho_c, beta, T_ref, inv_range, jc_m, T_melt, hc;
    std::vector<double> clink, ccontact;    // set_table: per type pair
  };

}    // namespace MCA_NS
}    // namespace LAMMPS_NS

#endif
