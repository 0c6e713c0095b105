/* ----------------------------------------------------------------------
   MCA package for LAMMPS: pair mca, the staged step (plasticity or bonds) after its
   trial pass (pair_mca_force.cpp): per automaton the radial return (8); per pair the
   plastic correction and the link kinetics (9)-(12), with the force corrections of
   the pairs they changed; the kinetic debonding of the pairs that fracture; the tally of
   the automata's mean stresses the corrections moved.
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
#include <cmath>
#include <mpi.h>

using namespace LAMMPS_NS;
using namespace MCA_NS;

/* ----------------------------------------------------------------------
   the pair correction rule of the radial return (PlasticModel::pair_correction), then the
   contact limit of a contact part; their dissipation (modification_work) tallied: the
   plastic one to the automata by their share of the correction (an automaton that did not
   yield, M = 1, takes none), the slip half and half
------------------------------------------------------------------------- */

template <int D>
inline void PairMCA::plastic_correction(const PairArrays &A, const ActivePair<D> &p,
                                        const TrialVelocity<D> &tv)
{
  double *h = p.h;
  const double Ma = Mfac[p.a], Mb = Mfac[p.b];
  double h0[nhistory<D>()];
  std::copy_n(h, nhistory<D>(), h0);
  PlasticModel::pair_correction<D>(h, Ma, Mb, smean[p.a], smean[p.b]);
  note_mean_shift<D>(A, p, h0, 0);
  const double w = modification_work<D>(A, p, h0, lmean, tv);
  const double fa = (1.0 - Ma) / ((1.0 - Ma) + (1.0 - Mb));
  A.wdis[p.a][W_PLAS] += fa * w;
  A.wdis[p.b][W_PLAS] += (1.0 - fa) * w;
  if (h[H_KLINK] < 1.0) {
    std::copy_n(h, nhistory<D>(), h0);
    const bool slipped = contact.limit<D>(h, A.type[p.a], A.type[p.b]);
    note_mean_shift<D>(A, p, h0, 0);
    if (slipped) add_dissipation(A, p.a, p.b, W_FRIC, modification_work<D>(A, p, h0, lmean, tv));
  }
}

/* ----------------------------------------------------------------------
   a pair's link fraction set to k1 (BondModel::set_link), its dissipation (modification_work)
   tallied as released link energy (debonding; bonding takes energy: negative)
------------------------------------------------------------------------- */

template <int D>
inline void PairMCA::set_link_tallied(const PairArrays &A, const ActivePair<D> &p, double k1,
                                      const TrialVelocity<D> &tv)
{
  double h0[nhistory<D>()];
  std::copy_n(p.h, nhistory<D>(), h0);
  BondModel::set_link<D>(p.h, k1);
  note_mean_shift<D>(A, p, h0, 1);
  add_dissipation(A, p.a, p.b, W_FRAC, modification_work<D>(A, p, h0, lmean, tv));
}

/* ----------------------------------------------------------------------
   a change of a pair's record (h0 before it) moves both automata's mean stresses: its
   normal traction in their tensors (7) and its lost face area (ligament_fraction), noted
   in mshift for mean_shift_pass under channel (MeanShift)
------------------------------------------------------------------------- */

template <int D>
inline void PairMCA::note_mean_shift(const PairArrays &A, const ActivePair<D> &p, const double *h0,
                                     int channel)
{
  const double dn = record_normal(p.h) - record_normal(h0);
  const double dl = record_lost(p.h) - record_lost(h0);
  if (dn == 0.0 && dl == 0.0) return;
  const double ra = A.radius[p.a], rb = A.radius[p.b];
  const double S0 = A.face * (ra + rb) * (ra + rb);
  double qa, qb;
  contact_arms(p.h, ra, rb, p.r, qa, qb);
  mshift[p.a][MS_TRACE + channel] += S0 * qa * dn;
  mshift[p.b][MS_TRACE + channel] += S0 * qb * dn;
  mshift[p.a][MS_LOST + channel] += S0 * dl;
  mshift[p.b][MS_LOST + channel] += S0 * dl;
}

