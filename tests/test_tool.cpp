// fix rigid-tool (doc/Howto_mca.rst) and compute mca/porosity (doc/Howto_mca.rst): exact rigid
// kinematics (with ramp, 2D and 3D, 1e6 steps without drift; motion programs of variables;
// tilt), the tool's force and torque
// against the reaction on the plate (Newton's third law and angular momentum), power and
// work, restart; porosity of known configurations and the crack content of a joint.
#include "mca_test.h"

#include <cmath>
#include <cstdio>
#include <random>

using namespace mca_test;

namespace {

const double D = 1.0e-3;

// a disk (2D) or ball (3D) of rigid Tool automata, radius rt, centred in a box of side L
std::string tool_only(int dim, double rt)
{
  const std::string lat = (dim == 2) ? "hex " + num(D) : "fcc " + num(D * std::sqrt(2.0));
  std::string s = "units si\ndimension " + std::to_string(dim) + "\nboundary s s " +
      (dim == 2 ? "p" : "s") +
      "\natom_style sphere\natom_modify map array\ncomm_modify vel yes\nlattice " + lat +
      "\nregion box block -10 10 -10 10 " + (dim == 2 ? "-0.5 0.5" : "-10 10") +
      "\ncreate_box 1 box\n" + "region ball " +
      (dim == 2 ? "cylinder z 0 0 " + num(rt) + " INF INF" : "sphere 0 0 0 " + num(rt)) +
      " units box\ncreate_atoms 1 region ball\nset type 1 diameter " + num(D) +
      "\nneighbor 1e-4 bin\npair_style mca\npair_coeff * * " + potential("duralumin.mca") +
      " Tool\ntimestep 1.0e-7\n";
  return s;
}

// analytic rigid motion: D(t) with ramp T, angle |w| D(t) about w, centre c0 + V D(t)
void analytic(const double *x0, const double *c0, const double *V, const double *w, double T,
              double t, double *x)
{
  const double Dt = (T > 0.0 && t < T) ? 0.5 * t * t / T : (T > 0.0 ? t - 0.5 * T : t);
  const double wn = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  const double u[3] = {w[0] / wn, w[1] / wn, w[2] / wn};
  const double a = wn * Dt, c = std::cos(a), s = std::sin(a);
  const double r[3] = {x0[0] - c0[0], x0[1] - c0[1], x0[2] - c0[2]};
  const double ud = u[0] * r[0] + u[1] * r[1] + u[2] * r[2];
  const double uxr[3] = {u[1] * r[2] - u[2] * r[1], u[2] * r[0] - u[0] * r[2],
                         u[0] * r[1] - u[1] * r[0]};
  for (int k = 0; k < 3; k++)
    x[k] = c0[k] + V[k] * Dt + r[k] * c + uxr[k] * s + u[k] * ud * (1 - c);
}

double max_kinematic_error(int dim, int nsteps, double ramp_steps)
{
  Sim sim(MPI_COMM_SELF);
  sim.cmd(tool_only(dim, 3.2 * D));
  const std::vector<double> x0 = sim.gather("x", 3);
  const double c0[3] = {0.2 * D, -0.1 * D, dim == 2 ? 0.0 : 0.3 * D};
  const double V[3] = {1.5, -0.5, dim == 2 ? 0.0 : 0.7};
  const double w[3] = {dim == 2 ? 0.0 : 1200.0, dim == 2 ? 0.0 : -700.0, 5000.0};
  const double T = ramp_steps * 1.0e-7;
  sim.cmd("fix t all rigid-tool center " + num(c0[0]) + " " + num(c0[1]) + " " + num(c0[2]) +
          " vel " + num(V[0]) + " " + num(V[1]) + " " + num(V[2]) + " omega " + num(w[0]) + " " +
          num(w[1]) + " " + num(w[2]) + (T > 0 ? " ramp " + num(T) : "") + "\nthermo 100000\nrun " +
          std::to_string(nsteps));
  const std::vector<double> x = sim.gather("x", 3), om = sim.gather("omega", 3);
  const double t = nsteps * 1.0e-7;
  double err = 0.0;
  for (size_t i = 0; i < x0.size() / 3; i++) {
    double xa[3];
    analytic(&x0[3 * i], c0, V, w, T, t, xa);
    for (int k = 0; k < 3; k++) err = std::max(err, std::fabs(x[3 * i + k] - xa[k]));
    const double s = (T > 0.0 && t < T) ? t / T : 1.0;
    for (int k = 0; k < 3; k++) EXPECT_NEAR(om[3 * i + k], s * w[k], 1e-12 * std::fabs(w[2]));
  }
  // the centre output
  for (int k = 0; k < 3; k++) {
    const double Dt = (T > 0.0 && t < T) ? 0.5 * t * t / T : (T > 0.0 ? t - 0.5 * T : t);
    EXPECT_NEAR(sim.eval("f_t[" + std::to_string(9 + k) + "]"), c0[k] + V[k] * Dt, 1e-15);
  }
  return err;
}

}    // namespace

TEST(RigidTool, exact_kinematics_2d_3d_with_ramp)
{
  for (int dim : {2, 3})
    for (double ramp : {0.0, 300.0}) {
      const double e1 = max_kinematic_error(dim, 100, ramp),
                   e2 = max_kinematic_error(dim, 1000, ramp);
      std::printf("[ tool %dD ramp %g steps ] max |x - analytic| after 100 steps %.2e m, after "
                  "1000 steps %.2e m\n",
                  dim, ramp, e1, e2);
      EXPECT_LT(e1, 1.0e-17);
      EXPECT_LT(e2, 1.0e-17);
    }
}

