/* ----------------------------------------------------------------------
   MCA package for LAMMPS: pair_style mca (doc/pair_mca.rst): settings, materials,
   init, the step's driver, restart and the access the MCA fixes and computes use.
   The passes are in pair_mca_kinematic.cpp, pair_mca_force.cpp, pair_mca_staged.cpp,
   pair_mca_output.cpp and pair_mca_comm.cpp.
------------------------------------------------------------------------- */

#include "pair_mca.h"

#include "atom.h"
#include "citeme.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_dummy.h"
#include "fix_neigh_history.h"
#include "fix_store_atom.h"
#include "force.h"
#include "input.h"
#include "mca_history.h"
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
constexpr double SAFE_DT_FRACTION = 0.25;    // warn above this fraction of d/c_p
constexpr double BIG_SIZE = 1.0e300;
// the seed paper of the package (no bibliographic record beyond its title is known to us)
const char *const cite_mca =
    "pair mca command (MCA package): the movable cellular automaton method\n\n"
    "@Misc{MCA-FSW,\n"
    " title = {Theoretical investigation of the dynamics of friction stir welding process\n"
    "          by movable cellular automaton method},\n"
    " note =  {The seed paper of the MCA package for LAMMPS}\n"
    "}\n\n";
const char *const HISTORY_ID = "NEIGH_HISTORY_MCA";
const char *const STORE_ID = "MCA_ATOM";
const char *const TALLY_ID = "MCA_DISSIPATION";
constexpr int RESTART_FORMAT = 5;    // write_restart
}    // namespace

/* ---------------------------------------------------------------------- */

