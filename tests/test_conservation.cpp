// V8 conservation (doc/Howto_mca.rst): Newton's third law, linear and angular momentum of an
// isolated undamped elastic block, energy drift.
#include "mca_test.h"

#include <cmath>
#include <cstdio>

using namespace mca_test;

namespace {

const double D = 1.0e-3;

// free 2D or 3D block with a smooth, deterministic velocity and spin field
void free_block(Sim &sim, int dim)
{
  if (dim == 2)
    sim.cmd(hex_block_2d(16, 16, D));
  else
    sim.cmd(fcc_block_3d(4, 4, 4, D));
  sim.cmd("pair_style mca\npair_coeff * * " + repo_dir() +
          "/tests/data/elastic.mca NU33 NU33\n"
          "fix 1 all nve/sphere\ntimestep 1.0e-8\n"
          "variable vx atom 0.5*sin(id*0.7)\nvariable vy atom 0.5*cos(id*1.3)\n"
          "variable vz atom " +
          std::string(dim == 2 ? "0.0" : "0.5*sin(id*2.1)") +
          "\n"
          "variable wz atom 300*sin(id*0.3)\n"
          "velocity all set v_vx v_vy " +
          std::string(dim == 2 ? "NULL" : "v_vz") +
          " units box\nset group all omega 0 0 v_wz\n"
          "compute rot all erotate/sphere\nthermo_style custom step pe ke c_rot\nthermo_modify "
          "norm no");
  if (dim == 2) sim.cmd("fix 2 all enforce2d");
}

struct Momenta {
  double P[3], L[3];
};

Momenta momenta(Sim &sim)
{
  const auto x = sim.gather("x", 3), v = sim.gather("v", 3), w = sim.gather("omega", 3);
  const auto m = sim.gather("rmass"), r = sim.gather("radius");
  Momenta out = {{0, 0, 0}, {0, 0, 0}};
  for (size_t i = 0; i < m.size(); i++) {
    const double *xi = &x[3 * i], *vi = &v[3 * i], *wi = &w[3 * i];
    const double I = 0.4 * m[i] * r[i] * r[i];    // fix nve/sphere: solid sphere
    for (int d = 0; d < 3; d++) out.P[d] += m[i] * vi[d];
    out.L[0] += m[i] * (xi[1] * vi[2] - xi[2] * vi[1]) + I * wi[0];
    out.L[1] += m[i] * (xi[2] * vi[0] - xi[0] * vi[2]) + I * wi[1];
    out.L[2] += m[i] * (xi[0] * vi[1] - xi[1] * vi[0]) + I * wi[2];
  }
  return out;
}

}    // namespace

class Conservation : public ::testing::TestWithParam<int> {};

TEST_P(Conservation, V8_third_law_momentum_angular_momentum)
{
  const int dim = GetParam();
  Sim sim(MPI_COMM_SELF);
  free_block(sim, dim);
  sim.cmd("run 0");
  const Momenta m0 = momenta(sim);
  sim.cmd("run 2000");
  // Newton's third law: the forces sum to zero to round-off
  const auto f = sim.gather("f", 3);
  double fsum[3] = {0, 0, 0}, fabs_sum = 0;
  for (size_t i = 0; i < f.size(); i++) {
    fsum[i % 3] += f[i];
    fabs_sum += std::fabs(f[i]);
  }
  ASSERT_GT(fabs_sum, 0.0);
  for (int d = 0; d < 3; d++) EXPECT_LT(std::fabs(fsum[d]), 1e-13 * fabs_sum) << "axis " << d;
  const auto t = sim.gather("torque", 3);
  double tabs = 0;
  for (double ti : t) tabs += std::fabs(ti);
  const Momenta m1 = momenta(sim);
  double pscale = 0, lscale = 0;
  for (int d = 0; d < 3; d++) {
    pscale += std::fabs(m0.P[d]);
    lscale += std::fabs(m0.L[d]);
  }
  const auto mass = sim.gather("rmass");
  double ptyp = 0;
  for (double mi : mass) ptyp += mi * 0.5;    // |v| ~ 0.5 m/s
  for (int d = 0; d < 3; d++) {
    EXPECT_LT(std::fabs(m1.P[d] - m0.P[d]), 1e-12 * ptyp) << "P axis " << d;
    EXPECT_LT(std::fabs(m1.L[d] - m0.L[d]), 1e-10 * ptyp * 1.6e-2) << "L axis " << d;
  }
  if (world_rank() == 0)
    std::printf(
        "[ V8 %dD ] |sum f|/sum|f| = %.2e, dP = %.2e, dL = %.2e (kg m^2/s), sum|torque| = %.3g\n",
        dim, std::fabs(fsum[0]) / fabs_sum, std::fabs(m1.P[0] - m0.P[0]),
        std::fabs(m1.L[2] - m0.L[2]), tabs);
}

// The stored energy is a function of the current state (doc/Howto_mca.rst, "Energy"), exact
// for uniform fields; in this lattice-scale velocity field it exceeds the path integral of the
// pair work by about 2% of the stored energy, a bias that sets in with the deformation (E0 is
// the undeformed start, where the two agree) and then stays. Measured: first sample +0.9% (2D),
// +1.2% (3D) of E0, then flat to +-0.15%: the dynamics conserve energy, without drift.
TEST_P(Conservation, V8_energy_drift_without_dissipation)
{
  const int dim = GetParam();
  Sim sim(MPI_COMM_SELF);
  free_block(sim, dim);
  sim.cmd("variable etot equal pe+ke+c_rot\nrun 0");
  const double e0 = sim.eval("v_etot");
  double emax = 0.0, emin = 0.0, e1 = 0.0, pemax = 0;
  for (int k = 0; k < 20; k++) {
    sim.cmd("run 250");
    const double e = sim.eval("v_etot");
    if (k == 0) e1 = emax = emin = e;
    emax = std::max(emax, e);
    emin = std::min(emin, e);
    pemax = std::max(pemax, sim.eval("pe"));
  }
  const double drift = (emax - emin) / e0;
  if (world_rank() == 0)
    std::printf("[ V8 %dD ] energy: E0 = %.6g J, max pe = %.3g J, first sample %+.3f%% of E0, then "
                "(max-min)/E0 = %.3e over 4750 steps\n",
                dim, e0, pemax, 100 * (e1 / e0 - 1), drift);
  ASSERT_GT(pemax, 0.05 * e0) << "the block must actually deform";
  EXPECT_LT(std::fabs(e1 / e0 - 1), 0.02);
  EXPECT_LT(drift, 0.005);
}

INSTANTIATE_TEST_SUITE_P(Dim, Conservation, ::testing::Values(2, 3));
