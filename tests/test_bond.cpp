// fix mca/bond (doc/fix_mca_bond.rst, V5): the Drucker-Prager strength of linked
// pairs in uniaxial tension and compression, kinetic debonding, and a crack that carries no
// tension but carries compression. All automata follow an exact affine motion (fix move) whose
// interior stress is uniaxial, so the pair law is checked without localisation.
#include "mca_test.h"

#include "force.h"
#include "mca_bond_model.h"
#include "mca_kernel.h"
#include "modify.h"
#include "pair_mca.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

using namespace mca_test;

namespace {

// one automaton's share of a pair for BondModel::kinetics: tensor t, its sigma_eq and mean
LAMMPS_NS::MCA_NS::BondModel::AtomShare share(const double *t, double dw)
{
  return {t, LAMMPS_NS::MCA_NS::von_mises(t), LAMMPS_NS::MCA_NS::tensor_mean(t), dw};
}

// eqs. (9)-(12) on one pair as pair mca applies them: the kinetics, then (a pair that
// fractures) the debonding with both automata's equivalent strain increment de
// (a 2D record along n = y with normal stress sigma, tangential tau)
double pair_kinetics(LAMMPS_NS::MCA_NS::BondModel *f, double klink, double sigma, int ta, int tb,
                     const LAMMPS_NS::MCA_NS::BondModel::AtomShare &a,
                     const LAMMPS_NS::MCA_NS::BondModel::AtomShare &b, double de, double tau = 0.0)
{
  using namespace LAMMPS_NS::MCA_NS;
  double h[nhistory<2>()] = {};
  h[H_SIGMA] = sigma;
  h[H_KLINK] = klink;
  h[H_TAUL] = tau;
  const double n[3] = {0.0, 1.0, 0.0};
  const double k1 = f->kinetics<2>(h, n, ta, tb, a, b, 1);
  return (k1 == LAMMPS_NS::MCA_NS::BondModel::FRACTURES) ? f->debond(klink, ta, tb, de, de, 1) : k1;
}

const double NU = 0.33, ST = 2.0e8, SC = 4.0e8, EPS_MAX = 0.001;

struct Trace {
  double peak = 0.0;              // largest |axial stress| of the interior
  double k_at_peak = 0.0;         // mean link fraction there
  double onset = 0.0;             // |axial stress| at the last sample before debonding began
  std::vector<double> s, k, e;    // per sample: axial stress, 1 - damage, eps_eq
};

// uniaxial-stress motion along y (2D) or z (3D) at strain rate 'rate' (tension > 0), lateral
// strain rate 'lateral' times it (0: -nu_eff, the uniaxial stress state); the interior
// (2.1 d from the surfaces) is sampled every 'every' steps
Trace affine(Sim &sim, int dim, double rate, int nsteps, int every, bool define = true,
             double lateral = 0.0)
{
  const double d = 1.0e-3;
  if (lateral == 0.0) lateral = (dim == 2) ? -NU / (1 - NU) : -NU;
  const int ax = (dim == 2) ? 1 : 2;
  double L[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  for (int k = 0; k < dim; k++) L[k][k] = (k == ax) ? rate : lateral * rate;
  if (define) {
    const char *c[3] = {"x", "y", "z"};
    std::string rin = "region rin block ";
    for (int k = 0; k < 3; k++)
      rin += (k < dim) ? num(sim.eval(std::string("bound(all,") + c[k] + "min)") + 2.1 * d) + " " +
              num(sim.eval(std::string("bound(all,") + c[k] + "max)") - 2.1 * d) + " "
                       : "INF INF ";
    const std::string axx = std::string(c[ax]) + c[ax];
    sim.cmd(rin + "units box\ngroup inner region rin\ncompute s all mca/atom s" + axx +
            " damage eps_eq\ncompute si inner reduce ave c_s[1] c_s[2] c_s[3]\n"
            "thermo_style custom step c_si[1] c_si[2]\nthermo 100000");
  }
  affine_motion(sim, dim, L);
  sim.cmd("run 0");
  Trace t;
  for (int n = 0; n < nsteps; n += every) {
    sim.cmd("run " + std::to_string(every));
    const double s = sim.eval("c_si[1]"), k = 1.0 - sim.eval("c_si[2]"), e = sim.eval("c_si[3]");
    t.s.push_back(s);
    t.k.push_back(k);
    t.e.push_back(e);
    if (k == 1.0) t.onset = std::fabs(s);
    if (std::fabs(s) > t.peak) {
      t.peak = std::fabs(s);
      t.k_at_peak = k;
    }
  }
  return t;
}

std::string block(int dim)
{
  const std::string setup = (dim == 2) ? hex_block_2d(10, 12, 1.0e-3)
                                       : fcc_block_3d(4, 4, 4, 1.0e-3);
  return setup + "neighbor 1.0e-4 bin\npair_style mca\npair_coeff * * " + repo_dir() +
      "/tests/data/plastic.mca FRAC FRAC\nfix bond all mca/bond\ntimestep 2.0e-8\n";
}

// V5: uniaxial strength from the criterion; 2D plane strain has sigma_zz = nu sigma_yy
double strength(int dim, bool tension)
{
  const double a = SC / ST;
  if (dim == 3) return tension ? ST : SC;
  const double q = std::sqrt(1 - NU + NU * NU), p = (1 + NU) / 3;
  // phi = 0.5(a+1) q |s| + 1.5(a-1) p s - sigma_c = 0
  return tension ? SC / (0.5 * (a + 1) * q + 1.5 * (a - 1) * p)
                 : SC / (0.5 * (a + 1) * q - 1.5 * (a - 1) * p);
}

void check_strength(int dim, double sign)
{
  Sim sim(MPI_COMM_SELF);
  sim.cmd(block(dim) + "run 0");
  const double linked0 = sim.eval("f_bond[5]");
  // failure strain ~ 3e-3-8e-3 at 50/s (1e-6 per step), then eps_max more to debond fully
  const Trace t = affine(sim, dim, sign * 50.0, sign > 0 ? 6000 : 12000, 20);
  const double sf = strength(dim, sign > 0);
  std::printf("[ V5 %dD %s ] onset of debonding at %.5g Pa, peak %.5g Pa, criterion %.5g Pa "
              "(onset %+.2f%%, peak %+.2f%%); k_link at the end %.4f\n",
              dim, sign > 0 ? "tension" : "compression", t.onset, t.peak, sf,
              100 * (t.onset / sf - 1), 100 * (t.peak / sf - 1), t.k.back());
  // the criterion starts debonding at the strength
  EXPECT_NEAR(t.onset / sf, 1.0, 0.05);
  // links counted as broken: the linked pairs lost (nothing bonds: FRAC FRAC has no bonding
  // keys)
  EXPECT_GT(sim.eval("f_bond[3]"), 0.0);
  EXPECT_EQ(sim.eval("f_bond[3]"), linked0 - sim.eval("f_bond[5]"));
  EXPECT_EQ(sim.eval("f_bond[4]"), 0.0);
  if (sign > 0) {
    // tension: eps_max is shorter than the failure strain, so the onset is the peak, and
    // the bar separates: the interior carries no tension at the end. The links across the
    // load broke; those normal to it (n in the cross-section: 2 of the 6 hexagonal faces, 4 of
    // the 12 fcc ones), laterally contracted, hold
    EXPECT_NEAR(t.peak / sf, 1.0, 0.05);
    EXPECT_LT(std::fabs(t.s.back()), 1.0e-6 * ST);
    EXPECT_NEAR(t.k.back(), 1.0 / 3.0, 0.01);
  } else {
    // compression: the contact part keeps carrying the load while the links debond
    EXPECT_LT(t.k.back(), 0.5);
    EXPECT_GT(t.peak, t.onset);
  }
}

}    // namespace

TEST(Fracture, V5_2d_tension)
{
  check_strength(2, +1);
}
TEST(Fracture, V5_2d_compression)
{
  check_strength(2, -1);
}
TEST(Fracture, V5_3d_tension)
{
  check_strength(3, +1);
}
TEST(Fracture, V5_3d_compression)
{
  check_strength(3, -1);
}

// fix mca/bond alone has pair mca make the automata's strain increments only for the pairs
// that fracture (their debonding needs them: fracture pass); with eps_eq accumulated
// (compute mca/atom eps_eq) they are made for every automaton in the force loop. Under the
// same prescribed motion both debond the same pairs by the same amounts (in the fracture
// pass both), to the bit.
TEST(Fracture, strain_increments_on_demand_debond_as_the_full_tensors)
{
  for (int dim : {2, 3}) {
    // per run (on demand, full), per snapshot (during debonding, at the end): damage, nlink
    // and the axial stress of every automaton
    std::vector<double> state[2][2];
    double broken[2] = {0.0, 0.0};
    for (int full = 0; full < 2; full++) {
      Sim sim(MPI_COMM_SELF);
      sim.cmd(block(dim));
      const std::string axx = (dim == 2) ? "syy" : "szz";
      sim.cmd("compute s all mca/atom damage nlink " + axx + (full ? " eps_eq" : "") +
              "\nthermo_style custom step f_bond[3]\nthermo 100000");
      // uniaxial tension at 250/s (2.5e-6 per step) past the strength, then debonding
      const double nu = (dim == 2) ? NU / (1 - NU) : NU;
      double L[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
      for (int k = 0; k < dim; k++) L[k][k] = (k == dim - 1) ? 250.0 : -nu * 250.0;
      affine_motion(sim, dim, L);
      for (int snap = 0; snap < 2; snap++) {
        sim.cmd(snap == 0 ? "run 1700" : "run 900");
        const int w = full ? 4 : 3;    // (eps_eq is the 4th column)
        const std::vector<double> all = sim.gather("c_s", w);
        for (size_t i = 0; i < all.size(); i += w)
          state[full][snap].insert(state[full][snap].end(), all.begin() + i, all.begin() + i + 3);
      }
      broken[full] = sim.eval("f_bond[3]");
    }
    for (int snap = 0; snap < 2; snap++) {
      const std::vector<double> &a = state[0][snap], &b = state[1][snap];
      ASSERT_EQ(a.size(), b.size());
      double dmean = 0.0, smax = 0.0, sdiff = 0.0;
      int ndiff = 0;
      for (size_t i = 0; i < a.size(); i += 3) {
        ndiff += (a[i] != b[i]) + (a[i + 1] != b[i + 1]);
        dmean += 3.0 * a[i] / a.size();
        smax = std::max(smax, std::fabs(b[i + 2]));
        sdiff = std::max(sdiff, std::fabs(a[i + 2] - b[i + 2]));
      }
      std::printf("[ strain on demand %dD, %s ] mean damage %.4f; damage or link counts "
                  "different for %d automata; largest stress difference %.3g Pa of %.3g Pa\n",
                  dim, snap ? "end" : "debonding", dmean, ndiff, sdiff, smax);
      EXPECT_GT(dmean, snap ? 0.5 : 0.01);    // the pairs fracture
      if (snap == 0) { EXPECT_GT(smax, 0.1 * ST); }
      EXPECT_EQ(ndiff, 0);
      // both add the fracturing pairs' corrections in the fracture pass, in the same order
      EXPECT_EQ(sdiff, 0.0);
    }
    std::printf("[ strain on demand %dD ] links broken %.0f / %.0f\n", dim, broken[0], broken[1]);
    EXPECT_GT(broken[0], 50.0);
    EXPECT_EQ(broken[0], broken[1]);
  }
}

// kinetic debonding: past the criterion k_link falls linearly in eps_eq with slope 1/eps_max.
// Equal biaxial tension stretches every pair direction of the lattice alike, so all interior
// pairs debond together and the mean is the per-pair law.
TEST(Fracture, kinetics_slope)
{
  Sim sim(MPI_COMM_SELF);
  sim.cmd(block(2));
  const Trace t = affine(sim, 2, 50.0, 6000, 20, true, 1.0);
  // samples strictly inside the debonding interval: 0.1 < k < 0.9
  double e0 = 0, k0 = 0, e1 = 0, k1 = 0;
  int n_in = 0;
  for (size_t n = 0; n < t.k.size(); n++) {
    if (t.k[n] < 0.9 && t.k[n] > 0.1) {
      if (!n_in) {
        e0 = t.e[n];
        k0 = t.k[n];
      }
      e1 = t.e[n];
      k1 = t.k[n];
      n_in++;
    }
  }
  ASSERT_GE(n_in, 10);
  ASSERT_GT(e1 - e0, 0.0);
  const double slope = -(k1 - k0) / (e1 - e0);
  std::printf("[ kinetics ] d k_link / d eps_eq = %.5g over %d samples, 1/eps_max = %.5g "
              "(%+.3f%%); k_link at the end %.4f\n",
              slope, n_in, 1 / EPS_MAX, 100 * (slope * EPS_MAX - 1), t.k.back());
  EXPECT_NEAR(slope * EPS_MAX, 1.0, 0.01);
  EXPECT_EQ(t.k.back(), 0.0);
}

// after the crack: no tension, but compression is carried (contact)
TEST(Fracture, crack_carries_compression_not_tension)
{
  Sim sim(MPI_COMM_SELF);
  sim.cmd(block(2));
  Trace t = affine(sim, 2, 50.0, 6000, 20);
  // separated: the links across the crack plane broke, those along it (1/3) remain
  ASSERT_NEAR(t.k.back(), 1.0 / 3.0, 0.01);
  const double s_broken = t.s.back();
  // reverse: the same motion back and beyond, into compression
  end_motion(sim);
  const Trace c = affine(sim, 2, -50.0, 16000, 200, false);
  double smin = 0.0;
  for (double s : c.s) smin = std::min(smin, s);
  std::printf("[ crack ] stress after full debonding in tension %.4g Pa; on reversal largest "
              "compression %.4g Pa\n",
              s_broken, smin);
  EXPECT_LT(std::fabs(s_broken), 1.0e-6 * ST);
  for (double s : c.s) EXPECT_LE(s, 1.0e-6 * ST);    // never tension
  EXPECT_LT(smin, -0.5 * ST);                        // carries compression
}

// ---------------------------------------------------------------------------------------
// V7 bonding (doc/Howto_mca.rst): two unlinked blocks (types 1 and 2 of material
// BOND) pressed together (in-plane compression, elastic) and then sheared plastically (pure
// shear, no spin) bond across the joint line at the rate (dw_a + dw_b) / W; with the
// pressure above sigma_link_max, W = W_max and k_link = 1 when the two automata have done
// W_max of plastic work together.

namespace {

const double D = 1.0e-3, W_MAX = 1.2e6;

struct Bonding {
  double w_at_full = -1.0;     // mean plastic work of the joint automata when k_link reached 1
  double gain = 0.0;           // linked area gained / (pairs formed x S0) at the end
  double formed = 0.0;         // pairs formed
  double ratio = 0.0;          // sigma_yy at the joint / in the bulk, pulled in tension
  std::vector<double> w, g;    // samples: joint plastic work, gained fraction
};

// Two blocks of material mat (types 1 below, 2 above a joint line through the middle of a 12 x
// 16 hexagonal block), unlinked across it, with plasticity and bonds; groups joint (the rows
// either side of the joint line) and bulk (rows of the lower block), both 2.1 d from the ends
void joint_blocks(Sim &sim, const std::string &mat)
{
  const double sp = D * std::sqrt(3.0) / 2.0;    // row spacing
  sim.cmd(hex_block_2d(12, 16, D) + "region up block INF INF " + num(7.5 * sp) +
          " INF INF INF units box\nset region up type 2\nset type 2 diameter " + num(D) +
          "\nneighbor 1.0e-4 bin\npair_style mca\npair_coeff * * " + repo_dir() +
          "/tests/data/plastic.mca " + mat + " " + mat +
          "\nfix p all mca/plasticity\nfix bond all mca/bond\ntimestep 2.0e-8\n");
  const double x0 = sim.eval("bound(all,xmin)") + 2.1 * D,
               x1 = sim.eval("bound(all,xmax)") - 2.1 * D;
  sim.cmd("region rj block " + num(x0) + " " + num(x1) + " " + num(6.6 * sp) + " " + num(8.4 * sp) +
          " INF INF units box\ngroup joint region rj\nregion rb block " + num(x0) + " " + num(x1) +
          " " + num(2.5 * sp) + " " + num(4.5 * sp) + " INF INF units box\ngroup bulk region rb\n");
}

// press: in-plane compressive strain (> 0), shear: pure-shear strain after it
Bonding press_shear_pull(double press, double shear)
{
  Sim sim(MPI_COMM_SELF);
  joint_blocks(sim, "BOND");
  sim.cmd(
      "compute s all mca/atom syy wpl damage\ncompute sj joint reduce ave c_s[1] c_s[2] c_s[3]\n"
      "compute sb bulk reduce ave c_s[1] c_s[2]\n"
      "thermo_style custom step c_sj[1] c_sb[1] f_bond[4] f_bond[6]\nthermo 100000\nrun 0");
  const double n0 = sim.eval("f_bond[5]"), a0 = sim.eval("f_bond[6]"), s0 = a0 / n0;
  const double rate = 100.0;    // 1/s, 2e-6 strain per step
  Bonding out;
  // stage 1: press (elastic)
  double L[3][3] = {{-rate, 0, 0}, {0, -rate, 0}, {0, 0, 0}};
  affine_motion(sim, 2, L);
  sim.cmd("run " + std::to_string(static_cast<int>(press / (rate * 2.0e-8) + 0.5)));
  end_motion(sim);
  EXPECT_EQ(sim.eval("c_sj[2]"), 0.0);    // pressing alone does no plastic work
  // stage 2: pure shear, sampled
  double S[3][3] = {{0, 0.5 * rate, 0}, {0.5 * rate, 0, 0}, {0, 0, 0}};
  affine_motion(sim, 2, S);
  const int every = 20, nsteps = static_cast<int>(shear / (rate * 2.0e-8) + 0.5);
  for (int n = 0; n < nsteps; n += every) {
    sim.cmd("run " + std::to_string(every));
    out.formed = sim.eval("f_bond[4]");
    // each joint automaton has 4 linked pairs at the start and 2 across the joint line:
    // damage = 1 - linked area / initial linked area = -g / 2, g = mean k_link across
    const double g = -2.0 * sim.eval("c_sj[3]");
    const double w = sim.eval("c_sj[2]");
    if (out.w_at_full < 0.0 && g > 1.0 - 1.0e-9 && !out.g.empty())
      // interpolate the work at which the gain reached 1 between the last two samples
      out.w_at_full = out.w.back() + (w - out.w.back()) * (1.0 - out.g.back()) / (g - out.g.back());
    out.w.push_back(w);
    out.g.push_back(g);
  }
  out.gain = (sim.eval("f_bond[6]") - a0) / (out.formed * s0);
  end_motion(sim);
  if (getenv("MCA_TRACE"))
    for (size_t n = 0; n < out.w.size(); n += 10)
      std::printf("  w %.4g g %.5f\n", out.w[n], out.g[n]);
  // stage 3: pull apart until the bulk is in tension
  double T[3][3] = {{rate, 0, 0}, {0, rate, 0}, {0, 0, 0}};
  affine_motion(sim, 2, T);
  sim.cmd("run " + std::to_string(static_cast<int>((press + 0.002) / (rate * 2.0e-8))));
  const double sj = sim.eval("c_sj[1]"), sb = sim.eval("c_sb[1]");
  out.ratio = sj / sb;
  EXPECT_GT(sb, 1.0e7);    // the bulk is in tension
  std::printf("[ V7 press %.2g shear %.2g ] pairs formed %.0f (linked before %.0f), gained "
              "area / (formed x S0) %.5f, joint work at k_link = 1: %.5g J/m^3 (W_max/2 = %.5g, "
              "%+.2f%%); pulled: sigma_yy joint %.4g Pa, bulk %.4g Pa (ratio %.4f)\n",
              press, shear, out.formed, n0, out.gain, out.w_at_full, 0.5 * W_MAX,
              100 * (out.w_at_full / (0.5 * W_MAX) - 1), sj, sb, out.ratio);
  return out;
}

}    // namespace

TEST(Bonding, V7_pressed_and_sheared_plastically_bonds)
{
  const Bonding b = press_shear_pull(0.0045, 0.012);
  EXPECT_GT(b.formed, 15.0);                // the joint line of 12 columns has ~23 crossing pairs
  EXPECT_NEAR(b.g.back(), 1.0, 1.0e-12);    // the interior of the joint fully linked
  EXPECT_GT(b.gain, 0.9);    // the whole line (the end pairs see less pressure and work)
  // k_link = 1 when the two automata of a pair have done W_max together: w = W_max / 2
  EXPECT_NEAR(b.w_at_full / (0.5 * W_MAX), 1.0, 0.05);
  // before that, the gained fraction follows 2 w / W_max
  for (size_t n = 0; n < b.w.size(); n++)
    if (b.g[n] < 0.95) { EXPECT_NEAR(b.g[n], std::min(1.0, 2.0 * b.w[n] / W_MAX), 0.05); }
  // the weld carries tension like the bulk
  EXPECT_NEAR(b.ratio, 1.0, 0.05);
}

TEST(Bonding, V7_pressed_elastically_stays_unlinked)
{
  // shear strain 1e-3: tau ~ 2.7e7 Pa, far below yield
  const Bonding b = press_shear_pull(0.0045, 0.001);
  EXPECT_EQ(b.formed, 0.0);
  EXPECT_LT(b.ratio, 0.8);    // the joint line does not carry the tension of the bulk
}

TEST(Bonding, V7_below_sigma_link_min_no_bonding)
{
  // no pressing: the pure shear alone compresses one pair orientation, but below
  // sigma_link_min, while it does more plastic work than W_min
  const Bonding b = press_shear_pull(0.001, 0.025);
  EXPECT_GT(b.w.back(), 2.4e6);
  EXPECT_EQ(b.formed, 0.0);
  EXPECT_LT(b.ratio, 0.8);
}

namespace {

// a small block of BOND (type 1) and FRAC (type 2) with fix mca/bond, set up (run 0), for
// calling the pair's BondModel::kinetics directly; the model, or null
LAMMPS_NS::MCA_NS::BondModel *bond_model_of(Sim &sim)
{
  sim.cmd(hex_block_2d(4, 4, D) + "neighbor 1.0e-4 bin\npair_style mca\npair_coeff * * " +
          repo_dir() +
          "/tests/data/plastic.mca BOND FRAC\nfix p all mca/plasticity\n"
          "fix bond all mca/bond\ntimestep 1.0e-8\nrun 0");
  auto *pair = dynamic_cast<LAMMPS_NS::PairMCA *>(sim.lmp->force->pair);
  return pair ? &pair->bond_model() : nullptr;
}

// a random pair of tensors of one random magnitude (up to 4.8e8 Pa): kind 0 equal, 1 opposite
// deviators with the same mean, 2 unrelated
void random_tensor_pair(std::mt19937_64 &rng, std::uniform_real_distribution<double> &u, int kind,
                        double *ta, double *tb)
{
  const double mag = 4.0e8 * (0.2 + std::fabs(u(rng)));
  for (int c = 0; c < 6; c++) ta[c] = mag * u(rng);
  for (int c = 0; c < 6; c++) tb[c] = (kind == 0) ? ta[c] : (kind == 1 ? -ta[c] : mag * u(rng));
  if (kind == 1)
    for (int c = 0; c < 3; c++) tb[c] += 2.0 * (ta[0] + ta[1] + ta[2]) / 3.0;
}

// eq. (9) in full: Drucker-Prager phi of the pair tensor scale (a + b)
double pair_phi(double A, double sc, double scale, const double *a, const double *b)
{
  double s[6];
  for (int c = 0; c < 6; c++) s[c] = scale * (a[c] + b[c]);
  return 0.5 * (A + 1.0) * LAMMPS_NS::MCA_NS::von_mises(s) +
      1.5 * (A - 1.0) * LAMMPS_NS::MCA_NS::tensor_mean(s) - sc;
}

}    // namespace

// eqs. (9)-(12) on one pair, called directly: the W interpolation between its two end
// points and its clamps, the sigma_link_min threshold, the cap k_link <= 1, the
// Drucker-Prager switch and the debonding step, and the event counters.
TEST(BondKinetics, formulas)
{
  Sim sim(MPI_COMM_SELF);
  auto *f = bond_model_of(sim);
  ASSERT_NE(f, nullptr);
  const double zero[6] = {0, 0, 0, 0, 0, 0};
  // type 1 = BOND (smin 4.5e8, smax 5.5e8, W_min 2.4e6, W_max 1.2e6)
  auto bond = [&](double k, double sigma, double dw) {
    return pair_kinetics(f, k, sigma, 1, 1, share(zero, dw), share(zero, dw), 0.0);
  };
  EXPECT_DOUBLE_EQ(bond(0.0, -5.0e8, 0.09e6), 0.18e6 / 1.8e6);    // midway: W = 1.8e6
  EXPECT_DOUBLE_EQ(bond(0.0, -4.5e8, 0.12e6), 0.24e6 / 2.4e6);    // at sigma_link_min: W_min
  EXPECT_DOUBLE_EQ(bond(0.0, -5.5e8, 0.06e6), 0.12e6 / 1.2e6);    // at sigma_link_max: W_max
  EXPECT_DOUBLE_EQ(bond(0.0, -9.0e8, 0.06e6), 0.12e6 / 1.2e6);    // beyond: clamped to W_max
  EXPECT_DOUBLE_EQ(bond(0.3, -4.4999e8, 1.0e9), 0.3);             // below the threshold
  EXPECT_DOUBLE_EQ(bond(0.3, 1.0e8, 1.0e9), 0.3);                 // in tension
  EXPECT_DOUBLE_EQ(bond(0.95, -6.0e8, 0.06e6), 1.0);              // capped at 1
  EXPECT_DOUBLE_EQ(bond(0.5, -6.0e8, 0.0), 0.5);                  // no plastic work
  EXPECT_DOUBLE_EQ(bond(1.0, -6.0e8, 1.0e6), 1.0);                // BOND has no strengths
  // type 2 = FRAC (sigma_t 2e8, sigma_c 4e8, eps_max 1e-3): uniaxial tension s_yy
  auto frac = [&](double k, double sigma, double syy, double de) {
    const double t[6] = {0, syy, 0, 0, 0, 0};
    return pair_kinetics(f, k, sigma, 2, 2, share(t, 0.0), share(t, 0.0), de);
  };
  EXPECT_DOUBLE_EQ(frac(1.0, 1.0e8, 1.99e8, 1.0e-5), 1.0);             // below sigma_t
  EXPECT_DOUBLE_EQ(frac(1.0, 1.0e8, 2.01e8, 1.0e-5), 1.0 - 1.0e-2);    // dk = -de / eps_max
  // stretched, partly linked pair: the traction on its face is the ligament's (the record's
  // sigma, tau), the rest of the pair tensor nominal. Uniaxial: sigma_t on the ligament
  EXPECT_DOUBLE_EQ(frac(0.5, 2.01e8, 1.05e8, 1.0e-5), 0.5 - 1.0e-2);
  EXPECT_DOUBLE_EQ(frac(0.5, 1.99e8, 1.05e8, 1.0e-5), 0.5);
  // finite as k_link -> 0: a fresh link with a moderate traction holds whatever its k_link
  EXPECT_DOUBLE_EQ(frac(1.0e-6, 1.0e8, 1.0e3, 1.0e-5), 1.0e-6);
  // its shear traction enters: sigma = 1e6, tau on the ligament: s_yy = sigma, s_xy = -tau
  // (t = z x n = -x), phi = 1.5 sqrt(sigma^2 + 3 tau^2) + 1.5 sigma / 3 - 4e8 changes sign
  // between tau = 1.2e8 and 1.6e8
  auto frac_tau = [&](double k, double sigma, double tau) {
    const double t[6] = {0, 0, 0, 0, 0, 0};
    return pair_kinetics(f, k, sigma, 2, 2, share(t, 0.0), share(t, 0.0), 1.0e-5, tau);
  };
  EXPECT_DOUBLE_EQ(frac_tau(0.3, 1.0e6, 1.2e8), 0.3);
  EXPECT_DOUBLE_EQ(frac_tau(0.3, 1.0e6, 1.6e8), 0.3 - 1.0e-2);
  // compressed pair: nominal tensor (the contact part shares the load): uniaxial sigma_c
  EXPECT_DOUBLE_EQ(frac(0.5, -1.0e8, -3.99e8, 1.0e-5), 0.5);
  EXPECT_DOUBLE_EQ(frac(0.5, -1.0e8, -4.01e8, 1.0e-5), 0.5 - 1.0e-2);
  EXPECT_DOUBLE_EQ(frac(0.005, 2.5e8, 1.0e7, 1.0e-5), 0.0);    // broken, not negative
  // a FRAC-BOND pair (no interface block): breakable by FRAC's strengths, not bondable
  const double t[6] = {0, 2.01e8, 0, 0, 0, 0};
  EXPECT_DOUBLE_EQ(pair_kinetics(f, 1.0, 1.0e8, 1, 2, share(t, 0), share(t, 0), 1.0e-5), 0.99);
}

// The kinetics skip the pair tensor where the bound phi <= A1 (seq_a + seq_b) + A2 (m_a + m_b)
// - sigma_c (triangle inequality of the von Mises norm) is clearly negative. Random pairs of
// tensors near the Drucker-Prager surface, with equal, opposite and unrelated deviators (equal
// ones make the bound exact: the margin case), against eq. (9) evaluated here in full.
TEST(BondKinetics, bound_never_skips_a_failing_pair)
{
  Sim sim(MPI_COMM_SELF);
  auto *f = bond_model_of(sim);
  ASSERT_NE(f, nullptr);
  // FRAC: sigma_t 2e8, sigma_c 4e8 (A = 2), eps_max 1e-3
  const double A = 2.0, sc = 4.0e8, de = 1.0e-5;
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int failing = 0, near = 0;
  for (int n = 0; n < 20000; n++) {
    double ta[6], tb[6];
    random_tensor_pair(rng, u, n % 3, ta, tb);
    // scale the pair onto the surface, then just inside or outside it
    // (the bound is of the pair tensor: fully linked pairs, and partly linked compressed ones)
    const double sigma = (n % 2) ? 1.0e8 : -1.0e8;
    const double klink = (sigma > 0.0) ? 1.0 : 0.25 + 0.75 * std::fabs(u(rng));
    const double scale = 0.5;
    auto phi = [&](const double *a, const double *b) {
      return pair_phi(A, sc, scale, a, b);
    };
    const double p0 = phi(ta, tb) + sc;
    if (!(p0 > 0.0)) continue;
    const double fac = sc / p0 * (1.0 + ((n / 2) % 2 ? 1.0 : -1.0) * 1.0e-9 * std::fabs(u(rng)));
    for (int c = 0; c < 6; c++) {
      ta[c] *= fac;
      tb[c] *= fac;
    }
    const double p = phi(ta, tb);
    const double expect = (p > 0.0) ? klink - de / 1.0e-3 : klink;
    failing += (p > 0.0);
    near += (std::fabs(p) < 1.0e-6 * sc);
    const double got = pair_kinetics(f, klink, sigma, 2, 2, share(ta, 0.0), share(tb, 0.0), de);
    ASSERT_EQ(got, std::max(expect, 0.0)) << "pair " << n << " phi " << p;
  }
  EXPECT_GT(failing, 5000);    // both sides of the surface are sampled, most within 1e-9
  EXPECT_GT(near, 15000);
}

// The correction pass visits a fully linked pair only if one of its automata may break one
// (BondModel::may_break: its share g = (A+1)/4 seq + 3(A-1)/4 mean - sigma_c/2 of phi_max is not
// clearly negative). Random pairs of tensors scaled onto the Drucker-Prager surface and just
// inside or outside it: a pair of two automata that may not break must not break in kinetics()
// (equal tensors make phi_max = g_a + g_b exact: the margin case), and the test must skip most
// pairs that are not close to failing (else it would be useless).
TEST(BondKinetics, automaton_bound_never_skips_a_failing_linked_pair)
{
  Sim sim(MPI_COMM_SELF);
  auto *f = bond_model_of(sim);
  ASSERT_NE(f, nullptr);
  // FRAC: sigma_t 2e8, sigma_c 4e8 (A = 2), eps_max 1e-3; klink 1: scale 1/2
  const double A = 2.0, sc = 4.0e8, de = 1.0e-5;
  std::mt19937_64 rng(2468);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int failing = 0, skipped = 0, far = 0;
  for (int n = 0; n < 20000; n++) {
    double ta[6], tb[6];
    random_tensor_pair(rng, u, n % 3, ta, tb);
    const double sigma = (n % 2) ? 1.0e8 : -1.0e8;
    auto phi = [&](const double *a, const double *b) {
      return pair_phi(A, sc, 0.5, a, b);
    };
    const double p0 = phi(ta, tb) + sc;
    if (!(p0 > 0.0)) continue;
    // onto the surface, then within 1e-9 of it (every fourth pair: well inside, 0.5 - 0.9)
    const double off = ((n / 2) % 2 ? 1.0 : -1.0) * 1.0e-9 * std::fabs(u(rng));
    const double fac = sc / p0 * ((n % 4 == 3) ? 0.5 + 0.4 * std::fabs(u(rng)) : 1.0 + off);
    for (int c = 0; c < 6; c++) {
      ta[c] *= fac;
      tb[c] *= fac;
    }
    const auto a = share(ta, 0.0), b = share(tb, 0.0);
    const bool visit = f->may_break(2, a.seq, a.mean) || f->may_break(2, b.seq, b.mean);
    const double got = pair_kinetics(f, 1.0, sigma, 2, 2, a, b, de);
    failing += (got < 1.0);
    if (!visit) {
      skipped++;
      ASSERT_EQ(got, 1.0) << "pair " << n << " phi " << phi(ta, tb);
    }
    if (n % 4 == 3) far++;
  }
  EXPECT_GT(failing, 3000);       // both sides of the surface are sampled
  EXPECT_GT(skipped, far / 2);    // most pairs well inside are skipped
}

// The staged step applies each pair's trial force in the increment pass and, after the radial
// return, only the correction F - F_trial of the pairs that the plastic correction or the bond
// kinetics changed; the virial is tallied the same way. Both must add up to the final pair
// forces: with no ghost automata (one rank, free edges) the pair virial equals sum_i x_i f_i
// exactly (in exact arithmetic), checked at steps where automata yield and links debond. The
// average stress tensor (7) of such a step is made on demand from the final pair records
// (it is output only): sum_i Omega_i sigma^i must be minus the same virial.
TEST(StagedStep, virial_of_trial_plus_corrections_is_that_of_the_final_forces)
{
  Sim sim(MPI_COMM_SELF);
  sim.cmd(hex_block_2d(10, 12, D) + "neighbor 1.0e-4 bin\npair_style mca\npair_coeff * * " +
          repo_dir() +
          "/tests/data/plastic.mca WELD WELD\nfix p all mca/plasticity\n"
          "fix bond all mca/bond\nfix nve all nve/sphere\nfix 2d all enforce2d\n"
          "timestep 1.0e-8\ncompute vir all pressure NULL virial\n"
          "compute s all mca/atom sxx syy\ncompute ss all reduce sum c_s[1] c_s[2]\n"
          "thermo_style custom step pe c_vir[*] f_p[2] f_bond[6] c_ss[*]\nthermo 100\nrun 0");
  const double omega = 0.5 * std::sqrt(3.0) * D * D * D;    // hexagonal cell, thickness d
  const double area0 = sim.eval("f_bond[6]");
  // uniaxial compression along y at 2000 1/s, lateral expansion at half the rate
  const double L[3][3] = {{1000.0, 0, 0}, {0, -2000.0, 0}, {0, 0, 0}};
  affine_motion(sim, 2, L);
  int checked = 0;
  for (int stage = 0; stage < 8; stage++) {
    sim.cmd("run 100 post no");
    if (!(sim.eval("f_p[2]") > 0.0)) continue;    // no automaton yields in this step
    const auto x = sim.gather("x", 3), f = sim.gather("f", 3);
    double w[3] = {0.0, 0.0, 0.0}, scale = 0.0;    // xx, yy, xy
    for (size_t i = 0; i < x.size() / 3; i++) {
      w[0] += x[3 * i] * f[3 * i];
      w[1] += x[3 * i + 1] * f[3 * i + 1];
      w[2] += x[3 * i] * f[3 * i + 1];
      scale += std::fabs(x[3 * i] * f[3 * i]) + std::fabs(x[3 * i + 1] * f[3 * i + 1]);
    }
    const double vol = sim.eval("vol");
    const double got[3] = {sim.eval("c_vir[1]") * vol, sim.eval("c_vir[2]") * vol,
                           sim.eval("c_vir[4]") * vol};
    for (int k = 0; k < 3; k++)
      EXPECT_NEAR(got[k], w[k], 1.0e-12 * scale) << "component " << k << " stage " << stage;
    const double t[2] = {sim.eval("c_ss[1]") * omega, sim.eval("c_ss[2]") * omega};
    for (int k = 0; k < 2; k++)
      EXPECT_NEAR(t[k], -got[k], 1.0e-12 * scale) << "tensor component " << k << " stage " << stage;
    checked++;
  }
  EXPECT_GE(checked, 3);                              // plastic flow in the checked steps
  EXPECT_LT(sim.eval("f_bond[6]"), 0.999 * area0);    // and links debonding
  end_motion(sim);
}

// The store's pair counts and areas (nlink, ncontact, damage) are made on demand from the
// pairs of the last step, not in the force passes. A bar in tension breaks its links; at each
// check the counts a compute reads after a run of many unobserved steps must be those of the
// current records: the same as the recount of the setup of a following `run 0`, which makes
// them from the final k_link of every pair again. (Counts left from an earlier step, or made
// before the bond kinetics of the step, differ while links break.)
TEST(PairCounts, on_demand_counts_are_those_of_the_current_pairs)
{
  Sim sim(MPI_COMM_SELF);
  sim.cmd(block(2));
  sim.cmd("compute c all mca/atom nlink ncontact damage\n"
          "compute cs all reduce sum c_c[1] c_c[2] c_c[3]\n"
          "thermo_style custom step c_cs[1] c_cs[2] c_cs[3]\nthermo 100000");
  const double L[3][3] = {{-NU / (1 - NU) * 50.0, 0, 0}, {0, 50.0, 0}, {0, 0, 0}};
  affine_motion(sim, 2, L);
  sim.cmd("run 0");
  const double nlink0 = sim.eval("c_cs[1]");
  ASSERT_GT(nlink0, 0.0);
  int changed = 0;
  double last = nlink0;
  for (int n = 0; n < 20; n++) {
    sim.cmd("run 300");
    const double a[3] = {sim.eval("c_cs[1]"), sim.eval("c_cs[2]"), sim.eval("c_cs[3]")};
    sim.cmd("run 0");
    const double b[3] = {sim.eval("c_cs[1]"), sim.eval("c_cs[2]"), sim.eval("c_cs[3]")};
    for (int k = 0; k < 3; k++) EXPECT_EQ(a[k], b[k]) << "column " << k << " at check " << n;
    if (a[0] != last) changed++;
    last = a[0];
  }
  // links broke over several checks, so stale counts would have shown
  EXPECT_GE(changed, 3);
  EXPECT_LT(last, nlink0);
}

// A fresh weld under moderate tension (doc/fix_mca_bond.rst, "Ligament traction"): two blocks
// pressed and sheared plastically until their joint is partly linked (k_link ~ 0.2), then
// pulled: at a bulk tension of about 100 MPa, a quarter of the links' strength, every fresh
// link holds, judged on its own traction (the earlier rule, the pair tensor / k_link, started
// to debond them at that load: k_link 0.200 -> 0.177); pulled on beyond the strength, the
// joint breaks.
TEST(Fracture, fresh_weld_holds_under_moderate_tension)
{
  Sim sim(MPI_COMM_SELF);
  joint_blocks(sim, "FRESH");
  sim.cmd("compute s all mca/atom syy damage\n"
          "compute sj joint reduce ave c_s[2]\ncompute sb bulk reduce ave c_s[1]\n"
          "thermo_style custom step c_sj c_sb f_bond[3] f_bond[4]\nthermo 100000\nrun 0");
  const double rate = 100.0;
  const int per = static_cast<int>(1.0e-4 / (rate * 2.0e-8) + 0.5);    // 1e-4 strain
  // press (elastic, about 440 MPa), then shear plastically until the joint is partly linked
  double L[3][3] = {{-rate, 0, 0}, {0, -rate, 0}, {0, 0, 0}};
  affine_motion(sim, 2, L);
  sim.cmd("run " + std::to_string(45 * per));
  end_motion(sim);
  double S[3][3] = {{0, 0.5 * rate, 0}, {0.5 * rate, 0, 0}, {0, 0, 0}};
  affine_motion(sim, 2, S);
  double k = 0.0;
  for (int n = 0; n < 200 && k < 0.2; n++) {
    sim.cmd("run " + std::to_string(per));
    k = -2.0 * sim.eval("c_sj");    // mean k_link across the joint (see V7)
  }
  end_motion(sim);
  const double formed = sim.eval("f_bond[4]");
  ASSERT_GT(formed, 15.0);
  ASSERT_GT(k, 0.15);
  ASSERT_LT(k, 0.4);
  // pull (biaxial) until the bulk carries about 100 MPa of tension
  double T[3][3] = {{rate, 0, 0}, {0, rate, 0}, {0, 0, 0}};
  affine_motion(sim, 2, T);
  double sb = -1.0e30;
  for (int n = 0; n < 600 && sb < 1.0e8; n++) {
    sim.cmd("run " + std::to_string(per / 4));
    sb = sim.eval("c_sb");
  }
  const double k_pulled = -2.0 * sim.eval("c_sj"), broken = sim.eval("f_bond[3]");
  std::printf("[ fresh weld ] %g pairs formed, joint k_link %.3f; pulled to %.4g Pa in the bulk: "
              "k_link %.3f, links broken %g\n",
              formed, k, sb, k_pulled, broken);
  EXPECT_GT(sb, 0.9e8);
  EXPECT_EQ(broken, 0.0);
  EXPECT_NEAR(k_pulled, k, 1.0e-12);
  // on, beyond the links' strength: the joint breaks
  sim.cmd("run " + std::to_string(60 * per));
  std::printf("[ fresh weld ] pulled on to %.4g Pa: links broken %g\n", sim.eval("c_sb"),
              sim.eval("f_bond[3]"));
  EXPECT_GT(sim.eval("f_bond[3]"), 0.0);
}
