/* ----------------------------------------------------------------------
   MCA package for LAMMPS: pair mca, pass 0 of a step: the records (initial links,
   new contacts, separation), this step's pairs as streams, each pair's motion over
   the step and the automata's volumetric strain increments d theta.
------------------------------------------------------------------------- */

#include "pair_mca.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "fix_store_atom.h"
#include "force.h"
#include "neigh_list.h"
#include "update.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;
using namespace MCA_NS;

/* ----------------------------------------------------------------------
   pass 0: records and kinematics, the pair streams, d theta of each automaton
------------------------------------------------------------------------- */

template <int D> MCA_HOT_LOOP void PairMCA::kinematic_pass(bool update_state)
{
  const Rows<3> x(atom->x);
  double *radius = atom->radius;
  tagint *tag = atom->tag;
  int *type = atom->type;
  const int nall = atom->nlocal + atom->nghost;
  const int *rigid = elastic.rigid.data();
  int **firsttouch = fix_history->firstflag;
  double **firsthist = fix_history->firstvalue;

  for (int i = 0; i < nall; i++) dtheta[i] = 0.0;
  if (nall) std::fill_n(wdis[0], static_cast<size_t>(NDISSIPATION) * nall, 0.0);
  if (thermal && heat_surface) std::fill_n(hsurf, 3 * static_cast<size_t>(nall), 0.0);
  // the pair streams are written in place (no push_back: building a record on the stack
  // and copying it stalled on store forwarding); they only grow, so there is no allocation
  // in steady state
  size_t maxpairs = 0;
  for (int ii = 0; ii < list->inum; ii++) maxpairs += list->numneigh[list->ilist[ii]];
  if (pair_h.size() < maxpairs) {
    const size_t cap = maxpairs + maxpairs / 8;
    pair_h.resize(cap);
    pair_atoms.resize(cap);
    geometry<D>().resize(cap);
    trial_vt<D>().resize(cap);
    if (D == 3) twists.resize(cap);
  }
  double **hs = pair_h.data();
  PairAtoms *pat = pair_atoms.data();
  PairGeometry<D> *geo = geometry<D>().data();
  // the arms, used by the motion loop only, are kept for the block it is given (not written
  // back to memory with the other streams): room for the block and the next automaton's pairs
  PairArms *arms = pair_arms.data();
  size_t na = 0;        // (a local count: the member would be stored and reloaded per pair)
  size_t nmoved = 0;    // the pairs before it have their motion made (for_pair_blocks)

  const double tol2 = (1.0 + link_tol) * (1.0 + link_tol);

  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int itype = type[i];
    const bool rigid_i = rigid[itype];
    const tagint tag_i = tag[i];
    const double xi[3] = {x[i][0], x[i][1], D == 3 ? x[i][2] : 0.0};
    const double radius_i = radius[i];
    const double *cutsq_i = cutsq[itype];
    const int *jlist = list->firstneigh[i];
    int *touch = firsttouch[i];
    double *allhist = firsthist[i];
    const int jnum = list->numneigh[i];
    if (pair_arms.size() < na - nmoved + jnum) {
      pair_arms.resize(2 * (na - nmoved + jnum));
      arms = pair_arms.data();
    }
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const int jtype = type[j];
      if (rigid_i && rigid[jtype]) continue;    // tool-tool pairs carry nothing
      double *h = &allhist[nhistory<D>() * jj];
      const bool flip = tag_i > tag[j];
      // dx = x_b - x_a from x_j - x_i (a - b = -(b - a) exactly): no selected addresses
      const double dij[3] = {x[j][0] - xi[0], x[j][1] - xi[1], D == 3 ? x[j][2] - xi[2] : 0.0};
      const double rsq = dot<D>(dij, dij);
      const double r0 = radius_i + radius[j];

      if (touch[jj]) {
        const double klink = h[H_KLINK];
        const bool gone = (klink == 0.0) ? (rsq >= r0 * r0) : (rsq >= cutsq_i[jtype]);
        if (gone) {    // contact separated, or link stretched out of range
          touch[jj] = 0;
          for (int k = 0; k < nhistory<D>(); k++) h[k] = 0.0;
          continue;
        }
      } else {
        if (rsq >= r0 * r0 * tol2) continue;
        const bool linkable = !links_made && contact.links_initially(itype, jtype);
        if (!linkable && rsq >= r0 * r0) continue;
        for (int k = 0; k < nhistory<D>(); k++) h[k] = 0.0;
        h[H_KLINK] = linkable ? 1.0 : 0.0;
        // stress-free start in the current geometry: q_a + q_b = r
        h[H_EPSA] = h[H_EPSB] = std::sqrt(rsq) / r0 - 1.0;
        touch[jj] = 1;
        if (!linkable && !contact.interface(itype, jtype))
          error->one(FLERR,
                     "Pair style mca: automata {} and {} touch, but the material file has no "
                     "interface block {} {}",
                     MIN(tag_i, tag[j]), MAX(tag_i, tag[j]),
                     mat[MIN(type2mat[itype], type2mat[jtype])].name,
                     mat[MAX(type2mat[itype], type2mat[jtype])].name);
      }
      const double r = std::sqrt(rsq);
      const double rinv = 1.0 / r;
      const int a = flip ? j : i, b = flip ? i : j;
      hs[na] = h;
      pat[na] = {a, b};
      PairGeometry<D> &g = geo[na];
      g.r = r;
      // n = (x_b - x_a) / r once here: the later loops need no division for it
      for (int d = 0; d < D; d++) g.n[d] = (flip ? -dij[d] : dij[d]) * rinv;
      // a's share wa = a_b d_a / (a_b d_a + a_a d_b) of the law (ElasticLaw::pair_law), one
      // half between automata of one material and size (the division gives it exactly)
      const double twoG_a = elastic.twoG[flip ? jtype : itype];
      const double twoG_b = elastic.twoG[flip ? itype : jtype];
      const double ga = twoG_a * radius[b], gb = twoG_b * radius[a];
      arms[na - nmoved] = {radius[a] * (1.0 + h[H_EPSA]), radius[b] * (1.0 + h[H_EPSB]),
                           ga == gb ? 0.5 : gb / (ga + gb)};
      na++;
    }
    // the motion of each block of new pairs while their records are in cache
    if (na - nmoved >= PAIR_BLOCK) {
      if (update_state) motion_pass<D>(nmoved, na);
      nmoved = na;
    }
  }
  nactive = na;
  if (update_state && na > nmoved) motion_pass<D>(nmoved, na);
  // in setup d theta is zero: nothing below changes the state
  if (force->newton_pair && update_state) reverse(CommStage().add(dtheta, 1));
  // the owners' sums are complete: the 1/Omega of each face share, once per automaton (the
  // rigid tool's automata have no mean-stress term)
  if (update_state)
    for (int i = 0; i < atom->nlocal; i++) dtheta[i] *= rigid[type[i]] ? 0.0 : invvol[i];
  // with fix mca/thermal the temperatures go to the ghosts in the same stage
  forward(CommStage().add(dtheta, 1).add_if(thermal != nullptr, atom->temperature, 1));
  if (thermal)    // the temperatures beside the heat flow of this step's pairs
    for (int i = 0; i < nall; i++) {
      hq[2 * i] = atom->temperature[i];
      hq[2 * i + 1] = 0.0;
    }
}

