/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS: inline pair kinematics and the increments of the
   pair law (spec section 4, eqs. 5-7). Shared by pair mca and the fixes.

   Conventions: a is the automaton with the lower tag, b the other; n points
   from a to b. Stresses are positive in tension. tau is the tangential
   traction on a (a vector in the contact plane, also in 2D). The force on a
   is F = S (sigma n + tau), the force on b is -F.
   Tensor components are ordered xx yy zz xy xz yz.
------------------------------------------------------------------------- */

#ifndef LMP_MCA_KERNEL_H
#define LMP_MCA_KERNEL_H

#include <cmath>

namespace LAMMPS_NS {
namespace MCA_NS {

  // relative motion of one pair over one step
  struct PairKinematics {
    double n[3];     // unit vector a -> b at the end of the step (forces act along it)
    double r;        // distance at the end of the step
    double dr;       // elongation increment (v_b - v_a).n_mid dt
    double dl[3];    // tangential displacement increment of the contact points
    double vt[3];    // tangential relative velocity of the contact points
  };

  // Increments of one step of velocity Verlet: positions are at t+dt, velocities at t+dt/2,
  // so (v_b - v_a) dt is the exact central difference of the relative displacement; it is
  // projected on the mid-step normal n_mid (x_b - x_a - dt/2 (v_b - v_a)), with the contact
  // arms scaled to the mid-step distance. Then a pair moving rigidly over the step
  // (w_a = w_b = w, v_b - v_a = w x r_mid) gets dr = 0 and dl = 0 exactly.
  // v_t = (v_b - v_a)_t - (q_a w_a + q_b w_b) x n   (eq. 6, contact-point velocity)
  // pa, pb: unscaled contact arms d/2 (1 + eps) of a and b
  inline void pair_kinematics(const double *dx, double r, const double *va, const double *vb,
                              const double *wa, const double *wb, double pa, double pb, double dt,
                              PairKinematics &k)
  {
    const double rinv = 1.0 / r;
    k.r = r;
    for (int d = 0; d < 3; ++d) k.n[d] = dx[d] * rinv;
    const double dv[3] = {vb[0] - va[0], vb[1] - va[1], vb[2] - va[2]};
    const double xm[3] = {dx[0] - 0.5 * dt * dv[0], dx[1] - 0.5 * dt * dv[1],
                          dx[2] - 0.5 * dt * dv[2]};
    const double rm = std::sqrt(xm[0] * xm[0] + xm[1] * xm[1] + xm[2] * xm[2]);
    const double nm[3] = {xm[0] / rm, xm[1] / rm, xm[2] / rm};
    const double s = rm / (pa + pb);
    const double qa = pa * s, qb = pb * s;
    const double vn = dv[0] * nm[0] + dv[1] * nm[1] + dv[2] * nm[2];
    const double w[3] = {qa * wa[0] + qb * wb[0], qa * wa[1] + qb * wb[1], qa * wa[2] + qb * wb[2]};
    const double wxn[3] = {w[1] * nm[2] - w[2] * nm[1], w[2] * nm[0] - w[0] * nm[2],
                           w[0] * nm[1] - w[1] * nm[0]};
    double vt[3];
    for (int d = 0; d < 3; ++d) vt[d] = dv[d] - vn * nm[d] - wxn[d];
    // the increment acts in the current contact plane
    const double vtn = vt[0] * k.n[0] + vt[1] * k.n[1] + vt[2] * k.n[2];
    for (int d = 0; d < 3; ++d) {
      k.vt[d] = vt[d] - vtn * k.n[d];
      k.dl[d] = k.vt[d] * dt;
    }
    k.dr = vn * dt;
  }

  // eq. (5): d sigma = (2 a_a a_b dr + a_b d_a B_a + a_a d_b B_b) / (a_b d_a + a_a d_b),
  // with a = 2G and B = (K - 2G/3) d theta the mean-stress term of the current step.
  inline double normal_increment(double aa, double ab, double da, double db, double dr, double Ba,
                                 double Bb)
  {
    return (2.0 * aa * ab * dr + ab * da * Ba + aa * db * Bb) / (ab * da + aa * db);
  }

