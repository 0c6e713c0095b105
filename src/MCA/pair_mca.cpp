/* ----------------------------------------------------------------------
   MCA package for LAMMPS: pair_style mca (spec sections 2-4).

   One time step (spec section 3), inside compute():
     pass 0  kinematic_pass(): record management (initial links, new contacts,
             separation), the active pairs; motion_pass(): each pair's motion over the
             step, d theta of each automaton (reverse comm, forward comm); the motion of
             each block of PAIR_BLOCK pairs is made as soon as the block is found
     pass 1  force_pass(): increment_loop(), elastic increments (5)-(6) with
             B = (K - 2G/3) d theta and the contact law; force_loop(), forces,
             torques, the strain-increment tensor (if wanted); both loops block by block
             (for_pair_blocks)
     finish_atoms(): 2D plane-strain sigma_zz, theta, per-automaton store, energy
   With fix mca/plasticity or fix mca/bond pass 1 is staged:
     increment_pass(): increment_loop(), then force_loop() with the trial tensor (7)
             (reverse comm)
     atom_stage(): radial return (8) by the fix per automaton, M, sigma_mean (and the
             bond values) to ghosts; mark_hot(): the automata whose pairs may change
     correction_pass(): plastic correction and bond kinetics of the pairs that may
             change; the force correction of those they changed
   What only output reads is made on demand by current_store() from the last step's
   pairs: the pair counts and areas and the average stress tensor (7) (in 2D but its
   sigma_zz, which is state).
------------------------------------------------------------------------- */

#include "pair_mca.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_dummy.h"
#include "fix_mca_bond.h"
#include "fix_mca_plasticity.h"
#include "fix_neigh_history.h"
#include "fix_store_atom.h"
#include "force.h"
#include "input.h"
#include "mca_kernel.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <mpi.h>

using namespace LAMMPS_NS;
using namespace MCA_NS;

namespace {
enum {
  REV_DTHETA,
  FWD_THETA,
  REV_TRIAL,
  FWD_PLASTIC,
  REV_STRESS,
  REV_COUNTS,
  REV_NEED,
  FWD_NEED,
  FWD_DEPS
};
constexpr double SAFE_DT_FRACTION = 0.25;    // warn above this fraction of d/c_p
constexpr double BIG_SIZE = 1.0e300;
const char *const HISTORY_ID = "NEIGH_HISTORY_MCA";
const char *const STORE_ID = "MCA_ATOM";
constexpr int RESTART_FORMAT = 2;    // write_restart
}    // namespace

/* ---------------------------------------------------------------------- */

PairMCA::PairMCA(LAMMPS *lmp) : Pair(lmp)
{
  single_enable = 0;
  restartinfo = 1;
  one_coeff = 1;
  manybody_flag = 1;
  no_virial_fdotr_compute = 1;
  beyond_contact = 1;    // keep the history of stretched links across rebuilds
  // the records are canonical (a = lower tag) whichever atom's list holds them: FixNeighHistory
  // hands a record to the other atom through transfer_history, a verbatim copy
  nondefault_history_transfer = 1;
  comm_forward = 11;    // with fix mca/bond: M, mean stress, tensor, its sigma_eq, d eps_eq, dw
  comm_reverse = 16;

  packing = Packing::AUTO;
  mass_scale = 1.0;
  link_tol = 0.05;
  cutoff_factor = 1.2;
  links_made = 0;
  natoms_linked = 0;
  strain_wanted = 0;
  dt_stable_estimate = 0.0;
  dt_reported = 0.0;

  type2mat = nullptr;
  twoG = inv2G = lam = bulk = shear = maxrad = nullptr;
  rigid = nullptr;
  mu = eta = nullptr;
  ifcflag = linkinit = nullptr;

  nmax = 0;
  de = stress = counts = nullptr;
  dtheta = theta = invvol = Mfac = smean = nullptr;
  tens = nullptr;
  depsv = dwv = tseq = nullptr;
  hot = nullptr;
  nhot = 0;
  rev_de = 0;
  rev_stress = 1;
  fix_plastic = nullptr;
  fix_bond = nullptr;
  comm_stage = REV_DTHETA;
  fwd_theta = 0;

  fix_history = nullptr;
  fix_store = nullptr;
  // reserve the history fix's place in the fix list now (as pair granular does)
  fix_dummy =
      dynamic_cast<FixDummy *>(modify->add_fix(std::string(HISTORY_ID) + "_DUMMY all DUMMY"));
}

/* ---------------------------------------------------------------------- */

PairMCA::~PairMCA()
{
  if (copymode) return;
  if (modify->get_fix_by_id(std::string(HISTORY_ID) + "_DUMMY"))
    modify->delete_fix(std::string(HISTORY_ID) + "_DUMMY");
  if (modify->get_fix_by_id(HISTORY_ID)) modify->delete_fix(HISTORY_ID);
  if (modify->get_fix_by_id(STORE_ID)) modify->delete_fix(STORE_ID);

  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(mu);
    memory->destroy(eta);
    memory->destroy(ifcflag);
    memory->destroy(linkinit);
    delete[] type2mat;
    delete[] twoG;
    delete[] inv2G;
    delete[] lam;
    delete[] bulk;
    delete[] shear;
    delete[] rigid;
    delete[] maxrad;
  }
  destroy_scratch();
}

void PairMCA::destroy_scratch()
{
  memory->destroy(de);
  memory->destroy(stress);
  memory->destroy(counts);
  memory->destroy(dtheta);
  memory->destroy(theta);
  memory->destroy(invvol);
  memory->destroy(Mfac);
  memory->destroy(smean);
  memory->destroy(tens);
  memory->destroy(depsv);
  memory->destroy(dwv);
  memory->destroy(tseq);
  memory->destroy(hot);
}

/* ---------------------------------------------------------------------- */

void PairMCA::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  memory->create(cutsq, n, n, "pair:cutsq");
  memory->create(mu, n, n, "pair:mu");
  memory->create(eta, n, n, "pair:eta");
  memory->create(ifcflag, n, n, "pair:ifcflag");
  memory->create(linkinit, n, n, "pair:linkinit");
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      setflag[i][j] = 0;
      mu[i][j] = eta[i][j] = 0.0;
      ifcflag[i][j] = linkinit[i][j] = 0;
    }
  type2mat = new int[n];
  twoG = new double[n];
  inv2G = new double[n];
  lam = new double[n];
  bulk = new double[n];
  shear = new double[n];
  rigid = new int[n];
  maxrad = new double[n];
  for (int i = 0; i < n; i++) {
    type2mat[i] = -1;
    twoG[i] = inv2G[i] = lam[i] = bulk[i] = shear[i] = maxrad[i] = 0.0;
    rigid[i] = 0;
  }
}

/* ----------------------------------------------------------------------
   pair_style mca [packing auto|hex|square|fcc|sc] [mass_scale S] [link_tol T] [cutoff F]
------------------------------------------------------------------------- */

void PairMCA::settings(int narg, char **arg)
{
  int iarg = 0;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 1 >= narg) error->all(FLERR, "Pair style mca: keyword {} needs a value", key);
    const std::string val = arg[iarg + 1];
    if (key == "packing") {
      if (val == "auto")
        packing = Packing::AUTO;
      else if (val == "hex")
        packing = Packing::HEX;
      else if (val == "square")
        packing = Packing::SQUARE;
      else if (val == "fcc")
        packing = Packing::FCC;
      else if (val == "sc")
        packing = Packing::SC;
      else
        error->all(FLERR, "Pair style mca: packing {} unknown (valid: auto hex square fcc sc)",
                   val);
      if (packing != Packing::AUTO && packing_dimension(packing) != domain->dimension)
        error->all(FLERR, "Pair style mca: packing {} is {}D, but the simulation is {}D", val,
                   packing_dimension(packing), domain->dimension);
    } else if (key == "mass_scale") {
      mass_scale = utils::numeric(FLERR, val, false, lmp);
      if (!(mass_scale > 0.0) || !std::isfinite(mass_scale))
        error->all(FLERR, "Pair style mca: mass_scale {} out of range (valid: > 0)", val);
    } else if (key == "link_tol") {
      link_tol = utils::numeric(FLERR, val, false, lmp);
      if (!(link_tol >= 0.0 && link_tol < 0.5))
        error->all(FLERR, "Pair style mca: link_tol {} out of range (valid: 0 <= T < 0.5)", val);
    } else if (key == "cutoff") {
      cutoff_factor = utils::numeric(FLERR, val, false, lmp);
      if (!(cutoff_factor > 1.0 && cutoff_factor <= 3.0))
        error->all(FLERR, "Pair style mca: cutoff {} out of range (valid: 1 < F <= 3)", val);
    } else {
      error->all(FLERR,
                 "Pair style mca: unknown keyword {} (valid: packing mass_scale link_tol cutoff)",
                 key);
    }
    iarg += 2;
  }
  if (cutoff_factor <= 1.0 + link_tol)
    error->all(FLERR, "Pair style mca: cutoff {} must exceed 1 + link_tol = {}", cutoff_factor,
               1.0 + link_tol);
}