PairMCA::PairMCA(LAMMPS *lmp) : Pair(lmp)
{
  if (lmp->citeme) lmp->citeme->add(cite_mca);
  single_enable = 0;
  restartinfo = 1;
  one_coeff = 1;
  manybody_flag = 1;
  no_virial_fdotr_compute = 1;
  beyond_contact = 1;    // keep the history of stretched links across rebuilds
  // the records are canonical (a = lower tag) whichever atom's list holds them: FixNeighHistory
  // hands a record to the other atom through transfer_history, a verbatim copy
  nondefault_history_transfer = 1;
  // the widest stages (forward and reverse check against these): with fix mca/bond, M, mean
  // stress, ligament mean stress, tensor, its sigma_eq, d eps_eq, dw forward; tensor,
  // ligament areas and strain increments reverse
  comm_forward = 12;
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
  maxrad = nullptr;

  nmax = 0;
  de = stress = counts = nullptr;
  dtheta = emean = lmean = mfin = ffrac = invvol = Mfac = smean = nullptr;
  wdis = nullptr;
  hq = hsurf = nullptr;
  lig = nullptr;
  mshift = nullptr;
  tens = nullptr;
  depsv = dwv = tseq = nullptr;
  hot = nullptr;
  nhot = 0;

  fix_history = nullptr;
  fix_store = fix_tally = nullptr;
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
  if (modify->get_fix_by_id(TALLY_ID)) modify->delete_fix(TALLY_ID);

  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    delete[] type2mat;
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
  memory->destroy(emean);
  memory->destroy(lig);
  memory->destroy(lmean);
  memory->destroy(mshift);
  memory->destroy(mfin);
  memory->destroy(ffrac);
  memory->destroy(wdis);
  memory->destroy(hq);
  memory->destroy(hsurf);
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
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) setflag[i][j] = 0;
  type2mat = new int[n];
  maxrad = new double[n];
  for (int i = 0; i < n; i++) {
    type2mat[i] = -1;
    maxrad[i] = 0.0;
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
    } else if (key == "core") {
      core_factor = utils::numeric(FLERR, val, false, lmp);
      if (!(core_factor >= 0.0 && core_factor < 1.0))
        error->all(FLERR, "Pair style mca: core {} out of range (valid: 0 <= s < 1; 0: off)", val);
    } else {
      error->all(FLERR,
                 "Pair style mca: unknown keyword {} (valid: packing mass_scale link_tol cutoff "
                 "core)",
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
  std::vector<std::string> names;
  for (int t = 1; t <= ntypes; t++) {
    if (file.find_material(arg[2 + t]) < 0)
      error->all(FLERR, "Pair coeff mca: type {} names material {} which is not in {}", t,
                 arg[2 + t], matfile);
    names.emplace_back(arg[2 + t]);
  }
  set_materials(file, names);
}

/* ----------------------------------------------------------------------
   the materials of a file (pair_coeff, restart) and one material name per type: the
   type -> material map and the models' per-type tables
------------------------------------------------------------------------- */

void PairMCA::set_materials(const MaterialFile &file, const std::vector<std::string> &names)
{
  mat = file.materials;
  interfaces = file.interfaces;
  const int nm = static_cast<int>(mat.size());
  ifc_of.assign(nm * nm, -1);
  for (int a = 0; a < nm; a++)
    for (int b = 0; b < nm; b++)
      if (const Interface *f = file.find_interface(mat[a].name, mat[b].name))
        ifc_of[a * nm + b] = static_cast<int>(f - file.interfaces.data());
  for (int t = 1; t <= atom->ntypes; t++) type2mat[t] = file.find_material(names[t - 1]);
  set_type_parameters();
}

std::vector<const Material *> PairMCA::type_materials() const
{
  std::vector<const Material *> m(atom->ntypes + 1, nullptr);
  for (int t = 1; t <= atom->ntypes; t++) m[t] = &mat[type2mat[t]];
  return m;
}

std::vector<const Interface *> PairMCA::type_interfaces() const
{
  const int n = atom->ntypes + 1;
  std::vector<const Interface *> f(static_cast<size_t>(n) * n, nullptr);
  for (int i = 1; i < n; i++)
    for (int j = 1; j < n; j++) f[i * n + j] = type_interface(i, j);
  return f;
}

void PairMCA::set_type_parameters()
{
  const int ntypes = atom->ntypes;
  elastic.set_types(type_materials());
  elastic.set_core(core_factor);
  contact.set_types(ntypes, type_interfaces());
  const int n1 = ntypes + 1;
  heat_share.assign(static_cast<size_t>(n1) * n1, 0.5);
  for (int i = 1; i <= ntypes; i++)
    for (int j = 1; j <= ntypes; j++) {
      const bool ti = type_material(i).thermal(), tj = type_material(j).thermal();
      if (ti != tj) heat_share[i * n1 + j] = ti ? 1.0 : 0.0;
    }
  for (int i = 1; i <= ntypes; i++)
    for (int j = 1; j <= ntypes; j++) setflag[i][j] = 1;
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
    fix_history = FixMCAHistory::replace(modify, std::string(HISTORY_ID) + "_DUMMY", HISTORY_ID,
                                         domain->dimension == 2 ? nhistory<2>() : nhistory<3>());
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
    fix_tally = dynamic_cast<FixStoreAtom *>(
        modify->add_fix(fmt::format("{} all STORE/ATOM {} 0 0 1", TALLY_ID, (int) NDISSIPATION)));
  }
  neighbor->add_request(this, NeighConst::REQ_HISTORY);
  strain_wanted = 0;    // set again by the computes and fixes that use eps_eq (their init)

  // plasticity and bonds are on while their fixes enable them (the fixes' init runs after
  // this)
  plastic = nullptr;
  bond = nullptr;
  thermal = nullptr;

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
   the pair law's coefficients: when every type has one radius (the usual packing), the
   pair law of each type pair is a table lookup instead of a division per pair and step
   (same arithmetic, same results). fix adapt may change radii during a run: then no table.
------------------------------------------------------------------------- */

void PairMCA::set_law_table(const std::vector<double> &dmin_all)
{
  const int ntypes = atom->ntypes;
  bool uniform_radius = modify->get_fix_by_style("^adapt").empty();
  for (int t = 1; t <= ntypes; t++)
    if (dmin_all[t] < BIG_SIZE && dmin_all[t] != 2.0 * maxrad[t]) uniform_radius = false;
  elastic.set_law_table(uniform_radius, maxrad);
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

double **PairMCA::dissipation() const
{
  return fix_tally ? fix_tally->astore : nullptr;
}

/* ----------------------------------------------------------------------
   mass of each automaton = mass_scale * density * Omega_i (doc/pair_mca.rst)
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
      if (!contact.links_initially(type[i], type[j])) continue;
      const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
      const double r0 = radius[i] + radius[j];
      if (dx * dx + dy * dy + dz * dz <= r0 * r0 * tol2) {
        counts[i][0] += 1.0;
        counts[j][0] += 1.0;
      }
    }
  }
  if (force->newton_pair) reverse(CommStage().add(flat(counts), 4));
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
  memory->create(emean, nmax, "pair:mca:emean");
  memory->create(lig, nmax, "pair:mca:lig");
  memory->create(lmean, nmax, "pair:mca:lmean");
  memory->create(mshift, nmax, NMEANSHIFT, "pair:mca:mshift");
  memory->create(mfin, nmax, "pair:mca:mfin");
  memory->create(ffrac, nmax, "pair:mca:ffrac");
  memory->create(wdis, nmax, NDISSIPATION, "pair:mca:wdis");
  memory->create(hq, 2 * nmax, "pair:mca:hq");
  memory->create(hsurf, 3 * nmax, "pair:mca:hsurf");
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
  in_compute = true;
  grow_scratch();
  // (owned automata only: every use of 1/Omega is once per owned automaton)
  if (packing != Packing::AUTO)
    for (int i = 0; i < atom->nlocal; i++) invvol[i] = 1.0 / cell_volume(i);
  // history changes only in real steps, never in setup (every run and run 0)
  const bool update_state = (update->setupflag == 0);

  if (!links_made) {
    detect_packing();
    for (int i = 0; i < atom->nlocal; i++) invvol[i] = 1.0 / cell_volume(i);
    if (plastic && packing == Packing::SC && comm->me == 0)
      error->warning(FLERR,
                     "Pair style mca: plasticity on the simple cubic packing: automata on a free "
                     "face miss the face along its normal and carry up to 10% more axial stress, "
                     "and a slender block yields up to 3% below the J2 curve (fcc: within 0.5%; "
                     "doc/Howto_mca.rst, \"Energy\")");
  }
  const bool first_links = !links_made;
  if (first_links) natoms_linked = atom->natoms;
  // staged step when plasticity corrects the trial state or the bond
  // kinetics need the automata's tensors of this step; else fused
  const bool staged = update_state && (plastic || bond);
  if (staged && bond) bond->begin_step();
  if (domain->dimension == 2)
    step<2>(update_state, staged);
  else
    step<3>(update_state, staged);
  finish_atoms(update_state, first_links, staged);
  if (staged && bond) bond->end_step();
  if (eflag_either) {
    if (domain->dimension == 2)
      energy_pass<2>();
    else
      energy_pass<3>();
  }
  in_compute = false;
}

/* ----------------------------------------------------------------------
   the passes of one step in dimension D (doc/Howto_mca.rst, "One step")
------------------------------------------------------------------------- */

template <int D> void PairMCA::step(bool update_state, bool staged)
{
  kinematic_pass<D>(update_state);
  links_made = 1;
  if (staged) {
    increment_pass<D>();
    atom_stage();
    correction_pass<D>();
    if (bond) fracture_pass<D>();
    mean_shift_pass();
  } else {
    force_pass<D>(update_state);
  }
}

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
             "torque = ({}, {}, {}) N m, d theta = {} (unstable time step, or a velocity or force "
             "set to nan/inf?)",
             atom->tag[i], update->ntimestep, xi[0], xi[1], xi[2], v[i][0], v[i][1], v[i][2],
             omega[i][0], omega[i][1], omega[i][2], fi[0], fi[1], fi[2], ti[0], ti[1], ti[2],
             dtheta[i]);
}

