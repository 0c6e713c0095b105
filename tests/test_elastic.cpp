// Elastic validation of pair_style mca (doc/Howto_mca.rst): V1 elastic isotropy, V2 P-wave speed,
// V3 simple shear and rotations, rigid rotation.
#include "mca_test.h"

#include <cmath>
#include <cstdio>

using namespace mca_test;

namespace {

struct Moduli {
  double E, nu;
};

const double E_IN = 72.0e9;

std::string material_for(double nu)
{
  if (nu == 0.20) return "NU20";
  if (nu == 0.33) return "NU33";
  return "NU45";
}

// Quasi-static uniaxial compression (0.1%, free lateral faces): interior E and nu from the
// mean stress of the core automata and the displacement of interior rows (as in
// tools/mca2d_proto.py). 2D returns the plane-strain values.
// lattice: hex (2D), square (2D), fcc (3D), sc (3D); the nearest distance is d
Moduli uniaxial(const std::string &lattice, double nu, MPI_Comm comm = MPI_COMM_SELF)
{
  const double d = 1.0e-3;
  const int dim = (lattice == "hex" || lattice == "square") ? 2 : 3;
  Sim sim(comm);
  int nsteps;
  double dt, gamma;
  std::string axis;    // loading axis
  // block sizes put the measuring rows and columns (1/4 and 3/4 of the extent) on lattice planes
  if (lattice == "hex")
    sim.cmd(hex_block_2d(30, 36, d));
  else if (lattice == "fcc")
    sim.cmd(fcc_block_3d(6, 6, 8, d));
  else if (lattice == "square")
    sim.cmd(square_block_2d(32, 32, d));
  else
    sim.cmd("units si\ndimension 3\nboundary s s s\natom_style sphere\natom_modify map array\n"
            "comm_modify vel yes\nneighbor 0.0001 bin\nlattice sc " +
            num(d) +
            "\nregion box block 0 16 0 16 0 16\ncreate_box 2 box\ncreate_atoms 1 box\n"
            "set type 1 diameter " +
            num(d));
  if (dim == 2) {
    axis = "y";
    nsteps = 40000;
    dt = 1.0e-8;
    gamma = 0.08;
  } else {
    axis = "z";
    nsteps = 16000;
    dt = 1.5e-8;
    gamma = 0.10;
  }
  const std::string m = material_for(nu);
  sim.cmd("pair_style mca\npair_coeff * * " + repo_dir() + "/tests/data/elastic.mca " + m + " " +
          m);
  const std::string lo = "INF", hi = "INF";
  const double zlo = sim.eval("bound(all," + axis + "min)");
  const double zhi = sim.eval("bound(all," + axis + "max)");
  const double c0 = sim.eval("bound(all,xmin)"), c1 = sim.eval("bound(all,xmax)");
  const double W = c1 - c0, H = zhi - zlo;    // extent across and along the load
  const double xc = 0.5 * (c0 + c1), zc = 0.5 * (zlo + zhi);
  auto slab = [&](const std::string &name, double from, double to) {
    std::string r = "region r" + name + " block ";
    for (const char *a : {"x", "y", "z"}) {
      if (axis == a)
        r += num(from) + " " + num(to) + " ";
      else
        r += "INF INF ";
    }
    sim.cmd(r + "units box\ngroup " + name + " region r" + name);
  };
  slab("bot", zlo - d, zlo + 0.4 * d);
  slab("top", zhi - 0.4 * d, zhi + d);
  sim.cmd("group mob subtract all bot top");
  // core: |x - xc| < 0.2 W (and |y - yc| < 0.2 W in 3D), |axis - zc| < 0.2 H
  auto box = [&](const std::string &name, double hz, double zcen, double hx) {
    std::string r = "region r" + name + " block " + num(xc - hx) + " " + num(xc + hx) + " ";
    if (dim == 2)
      r += num(zcen - hz) + " " + num(zcen + hz) + " INF INF";
    else {
      const double yc = 0.5 * (sim.eval("bound(all,ymin)") + sim.eval("bound(all,ymax)"));
      r += num(yc - hx) + " " + num(yc + hx) + " " + num(zcen - hz) + " " + num(zcen + hz);
    }
    sim.cmd(r + " units box\ngroup " + name + " region r" + name);
  };
  box("core", 0.2 * H, zc, 0.2 * W);
  box("row1", 0.45 * d, zlo + 0.25 * H, 0.2 * W);
  box("row2", 0.45 * d, zlo + 0.75 * H, 0.2 * W);
  // columns at 1/4 and 3/4 of the width, within the core's extent in the other directions
  for (int k = 1; k <= 2; k++) {
    const double xk = c0 + (k == 1 ? 0.25 : 0.75) * W;
    std::string r = "region rcol" + std::to_string(k) + " block " + num(xk - 0.45 * d) + " " +
        num(xk + 0.45 * d) + " ";
    if (dim == 2)
      r += num(zc - 0.2 * H) + " " + num(zc + 0.2 * H) + " INF INF";
    else {
      const double yc = 0.5 * (sim.eval("bound(all,ymin)") + sim.eval("bound(all,ymax)"));
      r += num(yc - 0.2 * W) + " " + num(yc + 0.2 * W) + " " + num(zc - 0.2 * H) + " " +
          num(zc + 0.2 * H);
    }
    sim.cmd(r + " units box\ngroup col" + std::to_string(k) + " region rcol" + std::to_string(k));
  }
  const std::string null3 = (axis == "y") ? "NULL 0.0 NULL" : "NULL NULL 0.0";
  sim.cmd("fix 1 all nve/sphere\nfix 3 top setforce " + null3 + "\nfix 4 bot setforce " + null3 +
          "\nfix 5 mob viscous " + num(gamma));
  if (dim == 2) sim.cmd("fix 2 all enforce2d");
  const double strain = 1.0e-3;
  const double vtop = -strain * (zhi - zlo) / (nsteps * dt);
  sim.cmd("velocity top set " +
          std::string(axis == "y" ? "NULL " + num(vtop) + " NULL" : "NULL NULL " + num(vtop)) +
          " units box");
  sim.cmd("timestep " + num(dt));
  const std::string col = axis == "y" ? "syy" : "szz";
  sim.cmd("compute s all mca/atom " + col +
          "\ncompute sc core reduce ave c_s\nthermo_style custom step c_sc\nrun 0");
  const double L0 = sim.eval("xcm(row2," + axis + ")-xcm(row1," + axis + ")");
  const double X0 = sim.eval("xcm(col2,x)-xcm(col1,x)");
  double s[2], ez[2], ex[2];
  for (int k = 0; k < 2; k++) {
    sim.cmd("run " + std::to_string(nsteps / 2));
    s[k] = sim.eval("c_sc");
    ez[k] = (sim.eval("xcm(row2," + axis + ")-xcm(row1," + axis + ")") - L0) / L0;
    ex[k] = (sim.eval("xcm(col2,x)-xcm(col1,x)") - X0) / X0;
  }
  return {(s[1] - s[0]) / (ez[1] - ez[0]), -(ex[1] - ex[0]) / (ez[1] - ez[0])};
}

}    // namespace