/* ----------------------------------------------------------------------
   pair_coeff * * file.mca name1 name2 ... (one material name per atom type)
------------------------------------------------------------------------- */

void PairMCA::coeff(int narg, char **arg)
{
  if (!allocated) allocate();
  const int ntypes = atom->ntypes;
  if (narg != 3 + ntypes)
    error->all(FLERR,
               "Pair coeff mca: expected * * file and {} material names (one per type), got {}",
               ntypes, narg - 3);
  if (strcmp(arg[0], "*") != 0 || strcmp(arg[1], "*") != 0)
    error->all(FLERR, "Pair coeff mca: the type arguments must be * *");

  MaterialFile file(lmp, "pair mca");
  file.read(arg[2]);
  matfile = arg[2];
  mat = file.materials;
  const int nm = static_cast<int>(mat.size());
  ifc.assign(nm * nm, Interface());
  has_ifc.assign(nm * nm, 0);
  for (int a = 0; a < nm; a++)
    for (int b = 0; b < nm; b++) {
      const Interface *f = file.find_interface(mat[a].name, mat[b].name);
      if (f) {
        ifc[a * nm + b] = *f;
        has_ifc[a * nm + b] = 1;
      }
    }
  for (int t = 1; t <= ntypes; t++) {
    const int m = file.find_material(arg[2 + t]);
    if (m < 0)
      error->all(FLERR, "Pair coeff mca: type {} names material {} which is not in {}", t,
                 arg[2 + t], matfile);
    type2mat[t] = m;
  }
  set_type_parameters();
}

/* ---------------------------------------------------------------------- */

void PairMCA::set_type_parameters()
{
  const int ntypes = atom->ntypes;
  const int nm = static_cast<int>(mat.size());
  for (int t = 1; t <= ntypes; t++) {
    const Material &m = mat[type2mat[t]];
    twoG[t] = 2.0 * m.G;
    inv2G[t] = 1.0 / twoG[t];
    lam[t] = m.lambda();
    bulk[t] = m.K;
    shear[t] = m.G;
    rigid[t] = m.rigid ? 1 : 0;
  }
  for (int i = 1; i <= ntypes; i++)
    for (int j = 1; j <= ntypes; j++) {
      const int k = type2mat[i] * nm + type2mat[j];
      ifcflag[i][j] = has_ifc[k];
      mu[i][j] = ifc[k].mu;
      eta[i][j] = ifc[k].eta;
      linkinit[i][j] = ifc[k].link_initial ? 1 : 0;
      setflag[i][j] = 1;
    }
}

/* ---------------------------------------------------------------------- */

void PairMCA::init_style()
{
  if (strcmp(update->unit_style, "si") != 0)
    error->all(FLERR, "Pair style mca requires units si, not units {}", update->unit_style);
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Pair style mca requires atom_style sphere (radius, rmass, omega, torque)");
  if (comm->ghost_velocity == 0)
    error->all(FLERR,
               "Pair style mca requires ghost atoms to store velocity: use comm_modify vel yes");
  if (packing != Packing::AUTO && packing_dimension(packing) != domain->dimension)
    error->all(FLERR, "Pair style mca: packing {} is {}D, but the simulation is {}D",
               packing_name(packing), packing_dimension(packing), domain->dimension);
  if (domain->dimension == 2 && domain->zperiodic == 0)
    error->all(FLERR, "Pair style mca: 2D needs a periodic z dimension (LAMMPS 2D convention)");

  // sizes: every automaton has a positive radius; per-type largest radius for the cutoffs
  const int ntypes = atom->ntypes;
  std::vector<double> rmax(ntypes + 1, 0.0), dmin(ntypes + 1, BIG_SIZE);
  double *radius = atom->radius;
  int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(radius[i] > 0.0) || !std::isfinite(radius[i]))
      error->one(FLERR, "Pair style mca: atom {} has radius {} (valid: > 0 m)", atom->tag[i],
                 radius[i]);
    rmax[type[i]] = MAX(rmax[type[i]], radius[i]);
    dmin[type[i]] = MIN(dmin[type[i]], 2.0 * radius[i]);
  }
  MPI_Allreduce(rmax.data(), maxrad, ntypes + 1, MPI_DOUBLE, MPI_MAX, world);
  std::vector<double> dmin_all(ntypes + 1);
  MPI_Allreduce(dmin.data(), dmin_all.data(), ntypes + 1, MPI_DOUBLE, MPI_MIN, world);
  double rall = 0.0;
  for (int t = 1; t <= ntypes; t++) rall = MAX(rall, maxrad[t]);
  for (int t = 1; t <= ntypes; t++)
    if (maxrad[t] == 0.0) maxrad[t] = rall;    // a type without atoms (yet)
  set_law_table(dmin_all);

  // per-pair history and per-automaton store, with fixed IDs (restart matching)
  if (!fix_history) {
    fix_history = dynamic_cast<FixNeighHistory *>(
        modify->replace_fix(std::string(HISTORY_ID) + "_DUMMY",
                            fmt::format("{} all NEIGH_HISTORY {}", HISTORY_ID,
                                        domain->dimension == 2 ? nhistory<2>() : nhistory<3>()),
                            1));
    fix_history->pair = this;
    fix_dummy = nullptr;
  }
  // The per-automaton store (fix STORE/ATOM) initialises only the automata that exist when it
  // is created; automata added after the first run would start with undefined state.
  if (links_made && atom->natoms > natoms_linked)
    error->all(FLERR,
               "Pair style mca: {} automata were added after the first run ({} then, {} now); "
               "create all automata before the first run",
               atom->natoms - natoms_linked, natoms_linked, atom->natoms);
  if (links_made && fix_store && input->command && strcmp(input->command, "write_data") == 0)
    warn_data_file_drops_links();
  if (!fix_store) {
    fix_store = dynamic_cast<FixStoreAtom *>(
        modify->add_fix(fmt::format("{} all STORE/ATOM {} 0 0 1", STORE_ID, (int) NSTORE)));
  }
  neighbor->add_request(this, NeighConst::REQ_HISTORY);
  strain_wanted = 0;    // set again by the computes and fixes that use eps_eq (their init)

  // the MCA fixes this pair calls inside compute() (spec section 11)
  const auto plastic_fixes = modify->get_fix_by_style("^mca/plasticity");
  fix_plastic = plastic_fixes.empty() ? nullptr
                                      : dynamic_cast<FixMCAPlasticity *>(plastic_fixes[0]);
  const auto bond_fixes = modify->get_fix_by_style("^mca/bond");
  fix_bond = bond_fixes.empty() ? nullptr : dynamic_cast<FixMCABond *>(bond_fixes[0]);

  if (packing != Packing::AUTO) {
    set_cell(packing);
    set_masses();
  }

  // time-step check: the stable estimate min(d) / c_p, c_p = sqrt((K + 4G/3) / rho)
  dt_stable_estimate = BIG_SIZE;
  for (int t = 1; t <= ntypes; t++) {
    if (dmin_all[t] >= BIG_SIZE) continue;
    const Material &m = mat[type2mat[t]];
    if (m.rigid) continue;
    const double cp = std::sqrt(m.p_modulus() / (mass_scale * m.density));
    dt_stable_estimate = MIN(dt_stable_estimate, dmin_all[t] / cp);
  }
  if (dt_stable_estimate < BIG_SIZE) {
    const double dt = update->dt;
    if (comm->me == 0 && dt != dt_reported)
      utils::logmesg(lmp,
                     "pair mca: stable time step estimate min(d)/c_p = {:.6g} s, dt = {:.6g} s "
                     "({:.3g} of it)\n",
                     dt_stable_estimate, dt, dt / dt_stable_estimate);
    if (dt > dt_stable_estimate)
      error->all(FLERR,
                 "Pair style mca: timestep {} s exceeds the stable estimate min(d)/c_p = {} s", dt,
                 dt_stable_estimate);
    if (dt > SAFE_DT_FRACTION * dt_stable_estimate && comm->me == 0 && dt != dt_reported)
      error->warning(FLERR, "Pair style mca: timestep {} s is above {} of the stable estimate {} s",
                     dt, SAFE_DT_FRACTION, dt_stable_estimate);
    dt_reported = dt;
  }
}