// 1e6 steps: positions stay the analytic ones (they are set, not integrated: no drift)
TEST(RigidTool, no_drift_over_a_million_steps)
{
  const double e = max_kinematic_error(2, 1000000, 1000.0);
  // the only error is the round-off of the angle |w| D(t) (~500 rad here, 1e-16 relative) and
  // of the centre: it does not accumulate step by step
  std::printf("[ tool 2D ] max |x - analytic| after 1e6 steps (80 turns) %.2e m\n", e);
  EXPECT_LT(e, 1.0e-15);
}

// the tool pressed into a plate while it turns: its force and torque are the pair forces on
// its automata, equal and opposite to those on the plate (no other force acts); the power
// is F.V + T.omega and the work its time integral
TEST(RigidTool, force_torque_power_work_against_the_plate)
{
  for (int dim : {2, 3}) {
    Sim sim(MPI_COMM_SELF);
    const std::string setup = (dim == 2) ? hex_block_2d(16, 16, D) : fcc_block_3d(6, 6, 6, D);
    sim.cmd(setup +
            "variable xc equal 0.5*(bound(all,xmin)+bound(all,xmax))\n"
            "variable zc equal 0.5*(bound(all,zmin)+bound(all,zmax))\n"
            "variable yt equal bound(all,ymax)\n");
    const double xc = sim.eval("v_xc"), yt = sim.eval("v_yt"), zc = sim.eval("v_zc");
    const double rt = 2.6 * D;
    // the tool: automata within rt of a centre just above the top face, set to type 2
    sim.cmd("region rt " +
            std::string(dim == 2
                            ? "cylinder z " + num(xc) + " " + num(yt) + " " + num(rt) + " INF INF"
                            : "sphere " + num(xc) + " " + num(yt) + " " + num(zc) + " " + num(rt)) +
            " units box\nset region rt type 2\ngroup tool type 2\ngroup plate type 1\n"
            "pair_style mca\npair_coeff * * " +
            potential("duralumin.mca") +
            " D16T Tool\n"
            "fix nve plate nve/sphere\n" +
            (dim == 2 ? "fix 2d all enforce2d\n" : "") + "fix t tool rigid-tool center " + num(xc) +
            " " + num(yt) + " " + num(dim == 2 ? 0.0 : zc) + " vel 0.3 -2.0 0.0 omega " +
            (dim == 2 ? "0 0" : "400 0") +
            " 3000 ramp 2e-6\n"
            "timestep 2.0e-8\nthermo 100000\n"
            "compute fp plate reduce sum fx fy fz\n"
            "variable cx equal f_t[9]\nvariable cy equal f_t[10]\nvariable cz equal f_t[11]\n"
            "variable mx atom (y-v_cy)*fz-(z-v_cz)*fy\nvariable my atom (z-v_cz)*fx-(x-v_cx)*fz\n"
            "variable mz atom (x-v_cx)*fy-(y-v_cy)*fx\n"
            "compute tq plate property/atom tqx tqy tqz\n"
            "compute mp plate reduce sum v_mx v_my v_mz c_tq[1] c_tq[2] c_tq[3]\n"
            "thermo_style custom step f_t[1] c_fp[1] c_mp[3] c_mp[6] f_t[6]\nrun 0");
    double work = 0.0, p_prev = 0.0, fmax = 0.0, tmax = 0.0, dF = 0.0, dT = 0.0, dP = 0.0;
    const double dt = 2.0e-8, ramp = 2.0e-6;
    for (int n = 1; n <= 300; n++) {
      sim.cmd("run 1 pre no post no");
      double F[3], Fp[3], T[3], Tp[3];
      for (int k = 0; k < 3; k++) {
        F[k] = sim.eval("f_t[" + std::to_string(1 + k) + "]");
        T[k] = sim.eval("f_t[" + std::to_string(4 + k) + "]");
        Fp[k] = sim.eval("c_fp[" + std::to_string(1 + k) + "]");
        Tp[k] = sim.eval("c_mp[" + std::to_string(1 + k) + "]+c_mp[" + std::to_string(4 + k) + "]");
      }
      for (int k = 0; k < dim; k++) {
        fmax = std::max(fmax, std::fabs(F[k]));
        dF = std::max(dF, std::fabs(F[k] + Fp[k]));
      }
      for (int k = (dim == 2 ? 2 : 0); k < 3; k++) {
        tmax = std::max(tmax, std::fabs(T[k]));
        dT = std::max(dT, std::fabs(T[k] + Tp[k]));
      }
      const double t = n * dt, s = std::min(1.0, t / ramp);
      const double V[3] = {0.3 * s, -2.0 * s, 0.0},
                   W[3] = {dim == 2 ? 0.0 : 400.0 * s, 0.0, 3000.0 * s};
      const double P =
          F[0] * V[0] + F[1] * V[1] + F[2] * V[2] + T[0] * W[0] + T[1] * W[1] + T[2] * W[2];
      dP = std::max(dP, std::fabs(P - sim.eval("f_t[7]")));
      work += 0.5 * (p_prev + P) * dt;
      p_prev = P;
    }
    const double w = sim.eval("f_t[8]");
    std::printf("[ tool %dD ] max |F| %.4g N, |F + F_plate| %.2e; max |T| %.4g N m, |T + T_plate| "
                "%.2e; |P - F.V - T.w| %.2e W; work %.6g J (trapezoid of the outputs %.6g J)\n",
                dim, fmax, dF, tmax, dT, dP, w, work);
    EXPECT_GT(fmax, 1.0);
    EXPECT_GT(tmax, 1.0e-4);
    EXPECT_LT(dF, 1.0e-10 * fmax);
    EXPECT_LT(dT, 1.0e-10 * tmax);
    EXPECT_LT(dP, 1.0e-10 * (fmax * 2.0 + tmax * 3000.0));
    EXPECT_NEAR(w, work, 1.0e-9 * std::fabs(work));
    EXPECT_LT(w, 0.0);    // the tool does work on the plate: F.V + T.w < 0
  }
}