// V1 on one lattice: interior E and nu within 2% of the input (2D: plane-strain values
// E/(1-nu^2), nu/(1-nu))
void check_isotropy(const std::string &lattice, double nu)
{
  const bool twod = (lattice == "hex" || lattice == "square");
  const Moduli m = uniaxial(lattice, nu);
  const double Eref = twod ? E_IN / (1 - nu * nu) : E_IN, nuref = twod ? nu / (1 - nu) : nu;
  std::printf("[ V1 %s %s ] nu=%.2f  E %.5g (exact %.5g, %+.2f%%)  nu %.4f (exact %.4f, %+.2f%%)\n",
              twod ? "2D plane strain" : "3D", lattice.c_str(), nu, m.E, Eref,
              100 * (m.E / Eref - 1), m.nu, nuref, 100 * (m.nu / nuref - 1));
  EXPECT_NEAR(m.E / Eref, 1.0, 0.02);
  EXPECT_NEAR(m.nu / nuref, 1.0, 0.02);
}

class Elastic : public ::testing::TestWithParam<double> {};

TEST_P(Elastic, V1_hex2d_plane_strain)
{
  check_isotropy("hex", GetParam());
}
TEST_P(Elastic, V1_fcc3d)
{
  check_isotropy("fcc", GetParam());
}
// the closure identity holds on the square and simple cubic cells too (doc/Howto_mca.rst)
TEST_P(Elastic, V1_square2d_plane_strain)
{
  check_isotropy("square", GetParam());
}
TEST_P(Elastic, V1_sc3d)
{
  check_isotropy("sc", GetParam());
}