/* ----------------------------------------------------------------------
   eqs. (5)-(6): when every type has one radius (the usual packing), the pair law of each
   type pair is a table lookup instead of a division per pair and step (same arithmetic,
   same results). fix adapt may change radii during a run: then no table.
------------------------------------------------------------------------- */

void PairMCA::set_law_table(const std::vector<double> &dmin_all)
{
  const int ntypes = atom->ntypes;
  uniform_radius = modify->get_fix_by_style("^adapt").empty();
  for (int t = 1; t <= ntypes; t++)
    if (dmin_all[t] < BIG_SIZE && dmin_all[t] != 2.0 * maxrad[t]) uniform_radius = false;
  law_stride = ntypes + 1;
  law_tab.assign(static_cast<size_t>(law_stride) * law_stride, PairLaw{0.0, 0.0, 0.0});
  if (!uniform_radius) return;
  for (int ta = 1; ta <= ntypes; ta++)
    for (int tb = 1; tb <= ntypes; tb++)
      law_tab[ta * law_stride + tb] =
          pair_law(twoG[ta], twoG[tb], 2.0 * maxrad[ta], 2.0 * maxrad[tb]);
}

/* ----------------------------------------------------------------------
   write_data (which inits the system first) keeps atoms but no pair history: say so when
   links exist, and how a deck continues from the file (doc/pair_mca.rst, Restart)
------------------------------------------------------------------------- */

void PairMCA::warn_data_file_drops_links()
{
  double **s = fix_store->astore;
  double mine = 0.0, all = 0.0;
  for (int i = 0; i < atom->nlocal; i++) mine += s[i][S_NLINK];
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  if (comm->me == 0 && all > 0.0)
    error->warning(FLERR,
                   "Pair style mca: write_data keeps no pair history: the {:.0f} live links, "
                   "their damage and the contact tractions are not in the data file (a run read "
                   "from it re-makes links by the initial-link rule); use write_restart to keep "
                   "them",
                   all / 2.0);
}

/* ---------------------------------------------------------------------- */

double PairMCA::init_one(int i, int j)
{
  if (setflag[i][j] == 0) error->all(FLERR, "Pair mca: all pair coeffs are not set");
  return cutoff_factor * (maxrad[i] + maxrad[j]);
}

/* ---------------------------------------------------------------------- */

void PairMCA::set_cell(Packing p)
{
  packing = p;
  cell = packing_cell(p);
}

double PairMCA::cell_volume(int i) const
{
  return cell.cell_volume(2.0 * atom->radius[i]);
}

double PairMCA::cell_cover(int i) const
{
  return cell.cover * 2.0 * atom->radius[i];
}

double **PairMCA::store() const
{
  return fix_store ? fix_store->astore : nullptr;
}

/* ----------------------------------------------------------------------
   mass of each automaton = mass_scale * density * Omega_i (spec section 8)
------------------------------------------------------------------------- */

void PairMCA::set_masses()
{
  double *rmass = atom->rmass;
  int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++)
    rmass[i] = mass_scale * mat[type2mat[type[i]]].density * cell_volume(i);
}

/* ----------------------------------------------------------------------
   First setup: count each automaton's initial-link candidates; the largest count
   identifies the packing (auto) or must not exceed the given packing's.
------------------------------------------------------------------------- */

void PairMCA::detect_packing()
{
  double **x = atom->x;
  double *radius = atom->radius;
  int *type = atom->type;
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) counts[i][0] = counts[i][1] = counts[i][2] = counts[i][3] = 0.0;

  const double tol2 = (1.0 + link_tol) * (1.0 + link_tol);
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      if (type[i] != type[j] && !linkinit[type[i]][type[j]]) continue;
      const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
      const double r0 = radius[i] + radius[j];
      if (dx * dx + dy * dy + dz * dz <= r0 * r0 * tol2) {
        counts[i][0] += 1.0;
        counts[j][0] += 1.0;
      }
    }
  }
  if (force->newton_pair) {
    comm_stage = REV_COUNTS;
    comm->reverse_comm(this, 4);
  }
  int cmax = 0;
  for (int i = 0; i < atom->nlocal; i++) cmax = MAX(cmax, static_cast<int>(counts[i][0]));
  int call = 0;
  MPI_Allreduce(&cmax, &call, 1, MPI_INT, MPI_MAX, world);

  const int dim = domain->dimension;
  if (packing == Packing::AUTO) {
    Packing p = Packing::AUTO;
    if (dim == 2 && call == 6)
      p = Packing::HEX;
    else if (dim == 2 && call == 4)
      p = Packing::SQUARE;
    else if (dim == 3 && call == 12)
      p = Packing::FCC;
    else if (dim == 3 && call == 6)
      p = Packing::SC;
    if (p == Packing::AUTO)
      error->all(FLERR,
                 "Pair style mca: cannot detect the packing: the most linked automaton has {} "
                 "neighbours within link_tol {} (valid in {}D: {}); use pair_style mca packing ...",
                 call, link_tol, dim, dim == 2 ? "hex 6, square 4" : "fcc 12, sc 6");
    set_cell(p);
    set_masses();
    if (comm->me == 0)
      utils::logmesg(lmp, "pair mca: packing {} detected (coordination {})\n", packing_name(p),
                     call);
  } else if (call > packing_coordination(packing)) {
    error->all(FLERR,
               "Pair style mca: an automaton has {} neighbours within link_tol {}, more than the "
               "{} of packing {}: automata overlap",
               call, link_tol, packing_coordination(packing), packing_name(packing));
  }
}

/* ---------------------------------------------------------------------- */

void PairMCA::grow_scratch()
{
  if (atom->nmax <= nmax) return;
  nmax = atom->nmax;
  destroy_scratch();
  memory->create(de, nmax, 6, "pair:mca:de");
  memory->create(stress, nmax, 6, "pair:mca:stress");
  memory->create(counts, nmax, 4, "pair:mca:counts");
  memory->create(dtheta, nmax, "pair:mca:dtheta");
  memory->create(theta, nmax, "pair:mca:theta");
  memory->create(invvol, nmax, "pair:mca:invvol");
  memory->create(Mfac, nmax, "pair:mca:M");
  memory->create(smean, nmax, "pair:mca:smean");
  memory->create(tens, nmax, 6, "pair:mca:tens");
  memory->create(depsv, nmax, "pair:mca:depsv");
  memory->create(dwv, nmax, "pair:mca:dwv");
  memory->create(tseq, nmax, "pair:mca:tseq");
  memory->create(hot, nmax, "pair:mca:hot");
}

/* ---------------------------------------------------------------------- */

void PairMCA::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  grow_scratch();
  // (owned automata only: every use of 1/Omega is once per owned automaton)
  if (packing != Packing::AUTO)
    for (int i = 0; i < atom->nlocal; i++) invvol[i] = 1.0 / cell_volume(i);
  // history changes only in real steps, never in setup (every run and run 0)
  const bool update_state = (update->setupflag == 0);

  if (!links_made) {
    detect_packing();
    for (int i = 0; i < atom->nlocal; i++) invvol[i] = 1.0 / cell_volume(i);
  }
  const bool first_links = !links_made;
  if (first_links) natoms_linked = atom->natoms;
  // staged step (spec section 3) when plasticity corrects the trial state or the bond
  // kinetics need the automata's tensors of this step; else fused
  const bool staged = update_state && (fix_plastic || fix_bond);
  if (staged && fix_bond) fix_bond->begin_step();
  if (domain->dimension == 2)
    step<2>(update_state, staged);
  else
    step<3>(update_state, staged);
  finish_atoms(update_state, first_links, staged);
  if (staged && fix_bond) fix_bond->end_step();
}