// restart: N + restart + N steps equal 2N steps (tool positions, work), 2D
TEST(RigidTool, restart_equals_continuous_run)
{
  const std::string file = std::string(MCA_BINARY_DIR) + "/tool.restart";
  auto deck = [](Sim &sim) {
    sim.cmd(hex_block_2d(12, 12, D) +
            "region rt cylinder z 0.006 0.0052 0.0021 INF INF units box\n"
            "set region rt type 2\ngroup tool type 2\ngroup plate type 1\n"
            "pair_style mca\npair_coeff * * " +
            potential("duralumin.mca") + " D16T Tool\n");
  };
  const std::string rest =
      "fix nve plate nve/sphere\nfix 2d all enforce2d\n"
      "fix t tool rigid-tool center 0.006 0.0052 0 vel 0.5 -1.0 0 omega 0 0 4000 ramp 1e-6\n"
      "timestep 2.0e-8\nthermo 100000\n";
  std::vector<double> xc, xr;
  double wc, wr;
  {
    Sim sim(MPI_COMM_SELF);
    deck(sim);
    sim.cmd(rest + "run 200\nwrite_restart " + file + "\nrun 200");
    xc = sim.gather("x", 3);
    wc = sim.eval("f_t[8]");
  }
  {
    Sim sim(MPI_COMM_SELF);
    sim.cmd("read_restart " + file +
            "\nneighbor 1e-4 bin\ngroup tool type 2\ngroup plate type 1\n" + rest + "run 200");
    xr = sim.gather("x", 3);
    wr = sim.eval("f_t[8]");
  }
  ASSERT_EQ(xc.size(), xr.size());
  double dx = 0.0;
  for (size_t k = 0; k < xc.size(); k++) dx = std::max(dx, std::fabs(xc[k] - xr[k]));
  std::printf("[ tool restart ] max |dx| %.2e m, work %.10g / %.10g J\n", dx, wc, wr);
  EXPECT_LT(dx, 1.0e-16);
  EXPECT_NEAR(wr, wc, 1e-12 * std::fabs(wc));
  EXPECT_LT(wc, 0.0);
}

// A motion program (rates as equal-style variables of time): plunge at 0.5 m/s for 200
// steps, dwell, traverse at 1.5 m/s from step 400, retract from step 800; the spindle ramped
// linearly over 300 steps about a fixed tilted axis. The midpoint rule integrates this
// piecewise linear program exactly: positions against the closed form.
namespace {
const char *PROGRAM =
    "variable vx equal 1.5*(time>=4.0e-5)\n"
    "variable vz equal -0.5*(time<2.0e-5)+0.5*(time>=8.0e-5)\n"
    "variable f equal (time/3.0e-5)*(time<3.0e-5)+(time>=3.0e-5)\n"
    "variable wx equal 1200.0*v_f\nvariable wy equal -700.0*v_f\nvariable wz equal 5000.0*v_f\n";

// the program's closed form at t: centre displacement and rotation angle about w / |w|
void program_closed_form(double t, double *dc, double &angle)
{
  dc[0] = 1.5 * std::max(0.0, t - 4.0e-5);
  dc[1] = 0.0;
  dc[2] = -0.5 * std::min(t, 2.0e-5) + 0.5 * std::max(0.0, t - 8.0e-5);
  const double T = 3.0e-5, F = (t < T) ? 0.5 * t * t / T : t - 0.5 * T;
  angle = std::sqrt(1200.0 * 1200.0 + 700.0 * 700.0 + 5000.0 * 5000.0) * F;
}

// rotation of r by angle a about the unit axis u (Rodrigues)
void rodrigues(const double *u, double a, const double *r, double *out)
{
  const double c = std::cos(a), s = std::sin(a);
  const double ud = u[0] * r[0] + u[1] * r[1] + u[2] * r[2];
  const double uxr[3] = {u[1] * r[2] - u[2] * r[1], u[2] * r[0] - u[0] * r[2],
                         u[0] * r[1] - u[1] * r[0]};
  for (int k = 0; k < 3; k++) out[k] = r[k] * c + uxr[k] * s + u[k] * ud * (1 - c);
}
}    // namespace