INSTANTIATE_TEST_SUITE_P(PoissonRatios, Elastic, ::testing::Values(0.20, 0.33, 0.45));

// V2: P-wave speed sqrt((K + 4G/3)/rho), 2D plane strain (laterally periodic), within 3%.
TEST(Elastic, V2_P_wave_speed)
{
  const double d = 1.0e-3, nu = 0.33, rho = 2780.0;
  Sim sim(MPI_COMM_SELF);
  sim.cmd(hex_block_2d(10, 200, d, "p s p"));
  sim.cmd("pair_style mca\npair_coeff * * " + repo_dir() + "/tests/data/elastic.mca NU33 NU33");
  const double ylo = sim.eval("bound(all,ymin)");
  const double h = d * std::sqrt(3.0) / 2;    // row spacing
  auto row = [&](const std::string &name, int k) {
    sim.cmd("region r" + name + " block INF INF " + num(ylo + (k - 0.4) * h) + " " +
            num(ylo + (k + 0.4) * h) + " INF INF units box\ngroup " + name + " region r" + name);
  };
  row("drive", 0);
  row("row1", 40);
  row("row2", 100);
  const double v0 = 0.1;
  sim.cmd("fix 1 all nve/sphere\nfix 2 all enforce2d\nfix 3 drive setforce 0.0 0.0 0.0\n"
          "velocity drive set 0.0 " +
          num(v0) +
          " 0.0 units box\ntimestep 1.0e-8\n"
          "variable v1 equal vcm(row1,y)\nvariable v2 equal vcm(row2,y)\n"
          "variable y1 equal xcm(row1,y)\nvariable y2 equal xcm(row2,y)\nrun 0");
  const double y1 = sim.eval("v_y1"), y2 = sim.eval("v_y2");
  sim.cmd("fix vec all vector 2 v_v1 v_v2\nrun 2400");
  const int n = 1200;
  double t[2] = {-1, -1};
  for (int c = 0; c < 2; c++) {
    double prev = 0;
    for (int k = 1; k <= n; k++) {
      const double val =
          sim.eval("f_vec[" + std::to_string(k) + "][" + std::to_string(c + 1) + "]");
      if (val >= 0.5 * v0 && prev < 0.5 * v0) {
        t[c] = 2.0e-8 * ((k - 1) + (0.5 * v0 - prev) / (val - prev));    // linear interpolation
        break;
      }
      prev = val;
    }
  }
  ASSERT_GT(t[0], 0.0);
  ASSERT_GT(t[1], t[0]);
  const double c = (y2 - y1) / (t[1] - t[0]);
  const double E = 72.0e9, G = E / (2 * (1 + nu)), K = E / (3 * (1 - 2 * nu));
  const double cp = std::sqrt((K + 4 * G / 3) / rho);
  std::printf("[ V2 ] P-wave speed %.5g m/s (exact %.5g, %+.2f%%)\n", c, cp, 100 * (c / cp - 1));
  EXPECT_NEAR(c / cp, 1.0, 0.03);
}

