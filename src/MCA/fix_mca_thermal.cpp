/* ----------------------------------------------------------------------
   MCA package for LAMMPS: fix mca/thermal (doc/fix_mca_thermal.rst).
   fix ID group mca/thermal [T0 T] [boundary GROUP h T_inf] [fixed GROUP T]
                            [plastic|friction|fracture|viscous yes|no]
------------------------------------------------------------------------- */

#include "fix_mca_thermal.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "mca_store.h"
#include "mca_thermal.h"
#include "memory.h"
#include "modify.h"
#include "pair_mca.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <mpi.h>

using namespace LAMMPS_NS;
using namespace MCA_NS;
using namespace FixConst;

namespace {
// the vector's entries: heat of each source, cold work, lost, tool, then the temperatures
// and the heat content
enum { V_MAXT = 7, V_MEANT = 8, V_CONTENT = 9, V_MOLTEN = 10, NVECTOR = 11 };

double positive(const char *file, int line, const std::string &word, const std::string &what,
                bool zero_ok, LAMMPS *lmp)
{
  const double v = utils::numeric(file, line, word, false, lmp);
  if (!std::isfinite(v) || (zero_ok ? !(v >= 0.0) : !(v > 0.0)))
    lmp->error->all(file, line, "Fix mca/thermal: {} {} out of range (valid: {})", what, word,
                    zero_ok ? ">= 0" : "> 0");
  return v;
}
}    // namespace

/* ---------------------------------------------------------------------- */

FixMCAThermal::FixMCAThermal(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), pair(nullptr), T0(293.15), started(0), warned(0), soften(1), nmax(0),
    q(nullptr), surf(nullptr), csum(nullptr)
{
  for (int &c : on) c = 1;
  for (double &t : tally) t = 0.0;
  const char *channel[4] = {"plastic", "friction", "fracture", "viscous"};
  int iarg = 3;
  auto need = [&](int n, const std::string &key) {
    if (iarg + n >= narg)
      error->all(FLERR, "Fix mca/thermal: keyword {} needs {} value{}", key, n, n > 1 ? "s" : "");
  };
  auto group_of = [&](const std::string &key, const std::string &name) {
    const int g = group->find(name);
    if (g < 0) error->all(FLERR, "Fix mca/thermal: {} group {} does not exist", key, name);
    return g;
  };
  while (iarg < narg) {
    const std::string key = arg[iarg];
    int c = -1;
    for (int k = 0; k < 4; k++)
      if (key == channel[k]) c = k;
    if (key == "T0") {
      need(1, key);
      T0 = positive(FLERR, arg[iarg + 1], "T0 (K)", false, lmp);
      iarg += 2;
    } else if (key == "boundary") {
      need(3, key);
      Boundary b;
      b.group = group_of(key, arg[iarg + 1]);
      b.groupbit = group->bitmask[b.group];
      b.h = positive(FLERR, arg[iarg + 2], "boundary h (W/m^2/K)", true, lmp);
      b.T_inf = positive(FLERR, arg[iarg + 3], "boundary T_inf (K)", false, lmp);
      boundaries.push_back(b);
      iarg += 4;
    } else if (key == "fixed") {
      need(2, key);
      Held h;
      h.group = group_of(key, arg[iarg + 1]);
      h.groupbit = group->bitmask[h.group];
      h.T = positive(FLERR, arg[iarg + 2], "fixed T (K)", false, lmp);
      held.push_back(h);
      iarg += 3;
    } else if (key == "softening") {
      need(1, key);
      const std::string val = arg[iarg + 1];
      if (val != "yes" && val != "no")
        error->all(FLERR, "Fix mca/thermal: softening {} unknown (valid: yes no)", val);
      soften = (val == "yes") ? 1 : 0;
      iarg += 2;
    } else if (c >= 0) {
      need(1, key);
      const std::string val = arg[iarg + 1];
      if (val != "yes" && val != "no")
        error->all(FLERR, "Fix mca/thermal: {} {} unknown (valid: yes no)", key, val);
      on[c] = (val == "yes") ? 1 : 0;
      iarg += 2;
    } else {
      error->all(FLERR,
                 "Fix mca/thermal: unknown keyword {} (valid: T0 boundary fixed plastic friction "
                 "fracture viscous softening)",
                 key);
    }
  }
  vector_flag = 1;
  size_vector = NVECTOR;
  global_freq = 1;
  extvector = -1;
  extlist = new int[NVECTOR];
  for (int k = 0; k < NVECTOR; k++) extlist[k] = (k == V_MAXT || k == V_MEANT) ? 0 : 1;
  // (the stability and melting checks' reductions: every 1000 steps and at the end of a run)
  restart_global = 1;
  nevery = 1;
}

