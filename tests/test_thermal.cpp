// Heat in pair mca (fix mca/thermal, doc/Howto_mca.rst, "Heat"): conduction against Fourier's
// law (a held linear profile is steady and carries kappa g A) and against the erf solution of
// a temperature step, on the hex, square, fcc and sc packings; the heat of plastic work and of
// Coulomb slip against the work done; the heat balance with convection.
#include "mca_test.h"

#include <cmath>
#include <cstdio>

using namespace mca_test;

namespace {

const double D = 1.0e-3;
const double KAPPA = 130.0, RHO = 2780.0, CP = 900.0;    // AL of tests/data/thermal.mca
const double ALPHA = KAPPA / (RHO * CP);

std::string thermal_file()
{
  return repo_dir() + "/tests/data/thermal.mca";
}

// a bar along x, periodic across (no free surface along the bar): ncol lattice cells long.
// Returns the commands; dx: the spacing of the automata's columns along x; omega: the cell
// volume. The automata stand still (no integrator): dt = 1 ms is stable for the heat
// (mass_scale makes it so for the pair; heat uses the material's own density).
struct Bar {
  std::string cmds;
  double dx, omega;
  int dim;
};

Bar bar(const std::string &lattice, int ncells)
{
  Bar b;
  const std::string n = std::to_string(ncells);
  std::string head = "units si\nboundary s p p\natom_style sphere\natom_modify map array\n"
                     "comm_modify vel yes\nfix tp all property/atom temperature heatflow ghost "
                     "yes\n";
  if (lattice == "hex") {
    b = {"dimension 2\n" + head + "lattice hex " + num(D) + "\nregion box block 0 " + n +
             " 0 2 -0.5 0.5\n",
         0.5 * D, 0.5 * std::sqrt(3.0) * D * D * D, 2};
  } else if (lattice == "square") {
    b = {"dimension 2\n" + head + "lattice sq " + num(D) + "\nregion box block 0 " + n +
             " 0 4 -0.5 0.5\n",
         D, D * D * D, 2};
  } else if (lattice == "fcc") {
    const double a = D * std::sqrt(2.0);
    b = {"dimension 3\n" + head + "lattice fcc " + num(a) + "\nregion box block 0 " + n +
             " 0 2 0 2\n",
         0.5 * a, D * D * D / std::sqrt(2.0), 3};
  } else {
    b = {"dimension 3\n" + head + "lattice sc " + num(D) + "\nregion box block 0 " + n +
             " 0 3 0 3\n",
         D, D * D * D, 3};
  }
  b.cmds += "create_box 2 box\ncreate_atoms 1 box\nset type 1 diameter " + num(D) +
      "\npair_style mca packing " + lattice + " mass_scale 1e9\npair_coeff * * " + thermal_file() +
      " AL AL\ntimestep 1.0e-3\n";
  return b;
}

// cross-section of the bar (2D: thickness d)
double section(Sim &sim, int dim)
{
  return sim.eval("ly") * (dim == 2 ? D : sim.eval("lz"));
}

class Conduction : public ::testing::TestWithParam<const char *> {};

// A linear profile T = T1 - g x held at the two columns of each end is the steady state of
// the interior (each automaton's pairs' flows cancel by symmetry) and carries kappa g A
// through the bar: the closure identity of the cell makes the pairs' conductances Fourier's
// law with the input conductivity exactly.
TEST_P(Conduction, steady_linear_profile_is_fourier)
{
  const std::string lattice = GetParam();
  Sim sim(MPI_COMM_SELF);
  Bar b = bar(lattice, lattice == "fcc" ? 14 : 20);
  sim.cmd(b.cmds);
  const double x0 = sim.eval("bound(all,xmin)"), x1 = sim.eval("bound(all,xmax)");
  const double T1 = 400.0, T2 = 300.0, g = (T1 - T2) / (x1 - x0);
  auto Tof = [&](double x) {
    return T1 - g * (x - x0);
  };
  std::string fixed;
  for (int k = 0; k < 4; k++) {
    const double xc = (k < 2) ? x0 + k * b.dx : x1 - (3 - k) * b.dx;
    const std::string id = "h" + std::to_string(k);
    sim.cmd("region " + id + " block " + num(xc - 0.25 * b.dx) + " " + num(xc + 0.25 * b.dx) +
            " INF INF INF INF units box\ngroup " + id + " region " + id);
    fixed += " fixed " + id + " " + num(Tof(xc));
  }
  sim.cmd("group right union h2 h3\nvariable Tlin atom " + num(T1) + "-" + num(g) + "*(x-" +
          num(x0) + ")\nset group all temperature v_Tlin\nfix th all mca/thermal" + fixed +
          "\ncompute T all property/atom temperature heatflow\ncompute qr right reduce sum c_T[2]\n"
          "variable dT atom abs(c_T[1]-v_Tlin)\ncompute dmax all reduce max v_dT\n"
          "thermo_style custom step c_qr c_dmax\nrun 200");
  const double flux = sim.eval("c_qr"), want = KAPPA * g * section(sim, b.dim);
  const double dmax = sim.eval("c_dmax");
  std::printf("[ steady %s ] flux into the cold end %.8g W, kappa g A %.8g W (%+.2e), largest "
              "|T - T_linear| %.2e K after 200 steps\n",
              lattice.c_str(), flux, want, flux / want - 1, dmax);
  EXPECT_NEAR(flux / want, 1.0, 0.01);
  EXPECT_LT(dmax, 1.0e-9 * (T1 - T2));
}

// A step T1 | T2 between two columns in the middle of the bar spreads as
// T = (T1 + T2)/2 + (T2 - T1)/2 erf((x - x0) / (2 sqrt(alpha t))); at sqrt(alpha t) = 4 d every
// automaton is within 2% of the step of it. The heat content stays the same (to round-off).
TEST_P(Conduction, temperature_step_spreads_as_erf)
{
  const std::string lattice = GetParam();
  Sim sim(MPI_COMM_SELF);
  Bar b = bar(lattice, lattice == "fcc" ? 28 : 40);
  sim.cmd(b.cmds);
  const double xmid = 0.5 * (sim.eval("bound(all,xmin)") + sim.eval("bound(all,xmax)"));
  // between two columns
  const double x0 = (std::floor(xmid / b.dx) + 0.5) * b.dx;
  const double T1 = 500.0, T2 = 300.0;
  const double t = 16.0 * D * D / ALPHA;
  const int nsteps = static_cast<int>(std::lround(t / 1.0e-3));
  sim.cmd("variable T0 atom " + num(T1) + "+(x>" + num(x0) + ")*" + num(T2 - T1) +
          "\nset group all temperature v_T0\nfix th all mca/thermal\n"
          "thermo_style custom step f_th[10]\nrun 0");
  const double h0 = sim.eval("f_th[10]");
  sim.cmd("run " + std::to_string(nsteps));
  const double tt = nsteps * 1.0e-3;
  const auto T = sim.gather("temperature");
  const auto x = sim.gather("x", 3);
  double worst = 0.0;
  for (size_t i = 0; i < T.size(); i++) {
    const double xi = x[3 * i];
    const double want =
        0.5 * (T1 + T2) + 0.5 * (T2 - T1) * std::erf((xi - x0) / (2.0 * std::sqrt(ALPHA * tt)));
    worst = std::max(worst, std::fabs(T[i] - want) / (T1 - T2));
  }
  const double h1 = sim.eval("f_th[10]");
  std::printf("[ erf %s ] sqrt(alpha t) = %.3f d after %d steps: largest |T - erf| = %.3f%% of "
              "the step; heat content %.10g -> %.10g J\n",
              lattice.c_str(), std::sqrt(ALPHA * tt) / D, nsteps, 100 * worst, h0, h1);
  EXPECT_LT(worst, 0.02);
  EXPECT_NEAR(h1, h0, 1.0e-9 * std::fabs(h0));
}

INSTANTIATE_TEST_SUITE_P(Packing, Conduction, ::testing::Values("hex", "square", "fcc", "sc"));

// the heat content sum rho c Omega (T - T0) of the automata, from their temperatures
double heat_content(Sim &sim, double omega, double T0)
{
  double h = 0.0;
  for (double T : sim.gather("temperature")) h += RHO * CP * omega * (T - T0);
  return h;
}

}    // namespace

