/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS: pair_style mca, the many-body hypoelastic
   interaction of movable cellular automata (doc/pair_mca.rst,
   doc/Howto_mca.rst). The pair is the plumbing of one step (pair streams,
   passes, communication, tallies); the physics lives in the models it owns:
   ElasticLaw (5)-(6), ContactLaw, PlasticModel (8), BondModel (9)-(12),
   ThermalModel (13)-(14). fix mca/plasticity, fix mca/bond and fix mca/thermal
   configure and enable the last three.

   The passes of one step (compute()):
     kinematic_pass()   records (initial links, new contacts, separation), the
                        active pairs; motion_pass(): each pair's motion over the
                        step and d theta of each automaton      pair_mca_kinematic.cpp
     force_pass()       fused step: increments (5)-(6), forces, torques
                                                               pair_mca_force.cpp
     increment_pass(), atom_stage(), correction_pass(), fracture_pass(),
     mean_shift_pass()  staged step (plasticity or bonds): trial increments and
                        tensors (7), radial return (8), pair corrections and link
                        kinetics (9)-(12), the tally of the mean stresses they
                        moved                                   pair_mca_staged.cpp
     finish_atoms()     dissipation, eps_eq, store              pair_mca_force.cpp
     energy_pass()      stored energy (energy steps)            pair_mca_output.cpp
   heat_pass()        the pairs' heat flow (fix mca/thermal)   pair_mca_thermal.cpp
   What only output reads is made on demand (current_store)     pair_mca_output.cpp
   Communication, one descriptor per stage                      pair_mca_comm.cpp
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(mca,PairMCA);
// clang-format on
#else

#ifndef LMP_PAIR_MCA_H
#define LMP_PAIR_MCA_H

#include "mca_bond_model.h"
#include "mca_cell.h"
#include "mca_contact.h"
#include "mca_elastic.h"
#include "mca_kernel.h"
#include "mca_material.h"
#include "mca_plastic.h"
#include "mca_store.h"
#include "mca_thermal.h"
#include "pair.h"

#include <cmath>

#include <string>
#include <vector>

namespace LAMMPS_NS {

class PairMCA : public Pair {
 public:
  PairMCA(class LAMMPS *);
  ~PairMCA() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void transfer_history(double *, double *, int, int) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  void *extract(const char *, int &) override;
  double memory_usage() override;

  // access for the MCA fixes and computes
  double **store() const;
  // the dissipation tallies (J/m^3, columns MCA_NS::Dissipation)
  double **dissipation() const;
  double cell_volume(int i) const;
  // covering radius of automaton i's cell (m): every point of a perfect packing lies
  // within it of some automaton's centre (compute mca/porosity)
  double cell_cover(int i) const;
  int material_of_type(int t) const { return type2mat[t]; }
  const MCA_NS::Material &type_material(int t) const { return mat[type2mat[t]]; }
  // interface block of the materials of two types (null if the file has none)
  const MCA_NS::Interface *type_interface(int i, int j) const
  {
    const int k = type2mat[i] * static_cast<int>(mat.size()) + type2mat[j];
    return ifc_of[k] >= 0 ? &interfaces[ifc_of[k]] : nullptr;
  }
  // per type (index 1..ntypes) the material; per type pair (ta * (ntypes + 1) + tb) the
  // interface or null
  std::vector<const MCA_NS::Material *> type_materials() const;
  std::vector<const MCA_NS::Interface *> type_interfaces() const;