TEST(RigidTool, motion_program_against_the_closed_form)
{
  Sim sim(MPI_COMM_SELF);
  sim.cmd(tool_only(3, 3.2 * D));
  const std::vector<double> x0 = sim.gather("x", 3);
  const double c0[3] = {0.2 * D, -0.1 * D, 0.3 * D};
  const double wn = std::sqrt(1200.0 * 1200.0 + 700.0 * 700.0 + 5000.0 * 5000.0);
  const double u[3] = {1200.0 / wn, -700.0 / wn, 5000.0 / wn};
  sim.cmd(std::string(PROGRAM) + "fix t all rigid-tool center " + num(c0[0]) + " " + num(c0[1]) +
          " " + num(c0[2]) + " vel v_vx 0 v_vz omega v_wx v_wy v_wz\nthermo 100000");
  double worst = 0.0, worst_c = 0.0;
  for (int n : {150, 350, 650, 1000}) {
    sim.cmd("run " + std::to_string(n - static_cast<int>(sim.eval("step"))));
    const std::vector<double> x = sim.gather("x", 3), v = sim.gather("v", 3),
                              om = sim.gather("omega", 3);
    const double t = n * 1.0e-7;
    double dc[3], angle;
    program_closed_form(t, dc, angle);
    // the rates at t (the physical velocity output reads)
    const double f = std::min(t / 3.0e-5, 1.0);
    const double V[3] = {t >= 4.0e-5 ? 1.5 : 0.0, 0.0,
                         t < 2.0e-5 ? -0.5 : (t >= 8.0e-5 ? 0.5 : 0.0)};
    for (size_t i = 0; i < x0.size() / 3; i++) {
      const double r0[3] = {x0[3 * i] - c0[0], x0[3 * i + 1] - c0[1], x0[3 * i + 2] - c0[2]};
      double r[3];
      rodrigues(u, angle, r0, r);
      for (int k = 0; k < 3; k++) {
        worst = std::max(worst, std::fabs(x[3 * i + k] - (c0[k] + dc[k] + r[k])));
        EXPECT_NEAR(om[3 * i + k], f * wn * u[k], 1e-9);
      }
      const double wxr[3] = {f * wn * (u[1] * r[2] - u[2] * r[1]),
                             f * wn * (u[2] * r[0] - u[0] * r[2]),
                             f * wn * (u[0] * r[1] - u[1] * r[0])};
      for (int k = 0; k < 3; k++) EXPECT_NEAR(v[3 * i + k], V[k] + wxr[k], 1e-9);
    }
    for (int k = 0; k < 3; k++)
      worst_c = std::max(worst_c,
                         std::fabs(sim.eval("f_t[" + std::to_string(9 + k) + "]") - c0[k] - dc[k]));
  }
  std::printf("[ tool program ] plunge, dwell, traverse, retract, ramped spin over 1000 steps: "
              "max |x - closed form| %.2e m, centre %.2e m\n",
              worst, worst_c);
  EXPECT_LT(worst, 1.0e-15);
  EXPECT_LT(worst_c, 1.0e-15);
}

// tilt: the tool turned by 5 degrees about y through its centre at the first run, its
// rotation about the tilted spindle; pressed into an fcc plate, the axial force and the
// spindle torque are the force and torque along that axis
TEST(RigidTool, tilt_turns_the_tool_and_its_spindle)
{
  const double a = 5.0 * M_PI / 180.0;
  const double s[3] = {std::sin(a), 0.0, std::cos(a)};    // z turned about y by 5 degrees
  {
    Sim sim(MPI_COMM_SELF);
    sim.cmd(tool_only(3, 3.2 * D));
    const std::vector<double> x0 = sim.gather("x", 3);
    const double c0[3] = {0.2 * D, -0.1 * D, 0.3 * D};
    sim.cmd("fix t all rigid-tool center " + num(c0[0]) + " " + num(c0[1]) + " " + num(c0[2]) +
            " vel 1.0 0 0 omega 0 0 4000 tilt 5 0 1 0\nthermo 100000\nrun 500");
    const std::vector<double> x = sim.gather("x", 3);
    const double t = 500 * 1.0e-7, ey[3] = {0.0, 1.0, 0.0};
    double worst = 0.0;
    for (size_t i = 0; i < x0.size() / 3; i++) {
      const double r0[3] = {x0[3 * i] - c0[0], x0[3 * i + 1] - c0[1], x0[3 * i + 2] - c0[2]};
      double rt[3], r[3];
      rodrigues(ey, a, r0, rt);
      rodrigues(s, 4000.0 * t, rt, r);
      const double want[3] = {c0[0] + 1.0 * t + r[0], c0[1] + r[1], c0[2] + r[2]};
      for (int k = 0; k < 3; k++) worst = std::max(worst, std::fabs(x[3 * i + k] - want[k]));
    }
    std::printf("[ tool tilt ] max |x - closed form| after 500 steps %.2e m\n", worst);
    EXPECT_LT(worst, 1.0e-17);
  }
  // the tool: the top two layers of an fcc block within 2.1 d of its axis, the layer below
  // them deleted (a gap), plunged at 30 m/s until its lower edge presses into the plate
  Sim sim(MPI_COMM_SELF);
  sim.cmd(fcc_block_3d(6, 6, 6, D) +
          "variable xc equal 0.5*(bound(all,xmin)+bound(all,xmax))\n"
          "variable yc equal 0.5*(bound(all,ymin)+bound(all,ymax))\n"
          "variable zt equal bound(all,zmax)\n");
  const double xc = sim.eval("v_xc"), yc = sim.eval("v_yc"), zt = sim.eval("v_zt");
  sim.cmd("region rt cylinder z " + num(xc) + " " + num(yc) + " " + num(2.1 * D) + " " +
          num(zt - 0.8 * D) +
          " INF units box\nset region rt type 2\n"
          "region gap cylinder z " +
          num(xc) + " " + num(yc) + " " + num(3.5 * D) + " " + num(zt - 1.5 * D) + " " +
          num(zt - 0.8 * D) +
          " units box\ndelete_atoms region gap\n"
          "group tool type 2\ngroup plate type 1\nregion rb block INF INF INF INF INF " +
          num(1.0 * D) +
          " units box\ngroup base region rb\ngroup free subtract plate base\n"
          "pair_style mca\npair_coeff * * " +
          potential("duralumin.mca") +
          " D16T Tool\nfix nve free nve/sphere\nfix t tool rigid-tool center " + num(xc) + " " +
          num(yc) + " " + num(zt - 0.35 * D) +
          " vel 0 0 -30.0 omega 0 0 3000 tilt 5 0 1 0\n"
          "timestep 2.0e-8\nthermo 100000\nrun 1000");
  double F[3], T[3];
  for (int k = 0; k < 3; k++) {
    F[k] = sim.eval("f_t[" + std::to_string(1 + k) + "]");
    T[k] = sim.eval("f_t[" + std::to_string(4 + k) + "]");
  }
  const double axial = F[0] * s[0] + F[1] * s[1] + F[2] * s[2];
  const double spin = T[0] * s[0] + T[1] * s[1] + T[2] * s[2];
  std::printf("[ tool tilt ] plunge into a plate: axial force %.4g N (F = %.4g %.4g %.4g), "
              "spindle torque %.4g N m\n",
              sim.eval("f_t[12]"), F[0], F[1], F[2], sim.eval("f_t[13]"));
  EXPECT_GT(axial, 1.0);    // the plate pushes the plunging tool back up its axis
  EXPECT_NEAR(sim.eval("f_t[12]"), axial, 1e-12 * std::fabs(axial));
  EXPECT_NEAR(sim.eval("f_t[13]"), spin, 1e-12 * std::fabs(spin) + 1e-20);
  EXPECT_LT(spin, 0.0);    // the plate resists the spin
}

