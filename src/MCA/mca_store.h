/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS: the layout of the per-pair history record and of the
   per-automaton store (doc/Howto_mca.rst, "State"). Shared by pair mca, its models,
   the MCA fixes and computes, so that none of them needs the pair's internals.
------------------------------------------------------------------------- */

#ifndef LMP_MCA_STORE_H
#define LMP_MCA_STORE_H

namespace LAMMPS_NS {
namespace MCA_NS {

  // Per-pair history record (FixNeighHistory, one per half-list pair, canonical orientation:
  // a = lower tag, whichever atom's list holds it); 6 values in 2D, 10 in 3D (the tangential
  // tractions have 1 or 3 components).
  enum History {
    H_SIGMA = 0,    // normal specific force (Pa), tension > 0
    H_KLINK,        // link fraction k_link in [0,1]
    H_EPSA,         // accumulated strain share of a: q_a = d_a/2 (1 + eps_a)
    H_EPSB,         // accumulated strain share of b
    H_TAUL          // tangential traction of the linked part on a (Pa), 3 components; 2D: one
                    // value, the component along t = z x n. Then the contact part's, h_tauc<D>
  };
  // components of a tangential traction: 1 in 2D (along t = z x n), 3 in 3D
  template <int D> constexpr int ntangential()
  {
    return D == 2 ? 1 : 3;
  }
  template <int D> constexpr int h_tauc()
  {
    return H_TAUL + ntangential<D>();
  }
  template <int D> constexpr int nhistory()
  {
    return H_TAUL + 2 * ntangential<D>();
  }

  // Per-automaton store (fix STORE/ATOM: migrates and restarts with the automata); 16 values,
  // two cache lines: the first holds what every step writes, the second the plastic state,
  // the fixed initial area and the counts made on demand.
  enum Store {
    S_SIGMA = 0,    // 6: average stress tensor xx yy zz xy xz yz (Pa); 2D: zz from the in-plane
                    // stress and S_ZZPL
    S_ZZPL = 6,     // 2D: plastic part of sigma_zz, sigma_zz - nu (sigma_xx + sigma_yy) (Pa)
    S_EPSEQ,        // accumulated equivalent strain
    S_EPL,          // equivalent plastic strain (plasticity)
    S_DW,           // plastic work increment of this step (J/m^3)
    S_WPL,          // plastic work per volume (J/m^3)
    S_AREA0,        // initial linked area (m^2)
    S_NLINK,        // linked pairs (this and S_NCONTACT, S_AREA, S_PAIRAREA: made on demand)
    S_NCONTACT,     // contact (unlinked) pairs
    S_AREA,         // linked area now (m^2)
    S_PAIRAREA,     // area of all pairs now, linked and contact (m^2)
    NSTORE
  };

  // Per-automaton dissipation tallies (J/m^3; a fix STORE/ATOM of their own, touched only
  // when an automaton dissipates, so the store above keeps its two cache lines), and the
  // columns of pair mca's per-step sums of them (J)
  enum Dissipation {
    W_PLAS = 0,    // spring energy the plastic correction removed from its pairs
    W_FRIC,        // Coulomb slip work of its contact parts (half of each pair's)
    W_FRAC,        // energy released by its links' debonding less that taken by bonding
    W_VISC,        // viscous (eta) traction work of its contact parts
    NDISSIPATION
  };

}    // namespace MCA_NS
}    // namespace LAMMPS_NS

#endif