  // The models of plasticity and bonds, configured and enabled by their fixes in the fixes'
  // init() (init_style, which runs first, disables them: a deleted fix leaves no model on)
  MCA_NS::PlasticModel &plastic_model() { return plastic_law; }
  MCA_NS::BondModel &bond_model() { return bond_law; }
  void enable_plasticity(int groupbit)
  {
    plastic = &plastic_law;
    plastic_groupbit = groupbit;
  }
  void enable_bonds() { bond = &bond_law; }
  // heat (fix mca/thermal): the model (softening of the flow stress, conductances) and the
  // automata that take part (the fix's group)
  MCA_NS::ThermalModel &thermal_model() { return thermal_law; }
  // the conductance table of the packing (once the packing is known: the fix's setup)
  void set_conductance_table() { thermal_law.set_table(elastic.uniform(), maxrad, cell.face); }
  // surface: the fix wants each automaton's covered face vector too (convection)
  void enable_thermal(int groupbit, bool surface)
  {
    thermal = &thermal_law;
    thermal_groupbit = groupbit;
    heat_surface = surface ? 1 : 0;
  }
  // this step's dissipation of each owned automaton, J per channel (MCA_NS::Dissipation),
  // valid after the pair's compute
  double **step_dissipation() const { return wdis; }
  // With fix mca/thermal, after a real step's compute, per owned automaton: the heat flow
  // (W) from its pairs (eq. 13, the temperatures as the step began, the pairs' state of the
  // step's trial pass), and (enable_thermal with surface) its covered face vector (3 each,
  // heat_pass)
  double step_heat_flow(int i) const { return hq[2 * i + 1]; }
  const double *step_covered_faces() const { return hsurf; }
  // eq. (13) with temperatures T (owned and ghost), the pairs' current state: the heat flow
  // (W) into each automaton, added into q (with newton on the ghosts' shares are
  // reverse-communicated); with surf (3 per automaton) also its covered face vector
  // sum S0 w n over the pairs (w = the fraction of the face that touches: linked, or a closed
  // contact), whose length is the automaton's free surface in a complete packing; with csum
  // the sum of its pairs' conductances (W/K, the explicit step's stability). Collective.
  void heat_flow(double *T, double *q, double *surf, double *csum);
  // T to the ghosts (collective)
  void forward_temperature(double *T) { forward(CommStage().add(T, 1)); }
  const MCA_NS::PlasticModel *plasticity() const { return plastic; }
  const MCA_NS::BondModel *bonds() const { return bond; }
  // the strain-increment tensor (eps_eq) is accumulated only while something uses it
  void request_strain() { strain_wanted = 1; }
  // The store's pair counts and areas (S_NLINK, S_NCONTACT, S_AREA, S_PAIRAREA), and without
  // plasticity and bonds the average stress tensor (S_SIGMA; 2D: not the state sigma_zz), are
  // made on demand from the last step's pairs, not in the force passes: the store, with them
  // current. Collective (reverse communication): call on every rank.
  double **current_store();

 protected:
  // settings
  MCA_NS::Packing packing;    // resolved packing (AUTO until detected)
  double mass_scale, link_tol, cutoff_factor;
  double core_factor = 0.0;    // s_core of ElasticLaw::core_stress (0: off)
  int links_made;              // 1 once the initial links of the first run exist
  int strain_wanted;           // 1 while eps_eq is accumulated (compute mca/atom eps_eq)
  bigint natoms_linked;        // automata at the first run (none may be added later)

  // materials: the file's blocks, the type -> material map
  std::vector<MCA_NS::Material> mat;
  std::vector<MCA_NS::Interface> interfaces;
  std::vector<int> ifc_of;    // per material pair (mat_i * nmat + mat_j): interface, or -1
  std::string matfile;
  int *type2mat;
  double *maxrad;    // per type, largest radius
  MCA_NS::Cell cell;
  double dt_stable_estimate, dt_reported;