/* ----------------------------------------------------------------------
   the passes of one step in dimension D (spec section 3)
------------------------------------------------------------------------- */

template <int D> void PairMCA::step(bool update_state, bool staged)
{
  kinematic_pass<D>(update_state);
  links_made = 1;
  if (staged) {
    increment_pass<D>();
    atom_stage();
    correction_pass<D>();
    if (fix_bond) fracture_pass<D>();
  } else {
    force_pass<D>(update_state);
  }
}

/* ----------------------------------------------------------------------
   contact point (spec section 4): q = d/2 (1 + eps) from the strain split, scaled so
   that q_a + q_b = r exactly (the torques then conserve angular momentum)
------------------------------------------------------------------------- */

static inline void contact_arms(const double *h, double ra, double rb, double r, double &qa,
                                double &qb)
{
  const double pa = ra * (1.0 + h[PairMCA::H_EPSA]);
  const double pb = rb * (1.0 + h[PairMCA::H_EPSB]);
  const double s = r / (pa + pb);
  qa = pa * s;
  qb = pb * s;
}

/* ----------------------------------------------------------------------
   pass 0: records and kinematics; strain-increment tensor of each automaton
   de^i = (1/Omega_i) sum_j S0_ij q_ij n (x) [de_ij n + dgamma_ij]   (spec section 4)
------------------------------------------------------------------------- */

template <int D> MCA_HOT_LOOP void PairMCA::kinematic_pass(bool update_state)
{
  const Rows<3> x(atom->x);
  double *radius = atom->radius;
  tagint *tag = atom->tag;
  int *type = atom->type;
  const int nall = atom->nlocal + atom->nghost;
  int **firsttouch = fix_history->firstflag;
  double **firsthist = fix_history->firstvalue;

  for (int i = 0; i < nall; i++) dtheta[i] = 0.0;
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
        const bool linkable = !links_made && (itype == jtype || linkinit[itype][jtype]);
        if (!linkable && rsq >= r0 * r0) continue;
        for (int k = 0; k < nhistory<D>(); k++) h[k] = 0.0;
        h[H_KLINK] = linkable ? 1.0 : 0.0;
        // stress-free start in the current geometry: q_a + q_b = r
        h[H_EPSA] = h[H_EPSB] = std::sqrt(rsq) / r0 - 1.0;
        touch[jj] = 1;
        if (!linkable && !ifcflag[itype][jtype])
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
      arms[na - nmoved] = {radius[a] * (1.0 + h[H_EPSA]), radius[b] * (1.0 + h[H_EPSB])};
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
  if (force->newton_pair && update_state) {
    comm_stage = REV_DTHETA;
    comm->reverse_comm(this, 1);
  }
  // the owners' sums are complete: the 1/Omega of each face share, once per automaton
  if (update_state)
    for (int i = 0; i < atom->nlocal; i++) dtheta[i] *= invvol[i];
  // theta, updated in the store by finish_atoms, is needed before only for the energy
  fwd_theta = eflag_either;
  if (fwd_theta) {
    double **s = fix_store->astore;
    for (int i = 0; i < atom->nlocal; i++) theta[i] = s[i][S_THETA] + dtheta[i];
  }
  comm_stage = FWD_THETA;
  comm->forward_comm(this, fwd_theta ? 2 : 1);
}

/* ----------------------------------------------------------------------
   the motion of this step's pairs over the step (pair_motion: elongation increment,
   contact-point velocity, 3D twist, kept for the increments (5)-(6)) and from it the
   volumetric strain increments. d theta = tr de: the tangential part of de (7) has no trace,
   so the elongation is all it needs: d theta_i = (1/Omega_i) sum_j S0 q_ij dr / r0, with the
   contact arms q = p r / (pa + pb) of contact_arms(). A loop of its own (each pair's chain
   of sqrt and divisions is long, and short loop bodies let the processor overlap more pairs),
   over the pairs k0 <= k < k1, a block the kinematic pass has just found (for_pair_blocks)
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
#pragma GCC ivdep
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
      // S0 / r0 = face r0
      double twist;
      const double w = face * r0 *
          pair_motion<D>(n, r, 1.0 / rm, va, vb, wa, wb, pa * sm, pb * sm, dt, tvs[k], twist);
      if (D == 3) tw[k] = twist;
      wqa[k - c0] = w * (pa * (r * pinv));
      wqb[k - c0] = w * (pb * (r * pinv));
    }
    for (size_t k = c0; k < c1; k++) {
      dtheta[pat[k].a] += wqa[k - c0];    // (1/Omega once per automaton, kinematic_pass)
      dtheta[pat[k].b] += wqb[k - c0];
    }
  }
}

/* ----------------------------------------------------------------------
   the views of the per-atom arrays for one loop over the pairs
------------------------------------------------------------------------- */