FixMCAThermal::~FixMCAThermal()
{
  delete[] extlist;
  memory->destroy(q);
  memory->destroy(surf);
  memory->destroy(csum);
}

int FixMCAThermal::setmask()
{
  return END_OF_STEP;    // (pair mca forwards the temperatures to the ghosts each step)
}

/* ---------------------------------------------------------------------- */

void FixMCAThermal::init()
{
  pair = dynamic_cast<PairMCA *>(force->pair_match("^mca", 0));
  if (!pair) error->all(FLERR, "Fix mca/thermal requires pair_style mca");
  if (modify->get_fix_by_style("^mca/thermal").size() > 1)
    error->all(FLERR, "Fix mca/thermal: only one such fix may be defined");
  if (!atom->temperature_flag)
    error->all(FLERR,
               "Fix mca/thermal requires the per-atom temperature property: "
               "fix ID all property/atom temperature heatflow ghost yes");
  if (!modify->get_fix_by_style("^heat/flow").empty())
    error->all(FLERR, "Fix mca/thermal and fix heat/flow would both integrate the temperature");

  // every automaton of the group must take heat, except the rigid tool (adiabatic without
  // thermal keys)
  const int ntypes = atom->ntypes;
  std::vector<int> present(ntypes + 1, 0), all(ntypes + 1, 0);
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) present[atom->type[i]] = 1;
  MPI_Allreduce(present.data(), all.data(), ntypes + 1, MPI_INT, MPI_MAX, world);
  for (int t = 1; t <= ntypes; t++) {
    const Material &m = pair->type_material(t);
    if (all[t] && !m.rigid && !m.thermal())
      error->all(FLERR,
                 "Fix mca/thermal: material {} (atom type {}) in group {} has no {} (give "
                 "conductivity and heat_capacity in the material file)",
                 m.name, t, group->names[igroup],
                 m.conductivity > 0.0 ? "heat_capacity" : "conductivity");
  }
  pair->thermal_model().set_types(pair->type_materials(), pair->type_interfaces(), soften);
  rigid.assign(ntypes + 1, 0);
  for (int t = 1; t <= ntypes; t++) rigid[t] = pair->type_material(t).rigid ? 1 : 0;
  pair->enable_thermal(groupbit, !boundaries.empty());
}

/* ----------------------------------------------------------------------
   the first run: T0 where no temperature is set (0 K), the held temperatures; then the
   conductances against the explicit step's limit
------------------------------------------------------------------------- */

void FixMCAThermal::setup(int /*vflag*/)
{
  double *T = atom->temperature;
  const int *mask = atom->mask;
  if (!started)
    for (int i = 0; i < atom->nlocal; i++)
      if ((mask[i] & groupbit) && T[i] == 0.0) T[i] = T0;
  started = 1;
  for (int i = 0; i < atom->nlocal; i++) {
    double Th;
    if ((mask[i] & groupbit) && is_held(i, Th)) T[i] = Th;
  }
  pair->set_conductance_table();    // (the pair's setup has found the packing)
  check_stability();
}