  // the models: the pair law and contact always, plasticity and bonds when their fixes
  // enable them (plastic, bond: null while off)
  MCA_NS::ElasticLaw elastic;
  MCA_NS::ContactLaw contact;
  MCA_NS::PlasticModel plastic_law;
  MCA_NS::BondModel bond_law;
  MCA_NS::PlasticModel *plastic = nullptr;
  MCA_NS::BondModel *bond = nullptr;
  MCA_NS::ThermalModel thermal_law;
  MCA_NS::ThermalModel *thermal = nullptr;
  int plastic_groupbit = 0;    // the automata that may yield
  int thermal_groupbit = 0;    // the automata that take heat
  int heat_surface = 0;        // the covered face vectors are wanted (convection)
  // per type pair (ta * (ntypes + 1) + tb) the share of a pair's dissipation that its
  // automaton of type ta takes: 1/2, or all of it where only its material takes heat
  std::vector<double> heat_share;

  class FixNeighHistory *fix_history;
  class FixDummy *fix_dummy;
  class FixStoreAtom *fix_store, *fix_tally;

  // per-atom scratch (owned + ghost), grown with atom->nmax
  int nmax;
  double **de;              // strain-increment tensor (6 components) of this step, as face moments
  double **stress;          // average stress tensor (7) as face moments summed over the pairs
                            // (add_face_moments; the tensor: tensor_from_moments)
  double **counts;          // linked pairs, contact pairs, linked area, all pairs area
  double *dtheta;           // volumetric strain increment (forward-communicated)
  double *emean;            // ligament mean stress of the final tensor (energy steps: the
                            // stored energy; forward-communicated)
  double *lig;              // face area of the pairs that does not carry their normal traction
                            // (the contact part of a stretched pair; ligament_fraction)
  double *lmean;            // ligament mean stress of the trial tensor (staged step)
  double **mshift;          // the corrections' changes of each automaton's tensor (7) trace
                            // (face moments; the plane-strain sigma_zz as the trace that
                            // moves the mean as much) and lost face area, per channel
                            // (MeanShift; staged step)
  double *mfin;             // ligament mean stress of the final tensor (staged step)
  double *ffrac;            // the share of fracture in the change lmean -> mfin (-1: none)
  double **wdis;            // this step's dissipation of the pairs, per channel (Dissipation), J
  double *hq, *hsurf;       // fix mca/thermal: rows of {T, this step's heat flow of the pairs
                            // (W)} (one cache line for both), covered face vector (3 each)
  double *invvol;           // 1 / Omega of each owned automaton
  double *Mfac;             // plastic correction factor sigma_pl / sigma_eq (1 = elastic)
  double *smean;            // trial mean stress of each automaton (plastic correction)
  double **tens;            // returned trial tensor (fix mca/bond: the pair tensor, eq. 9)
  double *depsv;            // equivalent strain increment of this step (fix mca/bond)
  double *dwv;              // plastic work increment of this step (fix mca/bond)
  double *tseq;             // von Mises stress of tens (fix mca/bond)
  unsigned char *hot;       // 1 if the automaton's pairs may change in the correction pass
                            // (mark_hot)
  int nhot;                 // owned and ghost automata with hot set
  bigint ncompute = 0;      // compute() calls
  bigint ncounted = -1;     // the call whose pairs the store's counts are of
  bigint nstressed = -1;    // the same for the store's stress tensor

  // the columns of mshift: channel 0 the plastic correction (and the contact limit), 1 the
  // link kinetics
  enum MeanShift { MS_TRACE = 0, MS_LOST = 2, NMEANSHIFT = 4 };

  // One communication stage: the per-atom arrays it carries (rows of a width, contiguous as
  // memory->create makes them), in order; a reverse stage adds the ghosts' values to the
  // owners' (or keeps the larger, max). pack/unpack_*_comm move exactly these fields.
  struct CommStage {
    struct Field {
      double *base;
      int width;
    };
    Field field[8];
    int nfield = 0;
    bool max = false;
    CommStage &add(double *base, int width)
    {
      field[nfield++] = {base, width};
      return *this;
    }
    CommStage &add_if(bool on, double *base, int width) { return on ? add(base, width) : *this; }
    int size() const;
  };
  CommStage comm_now;    // the stage under way
  // inside compute(): the stages' time is billed to Comm, not Pair, so that the timer
  // breakdown and fix balance's time weights see each rank's own work
  bool in_compute = false;
  // the block of a per-atom array of rows (memory->create), or null before any atom
  static double *flat(double **a) { return a ? a[0] : nullptr; }
  void forward(const CommStage &);
  void reverse(const CommStage &);
  bool any_rank(bool mine);