// V3: simple shear, G within 2%; the automata rotate with the continuum spin -gamma_dot/2.
TEST(Elastic, V3_simple_shear_modulus_and_rotation)
{
  const double d = 1.0e-3, nu = 0.33;
  Sim sim(MPI_COMM_SELF);
  sim.cmd(hex_block_2d(30, 30, d, "p s p"));
  sim.cmd("pair_style mca\npair_coeff * * " + repo_dir() + "/tests/data/elastic.mca NU33 NU33");
  const double ylo = sim.eval("bound(all,ymin)"), yhi = sim.eval("bound(all,ymax)");
  const double H = yhi - ylo, yc = 0.5 * (ylo + yhi);
  sim.cmd("region rbot block INF INF INF " + num(ylo + 0.4 * d) +
          " INF INF units box\n"
          "region rtop block INF INF " +
          num(yhi - 0.4 * d) +
          " INF INF INF units box\n"
          "region rcore block INF INF " +
          num(yc - 0.2 * H) + " " + num(yc + 0.2 * H) +
          " INF INF units box\n"
          "region rrow1 block INF INF " +
          num(ylo + 0.25 * H - 0.45 * d) + " " + num(ylo + 0.25 * H + 0.45 * d) +
          " INF INF units box\nregion rrow2 block INF INF " + num(ylo + 0.75 * H - 0.45 * d) + " " +
          num(ylo + 0.75 * H + 0.45 * d) +
          " INF INF units box\n"
          "group bot region rbot\ngroup top region rtop\ngroup mob subtract all bot top\n"
          "group core region rcore\ngroup row1 region rrow1\ngroup row2 region rrow2");
  const int nsteps = 40000;
  const double dt = 1.0e-8, strain = 1.0e-3;
  const double vtop = strain * H / (nsteps * dt);
  sim.cmd(
      "fix 1 all nve/sphere\nfix 2 all enforce2d\nfix 3 top setforce 0.0 0.0 0.0\n"
      "fix 4 bot setforce 0.0 0.0 0.0\nfix 5 mob viscous 0.08\n"
      "velocity top set " +
      num(vtop) + " 0.0 0.0 units box\ntimestep " + num(dt) +
      "\n"
      "compute s all mca/atom sxy\ncompute sxy core reduce ave c_s\n"
      "compute om all property/atom omegaz\ncompute w core reduce ave c_om\nvariable w equal c_w\n"
      "variable gam equal (xcm(row2,x)-xcm(row1,x))/(xcm(row2,y)-xcm(row1,y))\n"
      "thermo_style custom step c_sxy v_gam\nrun 0");
  double s[2], g[2];
  for (int k = 0; k < 2; k++) {
    if (k == 1) sim.cmd("fix wavg all ave/time 10 1000 " + std::to_string(nsteps / 2) + " v_w");
    sim.cmd("run " + std::to_string(nsteps / 2));
    s[k] = sim.eval("c_sxy");
    g[k] = sim.eval("v_gam");
  }
  const double Gm = (s[1] - s[0]) / (g[1] - g[0]);
  const double G = 72.0e9 / (2 * (1 + nu));
  // continuum spin of simple shear v_x = gamma_dot y: omega_z = -gamma_dot/2
  const double spin = -0.5 * (g[1] - g[0]) / (nsteps / 2 * dt);
  const double w = sim.eval("f_wavg");
  std::printf(
      "[ V3 ] G %.5g (exact %.5g, %+.2f%%); core spin %.5g rad/s (continuum %.5g, %+.2f%%)\n", Gm,
      G, 100 * (Gm / G - 1), w, spin, 100 * (w / spin - 1));
  EXPECT_NEAR(Gm / G, 1.0, 0.02);
  EXPECT_NEAR(w / spin, 1.0, 0.02);
}