bool FixMCAThermal::is_held(int i, double &T) const
{
  for (const Held &h : held)
    if (atom->mask[i] & h.groupbit) {
      T = h.T;
      return true;
    }
  return false;
}

/* ----------------------------------------------------------------------
   the explicit step is stable while dt sum C <= the automaton's heat capacity: the pairs'
   conductance sums now (at the start of each run and every 1000 steps)
------------------------------------------------------------------------- */

void FixMCAThermal::check_stability()
{
  grow();
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) q[i] = csum[i] = 0.0;
  if (!boundaries.empty())
    for (int i = 0; i < 3 * nall; i++) surf[i] = 0.0;
  double *T = atom->temperature;
  pair->forward_temperature(T);
  pair->heat_flow(T, q, boundaries.empty() ? nullptr : surf, csum);
  const ThermalModel &model = pair->thermal_model();
  const double dt = update->dt;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit) || !model.is_thermal(atom->type[i])) continue;
    const double cap = model.capacity(atom->type[i], pair->cell_volume(i));
    if (dt * csum[i] > cap)
      error->one(FLERR,
                 "Fix mca/thermal: time step {} s exceeds the conduction limit {} s of automaton "
                 "{} (its heat capacity over the sum of its pairs' conductances): reduce the "
                 "time step, the conductivity or the contact_conductance",
                 dt, cap / csum[i], atom->tag[i]);
  }
}

/* ----------------------------------------------------------------------
   one explicit step of the temperatures: the pairs' heat flow, the step's dissipation
   (ThermalModel::heat), convection on the boundaries; held automata keep their temperature
   and pass what they receive out of the system
------------------------------------------------------------------------- */

void FixMCAThermal::end_of_step()
{
  const ThermalModel &model = pair->thermal_model();
  double **w = pair->step_dissipation();
  const double *surf = pair->step_covered_faces();
  double *T = atom->temperature;
  double *heatflow = atom->heatflow_flag ? atom->heatflow : nullptr;
  const int *mask = atom->mask, *type = atom->type;
  const double dt = update->dt;
  const bool convect = !boundaries.empty(), hold = !held.empty();
  // this step's tallies in registers, added to the totals once
  double add[NTALLY] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = type[i];
    if (!(mask[i] & groupbit) || !model.is_thermal(t)) continue;
    double cold = 0.0;
    const double src = model.heat(t, w[i], on, cold);
    for (int c = 0; c < 4; c++)
      if (on[c]) add[H_PLAS + c] += (c == W_PLAS) ? w[i][c] - cold : w[i][c];
    add[H_COLD] += cold;
    double conv = 0.0;
    if (convect) {
      const double *s = &surf[3 * i];
      const double area = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
      for (const Boundary &b : boundaries)
        if (mask[i] & b.groupbit) conv += b.h * area * (b.T_inf - T[i]);
      add[H_LOST] -= conv * dt;
    }
    const double dE = (pair->step_heat_flow(i) + conv) * dt + src;
    double Th;
    if (hold && is_held(i, Th)) {
      add[H_LOST] += dE;
      T[i] = Th;
    } else {
      T[i] += dE / model.capacity(t, pair->cell_volume(i));
      if (rigid[t]) add[H_TOOL] += dE;
    }
    if (heatflow) heatflow[i] = dE / dt;
  }
  for (int k = 0; k < NTALLY; k++) tally[k] += add[k];
  if (update->ntimestep % 1000 == 0) {
    check_stability();
    check_melting();
  }
}

void FixMCAThermal::post_run()
{
  check_melting();
}

// automata of softening materials at or above their melting temperature
bigint FixMCAThermal::molten() const
{
  const ThermalModel &model = pair->thermal_model();
  const double *T = atom->temperature;
  bigint n = 0, all = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    const double Tm = model.melting(atom->type[i]);
    if ((atom->mask[i] & groupbit) && Tm > 0.0 && T[i] >= Tm) n++;
  }
  MPI_Allreduce(&n, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  return all;
}