// Adiabatic plastic heating: a block set stretching by its initial velocity yields (mass
// scaled 25 times: heat uses the physical density); its heat content is beta times the plastic
// dissipation exactly, and within 1% beta times the J2 work sigma_pl d eps_pl; the rest,
// (1 - beta) W_pl, is the fix's cold work.
TEST(Heat, adiabatic_plastic_heating_is_beta_w_pl)
{
  const double beta = 0.85, T0 = 300.0;
  Sim sim(MPI_COMM_SELF);
  sim.cmd(hex_block_2d(12, 25, D) +
          "fix tp all property/atom temperature heatflow ghost yes\n"
          "neighbor 1.0e-4 bin\npair_style mca mass_scale 25\npair_coeff * * " +
          thermal_file() +
          " ALPL ALPL\nfix plast all mca/plasticity\nfix th all mca/thermal T0 300\n"
          "fix 1 all nve/sphere\nfix 2 all enforce2d\ntimestep 5.0e-8\n"
          "variable yc equal 0.5*(bound(all,ymin)+bound(all,ymax))\n"
          "variable vy atom 800.0*(y-${yc})\nvelocity all set NULL v_vy NULL units box\n"
          "compute en all mca/energy\nthermo_style custom step c_en[2] f_plast f_th[1] f_th[5]\n"
          "run 4000");
  const double wdis = sim.eval("c_en[2]"), wj2 = sim.eval("f_plast");
  const double h = heat_content(sim, 0.5 * std::sqrt(3.0) * D * D * D, T0);
  const double dT = h / (RHO * CP * sim.eval("count(all)") * 0.5 * std::sqrt(3.0) * D * D * D);
  std::printf("[ adiabatic heating ] plastic dissipation %.6g J, J2 work %.6g J, heat content "
              "%.6g J = beta x %.6g J (dissipation %+.2e, J2 work %+.3f%%), mean dT %.4g K; cold "
              "work %.5g J\n",
              wdis, wj2, h, h / beta, h / (beta * wdis) - 1, 100 * (h / (beta * wj2) - 1), dT,
              sim.eval("f_th[5]"));
  EXPECT_GT(dT, 0.1);    // (plastic strains of order 1%: a fraction of a kelvin)
  EXPECT_NEAR(h / (beta * wdis), 1.0, 1.0e-9);
  EXPECT_NEAR(h / (beta * wj2), 1.0, 0.01);
  EXPECT_NEAR(sim.eval("f_th[1]"), beta * wdis, 1.0e-9 * wdis);
  EXPECT_NEAR(sim.eval("f_th[5]"), (1 - beta) * wdis, 1.0e-9 * wdis);
}