/* ----------------------------------------------------------------------
   the ligament mean stress of automaton i after changes of its tensor's face-moment trace
   and of its lost face area: the mean the stored energy sees (energy_pass) once the
   corrections are made
------------------------------------------------------------------------- */

double PairMCA::shifted_mean(int i, double trace, double lost) const
{
  const int t = atom->type[i];
  // 2D: sigma_zz = nu (sigma_xx + sigma_yy) + its plastic part follows the in-plane trace
  const double c = (domain->dimension == 2) ? 1.0 + elastic.nu_zz[t] : 1.0;
  const double mean = smean[i] + c * trace * invvol[i] / 3.0;
  const double l = lig[i] + lost;
  if (l == 0.0) return mean;
  const double phi = ligament_fraction(i, l);
  return phi > 0.0 ? mean / phi : 0.0;
}

/* ----------------------------------------------------------------------
   staged pass 3: the corrections' tallies are each pair's energy drop at the trial mean
   stresses (modification_work); they also moved the automata's mean stresses (mshift), and
   with them every pair's mean-stress part and each automaton's own energy
   (ElasticLaw::pair_energy, automaton_energy). That change is tallied here, so that the
   tallies are the stored energy's exact drop from the trial state to the final one. It goes
   to the channels by their shares of the change of the mean.
------------------------------------------------------------------------- */

void PairMCA::mean_shift_pass()
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  if (force->newton_pair) reverse(CommStage().add(flat(mshift), NMEANSHIFT));
  const int *type = atom->type;
  int nmoved = 0;
  for (int i = 0; i < nlocal; i++) {
    const double *m = mshift[i];
    mfin[i] = lmean[i];
    ffrac[i] = -1.0;
    if (m[0] == 0.0 && m[1] == 0.0 && m[2] == 0.0 && m[3] == 0.0) continue;
    nmoved++;
    const double lost = m[MS_LOST] + m[MS_LOST + 1];
    mfin[i] = shifted_mean(i, m[MS_TRACE] + m[MS_TRACE + 1], lost);
    const double dpl = std::fabs(shifted_mean(i, m[MS_TRACE], m[MS_LOST]) - lmean[i]);
    const double dfc = std::fabs(shifted_mean(i, m[MS_TRACE + 1], m[MS_LOST + 1]) - lmean[i]);
    ffrac[i] = (dpl + dfc > 0.0) ? dfc / (dpl + dfc) : 0.0;
    const double vol = cell_volume(i);
    const double e = elastic.automaton_energy(ligament_fraction(i) * vol, type[i], lmean[i]) -
        elastic.automaton_energy(ligament_fraction(i, lig[i] + lost) * vol, type[i], mfin[i]);
    wdis[i][W_PLAS] += (1.0 - ffrac[i]) * e;
    wdis[i][W_FRAC] += ffrac[i] * e;
  }
  forward(CommStage().add(mfin, 1).add(ffrac, 1));
  for (int i = nlocal; i < nall && nmoved == 0; i++) nmoved += (ffrac[i] >= 0.0);
  if (nmoved == 0) return;
  // every pair of an automaton whose mean moved: its mean-stress part at the final means
  const int nforced = force->newton_pair ? INT_MAX : nlocal;
  const double face = cell.face;
  for (size_t k = 0; k < nactive; k++) {
    const int a = pair_atoms[k].a, b = pair_atoms[k].b;
    const double fa = ffrac[a], fb = ffrac[b];
    if (fa < 0.0 && fb < 0.0) continue;
    const int ta = type[a], tb = type[b];
    const double ra = atom->radius[a], rb = atom->radius[b];
    const PairLaw law = elastic.law(ta, tb, ra, rb);
    const double S0 = face * (ra + rb) * (ra + rb);
    const double e =
        elastic.mean_shift_energy(pair_h[k], law, S0, ta, tb, lmean[a], lmean[b], mfin[a], mfin[b]);
    // to the automaton whose mean moved, half to each if both did
    const double wa = (fb < 0.0) ? 1.0 : (fa < 0.0) ? 0.0 : 0.5;
    if (a < nforced) {
      const double c = fa > 0.0 ? fa : 0.0;
      wdis[a][W_PLAS] += wa * e * (1.0 - c);
      wdis[a][W_FRAC] += wa * e * c;
    }
    if (b < nforced) {
      const double c = fb > 0.0 ? fb : 0.0;
      wdis[b][W_PLAS] += (1.0 - wa) * e * (1.0 - c);
      wdis[b][W_FRAC] += (1.0 - wa) * e * c;
    }
  }
}