PairMCA::PairArrays PairMCA::pair_arrays() const
{
  return {Rows<3>(atom->v), Rows<3>(atom->omega),
          Rows<3>(atom->f), Rows<3>(atom->torque),
          Rows<6>(stress),  Rows<6>(de),
          atom->radius,     dtheta,
          atom->type,       force->newton_pair ? INT_MAX : atom->nlocal,
          update->dt,       cell.face};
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

/* ----------------------------------------------------------------------
   eqs. (5)-(6) for one pair from its motion (pair_motion): rotate the tangential tractions
   with the pair, add the normal and tangential increments, then the contact law
   (compression only, Coulomb)
------------------------------------------------------------------------- */

template <int D>
MCA_ALWAYS_INLINE void PairMCA::update_record(const PairArrays &A, const ActivePair<D> &p,
                                              const TrialVelocity<D> &tv, double twist)
{
  const int a = p.a, b = p.b;
  const int ta = A.type[a], tb = A.type[b];
  double *h = p.h;
  double *taul = &h[H_TAUL], *tauc = &h[h_tauc<D>()];
  const double klink = h[H_KLINK];
  // the linked part's traction lives while k_link > 0, the contact part's while
  // k_link < 1 (a contact part appears stress-free when a link starts to break)
  const bool linked = klink > 0.0, contact = klink < 1.0;
  const double *n = p.n;
  const double dt = A.dt;
  // eq. (6), 3D: tau follows the contact plane and the pair's spin about n. (2D keeps
  // tau as its component along t = z x n, which turns with the pair by itself.)
  if (D == 3) {
    if (linked) rotate_tangential<3>(taul, n, twist);
    if (contact) rotate_tangential<3>(tauc, n, twist);
  }

  // eq. (5) with the current-step mean-stress term B = (K - 2G/3) d theta
  const PairLaw law = law_of(ta, tb, A.radius[a], A.radius[b]);
  const double Ba = lam[ta] * A.dtheta[a], Bb = lam[tb] * A.dtheta[b];
  const double dsig = normal_increment(law, tv.dr, Ba, Bb);
  h[H_EPSA] += strain_share(dsig, Ba, inv2G[ta]);
  h[H_EPSB] += strain_share(dsig, Bb, inv2G[tb]);
  h[H_SIGMA] += dsig;
  // eq. (6), the tangential increment dl = v_t dt
  if (D == 2) {
    const double dls = -(tv.v[0] * dt) * n[1] + (tv.v[1] * dt) * n[0];    // dl . t
    if (linked) taul[0] += law.kt * dls;
    if (contact) tauc[0] += law.kt * dls;
  } else {
    if (linked)
      for (int d = 0; d < 3; d++) taul[d] += law.kt * (tv.v[d] * dt);
    if (contact)
      for (int d = 0; d < 3; d++) tauc[d] += law.kt * (tv.v[d] * dt);
  }
  if (contact) contact_law<D>(h, mu[ta][tb]);
}

/* ----------------------------------------------------------------------
   contact (unlinked) part: compression only, Coulomb friction |tau| <= mu |sigma|
------------------------------------------------------------------------- */

template <int D> inline void PairMCA::contact_law(double *h, double mu_ab)
{
  if (!(h[H_KLINK] > 0.0) && h[H_SIGMA] > 0.0) h[H_SIGMA] = 0.0;
  coulomb_limit<D == 2 ? 1 : 3>(&h[h_tauc<D>()], MIN(h[H_SIGMA], 0.0), mu_ab);
}

/* ----------------------------------------------------------------------
   force on a of one pair: linked part on S0 k_link, contact part on S0 (1 - k_link)
   with viscous friction, F = S (sigma n + tau)
------------------------------------------------------------------------- */

template <int D>
inline void PairMCA::traction_force(const PairArrays &A, const ActivePair<D> &p, const double *n,
                                    const double *vt, double *F) const
{
  const double *h = p.h;
  const double r0 = A.radius[p.a] + A.radius[p.b];
  const double S0 = A.face * r0 * r0;    // cell.face_area(r0)
  const double klink = h[H_KLINK];
  const double sigma = h[H_SIGMA];
  const double *taul = &h[H_TAUL], *tauc = &h[h_tauc<D>()];
  if (D == 2) {
    // tangential traction along t = z x n = (-n_y, n_x)
    double sn = sigma, ts = taul[0];
    if (klink < 1.0) {
      const double visc = eta[A.type[p.a]][A.type[p.b]];
      const double vts = -vt[0] * n[1] + vt[1] * n[0];
      sn = klink * sigma + (1.0 - klink) * MIN(sigma, 0.0);
      ts = klink * taul[0] + (1.0 - klink) * (tauc[0] + visc * vts);
    }
    F[0] = S0 * (sn * n[0] - ts * n[1]);
    F[1] = S0 * (sn * n[1] + ts * n[0]);
    F[2] = 0.0;
  } else if (klink == 1.0) {
    for (int d = 0; d < 3; d++) F[d] = S0 * (sigma * n[d] + taul[d]);
  } else {
    const double visc = eta[A.type[p.a]][A.type[p.b]];
    const double sn = klink * sigma + (1.0 - klink) * MIN(sigma, 0.0);
    for (int d = 0; d < 3; d++)
      F[d] = S0 * (sn * n[d] + klink * taul[d] + (1.0 - klink) * (tauc[d] + visc * vt[d]));
  }
}

/* ----------------------------------------------------------------------
   strain-increment tensor de^i = (1/Omega_i) sum_j S0 q n (x) (dr n + dl) / r0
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
  add_face_moments<D>(A.de[p.a], w * qa, A.de[p.b], w * qb, n, e);
}

/* ----------------------------------------------------------------------
   eq. (8), the pair's share: both automata's corrections, averaged so that
   sigma_ij = sigma_ji ("mean rule", doc/fix_mca_plasticity.rst):
     sigma' = [(sigma - sm_a) M_a + sm_a + (sigma - sm_b) M_b + sm_b] / 2
     tau'   = tau (M_a + M_b) / 2
------------------------------------------------------------------------- */

template <int D> inline void PairMCA::plastic_correction(const ActivePair<D> &p)
{
  const double Ma = Mfac[p.a], Mb = Mfac[p.b];
  double *h = p.h;
  const double sa = smean[p.a], sb = smean[p.b];
  const double s = h[H_SIGMA];
  h[H_SIGMA] = 0.5 * ((s - sa) * Ma + sa + (s - sb) * Mb + sb);
  const double m = 0.5 * (Ma + Mb);
  for (int d = 0; d < (D == 2 ? 1 : 3); d++) {
    h[H_TAUL + d] *= m;
    h[h_tauc<D>() + d] *= m;
  }
  if (h[H_KLINK] < 1.0) contact_law<D>(h, mu[atom->type[p.a]][atom->type[p.b]]);
}

/* ----------------------------------------------------------------------
   eqs. (9)-(12), by fix mca/bond: fracture and bonding change k_link (the new value from
   bond_kinetics, set by set_link). The part that appears starts stress-free: the linked
   traction when a contact bonds, the contact traction when a full link starts to break.
------------------------------------------------------------------------- */

template <int D> inline double PairMCA::bond_kinetics(const ActivePair<D> &p, int count) const
{
  const double *h = p.h;
  const int a = p.a, b = p.b;
  const FixMCABond::AtomShare sa = {tens[a], tseq[a], smean[a], dwv[a]};
  const FixMCABond::AtomShare sb = {tens[b], tseq[b], smean[b], dwv[b]};
  return fix_bond->kinetics(h[H_KLINK], h[H_SIGMA], atom->type[a], atom->type[b], sa, sb, count);
}

template <int D> inline void PairMCA::set_link(const ActivePair<D> &p, double k1)
{
  double *h = p.h;
  const double k0 = h[H_KLINK];
  constexpr int DT = (D == 2) ? 1 : 3;
  if (k0 == 0.0)
    for (int d = 0; d < DT; d++) h[H_TAUL + d] = 0.0;
  if (k0 == 1.0)
    for (int d = 0; d < DT; d++) h[h_tauc<D>() + d] = 0.0;
  h[H_KLINK] = k1;
}

/* ----------------------------------------------------------------------
   a pair's force on a from its record as it stands, with the contact-point velocity vt of
   the step (for a contact part's viscous traction): normal, arms and force
------------------------------------------------------------------------- */

template <int D>
inline void PairMCA::pair_geometry(const PairArrays &A, const ActivePair<D> &p, double *n,
                                   double &qa, double &qb) const
{
  for (int d = 0; d < 3; d++) n[d] = (D == 3 || d < 2) ? p.n[d] : 0.0;
  contact_arms(p.h, A.radius[p.a], A.radius[p.b], p.r, qa, qb);
}

template <int D>
inline void PairMCA::record_force(const PairArrays &A, const ActivePair<D> &p, const double *vt,
                                  double *n, double &qa, double &qb, double *F) const
{
  pair_geometry<D>(A, p, n, qa, qb);
  traction_force<D>(A, p, n, vt, F);
}

// the tensor (7) of an owned automaton from its summed face moments m into its store row si
// (from S_SIGMA), w = 1 / Omega; in 2D sigma_zz is state
static inline void store_tensor(double *si, const double *m, double w, bool twod)
{
  const double zz = si[2];
  tensor_from_moments(m, w, twod, si);
  if (twod) si[2] = zz;
}

// the equivalent strain increment (eps_eq) of an owned automaton from its strain-increment
// moments m (add_strain), w = 1 / Omega
static inline double strain_increment(const double *m, double w, bool twod)
{
  double e[6];
  tensor_from_moments(m, w, twod, e);
  return equivalent_strain(e);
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
  const Rows<3> &f = A.f, &torque = A.torque;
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
  if (TENSOR) add_face_moments<D>(A.stress[a], qa, A.stress[b], qb, n, F);
}

/* ----------------------------------------------------------------------
   linked and contact pairs and areas of both automata
------------------------------------------------------------------------- */

template <int D> inline void PairMCA::count_pair(const ActivePair<D> &p, double klink)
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
  if (force->newton_pair) {
    comm_stage = REV_COUNTS;
    comm->reverse_comm(this, 4);
  }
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
  }
  if (force->newton_pair) {
    rev_de = 0;
    rev_stress = 1;
    comm_stage = REV_STRESS;
    comm->reverse_comm(this, 6);
  }
  for (int i = 0; i < nlocal; i++)
    store_tensor(&fix_store->astore[i][S_SIGMA], stress[i], invvol[i], D == 2);
  nstressed = ncompute;
}

/* ----------------------------------------------------------------------
   stored elastic energy of one pair's springs: the stored sigma less its mean-stress part
   sigma_B (the volumetric energy is the automata's, see finish_atoms); split between the
   automata this rank owns
------------------------------------------------------------------------- */