// a program restarts: N + restart + N steps equal 2N steps
TEST(RigidTool, program_restart_equals_continuous_run)
{
  const std::string file = std::string(MCA_BINARY_DIR) + "/tool_program.restart";
  const std::string fix = std::string(PROGRAM) +
      "fix t all rigid-tool center 0 0 0 vel v_vx 0 v_vz omega v_wx v_wy v_wz tilt 3 1 0 0\n"
      "thermo 100000\n";
  std::vector<double> xc, xr;
  {
    Sim sim(MPI_COMM_SELF);
    sim.cmd(tool_only(3, 2.2 * D) + fix + "run 450\nwrite_restart " + file + "\nrun 450");
    xc = sim.gather("x", 3);
  }
  {
    Sim sim(MPI_COMM_SELF);
    sim.cmd("read_restart " + file + "\nneighbor 1e-4 bin\ntimestep 1.0e-7\n" + fix + "run 450");
    xr = sim.gather("x", 3);
  }
  ASSERT_EQ(xc.size(), xr.size());
  double dx = 0.0;
  for (size_t k = 0; k < xc.size(); k++) dx = std::max(dx, std::fabs(xc[k] - xr[k]));
  std::printf("[ tool program restart ] max |dx| %.2e m\n", dx);
  EXPECT_LT(dx, 1.0e-18);
}

// ---------------------------------------------------------------------------------------
// compute mca/porosity

namespace {
// a hex block (no motion) and the porosity of an interior region, resolution h
double porosity(const std::string &extra, double h, double *crack = nullptr, double *n = nullptr)
{
  Sim sim(MPI_COMM_SELF);
  sim.cmd(hex_block_2d(20, 20, D) + extra + "pair_style mca packing hex\npair_coeff * * " +
          potential("duralumin.mca") +
          " D16T D16T\n"
          "region rp block 0.004 0.016 0.003 0.0142 INF INF units box\n"
          "compute p all mca/porosity region rp resolution " +
          num(h) + "\nthermo_style custom step c_p[1] c_p[2] c_p[3]\nrun 0");
  if (crack) *crack = sim.eval("c_p[2]");
  if (n) *n = sim.eval("c_p[3]");
  return sim.eval("c_p[1]");
}
}    // namespace

TEST(Porosity, perfect_lattice_is_zero)
{
  double crack, n;
  const double p = porosity("", D / 20, &crack, &n);
  std::printf("[ porosity ] perfect hex lattice: %.3g, crack content %.3g, %g automata\n", p, crack,
              n);
  EXPECT_EQ(p, 0.0);
  EXPECT_EQ(crack, 0.0);
  EXPECT_GT(n, 100.0);
}

