/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS: pair mca's per-pair and per-automaton helpers that
   more than one of its passes uses (pair_mca_*.cpp only). Each is a short
   piece of plumbing around one model call; they are inlined into the loops.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_MCA_INLINE_H
#define LMP_PAIR_MCA_INLINE_H

#include "pair_mca.h"

#include "atom.h"
#include "force.h"

namespace LAMMPS_NS {

/* ----------------------------------------------------------------------
   the force on a of one pair from its record (ContactLaw::force): S0 from the cell
------------------------------------------------------------------------- */

template <int D>
inline void PairMCA::traction_force(const PairArrays &A, const ActivePair<D> &p, const double *n,
                                    const double *vt, double *F) const
{
  const double r0 = A.radius[p.a] + A.radius[p.b];
  const double S0 = A.face * r0 * r0;    // cell.face_area(r0)
  const MCA_NS::ContactLaw &contact = *A.contact;
  MCA_NS::ContactLaw::force<D>(
      p.h, S0, n, vt,
      [&] {
        return contact.viscosity(A.type[p.a], A.type[p.b]);
      },
      F);
}

/* ----------------------------------------------------------------------
   a pair's normal (3 components) and contact arms from its record as it stands
------------------------------------------------------------------------- */

template <int D>
inline void PairMCA::pair_geometry(const PairArrays &A, const ActivePair<D> &p, double *n,
                                   double &qa, double &qb) const
{
  for (int d = 0; d < 3; d++) n[d] = (D == 3 || d < 2) ? p.n[d] : 0.0;
  MCA_NS::contact_arms(p.h, A.radius[p.a], A.radius[p.b], p.r, qa, qb);
}

// a pair's force on a from its record, with the contact-point velocity vt of the step (for a
// contact part's viscous traction): normal, arms and force
template <int D>
inline void PairMCA::record_force(const PairArrays &A, const ActivePair<D> &p, const double *vt,
                                  double *n, double &qa, double &qb, double *F) const
{
  pair_geometry<D>(A, p, n, qa, qb);
  traction_force<D>(A, p, n, vt, F);
}

/* ----------------------------------------------------------------------
   strain-increment tensor de^i = (1/Omega_i) sum_j S0 q n (x) (dr n + dl) / r0, one pair's
   face moments
------------------------------------------------------------------------- */

template <int D>
inline void PairMCA::add_strain(const PairArrays &A, const ActivePair<D> &p, const double *n,
                                const TrialVelocity<D> &tv, double qa, double qb)
{
  // S0 / r0 = face r0; the tangential increment dl = v_t dt (pair_kinematics_mid)
  const double w = A.face * (A.radius[p.a] + A.radius[p.b]);
  const double dt = A.dt;
  const double e[3] = {tv.dr * n[0] + tv.v[0] * dt, tv.dr * n[1] + tv.v[1] * dt,
                       D == 3 ? tv.dr * n[2] + tv.v[D - 1] * dt : 0.0};
  MCA_NS::add_face_moments<D>(A.de[p.a], w * qa, A.de[p.b], w * qb, n, e);
}

/* ----------------------------------------------------------------------
   forces and torques of one pair (F on a, -F on b, torques q n x F; 2D: z only) and its
   face's share of both automata's tensors (7). Linear in F: the staged step applies the
   trial force, then the correction F - F_trial of the pairs its stages changed.
------------------------------------------------------------------------- */

template <int D, bool TENSOR>
inline void PairMCA::apply_pair_force(const PairArrays &A, const ActivePair<D> &p, const double *n,
                                      const double *F, double qa, double qb)
{
  const MCA_NS::Rows<3> &f = A.f, &torque = A.torque;
  const int a = p.a, b = p.b;
  const double nxF[3] = {D == 3 ? n[1] * F[2] - n[2] * F[1] : 0.0,
                         D == 3 ? n[2] * F[0] - n[0] * F[2] : 0.0, n[0] * F[1] - n[1] * F[0]};
  if (a < A.nforced) {
    for (int d = 0; d < D; d++) f[a][d] += F[d];
    if (D == 3)
      for (int d = 0; d < 3; d++) torque[a][d] += qa * nxF[d];
    else
      torque[a][2] += qa * nxF[2];
  }
  if (b < A.nforced) {
    for (int d = 0; d < D; d++) f[b][d] -= F[d];
    if (D == 3)
      for (int d = 0; d < 3; d++) torque[b][d] += qb * nxF[d];
    else
      torque[b][2] += qb * nxF[2];
  }
  if (TENSOR) MCA_NS::add_face_moments<D>(A.stress[a], qa, A.stress[b], qb, n, F);
}

/* ----------------------------------------------------------------------
   a pair's face in the automata's ligament fractions (ligament_fraction): the area of a
   stretched pair's contact part, S0 (1 - k_link), carries no normal traction
------------------------------------------------------------------------- */

template <int D>
inline void PairMCA::add_ligament_share(const PairArrays &A, const ActivePair<D> &p) const
{
  const double lost_part = MCA_NS::record_lost(p.h);
  if (lost_part == 0.0) return;
  const double r0 = A.radius[p.a] + A.radius[p.b];
  const double lost = A.face * r0 * r0 * lost_part;
  A.lig[p.a] += lost;
  A.lig[p.b] += lost;
}

// the fraction of the cell's face area (packing_coordination faces of S0) that carries
// normal traction: an automaton with all its faces intact or compressed has 1 (missing
// faces do not count), a stretched pair's contact part counts as lost
inline double PairMCA::ligament_fraction(int i) const
{
  return ligament_fraction(i, lig[i]);
}

// the same with a lost face area of lost
inline double PairMCA::ligament_fraction(int i, double lost) const
{
  const double d = 2.0 * atom->radius[i];
  const double phi = 1.0 - lost / (MCA_NS::packing_coordination(packing) * cell.face_area(d));
  return phi > 0.0 ? phi : 0.0;
}

// the mean stress the load-carrying faces of automaton i see, sigma_m / phi (0 with no face
// left); most automata have every face intact, and x / 1 is x
inline double PairMCA::ligament_mean(int i, double mean) const
{
  if (lig[i] == 0.0) return mean;
  const double phi = ligament_fraction(i);
  return phi > 0.0 ? mean / phi : 0.0;
}

/* ----------------------------------------------------------------------
   stored elastic energy of one pair now (ElasticLaw::pair_energy), mean: the automata's mean
   stresses
------------------------------------------------------------------------- */

template <int D>
inline double PairMCA::pair_energy_now(const ActivePair<D> &p, const double *mean) const
{
  const int a = p.a, b = p.b;
  const int ta = atom->type[a], tb = atom->type[b];
  const double ra = atom->radius[a], rb = atom->radius[b];
  const double S0 = cell.face_area(ra + rb);
  return elastic.pair_energy<D>(p.h, elastic.law(ta, tb, ra, rb), S0, ta, tb, mean[a], mean[b]) +
      elastic.core_energy(ta, tb, S0, ra + rb, p.r / (ra + rb));
}

/* ----------------------------------------------------------------------
   the dissipation (J) of a change of a pair's record after this step's increments (the
   plastic correction, a new link fraction): h0 the record before the change, p.h after. Its
   stored energy drop less half the work of the force it removed over the step's relative
   displacement u = dr n + v_t dt, which the integrator's trapezoidal rule counts as work done
   on the pair: the balance closes to second order in the step. mean: the automata's mean
   stresses
------------------------------------------------------------------------- */

template <int D>
inline double PairMCA::modification_work(const PairArrays &A, const ActivePair<D> &p,
                                         const double *h0, const double *mean,
                                         const TrialVelocity<D> &tv) const
{
  using namespace MCA_NS;
  constexpr int DT = ntangential<D>();
  const double *h = p.h;
  // the traction per face area of the record's two parts (ContactLaw::force without the
  // viscous term, which does not change): normal, and tangential components
  double w = (record_normal(h0) - record_normal(h)) * tv.dr;
  double dl[3];
  if (D == 2)
    dl[0] = -(tv.v[0] * A.dt) * p.n[1] + (tv.v[1] * A.dt) * p.n[0];
  else
    for (int d = 0; d < DT; d++) dl[d] = tv.v[d] * A.dt;
  for (int d = 0; d < DT; d++) {
    const double t0 = h0[H_KLINK] * h0[H_TAUL + d] + (1.0 - h0[H_KLINK]) * h0[h_tauc<D>() + d];
    const double t1 = h[H_KLINK] * h[H_TAUL + d] + (1.0 - h[H_KLINK]) * h[h_tauc<D>() + d];
    w += (t0 - t1) * dl[d];
  }
  const int ta = A.type[p.a], tb = A.type[p.b];
  const double ra = A.radius[p.a], rb = A.radius[p.b];
  const PairLaw law = A.elastic->law(ta, tb, ra, rb);
  const double S0 = A.face * (ra + rb) * (ra + rb);
  const double ma = mean[p.a], mb = mean[p.b];
  return A.elastic->pair_energy<D>(h0, law, S0, ta, tb, ma, mb) -
      A.elastic->pair_energy<D>(h, law, S0, ta, tb, ma, mb) - 0.5 * S0 * w;
}

/* ----------------------------------------------------------------------
   eq. (13) for one pair: between two automata that take heat (in the group, of a thermal
   material) it conducts C (T_b - T_a) from b to a, into the automata below H.nforced (the
   owned ones with newton off, where the pair is on both ranks); its covered face vector
   (H.surf) for any pair, its conductance into H.csum
------------------------------------------------------------------------- */

template <int D>
MCA_ALWAYS_INLINE void PairMCA::conduct_pair(const HeatArrays &H, const ActivePair<D> &p)
{
  using namespace MCA_NS;
  const int a = p.a, b = p.b, ta = H.type[a], tb = H.type[b];
  const double ra = H.radius[a], rb = H.radius[b];
  const double klink = p.h[H_KLINK], sigma = p.h[H_SIGMA];
  if (H.surf) {
    const double S0 = H.face * (ra + rb) * (ra + rb);
    const double w = S0 * (klink + (klink < 1.0 && sigma < 0.0 ? 1.0 - klink : 0.0));
    for (int d = 0; d < D; d++) {
      if (a < H.nforced) H.surf[3 * a + d] += w * p.n[d];
      if (b < H.nforced) H.surf[3 * b + d] -= w * p.n[d];
    }
  }
  if (H.groupbit && (!(H.mask[a] & H.groupbit) || !(H.mask[b] & H.groupbit))) return;
  const double c = H.model->pair_conductance(ta, tb, ra, rb, H.face, klink, sigma);
  const double flow = c * (H.T[H.ts * b] - H.T[H.ts * a]);
  if (a < H.nforced) {
    H.q[H.ts * a] += flow;
    if (H.csum) H.csum[a] += c;
  }
  if (b < H.nforced) {
    H.q[H.ts * b] -= flow;
    if (H.csum) H.csum[b] += c;
  }
}

namespace MCA_NS {

  // the tensor (7) of an owned automaton of type t from its summed face moments m into its
  // store row si (from S_SIGMA), w = 1 / Omega; in 2D with the plane-strain sigma_zz
  inline void store_tensor(double *si, const double *m, double w, bool twod,
                           const ElasticLaw &elastic, int t)
  {
    tensor_from_moments(m, w, twod, si);
    if (twod) si[2] = elastic.sigma_zz(t, si[0], si[1], si[S_ZZPL - S_SIGMA]);
  }

  // the equivalent strain increment (eps_eq) of an owned automaton from its strain-increment
  // moments m (add_strain), w = 1 / Omega
  inline double strain_increment(const double *m, double w, bool twod)
  {
    double e[6];
    tensor_from_moments(m, w, twod, e);
    return equivalent_strain(e);
  }

}    // namespace MCA_NS
}    // namespace LAMMPS_NS

#endif