template <int D> inline void PairMCA::tally_pair_energy(const ActivePair<D> &p)
{
  const int a = p.a, b = p.b;
  const int ta = atom->type[a], tb = atom->type[b];
  const double ra = atom->radius[a], rb = atom->radius[b];
  const double *h = p.h;
  const double klink = h[H_KLINK];
  const double S0 = cell.face_area(ra + rb);
  const PairLaw law = law_of(ta, tb, ra, rb);
  const double sigma = h[H_SIGMA];
  const double sB = law.wa * lam[ta] * theta[a] + law.wb * lam[tb] * theta[b];
  const double wn = klink + ((sigma < 0.0) ? 1.0 - klink : 0.0);
  const double ss = sigma - sB;
  constexpr int DT = (D == 2) ? 1 : 3;
  const double e = S0 *
      (wn * ss * ss + klink * dot<DT>(&h[H_TAUL], &h[H_TAUL]) +
       (1.0 - klink) * dot<DT>(&h[h_tauc<D>()], &h[h_tauc<D>()])) /
      (2.0 * law.kt);
  const int nlocal = atom->nlocal, newton_pair = force->newton_pair;
  const double ea = (newton_pair || a < nlocal) ? 0.5 * e : 0.0;
  const double eb = (newton_pair || b < nlocal) ? 0.5 * e : 0.0;
  if (eflag_global) eng_vdwl += ea + eb;
  if (eflag_atom) {
    eatom[a] += ea;
    eatom[b] += eb;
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
  if (with_strain && n) std::fill_n(de[0], n, 0.0);
}

/* ----------------------------------------------------------------------
   staged pass 1 (spec section 3): increments, the trial forces and torques, and
   each automaton's trial tensor (7)
------------------------------------------------------------------------- */

template <int D> void PairMCA::increment_pass()
{
  zero_sums(true, strain_wanted);
  prepare_increments<D>(true);
  const PairArrays A = pair_arrays();
  for_pair_blocks([&](size_t k0, size_t k1) {
    increment_loop<D>(A, true, k0, k1);
    force_loop<D, true>(A, false, strain_wanted, k0, k1);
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
   the increments (5)-(6) of this step's records from the pairs' motion (motion_pass). A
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
      if (klink > 0.0 && klink < 1.0 && fix_bond) partial[npartial++] = static_cast<int>(k);
    }
    update_record<D>(A, p, tvs[k], D == 3 ? tw[k] : 0.0);
  }
}

/* ----------------------------------------------------------------------
   forces and torques of this step's pairs from their records (and TENSOR: their faces'
   shares of the automata's tensors (7)); tally: the pairs' energy; virial
------------------------------------------------------------------------- */

template <int D, bool TENSOR>
MCA_HOT_LOOP void PairMCA::force_loop(const PairArrays &A, bool tally, bool strain, size_t k0,
                                      size_t k1)
{
  const double zero[3] = {0.0, 0.0, 0.0};
  const int nlocal = atom->nlocal, newton_pair = force->newton_pair;
  const PairStreams<D> ap = pairs<D>();
  const TrialVelocity<D> *tvs = trial_vt<D>().data();
  for (size_t k = k0; k < k1; k++) {
    const ActivePair<D> p = ap[k];
    double n[3], qa, qb, F[3];
    record_force<D>(A, p, p.h[H_KLINK] < 1.0 ? tvs[k].v : zero, n, qa, qb, F);
    if (strain) add_strain<D>(A, p, n, tvs[k], qa, qb);
    apply_pair_force<D, TENSOR>(A, p, n, F, qa, qb);
    if (tally) tally_pair_energy<D>(p);
    // virial: force on a, x_a - x_b
    if (evflag)
      ev_tally_xyz(p.a, p.b, nlocal, newton_pair, 0.0, 0.0, F[0], F[1], F[2], -p.r * p.n[0],
                   -p.r * p.n[1], (D == 3 ? -p.r * p.n[2] : 0.0));
  }
}

/* ----------------------------------------------------------------------
   owned and ghost automata whose pairs the correction pass must visit: those that yielded
   (M != 1: the plastic correction (8)), and with fix mca/bond those with plastic work this
   step (bonding (10)-(12) needs dw_a + dw_b > 0) or for which a fully linked pair may meet
   the fracture test (9) (FixMCABond::may_break). The partly linked pairs (0 < k_link < 1:
   their ligament stress is the tensor / k_link) are visited anyway, from their list. Any
   other pair keeps its trial state exactly in the correction pass.
------------------------------------------------------------------------- */

inline void PairMCA::mark_hot(int i)
{
  hot[i] = (Mfac[i] != 1.0) ||
      (fix_bond && (dwv[i] != 0.0 || fix_bond->may_break(atom->type[i], tseq[i], smean[i])));
  nhot += hot[i];
}

/* ----------------------------------------------------------------------
   staged step 3 (spec section 3): per automaton, the trial tensor with the 2D
   plane-strain sigma_zz, the radial return (fix mca/plasticity) on a copy, then the
   correction factors and mean stresses to the ghosts. (The final tensor, trial plus
   corrections, is output only: current_store makes it on demand.)
------------------------------------------------------------------------- */

MCA_HOT_LOOP void PairMCA::atom_stage()
{
  if (force->newton_pair) {
    comm_stage = REV_TRIAL;
    comm->reverse_comm(this, strain_wanted ? 12 : 6);
  }
  const Rows<NSTORE> s(fix_store->astore);
  const Rows<6> stress(this->stress), tens(this->tens), de(this->de);
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int *type = atom->type;
  const int twod = (domain->dimension == 2);
  if (fix_plastic) fix_plastic->begin_return();
  nhot = 0;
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
      // d sigma_zz = (K - 2G/3)(de_xx + de_yy): carried, not a sum over faces
      if (twod) ti[2] = s[i][S_SIGMA + 2] + lam[type[i]] * dtheta[i];
      tseq[i] = von_mises(ti);
      if (fix_bond && strain_wanted) depsv[i] = strain_increment(de[i], invvol[i], twod);
    }
    for (int i = i0; i < i1; i++) {
      double *si = s[i];
      double *ti = tens[i];
      Mfac[i] = fix_plastic ? fix_plastic->return_atom(i, ti, si, tseq[i]) : 1.0;
      smean[i] = tensor_mean(ti);    // the return keeps the mean
      if (twod) si[S_SIGMA + 2] = ti[2];
      if (fix_bond) dwv[i] = si[S_DW];
      mark_hot(i);
    }
  }
  comm_stage = FWD_PLASTIC;
  comm->forward_comm(this, fix_bond ? (strain_wanted ? 11 : 10) : 2);
  for (int i = nlocal; i < nall; i++) mark_hot(i);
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
    force_loop<D, false>(A, eflag_either, strain, k0, k1);
  });
}

/* ----------------------------------------------------------------------
   staged pass 2: the plastic correction (8) and the bond kinetics (9)-(12) of each pair;
   where they changed the pair, the force correction F - F_trial
   (spec section 3, step 4); energy from the final state
------------------------------------------------------------------------- */

template <int D> MCA_HOT_LOOP void PairMCA::correction_pass()
{
  const int nlocal = atom->nlocal, newton_pair = force->newton_pair;
  nfracturing = 0;
  // nothing to correct and no energy to tally: the trial state is final
  if (nhot == 0 && npartial == 0 && !eflag_either) return;
  const PairArrays A = pair_arrays();
  const PairStreams<D> ap = pairs<D>();
  const TrialVelocity<D> *tvs = trial_vt<D>().data();
  const size_t np = nactive;
  size_t next_partial = 0;
  for (size_t k = 0; k < np; k++) {
    // the pairs of automata that are not hot, unless partly linked, keep their trial state
    // exactly (mark_hot, FixMCABond::may_break): only their energy is tallied
    const bool part = (next_partial < npartial && partial[next_partial] == static_cast<int>(k));
    next_partial += part;
    if (!part && !hot[pair_atoms[k].a] && !hot[pair_atoms[k].b]) {
      if (eflag_either) tally_pair_energy<D>(ap[k]);
      continue;
    }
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
      plastic_correction<D>(p);
    }
    if (fix_bond) {
      const double k1 = bond_kinetics<D>(p, newton_pair || p.a < nlocal);
      if (k1 == FixMCABond::FRACTURES) {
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
        set_link<D>(p, k1);
      }
    }
    if (changed) correct_force<D>(A, p, n, vt, Ft, qa, qb);
    if (eflag_either) tally_pair_energy<D>(p);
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
    int any = (nfracturing > 0), any_all = 0;
    MPI_Allreduce(&any, &any_all, 1, MPI_INT, MPI_MAX, world);
    if (!any_all) return;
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
      comm_stage = REV_NEED;
      comm->reverse_comm(this, 1);
      comm_stage = FWD_NEED;
      comm->forward_comm(this, 1);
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
    if (newton_pair) {
      comm_stage = REV_STRESS;
      rev_stress = 0;
      rev_de = 1;
      comm->reverse_comm(this, 6);
    }
    for (int i = 0; i < nlocal; i++)
      depsv[i] = (need_strain[i] != 0.0) ? strain_increment(de[i], invvol[i], D == 2) : 0.0;
    comm_stage = FWD_DEPS;
    comm->forward_comm(this, 1);
  }

  const int *type = atom->type;
  for (size_t m = 0; m < nfracturing; m++) {
    const Fracturing &fr = fracturing[m];
    const ActivePair<D> p = ap[fr.k];
    const double k0 = p.h[H_KLINK];
    const double k1 = fix_bond->debond(k0, type[p.a], type[p.b], depsv[p.a], depsv[p.b],
                                       newton_pair || p.a < nlocal);
    if (k1 != k0) set_link<D>(p, k1);
    if (k1 != k0 || fr.plastic) {
      double n[3], qa, qb;
      pair_geometry<D>(A, p, n, qa, qb);
      correct_force<D>(A, p, n, tvs[fr.k].v, fr.Ft, qa, qb);
    }
    if (eflag_either) tally_pair_energy<D>(p);
  }
}