/* ----------------------------------------------------------------------
   restart: the format, settings, the materials (as material-file text, exact to 17
   digits), the type map. Per-pair history and per-automaton state are in the fixes.
   Format 5 (written as -5, where format 1 began with the packing, >= 0): history records of
   6 (2D) / 10 (3D) values; the automata's state in two stores, the state (16 values) and
   the dissipation tallies (4); the settings with the core. Format 4 had no core (read as
   core 0, as it ran). Format 3 kept the tallies in the state store, format 2 had no
   tallies and an accumulated volumetric strain, format 1 an orientation mark.
------------------------------------------------------------------------- */

void PairMCA::write_restart(FILE *fp)
{
  int ip[4] = {-RESTART_FORMAT, static_cast<int>(packing), links_made, atom->ntypes};
  double dp[5] = {mass_scale, link_tol, cutoff_factor, static_cast<double>(natoms_linked),
                  core_factor};
  fwrite(ip, sizeof(int), 4, fp);
  fwrite(dp, sizeof(double), 5, fp);
  const std::string text = material_text(mat, interfaces);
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
  if (format != -RESTART_FORMAT && format != -4)
    error->all(
        FLERR,
        "Pair style mca: the restart file has pair mca restart format {} (this version "
        "reads formats 4 and {} only: the dissipation tallies have a store of their own); start "
        "from the data file, or continue with the version that wrote the restart",
        format >= 0 ? 1 : -format, RESTART_FORMAT);
  const int ndp = (format == -4) ? 4 : 5;
  int ip[3] = {0, 0, 0};
  double dp[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
  if (me == 0) {
    utils::sfread(FLERR, ip, sizeof(int), 3, fp, nullptr, error);
    utils::sfread(FLERR, dp, sizeof(double), ndp, fp, nullptr, error);
  }
  MPI_Bcast(ip, 3, MPI_INT, 0, world);
  MPI_Bcast(dp, 5, MPI_DOUBLE, 0, world);
  if (ip[2] != atom->ntypes) error->all(FLERR, "Pair style mca: restart has {} types", ip[2]);
  packing = static_cast<Packing>(ip[0]);
  if (packing != Packing::AUTO) set_cell(packing);
  links_made = ip[1];
  mass_scale = dp[0];
  link_tol = dp[1];
  cutoff_factor = dp[2];
  natoms_linked = static_cast<bigint>(dp[3]);
  core_factor = dp[4];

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
  std::vector<std::string> names;
  for (int t = 1; t <= atom->ntypes; t++) names.push_back(read_string());
  set_materials(file, names);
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
  // G, K and K - 2G/3 per type (Pa)
  if (strcmp(str, "shear") == 0) return (void *) elastic.shear.data();
  if (strcmp(str, "bulk") == 0) return (void *) elastic.bulk.data();
  if (strcmp(str, "lambda") == 0) return (void *) elastic.lam.data();
  dim = 0;
  if (strcmp(str, "mass_scale") == 0) return (void *) &mass_scale;
  if (strcmp(str, "dt_stable") == 0) return (void *) &dt_stable_estimate;
  return nullptr;
}

/* ---------------------------------------------------------------------- */

double PairMCA::memory_usage()
{
  // per-automaton scratch: de, stress, tens (6 each), counts (4), wdis (4), hq and hsurf (5),
  // mshift (4), lig, dtheta, emean, lmean, mfin, ffrac, invvol, Mfac, smean, depsv, dwv, tseq,
  // hot; per-pair scratch: the active pairs, their contact-point velocities and (3D) twists,
  // and (staged step) their automata and the list of the partly linked ones
  const double atoms = static_cast<double>(nmax) *
      ((6 + 6 + 6 + 4 + 4 + 5 + 4 + 12) * sizeof(double) + sizeof(char));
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