// one missing automaton leaves the part of its hexagon (area sqrt(3)/2 d^2) outside the
// six neighbours' covering disks (radius d/sqrt(3)): the hexagon less six circular segments
// of angle pi/3, void = sqrt(3)/2 d^2 - d^2 (pi/3 - sqrt(3)/2) = 0.684831 d^2 per hole
TEST(Porosity, isolated_holes_give_their_area)
{
  const double hole = (std::sqrt(3.0) / 2 - (M_PI / 3 - std::sqrt(3.0) / 2)) * D * D;
  // holes two lattice spacings apart in x and y (their hexagons do not touch)
  const std::string del = "variable del atom \"(round(x/0.002)*0.002-x)^2<1e-12 && "
                          "round(y/0.0034641016)*0.0034641016-y<1e-9 && "
                          "y-round(y/0.0034641016)*0.0034641016<1e-9 && "
                          "x>0.0045 && x<0.0155 && y>0.0035 && y<0.0137\"\n"
                          "group holes variable del\nvariable nh equal $(count(holes))\n"
                          "print \"HOLES ${nh}\"\ndelete_atoms group holes\n";
  Sim probe(MPI_COMM_SELF);
  probe.cmd(hex_block_2d(20, 20, D) + del);
  const double nholes = probe.eval("v_nh");
  ASSERT_GT(nholes, 5.0);
  const double area = (0.016 - 0.004) * (0.0142 - 0.003);
  for (double h : {D / 20, D / 40}) {
    const double p = porosity(del, h);
    const double expect = nholes * hole / area;
    std::printf(
        "[ porosity ] %g isolated holes, h = d/%g: void fraction %.6f, expected %.6f (%+.3f%%)\n",
        nholes, D / h, p, expect, 100 * (p / expect - 1));
    EXPECT_NEAR(p / expect, 1.0, 0.02);
  }
}

// 3D: an fcc block (covering radius d/sqrt(2)) with a spherical and a cylindrical hole. The
// reference is an independent Monte Carlo estimate of the same definition (a point is void
// where no automaton lies within its covering radius), by brute force over random points
// near the hole; the compute's grid of h = d/25 agrees within 2%, a perfect block gives 0
TEST(Porosity, fcc_3d_holes_against_monte_carlo)
{
  const double a = D * 1.4142135623730951, lo = 2 * a, hi = 6 * a, c = 4 * a;
  const double cover = D / std::sqrt(2.0);
  struct Hole {
    const char *name, *del;
    double box[6];    // where void can be: the hole's bounding box grown by the cover
  } holes[] = {
      {"none", "", {c, c, c, c, c, c}},
      {"sphere r = 1.6 d",
       "region hole sphere $(4*v_a) $(4*v_a) $(4*v_a) 1.6e-3 units box\n",
       {c - 2.4 * D, c + 2.4 * D, c - 2.4 * D, c + 2.4 * D, c - 2.4 * D, c + 2.4 * D}},
      {"cylinder r = 1.2 d",
       "region hole cylinder z $(4*v_a) $(4*v_a) 1.2e-3 INF INF units box\n",
       {c - 2.0 * D, c + 2.0 * D, c - 2.0 * D, c + 2.0 * D, lo, hi}},
  };
  for (const auto &hole : holes) {
    Sim sim(MPI_COMM_SELF);
    sim.cmd(fcc_block_3d(8, 8, 8, D) + "variable a equal " + num(a) + "\n" + hole.del +
            (hole.del[0] ? "delete_atoms region hole\n" : "") +
            "pair_style mca packing fcc\npair_coeff * * " + potential("duralumin.mca") +
            " D16T D16T\nregion rp block " + num(lo) + " " + num(hi) + " " + num(lo) + " " +
            num(hi) + " " + num(lo) + " " + num(hi) +
            " units box\ncompute p all mca/porosity region rp resolution " + num(D / 25) +
            "\nthermo_style custom step c_p[1]\nrun 0");
    const double p = sim.eval("c_p[1]");
    if (!hole.del[0]) {
      std::printf("[ porosity 3D ] perfect fcc block: %.3g\n", p);
      EXPECT_EQ(p, 0.0);
      continue;
    }
    // Monte Carlo: random points in the hole's box (within the region), void if no automaton
    // within the covering radius
    const std::vector<double> x = sim.gather("x", 3);
    double b[6];
    for (int k = 0; k < 3; k++) {
      b[2 * k] = std::max(hole.box[2 * k], lo);
      b[2 * k + 1] = std::min(hole.box[2 * k + 1], hi);
    }
    std::vector<double> near;
    for (size_t i = 0; i < x.size() / 3; i++) {
      bool in = true;
      for (int k = 0; k < 3; k++)
        in = in && x[3 * i + k] > b[2 * k] - cover && x[3 * i + k] < b[2 * k + 1] + cover;
      if (in) near.insert(near.end(), &x[3 * i], &x[3 * i] + 3);
    }
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const long n = 400000;
    long nvoid = 0;
    for (long m = 0; m < n; m++) {
      double q[3];
      for (int k = 0; k < 3; k++) q[k] = b[2 * k] + (b[2 * k + 1] - b[2 * k]) * u01(rng);
      bool solid = false;
      for (size_t i = 0; i < near.size() && !solid; i += 3) {
        const double dx = q[0] - near[i], dy = q[1] - near[i + 1], dz = q[2] - near[i + 2];
        solid = dx * dx + dy * dy + dz * dz <= cover * cover;
      }
      nvoid += !solid;
    }
    const double vbox = (b[1] - b[0]) * (b[3] - b[2]) * (b[5] - b[4]);
    const double f = static_cast<double>(nvoid) / n;
    const double vref = f * vbox, sref = std::sqrt(f * (1 - f) / n) * vbox;
    const double vreg = std::pow(hi - lo, 3), vgot = p * vreg;
    std::printf("[ porosity 3D ] %s: void %.5g mm^3 (grid h = d/25), Monte Carlo %.5g +- %.2g "
                "mm^3 (%+.2f%%)\n",
                hole.name, vgot * 1e9, vref * 1e9, sref * 1e9, 100 * (vgot / vref - 1));
    EXPECT_GT(vref, 0.0);
    EXPECT_NEAR(vgot / vref, 1.0, 0.02);
  }
}