/* ----------------------------------------------------------------------
   per automaton: the 2D plane-strain sigma_zz (fused step), theta, eps_eq, the non-finite
   check, energy (the initial linked area at the first step)
------------------------------------------------------------------------- */

MCA_HOT_LOOP void PairMCA::finish_atoms(bool update_state, bool first_links, bool staged)
{
  ncompute++;
  // in the staged step de was completed (reverse-communicated) before the return; neither
  // step makes the final tensor (current_store makes it on demand: only output reads it)
  rev_de = strain_wanted && !staged;
  rev_stress = 0;
  if (force->newton_pair && rev_de) {
    comm_stage = REV_STRESS;
    comm->reverse_comm(this, 6);
  }
  const Rows<NSTORE> s(fix_store->astore);
  const Rows<3> x(atom->x), f(atom->f), torque(atom->torque);
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int twod = (domain->dimension == 2);
  for (int i = 0; i < nlocal; i++) {
    double *si = &s[i][S_SIGMA];
    // d sigma_zz = (K - 2G/3)(de_xx + de_yy) (staged: done, and returned, in atom_stage)
    if (twod && update_state && !staged) si[2] += lam[type[i]] * dtheta[i];
    s[i][S_THETA] += dtheta[i];    // zero in setup
    if (!finite_state(s[i][S_THETA], x[i], f[i], torque[i])) non_finite(i);
    // (the staged step with fix mca/bond has it in depsv)
    if (strain_wanted && update_state)
      s[i][S_EPSEQ] += (staged && fix_bond) ? depsv[i] : strain_increment(de[i], invvol[i], twod);
    if (eflag_either) {
      // volumetric (mean-stress) energy of the automaton, Omega (K - 2G/3) theta^2 / 2
      const double th = s[i][S_THETA];
      const double e = 0.5 * cell_volume(i) * lam[type[i]] * th * th;
      if (eflag_global) eng_vdwl += e;
      if (eflag_atom) eatom[i] += e;
    }
  }
  if (first_links) {
    count_pairs();
    for (int i = 0; i < nlocal; i++) s[i][S_AREA0] = s[i][S_AREA];
  }
}

/* ---------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   a non-finite position, pair force or torque, or volumetric strain ends the run at once,
   naming the automaton and the step (a NaN would otherwise spread through the pairs
   silently)
------------------------------------------------------------------------- */

void PairMCA::non_finite(int i)
{
  // a NaN spreads from its source to the neighbours' forces within the step: name the
  // source (a local automaton with a non-finite position, velocity or spin) when there is one
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  for (int k = 0; k < atom->nlocal; k++)
    if (!std::isfinite(x[k][0] + x[k][1] + x[k][2] + v[k][0] + v[k][1] + v[k][2] + omega[k][0] +
                       omega[k][1] + omega[k][2])) {
      i = k;
      break;
    }
  const double *xi = atom->x[i], *fi = atom->f[i], *ti = atom->torque[i];
  error->one(FLERR,
             "Pair style mca: automaton {} has a non-finite state at step {}: x = ({}, {}, {}) m, "
             "v = ({}, {}, {}) m/s, omega = ({}, {}, {}) 1/s, pair force = ({}, {}, {}) N, "
             "torque = ({}, {}, {}) N m, theta = {} (unstable time step, or a velocity or force "
             "set to nan/inf?)",
             atom->tag[i], update->ntimestep, xi[0], xi[1], xi[2], v[i][0], v[i][1], v[i][2],
             omega[i][0], omega[i][1], omega[i][2], fi[0], fi[1], fi[2], ti[0], ti[1], ti[2],
             fix_store->astore[i][S_THETA]);
}

/* ---------------------------------------------------------------------- */

int PairMCA::pack_forward_comm(int n, int *list_, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  int m = 0;
  if (comm_stage == FWD_PLASTIC) {
    for (int k = 0; k < n; k++) {
      const int i = list_[k];
      buf[m++] = Mfac[i];
      buf[m++] = smean[i];
      if (fix_bond) {
        for (int c = 0; c < 6; c++) buf[m++] = tens[i][c];
        buf[m++] = tseq[i];
        if (strain_wanted) buf[m++] = depsv[i];
        buf[m++] = dwv[i];
      }
    }
  } else if (comm_stage == FWD_NEED) {
    for (int k = 0; k < n; k++) buf[m++] = need_strain[list_[k]];
  } else if (comm_stage == FWD_DEPS) {
    for (int k = 0; k < n; k++) buf[m++] = depsv[list_[k]];
  } else {
    for (int k = 0; k < n; k++) {
      buf[m++] = dtheta[list_[k]];
      if (fwd_theta) buf[m++] = theta[list_[k]];
    }
  }
  return m;
}

void PairMCA::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  if (comm_stage == FWD_PLASTIC) {
    for (int i = first; i < first + n; i++) {
      Mfac[i] = buf[m++];
      smean[i] = buf[m++];
      if (fix_bond) {
        for (int c = 0; c < 6; c++) tens[i][c] = buf[m++];
        tseq[i] = buf[m++];
        if (strain_wanted) depsv[i] = buf[m++];
        dwv[i] = buf[m++];
      }
    }
  } else if (comm_stage == FWD_NEED) {
    for (int i = first; i < first + n; i++) need_strain[i] = buf[m++];
  } else if (comm_stage == FWD_DEPS) {
    for (int i = first; i < first + n; i++) depsv[i] = buf[m++];
  } else {
    for (int i = first; i < first + n; i++) {
      dtheta[i] = buf[m++];
      if (fwd_theta) theta[i] = buf[m++];
    }
  }
}

int PairMCA::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    if (comm_stage == REV_DTHETA) {
      buf[m++] = dtheta[i];
    } else if (comm_stage == REV_STRESS) {
      if (rev_stress)
        for (int k = 0; k < 6; k++) buf[m++] = stress[i][k];
      if (rev_de)
        for (int k = 0; k < 6; k++) buf[m++] = de[i][k];
    } else if (comm_stage == REV_TRIAL) {
      for (int k = 0; k < 6; k++) buf[m++] = stress[i][k];
      if (strain_wanted)
        for (int k = 0; k < 6; k++) buf[m++] = de[i][k];
    } else if (comm_stage == REV_NEED) {
      buf[m++] = need_strain[i];
    } else {
      for (int k = 0; k < 4; k++) buf[m++] = counts[i][k];
    }
  }
  return m;
}

void PairMCA::unpack_reverse_comm(int n, int *list_, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; k++) {
    const int i = list_[k];
    if (comm_stage == REV_DTHETA) {
      dtheta[i] += buf[m++];
    } else if (comm_stage == REV_STRESS) {
      if (rev_stress)
        for (int c = 0; c < 6; c++) stress[i][c] += buf[m++];
      if (rev_de)
        for (int c = 0; c < 6; c++) de[i][c] += buf[m++];
    } else if (comm_stage == REV_TRIAL) {
      for (int c = 0; c < 6; c++) stress[i][c] += buf[m++];
      if (strain_wanted)
        for (int c = 0; c < 6; c++) de[i][c] += buf[m++];
    } else if (comm_stage == REV_NEED) {
      const double wanted = buf[m++];
      if (wanted > need_strain[i]) need_strain[i] = wanted;
    } else {
      for (int c = 0; c < 4; c++) counts[i][c] += buf[m++];
    }
  }
}

