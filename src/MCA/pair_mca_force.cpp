/* ----------------------------------------------------------------------
   MCA package for LAMMPS: pair mca, the force passes: the increments (5)-(6) of the
   records and the pairs' forces, torques, energies and virial, fused (elastic step)
   or as the staged step's trial pass; and the per-automaton end of every step.
------------------------------------------------------------------------- */

#include "pair_mca_inline.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "fix_store_atom.h"
#include "force.h"
#include "update.h"

#include <algorithm>
#include <climits>

using namespace LAMMPS_NS;
using namespace MCA_NS;

/* ----------------------------------------------------------------------
   the views of the per-atom arrays for one loop over the pairs
------------------------------------------------------------------------- */

PairMCA::PairArrays PairMCA::pair_arrays() const
{
  return {Rows<3>(atom->v),
          Rows<3>(atom->omega),
          Rows<3>(atom->f),
          Rows<3>(atom->torque),
          Rows<6>(stress),
          Rows<6>(de),
          Rows<NDISSIPATION>(wdis),
          lig,
          atom->radius,
          dtheta,
          atom->type,
          &elastic,
          &contact,
          heat_share.data(),
          atom->ntypes + 1,
          force->newton_pair ? INT_MAX : atom->nlocal,
          update->dt,
          cell.face};
}

/* ----------------------------------------------------------------------
   eqs. (5)-(6) for one pair from its motion (pair_motion): the normal and tangential
   increments of the pair law (ElasticLaw), then the contact law of the contact part
   (ContactLaw: compression only, Coulomb)
------------------------------------------------------------------------- */

template <int D>
MCA_ALWAYS_INLINE void PairMCA::update_record(const PairArrays &A, const ActivePair<D> &p,
                                              const TrialVelocity<D> &tv, double twist)
{
  const int a = p.a, b = p.b;
  const int ta = A.type[a], tb = A.type[b];
  double *h = p.h;
  const double ra = A.radius[a], rb = A.radius[b];
  const PairLaw law = A.elastic->law(ta, tb, ra, rb);
  A.elastic->normal_step(h, law, ta, tb, tv.dr, A.dtheta[a], A.dtheta[b]);
  ElasticLaw::tangential_step<D>(h, law, p.n, tv.v, twist, A.dt);
  if (h[H_KLINK] < 1.0) {
    double tau_tr[ntangential<D>()];
    for (int d = 0; d < ntangential<D>(); d++) tau_tr[d] = h[h_tauc<D>() + d];
    if (A.contact->limit<D>(h, ta, tb))
      add_dissipation(A, a, b, W_FRIC,
                      ContactLaw::slip_work<D>(h, tau_tr, A.face * (ra + rb) * (ra + rb), law.kt,
                                               p.n, tv.v, A.dt));
  }
}

/* ----------------------------------------------------------------------
   per-automaton sums of a pass that starts them: tensor, strain increments
------------------------------------------------------------------------- */

void PairMCA::zero_sums(bool with_tensor, bool with_strain)
{
  // the rows are one block (memory->create)
  const size_t n = 6 * static_cast<size_t>(atom->nlocal + atom->nghost);
  if (with_tensor && n) std::fill_n(stress[0], n, 0.0);
  if (with_tensor && n) std::fill_n(lig, n / 6, 0.0);
  if (with_strain && n) std::fill_n(de[0], n, 0.0);
}

/* ----------------------------------------------------------------------
   staged pass 1: increments, the trial forces and torques, and
   each automaton's trial tensor (7)
------------------------------------------------------------------------- */

template <int D> void PairMCA::increment_pass()
{
  zero_sums(true, strain_wanted);
  prepare_increments<D>(true);
  const PairArrays A = pair_arrays();
  for_pair_blocks([&](size_t k0, size_t k1) {
    increment_loop<D>(A, true, k0, k1);
    force_loop<D, true>(A, strain_wanted, true, k0, k1);
  });
}

/* ----------------------------------------------------------------------
   the per-pair arrays of the increments (they only grow: no allocation in steady state)
------------------------------------------------------------------------- */

template <int D> void PairMCA::prepare_increments(bool staged)
{
  if (staged && partial.size() < nactive) partial.resize(pair_h.size());
  npartial = 0;
}

/* ----------------------------------------------------------------------
   the increments (5)-(6) of this step's records from the pairs' motion (motion_pass), and
   in the staged step the faces' shares of the ligament fractions (add_ligament_share). A
   loop of its own: a pair's chain of dependent operations is long, and short loop bodies
   let the processor overlap more pairs (bench/README.md).
------------------------------------------------------------------------- */

template <int D>
MCA_HOT_LOOP void PairMCA::increment_loop(const PairArrays &A, bool staged, size_t k0, size_t k1)
{
  const PairStreams<D> ap = pairs<D>();
  const TrialVelocity<D> *tvs = trial_vt<D>().data();
  const double *tw = twists.data();
  for (size_t k = k0; k < k1; k++) {
    const ActivePair<D> p = ap[k];
    if (staged) {
      const double klink = p.h[H_KLINK];
      if (klink > 0.0 && klink < 1.0 && bond) partial[npartial++] = static_cast<int>(k);
    }
    update_record<D>(A, p, tvs[k], D == 3 ? tw[k] : 0.0);
    if (staged) add_ligament_share<D>(A, p);
  }
}

/* ----------------------------------------------------------------------
   forces and torques of this step's pairs from their records (and TENSOR: their faces'
   shares of the automata's tensors (7)); tally: the pairs' energy; virial
------------------------------------------------------------------------- */

