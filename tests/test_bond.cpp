// fix mca/bond (spec section 4, "Fracture (9)", V5): the Drucker-Prager strength of linked
// pairs in uniaxial tension and compression, kinetic debonding, and a crack that carries no
// tension but carries compression. All automata follow an exact affine motion (fix move) whose
// interior stress is uniaxial, so the pair law is checked without localisation.
#include "mca_test.h"

#include <cmath>
#include <cstdio>

using namespace mca_test;

namespace {

const double NU = 0.33, ST = 2.0e8, SC = 4.0e8, EPS_MAX = 0.001;

struct Trace {
  double peak = 0.0;              // largest |axial stress| of the interior
  double k_at_peak = 0.0;         // mean link fraction there
  std::vector<double> s, k, e;    // per sample: axial stress, 1 - damage, eps_eq
};

// affine uniaxial-stress motion of a block along y (2D) or z (3D) at strain rate 'rate'
// (sign: tension > 0), lateral strain -nu_eff times the axial one; samples every 'every' steps
Trace affine(Sim &sim, int dim, double rate, int nsteps, int every, bool define = true)
{
  const double d = 1.0e-3;
  const double nu_eff = (dim == 2) ? NU / (1 - NU) : NU;
  const char *ax = (dim == 2) ? "y" : "z";
  const char *c[3] = {"x", "y", "z"};
  double cen[3], lo[3], hi[3];
  for (int k = 0; k < dim; k++) {
    lo[k] = sim.eval(std::string("bound(all,") + c[k] + "min)");
    hi[k] = sim.eval(std::string("bound(all,") + c[k] + "max)");
    cen[k] = 0.5 * (lo[k] + hi[k]);
  }
  sim.cmd("fix x0 all store/state 0 x y z");
  for (int k = 0; k < 3; k++) {
    double r = 0.0;
    if (k < dim) r = (c[k] == std::string(ax)) ? rate : -nu_eff * rate;
    sim.cmd(std::string("variable d") + c[k] + " atom " + num(r) + "*time*(f_x0[" +
            std::to_string(k + 1) + "]-" + num(k < dim ? cen[k] : 0.0) + ")\nvariable v" + c[k] +
            " atom " + num(r) + "*(f_x0[" + std::to_string(k + 1) + "]-" +
            num(k < dim ? cen[k] : 0.0) + ")");
  }
  if (define) {
    std::string rin = "region rin block ";
    for (int k = 0; k < 3; k++)
      rin += (k < dim) ? num(lo[k] + 2.1 * d) + " " + num(hi[k] - 2.1 * d) + " " : "INF INF ";
    sim.cmd(rin + "units box\ngroup inner region rin\ncompute s all mca/atom s" +
            std::string(ax) + ax +
            " damage eps_eq\ncompute si inner reduce ave c_s[1] c_s[2] c_s[3]\n"
            "thermo_style custom step c_si[1] c_si[2]\nthermo 100000");
  }
  sim.cmd(std::string("fix mv all move variable v_dx v_dy ") + (dim == 2 ? "NULL" : "v_dz") +
          " v_vx v_vy " + (dim == 2 ? "NULL" : "v_vz") + "\nrun 0");
  Trace t;
  for (int n = 0; n < nsteps; n += every) {
    sim.cmd("run " + std::to_string(every));
    const double s = sim.eval("c_si[1]"), k = 1.0 - sim.eval("c_si[2]"), e = sim.eval("c_si[3]");
    t.s.push_back(s);
    t.k.push_back(k);
    t.e.push_back(e);
    if (std::fabs(s) > t.peak) {
      t.peak = std::fabs(s);
      t.k_at_peak = k;
    }
  }
  return t;
}

std::string block(int dim)
{
  const std::string setup = (dim == 2) ? hex_block_2d(10, 12, 1.0e-3) : fcc_block_3d(4, 4, 4, 1.0e-3);
  return setup + "neighbor 1.0e-4 bin\npair_style mca\npair_coeff * * " + repo_dir() +
      "/tests/data/plastic.mca FRAC FRAC\nfix bond all mca/bond\ntimestep 2.0e-8\n";
}

// spec V5: uniaxial strength from the criterion; 2D plane strain has sigma_zz = nu sigma_yy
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
  sim.cmd(block(dim));
  // failure strain ~ 3e-3-6e-3 at 50/s: ~3000-6000 steps of 2e-8 s
  const Trace t = affine(sim, dim, sign * 50.0, 8000, 20);
  const double sf = strength(dim, sign > 0);
  std::printf("[ V5 %dD %s ] peak interior stress %.5g Pa, criterion %.5g Pa (%+.2f%%); k_link "
              "there %.4f, at the end %.4f\n",
              dim, sign > 0 ? "tension" : "compression", t.peak, sf, 100 * (t.peak / sf - 1),
              t.k_at_peak, t.k.back());
  EXPECT_NEAR(t.peak / sf, 1.0, 0.05);
  EXPECT_EQ(t.k.back(), 0.0);    // fully debonded
  if (sign > 0) {
    EXPECT_EQ(sim.eval("f_bond[5]"), 0.0);    // no linked pair left in the whole block
    EXPECT_GT(sim.eval("f_bond[3]"), 100.0);
  }
}

}    // namespace

TEST(Fracture, V5_2d_tension) { check_strength(2, +1); }
TEST(Fracture, V5_2d_compression) { check_strength(2, -1); }
TEST(Fracture, V5_3d_tension) { check_strength(3, +1); }
TEST(Fracture, V5_3d_compression) { check_strength(3, -1); }

// kinetic debonding: past the criterion k_link falls linearly in eps_eq with slope 1/eps_max
TEST(Fracture, kinetics_slope)
{
  Sim sim(MPI_COMM_SELF);
  sim.cmd(block(2));
  const Trace t = affine(sim, 2, 50.0, 8000, 20);
  // samples strictly inside the debonding interval: 0.1 < k < 0.9
  double e0 = 0, k0 = 0, e1 = 0, k1 = 0;
  bool have0 = false;
  for (size_t n = 0; n < t.k.size(); n++) {
    if (t.k[n] < 0.9 && t.k[n] > 0.1) {
      if (!have0) {
        e0 = t.e[n];
        k0 = t.k[n];
        have0 = true;
      }
      e1 = t.e[n];
      k1 = t.k[n];
    }
  }
  ASSERT_TRUE(have0);
  ASSERT_GT(e1 - e0, 0.0);
  const double slope = -(k1 - k0) / (e1 - e0);
  std::printf("[ kinetics ] d k_link / d eps_eq = %.5g, 1/eps_max = %.5g (%+.3f%%)\n", slope,
              1 / EPS_MAX, 100 * (slope * EPS_MAX - 1));
  EXPECT_NEAR(slope * EPS_MAX, 1.0, 0.01);
}

// after the crack: no tension, but compression is carried (contact)
TEST(Fracture, crack_carries_compression_not_tension)
{
  Sim sim(MPI_COMM_SELF);
  sim.cmd(block(2));
  Trace t = affine(sim, 2, 50.0, 8000, 20);
  ASSERT_EQ(t.k.back(), 0.0);
  const double s_broken = t.s.back();
  // reverse: the same motion back and beyond, into compression
  sim.cmd("unfix mv\nunfix x0");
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