/* ----------------------------------------------------------------------
   the motion of this step's pairs over the step (pair_motion: elongation increment,
   contact-point velocity, 3D twist, kept for the increments (5)-(6)) and from it the
   volumetric strain increments. d theta = tr de: the tangential part of de (7) has no trace,
   so the elongation is all it needs. Each face moves by its automaton's share of the
   elongation, w_a dr with the weight w_a of the pair law (5) (ElasticLaw::pair_law; r_a / r0
   for automata of one material), so the cell's volume changes by
   d theta_i = (1/Omega_i) sum_j S0 w_ij dr: face area times the face's displacement. It is
   also the weight of the pair's mean-stress part in the stored energy
   (ElasticLaw::pair_energy), with which the increments (5) conserve it; the current contact
   arm instead (q / r0 dr) gives a stretched face more weight and a volume change to an
   isochoric flow (doc/Howto_mca.rst, "Energy"). A loop of its own (each pair's chain of sqrt
   and divisions is long, and short loop bodies let the processor overlap more pairs), over
   the pairs k0 <= k < k1, a block the kinematic pass has just found (for_pair_blocks)
------------------------------------------------------------------------- */

template <int D> MCA_HOT_LOOP void PairMCA::motion_pass(size_t k0, size_t k1)
{
  const double *radius = atom->radius;
  const double *vx = atom->v[0], *wx = atom->omega[0];    // (rows of 3)
  const double dt = update->dt;
  const double face = cell.face;
  const PairAtoms *pat = pair_atoms.data();
  const PairGeometry<D> *geo = geometry<D>().data();
  const PairArms *arms = pair_arms.data();
  TrialVelocity<D> *tvs = trial_vt<D>().data();
  double *tw = twists.data();
  // in chunks: the motion of the chunk's pairs in a loop that sums nothing into the automata
  // (no two pairs share an output: vectorised, gathers of the automata's rows), then their
  // face shares into d theta in the pairs' order (the same sums as one loop: bitwise)
  constexpr size_t chunk = 256;
  double wqa[chunk], wqb[chunk];
  for (size_t c0 = k0; c0 < k1; c0 += chunk) {
    const size_t c1 = MIN(c0 + chunk, k1);
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC ivdep
#endif
    for (size_t k = c0; k < c1; k++) {
      const int a = pat[k].a, b = pat[k].b;
      const double r = geo[k].r;
      const double n[3] = {geo[k].n[0], geo[k].n[1], D == 3 ? geo[k].n[D - 1] : 0.0};
      const double r0 = radius[a] + radius[b];
      const double pa = arms[k - k0].pa, pb = arms[k - k0].pb;
      const double pinv = 1.0 / (pa + pb);
      const int ia = 3 * a, ib = 3 * b;
      const double va[3] = {vx[ia], vx[ia + 1], vx[ia + 2]};
      const double vb[3] = {vx[ib], vx[ib + 1], vx[ib + 2]};
      const double wa[3] = {wx[ia], wx[ia + 1], wx[ia + 2]};
      const double wb[3] = {wx[ib], wx[ib + 1], wx[ib + 2]};
      const double dv[3] = {vb[0] - va[0], vb[1] - va[1], D == 3 ? vb[2] - va[2] : 0.0};
      const double rm = mid_step_length<D>(n, r, dv, dt);
      const double sm = rm * pinv;
      double twist;
      // S0 dr (S0 = face r0^2), a's and b's shares
      const double w = face * r0 * r0 *
          pair_motion<D>(n, r, 1.0 / rm, va, vb, wa, wb, pa * sm, pb * sm, dt, tvs[k], twist);
      if (D == 3) tw[k] = twist;
      const double sa = arms[k - k0].sa;
      wqa[k - c0] = w * sa;
      wqb[k - c0] = w * (1.0 - sa);
    }
    for (size_t k = c0; k < c1; k++) {
      dtheta[pat[k].a] += wqa[k - c0];    // (1/Omega once per automaton, kinematic_pass)
      dtheta[pat[k].b] += wqb[k - c0];
    }
  }
}