template <int D, bool TENSOR>
MCA_HOT_LOOP void PairMCA::force_loop(const PairArrays &A, bool strain, bool dissipate, size_t k0,
                                      size_t k1)
{
  const bool viscous = dissipate && contact.any_viscous();
  const bool core = elastic.core() > 0.0;
  const double zero[3] = {0.0, 0.0, 0.0};
  const int nlocal = atom->nlocal, newton_pair = force->newton_pair;
  const PairStreams<D> ap = pairs<D>();
  const TrialVelocity<D> *tvs = trial_vt<D>().data();
  // fix mca/thermal: the pairs' conduction here, where their records are in cache
  const bool heat = dissipate && thermal;
  const HeatArrays H = heat_arrays(hq, hq + 1, 2, heat_surface ? hsurf : nullptr, nullptr);
  for (size_t k = k0; k < k1; k++) {
    const ActivePair<D> p = ap[k];
    double n[3], qa, qb, F[3];
    record_force<D>(A, p, p.h[H_KLINK] < 1.0 ? tvs[k].v : zero, n, qa, qb, F);
    if (heat) conduct_pair<D>(H, p);
    if (viscous && p.h[H_KLINK] < 1.0) {
      const double visc = contact.viscosity(A.type[p.a], A.type[p.b]);
      const double r0 = A.radius[p.a] + A.radius[p.b];
      if (visc > 0.0)
        add_dissipation(
            A, p.a, p.b, W_VISC,
            ContactLaw::viscous_work<D>(p.h, A.face * r0 * r0, n, tvs[k].v, visc, A.dt));
    }
    if (strain) add_strain<D>(A, p, n, tvs[k], qa, qb);
    apply_pair_force<D, TENSOR>(A, p, n, F, qa, qb);
    if (core) {
      // the core's force, along n (no torque), outside the tensor (7): the plastic mean rule
      // must not move the records towards a pressure they do not carry
      const double r0 = A.radius[p.a] + A.radius[p.b];
      const double sc = elastic.core_stress(A.type[p.a], A.type[p.b], p.r / r0);
      if (sc != 0.0) {
        const double fs = A.face * r0 * r0 * sc;
        for (int d = 0; d < D; d++) {
          if (p.a < A.nforced) A.f[p.a][d] += fs * n[d];
          if (p.b < A.nforced) A.f[p.b][d] -= fs * n[d];
          F[d] += fs * n[d];
        }
      }
    }
    // virial: force on a, x_a - x_b
    if (evflag)
      ev_tally_xyz(p.a, p.b, nlocal, newton_pair, 0.0, 0.0, F[0], F[1], F[2], -p.r * p.n[0],
                   -p.r * p.n[1], (D == 3 ? -p.r * p.n[2] : 0.0));
  }
}

/* ----------------------------------------------------------------------
   fused pass 1: increments (real steps), then forces, torques, energy and virial (the
   average stress tensor (7) is made on demand, current_store)
------------------------------------------------------------------------- */

template <int D> void PairMCA::force_pass(bool update_state)
{
  zero_sums(false, update_state && strain_wanted);
  prepare_increments<D>(false);
  // setup: forces from the stored state, no increments (the contact points at rest)
  const PairStreams<D> ap = pairs<D>();
  TrialVelocity<D> *tvs = trial_vt<D>().data();
  if (!update_state)
    for (size_t k = 0; k < nactive; k++)
      if (ap[k].h[H_KLINK] < 1.0) tvs[k] = TrialVelocity<D>{};
  const PairArrays A = pair_arrays();
  const bool strain = update_state && strain_wanted;
  for_pair_blocks([&](size_t k0, size_t k1) {
    if (update_state) increment_loop<D>(A, false, k0, k1);
    force_loop<D, false>(A, strain, update_state, k0, k1);
  });
}

/* ----------------------------------------------------------------------
   per automaton: the dissipation tallies, eps_eq, the non-finite check (the initial linked
   area at the first step)
------------------------------------------------------------------------- */

MCA_HOT_LOOP void PairMCA::finish_atoms(bool update_state, bool first_links, bool staged)
{
  ncompute++;
  // in the staged step de was completed (reverse-communicated) before the return; neither
  // step makes the final tensor (current_store makes it on demand: only output reads it)
  if (force->newton_pair)
    reverse(CommStage()
                .add_if(strain_wanted && !staged, flat(de), 6)
                .add(flat(wdis), NDISSIPATION)
                .add_if(thermal && update_state, hq, 2)    // (the T copies are scratch)
                .add_if(thermal && update_state && heat_surface, hsurf, 3));
  const Rows<NSTORE> s(fix_store->astore);
  const Rows<NDISSIPATION> tally(fix_tally->astore);
  const Rows<3> x(atom->x), f(atom->f), torque(atom->torque);
  const int nlocal = atom->nlocal;
  const int twod = (domain->dimension == 2);
  for (int i = 0; i < nlocal; i++) {
    if (!finite_state(dtheta[i], x[i], f[i], torque[i])) non_finite(i);
    const double *w = wdis[i];
    if (w[W_PLAS] != 0.0 || w[W_FRIC] != 0.0 || w[W_FRAC] != 0.0 || w[W_VISC] != 0.0)
      for (int c = 0; c < NDISSIPATION; c++) tally[i][c] += w[c] * invvol[i];
    // (the staged step with fix mca/bond has it in depsv)
    if (strain_wanted && update_state)
      s[i][S_EPSEQ] += (staged && bond) ? depsv[i] : strain_increment(de[i], invvol[i], twod);
  }
  if (first_links) {
    count_pairs();
    for (int i = 0; i < nlocal; i++) s[i][S_AREA0] = s[i][S_AREA];
  }
}

template void PairMCA::force_pass<2>(bool);
template void PairMCA::force_pass<3>(bool);
template void PairMCA::increment_pass<2>();
template void PairMCA::increment_pass<3>();