  // eq. (5): automaton's share of the pair strain, de_a = (d sigma - B_a) / a_a
  inline double strain_share(double dsigma, double B, double a)
  {
    return (dsigma - B) / a;
  }

  // eq. (6): d tau = 2 a_a a_b dl / (a_b d_a + a_a d_b)
  inline double tangential_stiffness(double aa, double ab, double da, double db)
  {
    return 2.0 * aa * ab / (ab * da + aa * db);
  }

  // eq. (6), 3D convention: keep tau in the current contact plane (projection that keeps
  // its magnitude) and turn it with the pair's mean spin about n (angle twist = w.n dt).
  inline void rotate_tangential(double *tau, const double *n, double twist)
  {
    const double tn = tau[0] * n[0] + tau[1] * n[1] + tau[2] * n[2];
    const double old2 = tau[0] * tau[0] + tau[1] * tau[1] + tau[2] * tau[2];
    if (old2 == 0.0) return;
    for (int d = 0; d < 3; ++d) tau[d] -= tn * n[d];
    if (twist != 0.0) {
      const double nxt[3] = {n[1] * tau[2] - n[2] * tau[1], n[2] * tau[0] - n[0] * tau[2],
                             n[0] * tau[1] - n[1] * tau[0]};
      for (int d = 0; d < 3; ++d) tau[d] += twist * nxt[d];
    }
    const double new2 = tau[0] * tau[0] + tau[1] * tau[1] + tau[2] * tau[2];
    if (new2 > 0.0) {
      const double s = std::sqrt(old2 / new2);
      for (int d = 0; d < 3; ++d) tau[d] *= s;
    }
  }

  // Contact: dry Coulomb friction |tau| <= mu |sigma| for sigma <= 0 (slip returns tau to the
  // cone). Returns true when the contact slips.
  inline bool coulomb_limit(double *tau, double sigma, double mu)
  {
    const double limit = mu * (sigma < 0.0 ? -sigma : 0.0);
    const double t2 = tau[0] * tau[0] + tau[1] * tau[1] + tau[2] * tau[2];
    if (t2 <= limit * limit) return false;
    const double s = (t2 > 0.0) ? limit / std::sqrt(t2) : 0.0;
    for (int d = 0; d < 3; ++d) tau[d] *= s;
    return true;
  }

  // eq. (7): s += w sym(n (x) f), w = q / Omega
  inline void add_face_tensor(double *s, double w, const double *n, const double *f)
  {
    s[0] += w * n[0] * f[0];
    s[1] += w * n[1] * f[1];
    s[2] += w * n[2] * f[2];
    s[3] += 0.5 * w * (n[0] * f[1] + n[1] * f[0]);
    s[4] += 0.5 * w * (n[0] * f[2] + n[2] * f[0]);
    s[5] += 0.5 * w * (n[1] * f[2] + n[2] * f[1]);
  }

  inline double dot3(const double *a, const double *b)
  {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  }

  inline double tensor_mean(const double *s)
  {
    return (s[0] + s[1] + s[2]) / 3.0;
  }

  // von Mises equivalent stress sqrt(3/2 D:D)
  inline double von_mises(const double *s)
  {
    const double m = tensor_mean(s);
    const double dxx = s[0] - m, dyy = s[1] - m, dzz = s[2] - m;
    return std::sqrt(1.5 * (dxx * dxx + dyy * dyy + dzz * dzz) +
                     3.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]));
  }

  // equivalent strain increment sqrt(2/3 de':de') of a strain-increment tensor
  inline double equivalent_strain(const double *e)
  {
    const double m = tensor_mean(e);
    const double dxx = e[0] - m, dyy = e[1] - m, dzz = e[2] - m;
    return std::sqrt(
        2.0 / 3.0 *
        (dxx * dxx + dyy * dyy + dzz * dzz + 2.0 * (e[3] * e[3] + e[4] * e[4] + e[5] * e[5])));
  }

}    // namespace MCA_NS
}    // namespace LAMMPS_NS

#endif