/* ----------------------------------------------------------------------
   the link kinetics (9)-(12) of one pair (BondModel::kinetics) from its automata's returned
   trial tensors, their von Mises stresses and means and plastic work increments
------------------------------------------------------------------------- */

template <int D> inline double PairMCA::bond_kinetics(const ActivePair<D> &p, int count)
{
  const double *h = p.h;
  const int a = p.a, b = p.b;
  const BondModel::AtomShare sa = {tens[a], tseq[a], smean[a], dwv[a]};
  const BondModel::AtomShare sb = {tens[b], tseq[b], smean[b], dwv[b]};
  const double n[3] = {p.n[0], p.n[1], D == 3 ? p.n[D - 1] : 0.0};
  return bond->kinetics<D>(h, n, atom->type[a], atom->type[b], sa, sb, count);
}

/* ----------------------------------------------------------------------
   owned and ghost automata whose pairs the correction pass must visit: those that yielded
   (M != 1: the plastic correction (8)), and with fix mca/bond those with plastic work this
   step (bonding (10)-(12) needs dw_a + dw_b > 0) or for which a fully linked pair may meet
   the fracture test (9) (BondModel::may_break). The partly linked pairs (0 < k_link < 1:
   their ligament's traction enters the criterion) are visited anyway, from their list. Any
   other pair keeps its trial state exactly in the correction pass.
------------------------------------------------------------------------- */

inline void PairMCA::mark_hot(int i)
{
  hot[i] = (Mfac[i] != 1.0) ||
      (bond && (dwv[i] != 0.0 || bond->may_break(atom->type[i], tseq[i], smean[i])));
  nhot += hot[i];
}

/* ----------------------------------------------------------------------
   staged step, per automaton: the trial tensor with the 2D plane-strain sigma_zz, the
   radial return (8, PlasticModel) on a copy, then the
   correction factors and mean stresses to the ghosts. (The final tensor, trial plus
   corrections, is output only: current_store makes it on demand.)
------------------------------------------------------------------------- */

MCA_HOT_LOOP void PairMCA::atom_stage()
{
  if (force->newton_pair)
    reverse(CommStage().add(flat(stress), 6).add(lig, 1).add_if(strain_wanted, flat(de), 6));
  const Rows<NSTORE> s(fix_store->astore);
  const Rows<6> stress(this->stress), tens(this->tens), de(this->de);
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int *type = atom->type, *mask = atom->mask;
  const double *temperature = atom->temperature;
  const int twod = (domain->dimension == 2);
  if (plastic) plastic->begin_step(update->ntimestep);
  nhot = 0;
  if (nall) std::fill_n(mshift[0], static_cast<size_t>(NMEANSHIFT) * nall, 0.0);
  // in blocks of automata: first the trial tensors and their von Mises stresses (and the
  // equivalent strain increments), in a loop of their own (a short body: the processor
  // overlaps the square roots of many automata), then the return; the block's rows stay
  // in cache between the two (bench/README.md)
  constexpr int block = 256;
  for (int i0 = 0; i0 < nlocal; i0 += block) {
    const int i1 = MIN(i0 + block, nlocal);
    for (int i = i0; i < i1; i++) {
      double *ti = tens[i];
      tensor_from_moments(stress[i], invvol[i], twod, ti);
      // plane strain: sigma_zz = nu (sigma_xx + sigma_yy) + its plastic part (not a face sum)
      if (twod) ti[2] = elastic.sigma_zz(type[i], ti[0], ti[1], s[i][S_ZZPL]);
      tseq[i] = von_mises(ti);
      if (bond && strain_wanted) depsv[i] = strain_increment(de[i], invvol[i], twod);
    }
    for (int i = i0; i < i1; i++) {
      double *si = s[i];
      double *ti = tens[i];
      Mfac[i] = plastic
          ? plastic->radial_return(type[i], mask[i] & plastic_groupbit, ti, si, tseq[i],
                                   thermal ? thermal->softening(type[i], temperature[i]) : 1.0)
          : 1.0;
      smean[i] = tensor_mean(ti);    // the return keeps the mean
      lmean[i] = ligament_mean(i, smean[i]);
      if (twod) {
        const double zp = ti[2] - elastic.sigma_zz(type[i], ti[0], ti[1], 0.0);
        // (as the trace that moves the mean as much: shifted_mean)
        mshift[i][MS_TRACE] = (zp - s[i][S_ZZPL]) / ((1.0 + elastic.nu_zz[type[i]]) * invvol[i]);
        s[i][S_ZZPL] = zp;
      }
      if (bond) dwv[i] = si[S_DW];
      mark_hot(i);
    }
  }
  forward(CommStage()
              .add(Mfac, 1)
              .add(smean, 1)
              .add(lmean, 1)
              .add_if(bond, flat(this->tens), 6)
              .add_if(bond, tseq, 1)
              .add_if(bond && strain_wanted, depsv, 1)
              .add_if(bond, dwv, 1));
  for (int i = nlocal; i < nall; i++) mark_hot(i);
}