// a region that moves (region ... move, as a region following the tool) samples where it is
// now: the same numbers as a static region placed there
TEST(Porosity, moving_region)
{
  Sim sim(MPI_COMM_SELF);
  sim.cmd(
      hex_block_2d(20, 20, D) +
      "region hole cylinder z 0.0121 0.0083 0.0021 INF INF units box\ndelete_atoms region hole\n"
      "pair_style mca packing hex\npair_coeff * * " +
      potential("duralumin.mca") +
      " D16T D16T\n"
      "timestep 1.0e-8\nvariable dx equal 500.0*time\n"    // 5 mm after 1000 steps
      "region rm block 0.0043 0.0083 0.0061 0.0111 INF INF units box move v_dx NULL NULL\n"
      "region rs block 0.0093 0.0133 0.0061 0.0111 INF INF units box\n"
      "compute pm all mca/porosity region rm resolution 5e-5\n"
      "compute ps all mca/porosity region rs resolution 5e-5\n"
      "thermo_style custom step c_pm[1] c_ps[1] c_pm[3] c_ps[3]\nrun 0");
  const double before = sim.eval("c_pm[1]");
  sim.cmd("run 1000");
  const double pm = sim.eval("c_pm[1]"), ps = sim.eval("c_ps[1]");
  std::printf("[ porosity ] moving region: %.6f at the start, %.6f after moving 5 mm onto a "
              "hole; static region there %.6f\n",
              before, pm, ps);
  EXPECT_EQ(before, 0.0);
  EXPECT_GT(pm, 0.1);
  EXPECT_DOUBLE_EQ(pm, ps);
  EXPECT_EQ(sim.eval("c_pm[3]"), sim.eval("c_ps[3]"));
}

// the two rows at a joint line between two blocks: each automaton has 4 linked pairs and 2
// contact pairs across the joint, so the crack content is 1/3
TEST(Porosity, crack_content_of_a_joint)
{
  Sim sim(MPI_COMM_SELF);
  const double sp = D * std::sqrt(3.0) / 2;
  sim.cmd(hex_block_2d(20, 20, D) + "region up block INF INF " + num(9.5 * sp) +
          " INF INF INF units box\nset region up type 2\ngroup up type 2\n"
          // pressed together by 1e-3 d: the pairs across the joint line touch (contacts)
          "displace_atoms up move 0 -1.0e-6 0 units box\npair_style mca packing hex\n"
          "pair_coeff * * " +
          potential("duralumin.mca") +
          " D16T D16T\n"
          "region rj block 0.004 0.016 " +
          num(8.6 * sp) + " " + num(10.4 * sp) +
          " INF INF units box\n"
          "region rb block 0.004 0.016 " +
          num(3.6 * sp) + " " + num(6.4 * sp) +
          " INF INF units box\n"
          "compute pj all mca/porosity region rj\ncompute pb all mca/porosity region rb\n"
          "thermo_style custom step c_pj[2] c_pb[2] c_pj[3]\nrun 0");
  const double cj = sim.eval("c_pj[2]"), cb = sim.eval("c_pb[2]");
  std::printf("[ crack content ] joint rows %.6f (1/3), bulk %.3g, %g joint automata\n", cj, cb,
              sim.eval("c_pj[3]"));
  EXPECT_NEAR(cj, 1.0 / 3.0, 1e-12);
  EXPECT_EQ(cb, 0.0);
}

// a region (inside the box) without automata of the group is all void, as a tunnel behind the
// tool can be: void fraction 1, no automata, no crack content; a warning, not an error, so
// that a weld's measurement at its end does not fail on a void trace
TEST(Porosity, region_without_automata_is_all_void)
{
  Sim sim(MPI_COMM_SELF);
  sim.cmd(hex_block_2d(8, 8, D, "f f p") +
          "region right block 0.0041 INF INF INF INF INF units box\ndelete_atoms region right\n"
          "pair_style mca packing hex\npair_coeff * * " +
          potential("duralumin.mca") +
          " D16T D16T\n"
          "region far block 0.005 0.007 0.001 0.003 INF INF units box\n"
          "region half block 0.001 0.003 0.001 0.003 INF INF units box\n"
          "compute pf all mca/porosity region far\ncompute ph all mca/porosity region half\n"
          "thermo_style custom step c_pf[1] c_pf[2] c_pf[3] c_ph[1] c_ph[3]\nrun 0");
  std::printf("[ porosity ] region without automata: void fraction %g, crack content %g, %g "
              "automata; inside the block %g, %g automata\n",
              sim.eval("c_pf[1]"), sim.eval("c_pf[2]"), sim.eval("c_pf[3]"), sim.eval("c_ph[1]"),
              sim.eval("c_ph[3]"));
  EXPECT_EQ(sim.eval("c_pf[1]"), 1.0);
  EXPECT_EQ(sim.eval("c_pf[2]"), 0.0);
  EXPECT_EQ(sim.eval("c_pf[3]"), 0.0);
  EXPECT_LT(sim.eval("c_ph[1]"), 0.05);    // the same compute inside the block finds it solid
  EXPECT_GT(sim.eval("c_ph[3]"), 0.0);
}