/* ----------------------------------------------------------------------
   restart: the format, settings, the materials (as material-file text, exact to 17
   digits), the type map. Per-pair history and per-automaton state are in the fixes.
   Format 2 (written as -2, where format 1 began with the packing, >= 0): history records of
   6 (2D) / 10 (3D) values, without format 1's orientation mark.
------------------------------------------------------------------------- */

static std::string material_text(const std::vector<Material> &mat,
                                 const std::vector<Interface> &ifc, const std::vector<int> &has_ifc)
{
  std::string t;
  for (const auto &m : mat) {
    t += fmt::format("material {}\nK {:.17g}\nG {:.17g}\ndensity {:.17g}\n", m.name, m.K, m.G,
                     m.density);
    if (m.yield > 0.0) t += fmt::format("yield {:.17g}\nhardening {:.17g}\n", m.yield, m.hardening);
    if (!m.curve.empty()) {
      t += "curve";
      for (double c : m.curve) t += fmt::format(" {:.17g}", c);
      t += "\n";
    }
    if (m.sigma_t > 0.0)
      t += fmt::format("sigma_t {:.17g}\nsigma_c {:.17g}\neps_max {:.17g}\n", m.sigma_t, m.sigma_c,
                       m.eps_max);
    t += fmt::format("rigid {}\nend\n", m.rigid ? "yes" : "no");
  }
  const size_t nm = mat.size();
  for (size_t a = 0; a < nm; a++)
    for (size_t b = a; b < nm; b++) {
      if (!has_ifc[a * nm + b]) continue;
      const Interface &f = ifc[a * nm + b];
      t += fmt::format("interface {} {}\nmu {:.17g}\neta {:.17g}\nlink_initial {}\n", mat[a].name,
                       mat[b].name, f.mu, f.eta, f.link_initial ? "yes" : "no");
      if (f.bonding)
        t += fmt::format("sigma_link_min {:.17g}\nsigma_link_max {:.17g}\nW_min {:.17g}\n"
                         "W_max {:.17g}\n",
                         f.sigma_link_min, f.sigma_link_max, f.W_min, f.W_max);
      t += "end\n";
    }
  return t;
}

void PairMCA::write_restart(FILE *fp)
{
  int ip[4] = {-RESTART_FORMAT, static_cast<int>(packing), links_made, atom->ntypes};
  double dp[4] = {mass_scale, link_tol, cutoff_factor, static_cast<double>(natoms_linked)};
  fwrite(ip, sizeof(int), 4, fp);
  fwrite(dp, sizeof(double), 4, fp);
  const std::string text = material_text(mat, ifc, has_ifc);
  int n = static_cast<int>(text.size());
  fwrite(&n, sizeof(int), 1, fp);
  fwrite(text.data(), 1, n, fp);
  for (int t = 1; t <= atom->ntypes; t++) {
    const std::string &name = mat[type2mat[t]].name;
    n = static_cast<int>(name.size());
    fwrite(&n, sizeof(int), 1, fp);
    fwrite(name.data(), 1, n, fp);
  }
}

void PairMCA::read_restart(FILE *fp)
{
  allocate();
  const int me = comm->me;
  int format = 0;
  if (me == 0) utils::sfread(FLERR, &format, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&format, 1, MPI_INT, 0, world);
  if (format != -RESTART_FORMAT)
    error->all(FLERR,
               "Pair style mca: the restart file has pair mca restart format {} (this version "
               "reads format {} only: its history records have no orientation mark); start from "
               "the data file, or continue with the version that wrote the restart",
               format >= 0 ? 1 : -format, RESTART_FORMAT);
  int ip[3] = {0, 0, 0};
  double dp[4] = {0.0, 0.0, 0.0, 0.0};
  if (me == 0) {
    utils::sfread(FLERR, ip, sizeof(int), 3, fp, nullptr, error);
    utils::sfread(FLERR, dp, sizeof(double), 4, fp, nullptr, error);
  }
  MPI_Bcast(ip, 3, MPI_INT, 0, world);
  MPI_Bcast(dp, 4, MPI_DOUBLE, 0, world);
  if (ip[2] != atom->ntypes) error->all(FLERR, "Pair style mca: restart has {} types", ip[2]);
  packing = static_cast<Packing>(ip[0]);
  if (packing != Packing::AUTO) set_cell(packing);
  links_made = ip[1];
  mass_scale = dp[0];
  link_tol = dp[1];
  cutoff_factor = dp[2];
  natoms_linked = static_cast<bigint>(dp[3]);

  auto read_string = [&]() {
    int n = 0;
    std::string s;
    if (me == 0) utils::sfread(FLERR, &n, sizeof(int), 1, fp, nullptr, error);
    MPI_Bcast(&n, 1, MPI_INT, 0, world);
    s.resize(n);
    if (me == 0 && n > 0) utils::sfread(FLERR, s.data(), 1, n, fp, nullptr, error);
    MPI_Bcast(s.data(), n, MPI_CHAR, 0, world);
    return s;
  };
  MaterialFile file(lmp, "pair mca restart");
  file.parse(read_string(), "(restart)");
  mat = file.materials;
  const int nm = static_cast<int>(mat.size());
  ifc.assign(nm * nm, Interface());
  has_ifc.assign(nm * nm, 0);
  for (int a = 0; a < nm; a++)
    for (int b = 0; b < nm; b++)
      if (const Interface *f = file.find_interface(mat[a].name, mat[b].name)) {
        ifc[a * nm + b] = *f;
        has_ifc[a * nm + b] = 1;
      }
  for (int t = 1; t <= atom->ntypes; t++) type2mat[t] = file.find_material(read_string());
  set_type_parameters();
}

/* ----------------------------------------------------------------------
   FixNeighHistory hands a pair's record to the other atom's list: the record is canonical
   (a = lower tag) for both, so it is copied as it is (no negation)
------------------------------------------------------------------------- */

void PairMCA::transfer_history(double *source, double *target, int /*itype*/, int /*jtype*/)
{
  const int n = domain->dimension == 2 ? nhistory<2>() : nhistory<3>();
  for (int k = 0; k < n; k++) target[k] = source[k];
}

/* ---------------------------------------------------------------------- */

void *PairMCA::extract(const char *str, int &dim)
{
  dim = 1;
  if (strcmp(str, "shear") == 0) return (void *) shear;    // G per type (Pa)
  if (strcmp(str, "bulk") == 0) return (void *) bulk;      // K per type (Pa)
  if (strcmp(str, "lambda") == 0) return (void *) lam;     // K - 2G/3 per type (Pa)
  dim = 0;
  if (strcmp(str, "mass_scale") == 0) return (void *) &mass_scale;
  if (strcmp(str, "dt_stable") == 0) return (void *) &dt_stable_estimate;
  return nullptr;
}

/* ---------------------------------------------------------------------- */

double PairMCA::memory_usage()
{
  // per-automaton scratch: de, stress, tens (6 each), counts (4), dtheta, theta, invvol, Mfac,
  // smean, depsv, dwv, tseq, hot; per-pair scratch: the active pairs, their
  // contact-point velocities and (3D) twists, and (staged step) their automata and the list
  // of the partly linked ones
  const double atoms =
      static_cast<double>(nmax) * ((6 + 6 + 6 + 4 + 8) * sizeof(double) + sizeof(char));
  const double pairs = static_cast<double>(pair_h.capacity()) * sizeof(double *) +
      static_cast<double>(geometry2.capacity()) * sizeof(PairGeometry<2>) +
      static_cast<double>(geometry3.capacity()) * sizeof(PairGeometry<3>) +
      static_cast<double>(pair_arms.capacity()) * sizeof(PairArms) +
      static_cast<double>(twists.capacity()) * sizeof(double) +
      static_cast<double>(trial_vt2.capacity()) * sizeof(TrialVelocity<2>) +
      static_cast<double>(trial_vt3.capacity()) * sizeof(TrialVelocity<3>) +
      static_cast<double>(pair_atoms.capacity()) * sizeof(PairAtoms) +
      static_cast<double>(partial.capacity()) * sizeof(int);
  return Pair::memory_usage() + atoms + pairs;
}