/* ----------------------------------------------------------------------
   staged pass 2: the plastic correction (8) and the bond kinetics (9)-(12) of each pair;
   where they changed the pair, the force correction F - F_trial; energy from the final
   state
------------------------------------------------------------------------- */

template <int D> MCA_HOT_LOOP void PairMCA::correction_pass()
{
  const int nlocal = atom->nlocal, newton_pair = force->newton_pair;
  nfracturing = 0;
  // nothing to correct: the trial state is final
  if (nhot == 0 && npartial == 0) return;
  const PairArrays A = pair_arrays();
  const PairStreams<D> ap = pairs<D>();
  const TrialVelocity<D> *tvs = trial_vt<D>().data();
  const size_t np = nactive;
  size_t next_partial = 0;
  for (size_t k = 0; k < np; k++) {
    // the pairs of automata that are not hot, unless partly linked, keep their trial state
    // exactly (mark_hot, BondModel::may_break)
    const bool part = (next_partial < npartial && partial[next_partial] == static_cast<int>(k));
    next_partial += part;
    if (!part && !hot[pair_atoms[k].a] && !hot[pair_atoms[k].b]) { continue; }
    const ActivePair<D> p = ap[k];
    const double k0 = p.h[H_KLINK];
    const double *vt = tvs[k].v;
    // a pair about to change: its trial force remade exactly as the increment pass made it
    // (same record, normal, arms and contact-point velocity; the corrections change neither
    // the strain shares nor the arms)
    double n[3], qa, qb, Ft[3];
    bool changed = false;
    auto remake_trial = [&]() {
      record_force<D>(A, p, vt, n, qa, qb, Ft);
      changed = true;
    };
    if (Mfac[p.a] != 1.0 || Mfac[p.b] != 1.0) {
      remake_trial();
      plastic_correction<D>(A, p, tvs[k]);
    }
    if (bond) {
      const double k1 = bond_kinetics<D>(p, newton_pair || p.a < nlocal);
      if (k1 == BondModel::FRACTURES) {
        // debonds in fracture_pass, once its automata's strain increments are made: its
        // force correction and energy follow there
        const int plastic = changed;
        if (!changed) remake_trial();
        if (nfracturing == fracturing.size()) fracturing.resize(2 * nfracturing + 16);
        fracturing[nfracturing++] = {static_cast<int>(k), plastic, {Ft[0], Ft[1], Ft[2]}};
        continue;
      }
      if (k1 != k0) {
        if (!changed) remake_trial();
        set_link_tallied<D>(A, p, k1, tvs[k]);
      }
    }
    if (changed) correct_force<D>(A, p, n, vt, Ft, qa, qb);
  }
}

/* ----------------------------------------------------------------------
   a changed pair's force correction F - F_trial (F from its record now), applied and tallied
------------------------------------------------------------------------- */

