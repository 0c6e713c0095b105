/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS: pair_style mca, the many-body hypoelastic
   interaction of movable cellular automata (spec sections 2-4).
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(mca,PairMCA);
// clang-format on
#else

#ifndef LMP_PAIR_MCA_H
#define LMP_PAIR_MCA_H

#include "mca_cell.h"
#include "mca_kernel.h"
#include "mca_material.h"
#include "pair.h"

#include <cmath>

#include <string>
#include <vector>

namespace LAMMPS_NS {

class PairMCA : public Pair {
 public:
  // per-pair history record (one per half-list pair, canonical orientation: a = lower tag,
  // whichever atom's list holds it: transfer_history copies it verbatim); 6 values in 2D, 10
  // in 3D (the tangential tractions have 1 or 3 components)
  enum History {
    H_SIGMA = 0,    // normal specific force (Pa), tension > 0
    H_KLINK,        // link fraction k_link in [0,1]
    H_EPSA,         // accumulated strain share of a: q_a = d_a/2 (1 + eps_a)
    H_EPSB,         // accumulated strain share of b
    H_TAUL          // tangential traction of the linked part on a (Pa), 3 components; 2D: one
                    // value, the component along t = z x n. Then the contact part's, h_tauc<D>
  };
  template <int D> static constexpr int h_tauc() { return H_TAUL + (D == 2 ? 1 : 3); }
  template <int D> static constexpr int nhistory() { return H_TAUL + 2 * (D == 2 ? 1 : 3); }
  // per-automaton store (fix STORE/ATOM, migrates and restarts)
  // (16 values, two cache lines: the first holds what every step writes, the second the
  // plastic state, the fixed initial area and the counts made on demand)
  enum Store {
    S_SIGMA = 0,    // 6: average stress tensor xx yy zz xy xz yz (Pa); 2D: zz is state
    S_THETA = 6,    // accumulated volumetric strain (mean-stress energy)
    S_EPSEQ,        // accumulated equivalent strain
    S_EPL,          // equivalent plastic strain (fix mca/plasticity)
    S_DW,           // plastic work increment of this step (J/m^3)
    S_WPL,          // plastic work per volume (J/m^3)
    S_AREA0,        // initial linked area (m^2)
    S_NLINK,        // linked pairs (this and S_NCONTACT, S_AREA, S_PAIRAREA: current_store())
    S_NCONTACT,     // contact (unlinked) pairs
    S_AREA,         // linked area now (m^2)
    S_PAIRAREA,     // area of all pairs now, linked and contact (m^2)
    NSTORE
  };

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
    return has_ifc[k] ? &ifc[k] : nullptr;
  }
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
  int links_made;          // 1 once the initial links of the first run exist
  int strain_wanted;       // 1 while eps_eq is accumulated (compute mca/atom eps_eq)
  bigint natoms_linked;    // automata at the first run (none may be added later)

  // materials: the file's blocks, the type -> material map, per-type flat parameters
  std::vector<MCA_NS::Material> mat;
  std::vector<MCA_NS::Interface> ifc;    // per material pair, index mat_i * nmat + mat_j
  std::vector<int> has_ifc;
  std::string matfile;
  int *type2mat;
  double *twoG, *inv2G, *lam, *bulk, *shear;    // per type
  int *rigid;
  double **mu, **eta;    // per type pair
  int **ifcflag, **linkinit;
  double *maxrad;    // per type, largest radius
  MCA_NS::Cell cell;
  double dt_stable_estimate, dt_reported;

  class FixNeighHistory *fix_history;
  class FixDummy *fix_dummy;
  class FixStoreAtom *fix_store;
  class FixMCAPlasticity *fix_plastic;    // null without plasticity
  class FixMCABond *fix_bond;             // null without fracture and bonding