// Frictional heating: a block pressed on another and slid over it (the Coulomb slip of
// Dissipation.coulomb_slip_work_is_mu_N_x) heats the automata by mu N x (1%); the contact
// conductance passes heat across the interface without changing the total.
TEST(Heat, frictional_heating_is_mu_N_x)
{
  const double mu = 0.3, p = 1.0e7, T0 = 300.0;
  Sim sim(MPI_COMM_SELF);
  const double fy = -p * D * D;
  sim.cmd(slip_rig(D, p, thermal_file(), "AL",
                   "fix tp all property/atom temperature heatflow ghost yes\n",
                   "fix th all mca/thermal T0 300\n"));
  const double x0 = sim.eval("xcm(top,x)"), b0 = sim.eval("xcm(block,x)");
  const double h0 = heat_content(sim, D * D * D, T0), ht0 = sim.eval("f_th[2]");
  sim.cmd("run 20000");
  const double slip = (sim.eval("xcm(top,x)") - x0) - (sim.eval("xcm(block,x)") - b0);
  const double N = -fy * sim.eval("count(top)");
  const double h = heat_content(sim, D * D * D, T0) - h0, want = mu * N * slip;
  std::printf("[ friction heat ] heat %.6g J over a slip of %.4g m under N = %.4g N: mu N x = "
              "%.6g J (%+.3f%%); the fix's friction heat %.6g J\n",
              h, slip, N, want, 100 * (h / want - 1), sim.eval("f_th[2]") - ht0);
  EXPECT_NEAR(h / want, 1.0, 0.01);
  // (the fix's tally against the temperatures' content: equal to the round-off of 5e-4 K
  // rises on 300 K, 1e-13 K / 5e-4 K per automaton)
  EXPECT_NEAR(sim.eval("f_th[2]") - ht0, h, 1.0e-7 * h);
}