template <int D>
inline void PairMCA::correct_force(const PairArrays &A, const ActivePair<D> &p, const double *n,
                                   const double *vt, const double *Ft, double qa, double qb)
{
  double F[3];
  traction_force<D>(A, p, n, vt, F);
  const double dF[3] = {F[0] - Ft[0], F[1] - Ft[1], F[2] - Ft[2]};
  apply_pair_force<D, false>(A, p, n, dF, qa, qb);
  if (evflag)
    ev_tally_xyz(p.a, p.b, atom->nlocal, force->newton_pair, 0.0, 0.0, dF[0], dF[1], dF[2],
                 -p.r * p.n[0], -p.r * p.n[1], (D == 3 ? -p.r * p.n[2] : 0.0));
}

/* ----------------------------------------------------------------------
   staged pass 2b (fix mca/bond): the kinetic debonding (9) of the pairs that fracture this
   step needs their automata's equivalent strain increments. Unless eps_eq is accumulated
   (then all are made), those automata's tensors de (7) are summed over all their pairs (on
   every rank: ghosts take part with newton on), in the pairs' order, as the force loop would,
   only on steps where some pair fractures (one reduction over the ranks each step). Then
   the pairs debond, their force corrections F - F_trial and energies.
------------------------------------------------------------------------- */

template <int D> void PairMCA::fracture_pass()
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const int newton_pair = force->newton_pair;
  const PairStreams<D> ap = pairs<D>();
  const TrialVelocity<D> *tvs = trial_vt<D>().data();
  const PairArrays A = pair_arrays();
  // while eps_eq is accumulated, every automaton's increment is made already (atom_stage,
  // the ghosts' by FWD_PLASTIC)
  if (!strain_wanted) {
    if (!any_rank(nfracturing > 0)) return;
    if (need_strain.size() < static_cast<size_t>(nall)) need_strain.resize(atom->nmax);
    std::fill_n(need_strain.data(), nall, 0.0);
    for (size_t m = 0; m < nfracturing; m++) {
      const ActivePair<D> p = ap[fracturing[m].k];
      need_strain[p.a] = need_strain[p.b] = 1.0;
    }
    // with newton on, a pair of an owned and a ghost automaton is on one rank only: the
    // owners learn what is needed, then the ghosts (with newton off each rank has all pairs
    // of its own)
    if (newton_pair) {
      CommStage need;
      need.add(need_strain.data(), 1).max = true;
      reverse(need);
      forward(CommStage().add(need_strain.data(), 1));
    }
    zero_sums(false, true);
    // (the scan reads the compact stream of the pairs' automata, as the correction pass does)
    for (size_t k = 0; k < nactive; k++) {
      if (need_strain[pair_atoms[k].a] == 0.0 && need_strain[pair_atoms[k].b] == 0.0) continue;
      const ActivePair<D> p = ap[k];
      double n[3], qa, qb;
      pair_geometry<D>(A, p, n, qa, qb);
      add_strain<D>(A, p, n, tvs[k], qa, qb);
    }
    if (newton_pair) reverse(CommStage().add(flat(de), 6));
    for (int i = 0; i < nlocal; i++)
      depsv[i] = (need_strain[i] != 0.0) ? strain_increment(de[i], invvol[i], D == 2) : 0.0;
    forward(CommStage().add(depsv, 1));
  }

  const int *type = atom->type;
  for (size_t m = 0; m < nfracturing; m++) {
    const Fracturing &fr = fracturing[m];
    const ActivePair<D> p = ap[fr.k];
    const double k0 = p.h[H_KLINK];
    const double k1 =
        bond->debond(k0, type[p.a], type[p.b], depsv[p.a], depsv[p.b], newton_pair || p.a < nlocal);
    if (k1 != k0) set_link_tallied<D>(A, p, k1, tvs[fr.k]);
    if (k1 != k0 || fr.plastic) {
      double n[3], qa, qb;
      pair_geometry<D>(A, p, n, qa, qb);
      correct_force<D>(A, p, n, tvs[fr.k].v, fr.Ft, qa, qb);
    }
  }
}

template void PairMCA::correction_pass<2>();
template void PairMCA::correction_pass<3>();
template void PairMCA::fracture_pass<2>();
template void PairMCA::fracture_pass<3>();