  // This step's pairs with a record (canonical orientation), found by pass 0 and kept as
  // streams indexed by the pair k: record pointer, automata, geometry (and, for the motion
  // loop only, the contact arms of the block it is given). Streams of plain doubles and ints
  // let the compiler vectorise the motion loop (GCC cannot vectorise strided loads from a
  // record that mixes pointers, ints and doubles); the other
  // loops read a pair as an ActivePair value (PairStreams: ap[k]), whose unused fields are
  // not loaded.
  template <int D> struct ActivePair {
    double *h;      // history record
    int a, b;       // a = lower tag
    double r;       // distance |x_b - x_a|
    double n[D];    // unit vector a -> b, (x_b - x_a) / r (x_b - x_a is r n)
  };
  struct PairAtoms {
    int a, b;
  };
  template <int D> struct PairGeometry {
    double r;       // distance |x_b - x_a|
    double n[D];    // unit vector a -> b
  };
  // the unscaled contact arms d/2 (1 + eps) of a and b as the step begins (contact_arms), of
  // the block of pairs the kinematic pass gives the motion loop (index k - the block's first)
  struct PairArms {
    double pa, pb;
    double sa;    // a's share of the face's elongation in d theta (motion_pass)
  };
  std::vector<double *> pair_h;
  std::vector<PairAtoms> pair_atoms;
  std::vector<PairGeometry<2>> geometry2;
  std::vector<PairGeometry<3>> geometry3;
  std::vector<PairArms> pair_arms;
  // 3D: each pair's twist, the angle of its mean spin about n over the step (motion_pass)
  std::vector<double> twists;
  // of a member kept once per dimension (2D, 3D), the one of dimension D
  template <int D, class T2, class T3> static auto &of_dim(T2 &two, T3 &three)
  {
    if constexpr (D == 2)
      return two;
    else
      return three;
  }
  template <int D> std::vector<PairGeometry<D>> &geometry()
  {
    return of_dim<D>(geometry2, geometry3);
  }
  // a view of the streams, taken once per loop: ap[k] is pair k as the per-pair functions
  // take it
  template <int D> struct PairStreams {
    double *const *h;
    const PairAtoms *atoms;
    const PairGeometry<D> *geometry;
    ActivePair<D> operator[](size_t k) const
    {
      ActivePair<D> p{h[k], atoms[k].a, atoms[k].b, geometry[k].r, {}};
      for (int d = 0; d < D; d++) p.n[d] = geometry[k].n[d];
      return p;
    }
  };
  template <int D> PairStreams<D> pairs() const
  {
    return {pair_h.data(), pair_atoms.data(), of_dim<D>(geometry2, geometry3).data()};
  }
  // the first nactive entries of the streams are this step's pairs
  size_t nactive = 0;
  // each pair's contact-point tangential velocity and elongation increment of the step
  // (motion_pass, real steps), for the increments (5)-(6), the force loop's strain-increment
  // tensor and the contact part's viscous traction, and (staged step) for the correction
  // pass, which remakes the trial force of the pairs it changes; D components
  template <int D> struct TrialVelocity {
    double v[D];
    double dr;
  };
  std::vector<TrialVelocity<2>> trial_vt2;
  std::vector<TrialVelocity<3>> trial_vt3;
  template <int D> std::vector<TrialVelocity<D>> &trial_vt()
  {
    return of_dim<D>(trial_vt2, trial_vt3);
  }
  // staged step with fix mca/bond, written by the increment pass: the partly linked pairs
  // (0 < k_link < 1), ascending
  std::vector<int> partial;
  size_t npartial = 0;
  // staged step with fix mca/bond: the pairs that fracture this step (eq. (9) true), whose
  // debonding waits for their automata's strain increments (fracture_pass): the pair and
  // its trial force
  struct Fracturing {
    int k;          // active pair
    int plastic;    // 1 if its record was corrected plastically (8)
    double Ft[3];
  };
  std::vector<Fracturing> fracturing;
  size_t nfracturing = 0;
  std::vector<double> need_strain;    // per automaton: 1 if its strain increment is wanted