// bad input: fix rigid-tool and compute mca/porosity
TEST(BadInput, rigid_tool_and_porosity)
{
  const std::string tool = tool_only(2, 2.2 * D), tool3 = tool_only(3, 2.2 * D);
  // a fixed box, automata in its left half only
  const std::string half = hex_block_2d(8, 8, D, "f f p") +
      "region right block 0.0041 INF INF INF INF INF units box\ndelete_atoms region right\n"
      "pair_style mca packing hex\npair_coeff * * " +
      potential("duralumin.mca") +
      " D16T D16T\n"
      "region far block 0.005 0.007 0.001 0.003 INF INF units box\n";
  const std::string good = " center 0 0 0 vel 1 0 0 omega 0 0 100";
  struct Case {
    std::string deck, want;
  } cases[] = {
      {tool + "group none empty\nfix t none rigid-tool" + good, "group none is empty"},
      {tool + "fix t all rigid-tool center 1 0 0 vel 1 0 0 omega 0 0 100", "outside the box"},
      {tool + "fix t all rigid-tool center 0 0 0 vel inf 0 0 omega 0 0 100",
       "vel value inf is not finite"},
      {tool + "fix t all rigid-tool center 0 0 0 vel 1 0 0 omega 0 0 nan",
       "omega value nan is not finite"},
      {tool + "fix t all rigid-tool center 0 0 0 vel 1 0 0",
       "center, vel and omega are all required"},
      {tool + "fix t all rigid-tool center 0 0 0 vel 1 0 0 omega 1 0 100", "omega must be along z"},
      {tool + "fix t all rigid-tool center 0 0 0 vel 1 0 1 omega 0 0 100", "vz = 0"},
      {tool + "fix t all rigid-tool" + good + " ramp -1", "ramp -1 out of range"},
      {tool + "fix t all rigid-tool" + good + " spin 3", "unknown keyword spin"},
      {tool + "fix t all rigid-tool center 0 0", "center needs 3 values"},
      {tool + "fix t all rigid-tool center 0 0 0 vel v_nope 0 0 omega 0 0 100\nrun 0",
       "variable nope (vx) does not exist"},
      {tool +
           "variable w atom x\nfix t all rigid-tool center 0 0 0 vel 1 0 0 omega 0 0 v_w\n"
           "run 0",
       "variable w (wz) is not equal-style"},
      {tool +
           "variable w equal exp(1000)\nfix t all rigid-tool center 0 0 0 vel 1 0 0 omega 0 0 "
           "v_w\nrun 1",
       "variable w is inf at t"},
      {tool + "variable v equal 1\nfix t all rigid-tool center 0 0 0 vel 1 0 v_v omega 0 0 100",
       "vz = 0"},
      {tool + "fix t all rigid-tool" + good + " tilt 5 0 1 0", "tilt needs a 3D system"},
      {tool3 + "fix t all rigid-tool" + good + " tilt 5 0 0 0", "tilt axis (0, 0, 0) has no"},
      {tool3 + "fix t all rigid-tool" + good + " tilt 95 0 1 0", "tilt angle 95 out of range"},
      {tool3 + "fix t all rigid-tool" + good + " tilt 5 0 1", "tilt needs 4 values"},
      {tool + "fix n all nve/sphere\nfix t all rigid-tool" + good + "\nrun 0",
       "also moved by fix n nve/sphere"},
      {tool + "fix t all rigid-tool" + good + "\nfix u all rigid-tool" + good + "\nrun 0",
       "also moved by fix"},
      {half + "compute p all mca/porosity region nowhere", "region nowhere does not exist"},
      {half + "compute p all mca/porosity region far resolution 0", "resolution 0 out of range"},
      // found by the style fuzzer (tests/fuzz): h = 2e-40 overflowed the grid index
      {half +
           "compute p all mca/porosity region far resolution 1e-12\nthermo_style custom step "
           "c_p[1]\nrun 0",
       "sample points in region far (valid: at most 1e+07"},
      // and fine grids within the old limit of 1e9 points took tens of seconds per evaluation
      {half +
           "compute p all mca/porosity region far resolution 5e-7\nthermo_style custom step "
           "c_p[1]\nrun 0",
       "gives 1.6e+07 sample points in region far (valid: at most 1e+07"},
      {half + "compute p all mca/porosity region far size 1", "unknown keyword size"},
      {half + "compute p all mca/porosity", "usage"},
      {half +
           "region flat block 0.001 0.001 0 0.003 INF INF units box\n"
           "compute p all mca/porosity region flat\nthermo_style custom step c_p[1]\nrun 0",
       "holds no sample point"},
  };
  for (const auto &c : cases) {
    Sim sim(MPI_COMM_SELF);
    const std::string msg = sim.error_of(c.deck);
    print_error(msg);
    EXPECT_NE(msg.find(c.want), std::string::npos) << c.deck << "\n -> " << msg;
  }
}