// Convection: a hot block cools through its free surface, h A (T - T_inf); the surface area
// of each automaton is the length of its missing face vector: one face d^2 on a side of a
// square block, sqrt(2) d^2 at a corner. At the first step the block loses h A (T0 - T_inf);
// heat lost + heat content stays zero over the run.
TEST(Heat, convection_balances)
{
  Sim sim(MPI_COMM_SELF);
  sim.cmd("units si\ndimension 2\nboundary s s p\natom_style sphere\natom_modify map array\n"
          "comm_modify vel yes\nfix tp all property/atom temperature heatflow ghost yes\n"
          "lattice sq " +
          num(D) +
          "\nregion box block 0 10 0 6 -0.5 0.5\ncreate_box 2 box\ncreate_atoms 1 box\n"
          "set type 1 diameter " +
          num(D) + "\npair_style mca packing square mass_scale 1e9\npair_coeff * * " +
          thermal_file() +
          " AL AL\ntimestep 1.0e-3\nfix th all mca/thermal T0 400 boundary all 5.0e4 300\n"
          "compute T all property/atom heatflow\ncompute q all reduce sum c_T\n"
          "thermo_style custom step c_q f_th[6] f_th[10]\nrun 1");
  const double nx = std::round((sim.eval("bound(all,xmax)") - sim.eval("bound(all,xmin)")) / D) + 1;
  const double ny = std::round((sim.eval("bound(all,ymax)") - sim.eval("bound(all,ymin)")) / D) + 1;
  const double area = (2 * (nx - 2) + 2 * (ny - 2) + 4 * std::sqrt(2.0)) * D * D;
  const double want = -5.0e4 * area * 100.0;
  const double got = sim.eval("c_q");
  std::printf("[ convection ] first-step heat flow %.6g W, -h A (T - T_inf) %.6g W (%+.2e)\n", got,
              want, got / want - 1);
  EXPECT_NEAR(got / want, 1.0, 1.0e-9);
  sim.cmd("run 500");
  const double lost = sim.eval("f_th[6]"), content = sim.eval("f_th[10]");
  std::printf("[ convection ] after 501 steps: lost %.8g J, content %.8g J, sum %.3e J\n", lost,
              content, lost + content);
  EXPECT_GT(lost, 0.0);
  EXPECT_NEAR(lost + content, 0.0, 1.0e-9 * lost);
}

// Heat without softening leaves the mechanics alone: a yielding block of a softening material
// (ALJC at 650 K, where softening halves its flow stress), with fix mca/thermal softening no,
// moves bitwise as the same block without the fix (and with softening it does not).
TEST(Heat, without_softening_the_mechanics_is_unchanged)
{
  std::vector<double> x[3];
  const char *fix[3] = {"", "fix th all mca/thermal softening no\n", "fix th all mca/thermal\n"};
  for (int with_heat = 0; with_heat < 3; with_heat++) {
    Sim sim(MPI_COMM_SELF);
    sim.cmd(hex_block_2d(12, 25, D) +
            "fix tp all property/atom temperature heatflow ghost yes\nset group all temperature "
            "650\nneighbor 1.0e-4 bin\npair_style mca\npair_coeff * * " +
            thermal_file() +
            " ALJC ALJC\nfix plast all mca/plasticity\nfix 1 all nve/sphere\nfix 2 all "
            "enforce2d\ntimestep 1.0e-8\nvariable yc equal 0.5*(bound(all,ymin)+bound(all,ymax))\n"
            "variable vy atom 4000.0*(y-${yc})\nvelocity all set NULL v_vy NULL units box\n" +
            fix[with_heat] + "run 2000");
    x[with_heat] = sim.gather("x", 3);
    if (with_heat == 1) {
      std::printf("[ no softening ] plastic heat %.5g J, max T %.6g K\n", sim.eval("f_th[1]"),
                  sim.eval("f_th[8]"));
      EXPECT_GT(sim.eval("f_th[1]"), 0.0);
    }
  }
  ASSERT_EQ(x[0].size(), x[1].size());
  for (size_t k = 0; k < x[0].size(); k++) ASSERT_EQ(x[0][k], x[1][k]) << "coordinate " << k;
  double moved = 0.0;
  for (size_t k = 0; k < x[0].size(); k++) moved = std::max(moved, std::fabs(x[2][k] - x[0][k]));
  std::printf("[ no softening ] with softening the block differs by up to %.3g m\n", moved);
  EXPECT_GT(moved, 1.0e-9);
}