  // The per-atom arrays and constants the per-pair functions use, taken once per loop: the
  // compiler cannot keep this->atom->... in registers across a pair's stores of doubles (it
  // reloaded them for every pair), and flat rows (MCA_NS::Rows) need no row-pointer loads.
  struct PairArrays {
    MCA_NS::Rows<3> v, omega, f, torque;
    MCA_NS::Rows<6> stress, de;
    MCA_NS::Rows<MCA_NS::NDISSIPATION> wdis;
    double *lig;
    const double *radius, *dtheta;
    const int *type;
    const MCA_NS::ElasticLaw *elastic;
    const MCA_NS::ContactLaw *contact;
    const double *heat_share;    // PairMCA::heat_share, rows of ntypes + 1
    int nt1;
    int nforced;    // a pair's force acts on the automata below this index: all with newton
                    // on, the owned ones with newton off
    double dt, face;
  };
  PairArrays pair_arrays() const;

  void allocate();
  void grow_scratch();
  void destroy_scratch();
  void set_cell(MCA_NS::Packing p);
  void detect_packing();
  void set_masses();
  void set_materials(const MCA_NS::MaterialFile &file, const std::vector<std::string> &names);
  void set_type_parameters();
  template <int D> void step(bool update_state, bool staged);
  template <int D> void kinematic_pass(bool update_state);
  // A pass's loops over the pairs run block by block, each block of PAIR_BLOCK pairs through
  // all of the pass's loops in turn (the loops' arguments k0, k1: the block): the block's
  // records stay in the L2 cache from one loop to the next, and every loop keeps its short
  // body. The loops of a pass touch no other pair's data and sum into the automata in the
  // pairs' order, so the results do not depend on the block size (bitwise).
  static constexpr size_t PAIR_BLOCK = 1024;
  template <class Loops> void for_pair_blocks(Loops &&loops) const
  {
    for (size_t k0 = 0; k0 < nactive; k0 += PAIR_BLOCK) loops(k0, MIN(k0 + PAIR_BLOCK, nactive));
  }
  template <int D> void motion_pass(size_t k0, size_t k1);
  template <int D> void increment_pass();
  template <int D> void prepare_increments(bool staged);
  template <int D> void increment_loop(const PairArrays &A, bool staged, size_t k0, size_t k1);
  template <int D, bool TENSOR>
  void force_loop(const PairArrays &A, bool strain, bool dissipate, size_t k0, size_t k1);
  void atom_stage();
  void mark_hot(int i);
  template <int D> void force_pass(bool update_state);
  template <int D> void correction_pass();
  template <int D> void fracture_pass();
  void mean_shift_pass();
  template <int D>
  void note_mean_shift(const PairArrays &A, const ActivePair<D> &p, const double *h0, int channel);
  double shifted_mean(int i, double trace, double lost) const;
  template <int D>
  void correct_force(const PairArrays &A, const ActivePair<D> &p, const double *n, const double *vt,
                     const double *Ft, double qa, double qb);
  void zero_sums(bool with_tensor, bool with_strain);
  void finish_atoms(bool update_state, bool first_links, bool staged);
  // one sum of the automaton's volumetric strain, position and this step's pair force and
  // torque: NaN or inf in any term makes it non-finite (an overflow of huge finite values is
  // reported too, and is as fatal)
  static bool finite_state(double th, const double *xi, const double *fi, const double *ti)
  {
    return std::isfinite(th + xi[0] + xi[1] + xi[2] + fi[0] + fi[1] + fi[2] + ti[0] + ti[1] +
                         ti[2]);
  }
  void non_finite(int i);
  void warn_data_file_drops_links();
  void set_law_table(const std::vector<double> &dmin_all);
  // one pair (shared by the fused and staged passes)
  template <int D>
  static double pair_motion(const double *n, double r, double rminv, const double *va,
                            const double *vb, const double *wa, const double *wb, double qa,
                            double qb, double dt, TrialVelocity<D> &tv, double &twist);
  template <int D>
  void update_record(const PairArrays &A, const ActivePair<D> &p, const TrialVelocity<D> &tv,
                     double twist);
  template <int D>
  void traction_force(const PairArrays &A, const ActivePair<D> &p, const double *n,
                      const double *vt, double *F) const;
  template <int D>
  void add_strain(const PairArrays &A, const ActivePair<D> &p, const double *n,
                  const TrialVelocity<D> &tv, double qa, double qb);
  template <int D>
  void plastic_correction(const PairArrays &A, const ActivePair<D> &p, const TrialVelocity<D> &tv);
  template <int D, bool TENSOR>
  void apply_pair_force(const PairArrays &A, const ActivePair<D> &p, const double *n,
                        const double *F, double qa, double qb);
  template <int D>
  void pair_geometry(const PairArrays &A, const ActivePair<D> &p, double *n, double &qa,
                     double &qb) const;
  template <int D>
  void record_force(const PairArrays &A, const ActivePair<D> &p, const double *vt, double *n,
                    double &qa, double &qb, double *F) const;
  template <int D> void count_pair(const ActivePair<D> &p, double klink);
  template <int D> void count_pairs_of();
  void count_pairs();
  template <int D> void stress_from_pairs();
  template <int D> void energy_pass();
  template <int D> void add_ligament_share(const PairArrays &A, const ActivePair<D> &p) const;
  double ligament_fraction(int i) const;
  double ligament_fraction(int i, double lost) const;
  double ligament_mean(int i, double mean) const;
  template <int D> double pair_energy_now(const ActivePair<D> &p, const double *mean) const;
  template <int D>
  void set_link_tallied(const PairArrays &A, const ActivePair<D> &p, double k1,
                        const TrialVelocity<D> &tv);
  template <int D>
  double modification_work(const PairArrays &A, const ActivePair<D> &p, const double *h0,
                           const double *mean, const TrialVelocity<D> &tv) const;
  // the arrays of the pairs' conduction (eq. 13) and where it goes: q, surf, csum as in
  // heat_flow (surf, csum may be null)
  // (T and q have the stride ts: 2 in the rows hq, else 1)
  struct HeatArrays {
    const double *T;
    double *q, *surf, *csum;
    int ts;
    const int *type, *mask;
    const double *radius;
    const MCA_NS::ThermalModel *model;
    int groupbit, nforced;    // groupbit 0: all automata (no mask test)
    double face;
  };
  HeatArrays heat_arrays(const double *T, double *q, int ts, double *surf, double *csum) const;
  template <int D> static void conduct_pair(const HeatArrays &H, const ActivePair<D> &p);
  static void add_dissipation(const PairArrays &A, int a, int b, int channel, double w)
  {
    const double fa = A.heat_share[A.type[a] * A.nt1 + A.type[b]];
    A.wdis[a][channel] += fa * w;
    A.wdis[b][channel] += (1.0 - fa) * w;
  }
  template <int D> void heat_pass(const double *T, double *q, double *surf, double *csum);
  template <int D> double bond_kinetics(const ActivePair<D> &p, int count);
};

}    // namespace LAMMPS_NS

#endif
#endif