  // per-atom scratch (owned + ghost), grown with atom->nmax
  int nmax;
  double **de;           // strain-increment tensor (6) of this step, as face moments
  double **stress;       // average stress tensor (6) as face moments summed over the pairs
                         // (add_face_moments; the tensor: tensor_from_moments)
  double **counts;       // linked pairs, contact pairs, linked area, all pairs area
  double *dtheta;        // volumetric strain increment (forward-communicated)
  double *theta;         // accumulated volumetric strain at the end of the step (energy steps
                         // only: the pair energy; forward-communicated)
  double *invvol;        // 1 / Omega of each owned automaton
  double *Mfac;          // plastic correction factor sigma_pl / sigma_eq (1 = elastic)
  double *smean;         // trial mean stress of each automaton (plastic correction)
  double **tens;         // returned trial tensor (fix mca/bond: the pair tensor, eq. 9)
  double *depsv;         // equivalent strain increment of this step (fix mca/bond)
  double *dwv;           // plastic work increment of this step (fix mca/bond)
  double *tseq;          // von Mises stress of tens (fix mca/bond)
  unsigned char *hot;    // 1 if the automaton's pairs may change in the correction pass
                         // (mark_hot)
  int nhot;              // owned and ghost automata with hot set
  int comm_stage;
  int fwd_theta;            // 1 if FWD_THETA carries theta too (energy steps)
  bigint ncompute = 0;      // compute() calls
  bigint ncounted = -1;     // the call whose pairs the store's counts are of
  bigint nstressed = -1;    // the same for the store's stress tensor
  int rev_stress;           // 1 if REV_STRESS carries the stress tensor
  int rev_de;               // 1 if the final reverse communication carries de

  // This step's pairs with a record (canonical orientation), found by pass 0 and kept as
  // streams indexed by the pair k: record pointer, automata, geometry (and, for the motion
  // loop only, the contact arms of the block it is given). Streams of plain doubles and ints
  // let the compiler vectorise the motion loop (GCC cannot vectorise strided loads from a
  // record that mixes pointers, ints and doubles, bench/README.md session 15); the other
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
    const double *radius, *dtheta;
    const int *type;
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
  void force_loop(const PairArrays &A, bool tally, bool strain, size_t k0, size_t k1);
  void atom_stage();
  void mark_hot(int i);
  template <int D> void force_pass(bool update_state);
  template <int D> void correction_pass();
  template <int D> void fracture_pass();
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
  // eqs. (5)-(6): the pair law of a type pair (table when the radii are uniform per type)
  MCA_NS::PairLaw law_of(int ta, int tb, double ra, double rb) const
  {
    return uniform_radius ? law_tab[ta * law_stride + tb]
                          : MCA_NS::pair_law(twoG[ta], twoG[tb], 2.0 * ra, 2.0 * rb);
  }
  std::vector<MCA_NS::PairLaw> law_tab;
  int law_stride = 0;
  bool uniform_radius = false;
  // one pair (shared by the fused and staged passes)
  template <int D>
  static double pair_motion(const double *n, double r, double rminv, const double *va,
                            const double *vb, const double *wa, const double *wb, double qa,
                            double qb, double dt, TrialVelocity<D> &tv, double &twist);
  template <int D>
  void update_record(const PairArrays &A, const ActivePair<D> &p, const TrialVelocity<D> &tv,
                     double twist);
  template <int D> void contact_law(double *h, double mu_ab);
  template <int D>
  void traction_force(const PairArrays &A, const ActivePair<D> &p, const double *n,
                      const double *vt, double *F) const;
  template <int D>
  void add_strain(const PairArrays &A, const ActivePair<D> &p, const double *n,
                  const TrialVelocity<D> &tv, double qa, double qb);
  template <int D> void plastic_correction(const ActivePair<D> &p);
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
  template <int D> void tally_pair_energy(const ActivePair<D> &p);
  template <int D> double bond_kinetics(const ActivePair<D> &p, int count) const;
  template <int D> void set_link(const ActivePair<D> &p, double k1);
};

}    // namespace LAMMPS_NS

#endif
#endif