// the model is solid-state (no latent heat, no melt flow): say so once when automata melt
void FixMCAThermal::check_melting()
{
  if (warned) return;
  const bigint n = molten();
  if (n > 0 && comm->me == 0)
    error->warning(FLERR,
                   "Fix mca/thermal: {} automata are at or above T_melt of their material at step "
                   "{}: they carry no shear stress (Johnson-Cook), and the model has no latent "
                   "heat and no melt flow",
                   n, update->ntimestep);
  if (n > 0) warned = 1;
}

/* ----------------------------------------------------------------------
   1-4 heat of plastic work (beta W_pl), friction, fracture, viscous traction; 5 cold work
   (1 - beta) W_pl; 6 heat lost (convection, held automata); 7 heat taken by the tool; 8, 9
   max and mean temperature of the group's thermal automata; 10 their heat content
   sum C (T - T0) (J); 11 automata at or above their T_melt
------------------------------------------------------------------------- */

double FixMCAThermal::compute_vector(int n)
{
  if (n == V_MOLTEN) return static_cast<double>(molten());
  if (n < NTALLY) {
    double all = 0.0;
    MPI_Allreduce(&tally[n], &all, 1, MPI_DOUBLE, MPI_SUM, world);
    return all;
  }
  const double *T = atom->temperature;
  double tmax = 0.0, sum[2] = {0.0, 0.0}, content = 0.0;
  if (pair && T) {
    const ThermalModel &model = pair->thermal_model();
    for (int i = 0; i < atom->nlocal; i++) {
      if (!(atom->mask[i] & groupbit) || !model.is_thermal(atom->type[i])) continue;
      tmax = MAX(tmax, T[i]);
      sum[0] += T[i];
      sum[1] += 1.0;
      content += model.capacity(atom->type[i], pair->cell_volume(i)) * (T[i] - T0);
    }
  }
  if (n == V_MAXT) {
    double all = 0.0;
    MPI_Allreduce(&tmax, &all, 1, MPI_DOUBLE, MPI_MAX, world);
    return all;
  }
  if (n == V_MEANT) {
    double all[2] = {0.0, 0.0};
    MPI_Allreduce(sum, all, 2, MPI_DOUBLE, MPI_SUM, world);
    return all[1] > 0.0 ? all[0] / all[1] : 0.0;
  }
  double all = 0.0;
  MPI_Allreduce(&content, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

/* ---------------------------------------------------------------------- */

void FixMCAThermal::write_restart(FILE *fp)
{
  double total[NTALLY];
  MPI_Allreduce(tally, total, NTALLY, MPI_DOUBLE, MPI_SUM, world);
  if (comm->me == 0) {
    double list[NTALLY + 1];
    for (int k = 0; k < NTALLY; k++) list[k] = total[k];
    list[NTALLY] = started;
    const int size = (NTALLY + 1) * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), NTALLY + 1, fp);
  }
}

void FixMCAThermal::restart(char *buf)
{
  auto *list = reinterpret_cast<double *>(buf);
  for (int k = 0; k < NTALLY; k++) tally[k] = (comm->me == 0) ? list[k] : 0.0;
  started = static_cast<int>(list[NTALLY]);
}

/* ---------------------------------------------------------------------- */

void FixMCAThermal::grow()
{
  if (atom->nmax <= nmax) return;
  nmax = atom->nmax;
  memory->destroy(q);
  memory->destroy(surf);
  memory->destroy(csum);
  memory->create(q, nmax, "mca/thermal:q");
  memory->create(surf, 3 * nmax, "mca/thermal:surf");
  memory->create(csum, nmax, "mca/thermal:csum");
}

double FixMCAThermal::memory_usage()
{
  return 5.0 * nmax * sizeof(double);
}
