/* ----------------------------------------------------------------------
   MCA package for LAMMPS: pair mca, what only output reads, made on demand from the
   last step's pairs: the store's pair counts and areas and the average stress tensor
   (7) with the 2D plane-strain sigma_zz.
------------------------------------------------------------------------- */

#include "pair_mca_inline.h"

#include "atom.h"
#include "domain.h"
#include "fix_store_atom.h"
#include "force.h"

using namespace LAMMPS_NS;
using namespace MCA_NS;

/* ----------------------------------------------------------------------
   linked and contact pairs and areas of both automata
------------------------------------------------------------------------- */

template <int D> void PairMCA::count_pair(const ActivePair<D> &p, double klink)
{
  const int a = p.a, b = p.b;
  const double S0 = cell.face_area(atom->radius[a] + atom->radius[b]);
  const int c = (klink > 0.0) ? 0 : 1;
  counts[a][c] += 1.0;
  counts[b][c] += 1.0;
  counts[a][2] += S0 * klink;
  counts[b][2] += S0 * klink;
  counts[a][3] += S0;
  counts[b][3] += S0;
}

// the counts of all this step's pairs into the store (reverse-communicated)
void PairMCA::count_pairs()
{
  if (domain->dimension == 2)
    count_pairs_of<2>();
  else
    count_pairs_of<3>();
}

template <int D> void PairMCA::count_pairs_of()
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) counts[i][0] = counts[i][1] = counts[i][2] = counts[i][3] = 0.0;
  const PairStreams<D> ap = pairs<D>();
  for (size_t k = 0; k < nactive; k++) count_pair<D>(ap[k], ap[k].h[H_KLINK]);
  if (force->newton_pair) reverse(CommStage().add(flat(counts), 4));
  double **s = fix_store->astore;
  for (int i = 0; i < nlocal; i++) {
    s[i][S_NLINK] = counts[i][0];
    s[i][S_NCONTACT] = counts[i][1];
    s[i][S_AREA] = counts[i][2];
    s[i][S_PAIRAREA] = counts[i][3];
  }
  ncounted = ncompute;
}

double **PairMCA::current_store()
{
  if (!fix_store) return nullptr;
  if (ncounted != ncompute) count_pairs();
  if (nstressed != ncompute) {
    if (domain->dimension == 2)
      stress_from_pairs<2>();
    else
      stress_from_pairs<3>();
  }
  return fix_store->astore;
}

// eq. (7) from the last step's pairs: their records, normals, arms and (contact parts) the
// contact-point velocities; the same forces the fused pass applied
template <int D> MCA_HOT_LOOP void PairMCA::stress_from_pairs()
{
  const int nlocal = atom->nlocal;
  zero_sums(true, false);
  const double zero[3] = {0.0, 0.0, 0.0};
  const PairArrays A = pair_arrays();
  const PairStreams<D> ap = pairs<D>();
  const TrialVelocity<D> *tvs = trial_vt<D>().data();
  for (size_t k = 0; k < nactive; k++) {
    const ActivePair<D> p = ap[k];
    double n[3], qa, qb, F[3];
    record_force<D>(A, p, p.h[H_KLINK] < 1.0 ? tvs[k].v : zero, n, qa, qb, F);
    add_face_moments<D>(A.stress[p.a], qa, A.stress[p.b], qb, n, F);
    add_ligament_share<D>(A, p);
  }
  if (force->newton_pair) reverse(CommStage().add(flat(stress), 6).add(lig, 1));
  for (int i = 0; i < nlocal; i++)
    store_tensor(&fix_store->astore[i][S_SIGMA], stress[i], invvol[i], D == 2, elastic,
                 atom->type[i]);
  nstressed = ncompute;
}

/* ----------------------------------------------------------------------
   stored elastic energy of the current state (ElasticLaw::pair_energy, automaton_energy):
   the final tensor of every automaton and the ligament mean stress sigma_m / phi its
   load-carrying faces see (phi: the fraction of its face area that carries normal
   traction, ligament_fraction; a damaged automaton's nominal mean stress is phi times the
   ligament's), to the ghosts; then each pair's energy, split between the automata this rank
   owns, and each automaton's own, on the volume phi Omega that carries it
------------------------------------------------------------------------- */

template <int D> void PairMCA::energy_pass()
{
  stress_from_pairs<D>();    // (with the ligament fractions)
  double **s = fix_store->astore;
  const int *type = atom->type;
  const int nlocal = atom->nlocal, newton_pair = force->newton_pair;
  for (int i = 0; i < nlocal; i++) emean[i] = ligament_mean(i, tensor_mean(&s[i][S_SIGMA]));
  forward(CommStage().add(emean, 1));
  const PairStreams<D> ap = pairs<D>();
  for (size_t k = 0; k < nactive; k++) {
    const ActivePair<D> p = ap[k];
    const double e = pair_energy_now<D>(p, emean);
    const double ea = (newton_pair || p.a < nlocal) ? 0.5 * e : 0.0;
    const double eb = (newton_pair || p.b < nlocal) ? 0.5 * e : 0.0;
    if (eflag_global) eng_vdwl += ea + eb;
    if (eflag_atom) {
      eatom[p.a] += ea;
      eatom[p.b] += eb;
    }
  }
  for (int i = 0; i < nlocal; i++) {
    const double e =
        elastic.automaton_energy(ligament_fraction(i) * cell_volume(i), type[i], emean[i]);
    if (eflag_global) eng_vdwl += e;
    if (eflag_atom) eatom[i] += e;
  }
}

template void PairMCA::energy_pass<2>();
template void PairMCA::energy_pass<3>();