/* ----------------------------------------------------------------------
   the relative motion of one pair over the step for eqs. (5)-(6): the contact-point
   tangential velocity and (3D) the twist, the angle w.n dt of the pair's mean spin about n,
   into tv and twist; returns the elongation increment (also in tv). n, r: the pair's
   geometry; rminv: 1 / the mid-step length; va, vb, wa, wb: the automata's velocities and
   spins (3 components); qa, qb: the contact arms at mid-step (pair_kinematics_mid)
------------------------------------------------------------------------- */

template <int D>
MCA_ALWAYS_INLINE double PairMCA::pair_motion(const double *n, double r, double rminv,
                                              const double *va, const double *vb, const double *wa,
                                              const double *wb, double qa, double qb, double dt,
                                              TrialVelocity<D> &tv, double &twist)
{
  PairKinematics kin;
  pair_kinematics_mid<D>(n, r, rminv, va, vb, wa, wb, qa, qb, dt, kin);
  for (int d = 0; d < D; d++) tv.v[d] = kin.vt[d];
  tv.dr = kin.dr;
  twist = 0.0;
  if (D == 3) {
    const double ws[3] = {wa[0] + wb[0], wa[1] + wb[1], wa[2] + wb[2]};
    twist = 0.5 * dt * dot<3>(ws, n);
  }
  return kin.dr;
}

template void PairMCA::kinematic_pass<2>(bool);
template void PairMCA::kinematic_pass<3>(bool);
