// fix mca/plasticity (doc/Howto_mca.rst, "Plasticity (8)", V4): response curves, uniaxial curves of
// a 2D hexagonal and square and a 3D fcc block against a J2 material point, unloading slope, plastic
// work, hydrostatic compression, a two-material bar, energy balance.
#include "mca_plastic.h"
#include "mca_test.h"

#include <cmath>
#include <cstdio>
#include <vector>

using namespace mca_test;
using LAMMPS_NS::MCA_NS::ResponseCurve;

namespace {

const double E_IN = 72.0e9, NU_IN = 0.33;
const double G_IN = E_IN / (2 * (1 + NU_IN)), K_IN = E_IN / (3 * (1 - 2 * NU_IN));
const double LAM_IN = K_IN - 2 * G_IN / 3;

std::string plastic_file()
{
  return repo_dir() + "/tests/data/plastic.mca";
}

// the curves of tests/data/plastic.mca (the package's ResponseCurve, for the automaton's own
// curve check)
ResponseCurve curve_of(const std::string &m)
{
  if (m == "BILIN") return ResponseCurve::bilinear(1.6e8, 7.2e9);
  if (m == "SOFT") return ResponseCurve::bilinear(2.0e8, 1.0e9);
  return ResponseCurve::table({0, 1.5e8, 0.002, 1.75e8, 0.005, 1.9e8, 0.015, 2.0e8}, false);
}

// The same curves for the J2 material point, written here independently of the package: the
// points (eps_pl, sigma) of tests/data/plastic.mca, linear between them, the bilinear curves'
// hardening continuing past their single point, the table flat past its last
struct Curve {
  std::vector<double> e, s;
  double tail = 0.0;    // slope past the last point
  double stress(double ep) const
  {
    size_t k = 0;
    while (k + 1 < e.size() && ep > e[k + 1]) k++;
    if (k + 1 == e.size()) return s[k] + tail * (ep - e[k]);
    return s[k] + (s[k + 1] - s[k]) * (ep - e[k]) / (e[k + 1] - e[k]);
  }
  // the radial return's plastic increment: sigma_eq - 3G d = sigma_pl(e0 + d), by bisection
  double increment(double seq, double e0, double threeG) const
  {
    double lo = 0.0, hi = seq / threeG;
    for (int it = 0; it < 200; it++) {
      const double mid = 0.5 * (lo + hi);
      if (seq - threeG * mid > stress(e0 + mid))
        lo = mid;
      else
        hi = mid;
    }
    return 0.5 * (lo + hi);
  }
  // plastic work from e0 to e1: the area under the curve, a trapezoid on each linear piece
  double work(double e0, double e1) const
  {
    double w = 0.0, a = e0;
    for (double b : e)
      if (b > a && b < e1) {
        w += 0.5 * (stress(a) + stress(b)) * (b - a);
        a = b;
      }
    return w + 0.5 * (stress(a) + stress(e1)) * (e1 - a);
  }
};

Curve j2_curve_of(const std::string &m)
{
  if (m == "BILIN") return {{0.0}, {1.6e8}, 7.2e9};
  if (m == "SOFT") return {{0.0}, {2.0e8}, 1.0e9};
  return {{0, 0.002, 0.005, 0.015}, {1.5e8, 1.75e8, 1.9e8, 2.0e8}, 0.0};
}

// ------------------------------------------------------------------------------------------
// J2 material point (principal axes xx yy zz), independent of the pair: isotropic Hooke's law
// plus radial return. Axial direction ax; lateral stress-free by bisection on the lateral
// strain increment: 2D plane strain (x free, z fixed), 3D uniaxial stress (x = y free).
struct MaterialPoint {
  double s[3] = {0, 0, 0};
  double epl = 0, wpl = 0;
  Curve c;
  int dim;
  explicit MaterialPoint(Curve c, int dim) : c(std::move(c)), dim(dim) {}

  void trial(const double *de, double *out, double &depl, double &dw) const
  {
    const double tr = de[0] + de[1] + de[2];
    for (int k = 0; k < 3; k++) out[k] = s[k] + 2 * G_IN * de[k] + LAM_IN * tr;
    const double m = (out[0] + out[1] + out[2]) / 3;
    double dd = 0;
    for (int k = 0; k < 3; k++) dd += (out[k] - m) * (out[k] - m);
    const double seq = std::sqrt(1.5 * dd);
    depl = dw = 0;
    if (seq > c.stress(epl)) {
      depl = c.increment(seq, epl, 3 * G_IN);
      const double f = c.stress(epl + depl) / seq;
      for (int k = 0; k < 3; k++) out[k] = (out[k] - m) * f + m;
      dw = c.work(epl, epl + depl);
    }
  }
  // axial strain increment (axis 1 in 2D, 2 in 3D)
  void step(double deax)
  {
    const int ax = (dim == 2) ? 1 : 2;
    double lo = -2 * std::fabs(deax), hi = 2 * std::fabs(deax);
    double out[3], depl, dw;
    auto lateral = [&](double dl) {
      double de[3] = {dl, dim == 3 ? dl : 0.0, 0.0};
      de[ax] = deax;
      trial(de, out, depl, dw);
      return out[0];
    };
    for (int it = 0; it < 100; it++) {
      const double mid = 0.5 * (lo + hi);
      if (lateral(mid) > 0)
        hi = mid;
      else
        lo = mid;
    }
    lateral(0.5 * (lo + hi));
    for (int k = 0; k < 3; k++) s[k] = out[k];
    epl += depl;
    wpl += dw;
  }
  double axial() const { return s[dim == 2 ? 1 : 2]; }
};

// ------------------------------------------------------------------------------------------
struct Sample {
  double eps, sig, seq, epl, wpl, sxx, szz;    // szz: the out-of-plane stress in 2D
};

// block of one material under a strain path (waypoints of the engineering strain), samples
// every 1/nsamp of each leg
// (file: the material file; heat: the commands that give the automata a temperature)
std::vector<Sample> run_path(const std::string &lattice, const std::string &mat,
                             const std::vector<double> &waypoints, double rate, int nsamp,
                             MPI_Comm comm = MPI_COMM_SELF, const std::string &file = "",
                             const std::string &heat = "")
{
  const double d = 1.0e-3;
  Sim sim(comm);
  // slender blocks (height ~ 3 widths): the end rows, which miss faces and stay elastic,
  // restrain the lateral contraction only near the ends, not in the core
  if (lattice == "hex")
    sim.cmd(hex_block_2d(12, 49, d));
  else if (lattice == "square")
    sim.cmd(square_block_2d(12, 42, d));
  else
    sim.cmd(fcc_block_3d(4, 4, 10, d));
  sim.cmd("neighbor 1.0e-4 bin\npair_style mca\npair_coeff * * " +
          (file.empty() ? plastic_file() : file) + " " + mat + " " + mat +
          "\nfix plast all mca/plasticity\n" + heat);
  // strain over the core's height
  UniaxialRig rig(sim, d, 2.0e-8, 0.08, 0.3, lattice == "square");
  const std::string col = (rig.dim == 2) ? "syy" : "szz";
  sim.cmd("compute s all mca/atom " + col +
          " seq epl wpl sxx szz\ncompute sc core reduce ave "
          "c_s[1] c_s[2] c_s[3] c_s[4] c_s[5] c_s[6]\nthermo_style custom step c_sc[1]\n"
          "thermo 100000");
  std::vector<Sample> out;
  double eps = 0.0;
  for (double target : waypoints) {
    const double r = (target > eps) ? rate : -rate;
    rig.set_rate(r);
    const int n = rig.steps_for(target - eps, rate);
    for (int k = 0; k < nsamp; k++) {
      sim.cmd("run " + std::to_string(n / nsamp));
      out.push_back({rig.strain(), sim.eval("c_sc[1]"), sim.eval("c_sc[2]"), sim.eval("c_sc[3]"),
                     sim.eval("c_sc[4]"), sim.eval("c_sc[5]"), sim.eval("c_sc[6]")});
    }
    eps = target;
  }
  return out;
}

// V4 on one lattice and material: load to +-0.6% (yield at ~0.2%), unload by 0.15%. The pair
// law is a small-strain law; at ~1% strain its finite-strain terms (arms q growing with the
// pair, bond rotation under stress) shift the incremental modulus by ~2%, elastic or plastic,
// so the checks stay at strains where they are well below the 3% tolerance.
void check_curve(const std::string &lattice, const std::string &mat, double sign)
{
  const int dim = (lattice == "hex" || lattice == "square") ? 2 : 3;
  const int nsamp = 24;
  const auto path = run_path(lattice, mat, {sign * 0.006, sign * 0.0045}, 20.0, nsamp);
  // the J2 material point along the measured axial strain path
  MaterialPoint mp(j2_curve_of(mat), dim);
  double eprev = 0.0;
  std::vector<double> ref, refw, refe;
  for (const Sample &s : path) {
    const int sub = 400;
    for (int k = 0; k < sub; k++) mp.step((s.eps - eprev) / sub);
    eprev = s.eps;
    ref.push_back(mp.axial());
    refe.push_back(mp.epl);
    refw.push_back(mp.wpl);
  }
  const char *kind = sign > 0 ? "tension" : "compression";
  // stress at 5 strain points past yield (the last 5 loading samples, all well past yield)
  int checked = 0;
  for (int k = nsamp - 9; k < nsamp; k += 2) {
    const Sample &s = path[k];
    std::printf("[ V4 %s %s %s ] eps %+.5f  sigma %.5g Pa  J2 point %.5g Pa (%+.2f%%)  eps_pl "
                "%.4e (point %.4e)\n",
                lattice.c_str(), mat.c_str(), kind, s.eps, s.sig, ref[k],
                100 * (s.sig / ref[k] - 1), s.epl, refe[k]);
    EXPECT_GT(refe[k], 1.0e-3);    // well past yield
    EXPECT_NEAR(s.sig / ref[k], 1.0, 0.03);
    checked++;
  }
  EXPECT_EQ(checked, 5);
  // the automaton's own curve: sigma_eq of the core against sigma_pl(eps_pl)
  const ResponseCurve c = curve_of(mat);
  const Sample &top = path[nsamp - 1];
  std::printf("[ V4 %s %s %s ] core sigma_eq %.5g vs sigma_pl(core eps_pl) %.5g (%+.2f%%)\n",
              lattice.c_str(), mat.c_str(), kind, top.seq, c.stress(top.epl),
              100 * (top.seq / c.stress(top.epl) - 1));
  EXPECT_NEAR(top.seq / c.stress(top.epl), 1.0, 0.03);
  // plastic work: the core's w_pl against the area under the core's own stress-strain
  // curve, sigma : d eps_pl with the elastic strains from Hooke's law (independent of the
  // eps_pl tally). 3D uniaxial: eps_pl = eps - sigma/E. 2D plane strain (sigma_xx ~ 0):
  // eps_pl,yy = eps - (syy - nu szz)/E, eps_pl,zz = -(szz - nu syy)/E.
  double w = 0.0, py0 = 0.0, pz0 = 0.0, sy0 = 0.0, sz0 = 0.0;
  for (int k = 0; k < nsamp; k++) {
    const Sample &p = path[k];
    double py, pz = 0.0;
    if (dim == 3)
      py = p.eps - p.sig / E_IN;
    else {
      py = p.eps - (p.sig - NU_IN * (p.szz + p.sxx)) / E_IN;
      pz = -(p.szz - NU_IN * (p.sig + p.sxx)) / E_IN;
    }
    w += 0.5 * (p.sig + sy0) * (py - py0) + 0.5 * (p.szz + sz0) * (pz - pz0) * (dim == 2);
    py0 = py;
    pz0 = pz;
    sy0 = p.sig;
    sz0 = p.szz;
  }
  std::printf("[ V4 %s %s %s ] w_pl %.5g J/m^3, area under the core's curve %.5g (%+.2f%%), "
              "J2 point %.5g\n",
              lattice.c_str(), mat.c_str(), kind, top.wpl, w, 100 * (top.wpl / w - 1),
              refw[nsamp - 1]);
  EXPECT_NEAR(top.wpl / w, 1.0, 0.03);
  // unloading: the unloading leg follows the elastic slope (from its first sample, after the
  // reversal's transient)
  const Sample &u0 = path[nsamp], &u1 = path[2 * nsamp - 1];
  const double slope = (u1.sig - u0.sig) / (u1.eps - u0.eps);
  const double Eel = (dim == 2) ? E_IN / (1 - NU_IN * NU_IN) : E_IN;
  std::printf("[ V4 %s %s %s ] unloading slope %.5g Pa, elastic %.5g (%+.2f%%); eps_pl grew by "
              "%.2e\n",
              lattice.c_str(), mat.c_str(), kind, slope, Eel, 100 * (slope / Eel - 1),
              u1.epl - u0.epl);
  EXPECT_NEAR(slope / Eel, 1.0, 0.03);
  EXPECT_LT(u1.epl - u0.epl, 1.0e-3 * u0.epl);
}

}    // namespace

// ------------------------------------------------------------------------------------------
TEST(ResponseCurve, BilinearAndTable)
{
  const ResponseCurve b = ResponseCurve::bilinear(3.0e8, 1.0e9);
  EXPECT_DOUBLE_EQ(b.stress(0.0), 3.0e8);
  EXPECT_DOUBLE_EQ(b.stress(0.1), 3.0e8 + 1.0e8);
  const ResponseCurve t =
      ResponseCurve::table({0, 3.0e8, 0.004, 3.5e8, 0.01, 3.8e8, 0.03, 4.0e8}, false);
  EXPECT_DOUBLE_EQ(t.stress(0.002), 3.25e8);
  EXPECT_DOUBLE_EQ(t.stress(0.007), 3.65e8);
  EXPECT_DOUBLE_EQ(t.stress(0.05), 4.0e8);    // flat past the last point
  const ResponseCurve te =
      ResponseCurve::table({0, 3.0e8, 0.004, 3.5e8, 0.01, 3.8e8, 0.03, 4.0e8}, true);
  EXPECT_NEAR(te.stress(0.05), 4.2e8, 1.0);    // last slope 1e9 continues
  // the return solves sigma_eq - 3G d = sigma_pl(e0 + d) exactly, across segment ends
  const double threeG = 3 * G_IN;
  for (double seq : {3.2e8, 6.0e8, 2.0e9, 5.0e9}) {
    const double d = t.plastic_increment(seq, 0.001, threeG);
    EXPECT_GT(d, 0.0);
    EXPECT_NEAR(seq - threeG * d, t.stress(0.001 + d), 1e-6 * seq);
  }
  // work = area under the curve (trapezoids of a piecewise-linear curve are exact)
  const double area =
      0.5 * (3.0e8 + 3.5e8) * 0.004 + 0.5 * (3.5e8 + 3.8e8) * 0.006 + 0.5 * (3.8e8 + 3.9e8) * 0.01;
  EXPECT_NEAR(t.work(0.0, 0.02), area, 1e-9 * area);
  EXPECT_NEAR(t.work(0.0, 0.013) + t.work(0.013, 0.02), area, 1e-9 * area);
}

TEST(Plasticity, V4_hex_bilinear_tension)
{
  check_curve("hex", "BILIN", +1);
}
TEST(Plasticity, V4_hex_table_compression)
{
  check_curve("hex", "TABLE", -1);
}
TEST(Plasticity, V4_fcc_bilinear_compression)
{
  check_curve("fcc", "BILIN", -1);
}
TEST(Plasticity, V4_square_bilinear_compression)
{
  check_curve("square", "BILIN", -1);
}
TEST(Plasticity, V4_fcc_table_tension)
{
  check_curve("fcc", "TABLE", +1);
}

// Thermal softening (Johnson-Cook, eq. 14): a hex block held at 600 K (the heat sources off,
// so that it stays there) yields on f sigma_pl, f = 1 - T*^m, T* = (T - T_ref) / (T_melt -
// T_ref): ALJC of tests/data/thermal.mca is BILIN with T_ref 293.15 K, T_melt 775 K, m = 1.5,
// f = 0.492. The core's stress against the J2 point of the scaled curve, within 2%.
TEST(Plasticity, thermal_softening_is_johnson_cook)
{
  const double T = 600.0, f = 1.0 - std::pow((T - 293.15) / (775.0 - 293.15), 1.5);
  const int nsamp = 24;
  const auto path = run_path("hex", "ALJC", {-0.006}, 20.0, nsamp, MPI_COMM_SELF,
                             repo_dir() + "/tests/data/thermal.mca",
                             "fix tp all property/atom temperature ghost yes\n"
                             "set group all temperature " +
                                 num(T) +
                                 "\nfix th all mca/thermal plastic no friction no fracture no "
                                 "viscous no\n");
  Curve c = j2_curve_of("BILIN");
  for (double &s : c.s) s *= f;
  c.tail *= f;
  MaterialPoint mp(c, 2);
  double eprev = 0.0;
  int checked = 0;
  for (int k = 0; k < nsamp; k++) {
    const Sample &s = path[k];
    for (int j = 0; j < 400; j++) mp.step((s.eps - eprev) / 400);
    eprev = s.eps;
    if (k < nsamp - 9 || (k - nsamp) % 2 == 0) continue;
    std::printf("[ softening ] T %.0f K, f %.4f: eps %+.5f sigma %.5g Pa, J2 point %.5g Pa "
                "(%+.2f%%), eps_pl %.3e\n",
                T, f, s.eps, s.sig, mp.axial(), 100 * (s.sig / mp.axial() - 1), s.epl);
    EXPECT_GT(mp.epl, 2.0e-3);
    EXPECT_NEAR(s.sig / mp.axial(), 1.0, 0.02);
    checked++;
  }
  EXPECT_EQ(checked, 5);
}

// V4: hydrostatic compression to more than 3 sigma_y gives no plastic strain. All automata
// follow an exact affine compression (fix move). Automata more than 2 d inside the block are
// checked: nearer the surface the pairs' mean-stress terms B mix in the smaller volumetric
// strain of surface automata (missing faces), which is not hydrostatic.
TEST(Plasticity, V4_hydrostatic_no_plastic_strain)
{
  const double d = 1.0e-3, sy = 1.6e8;
  Sim sim(MPI_COMM_SELF);
  sim.cmd(fcc_block_3d(5, 5, 5, d) + "neighbor 1.0e-4 bin\npair_style mca\npair_coeff * * " +
          plastic_file() + " BILIN BILIN\nfix plast all mca/plasticity\ntimestep 2.0e-8");
  // linear strain -0.003 per axis: sigma_mean = K theta = -3.97 sigma_y
  const double rate = 0.003 / 2.0e-4;
  const double xc = 0.5 * (sim.eval("bound(all,xmin)") + sim.eval("bound(all,xmax)"));
  const double yc = 0.5 * (sim.eval("bound(all,ymin)") + sim.eval("bound(all,ymax)"));
  const double zc = 0.5 * (sim.eval("bound(all,zmin)") + sim.eval("bound(all,zmax)"));
  sim.cmd("fix x0 all store/state 0 x y z\nvariable R equal " + num(rate));
  const char *c[3] = {"x", "y", "z"};
  const double cen[3] = {xc, yc, zc};
  for (int k = 0; k < 3; k++)
    sim.cmd(std::string("variable d") + c[k] + " atom -v_R*time*(f_x0[" + std::to_string(k + 1) +
            "]-" + num(cen[k]) + ")\nvariable v" + c[k] + " atom -v_R*(f_x0[" +
            std::to_string(k + 1) + "]-" + num(cen[k]) + ")");
  sim.cmd("fix mv all move variable v_dx v_dy v_dz v_vx v_vy v_vz\n"
          "compute s all mca/atom smean seq epl nlink\n"
          "region rin block " +
          num(sim.eval("bound(all,xmin)") + 2.1 * d) + " " +
          num(sim.eval("bound(all,xmax)") - 2.1 * d) + " " +
          num(sim.eval("bound(all,ymin)") + 2.1 * d) + " " +
          num(sim.eval("bound(all,ymax)") - 2.1 * d) + " " +
          num(sim.eval("bound(all,zmin)") + 2.1 * d) + " " +
          num(sim.eval("bound(all,zmax)") - 2.1 * d) +
          " units box\ngroup inner region rin\n"
          "compute smin inner reduce ave c_s[1]\ncompute seqmax inner reduce max c_s[2]\n"
          "compute eplmax inner reduce max c_s[3]\ncompute eplall all reduce max c_s[3]\n"
          "thermo_style custom step c_smin c_seqmax c_eplmax c_eplall\nrun 10000");
  const double sm = sim.eval("c_smin"), seq = sim.eval("c_seqmax"), epl = sim.eval("c_eplmax");
  EXPECT_GT(sim.eval("count(inner)"), 10.0);
  std::printf("[ V4 hydrostatic ] interior sigma_mean %.4g Pa (%.2f sigma_y), largest sigma_eq "
              "%.3g Pa, largest eps_pl %.3g (all automata: %.3g)\n",
              sm, sm / sy, seq, epl, sim.eval("c_eplall"));
  EXPECT_LT(sm, -3.0 * sy);
  EXPECT_LT(seq, 1.0e-6 * sy);
  EXPECT_EQ(epl, 0.0);
}

// Two materials in series (soft below, hard above, linked across): only the soft part yields,
// and the force is the same through both.
TEST(Plasticity, two_material_bar)
{
  const double d = 1.0e-3;
  Sim sim(MPI_COMM_SELF);
  sim.cmd(hex_block_2d(12, 49, d) +
          "variable ymid equal 0.5*(bound(all,ymin)+bound(all,ymax))\n"
          "region rup block INF INF ${ymid} INF INF INF units box\nset region rup type 2\n"
          "neighbor 1.0e-4 bin\npair_style mca\npair_coeff * * " +
          plastic_file() + " SOFT HARD\nfix plast all mca/plasticity");
  UniaxialRig rig(sim, d, 2.0e-8, 0.08);
  const double ylo = rig.zlo, H = rig.zhi - rig.zlo;
  auto slab = [&](const std::string &name, double f0, double f1) {
    sim.cmd("region r" + name + " block " + num(sim.eval("bound(all,xmin)") + 3.5 * d) + " " +
            num(sim.eval("bound(all,xmax)") - 3.5 * d) + " " + num(ylo + f0 * H) + " " +
            num(ylo + f1 * H) + " INF INF units box\ngroup " + name + " region r" + name);
  };
  slab("lowmid", 0.15, 0.35);
  slab("upmid", 0.65, 0.85);
  sim.cmd("group soft type 1\ngroup hard type 2\n"
          "compute s all mca/atom syy epl\ncompute slo lowmid reduce ave c_s[1]\n"
          "compute sup upmid reduce ave c_s[1]\ncompute eps_soft lowmid reduce ave c_s[2]\n"
          "compute eps_hard hard reduce max c_s[2]\nvariable vy atom vy\n"
          "compute vsum mob reduce sum v_vy\nthermo_style custom step c_slo c_sup\n"
          "thermo 100000");
  rig.set_rate(20.0);
  sim.cmd("run " + std::to_string(rig.steps_for(0.005, 20.0)));
  const double slo = sim.eval("c_slo"), sup = sim.eval("c_sup");
  const double ftop = sim.eval("f_mca_rig_top[2]"), fbot = sim.eval("f_mca_rig_bot[2]");
  // the ends balance each other and the damping force gamma sum v of the stretching interior
  const double damping = 0.08 * sim.eval("c_vsum");
  std::printf("[ two-material bar ] sigma_yy soft %.5g Pa, hard %.5g Pa (%+.3f%%); reaction top "
              "%.5g N, bottom %.5g N, damping %.4g N; eps_pl soft %.3e, hard (max) %.3e\n",
              slo, sup, 100 * (slo / sup - 1), ftop, fbot, damping, sim.eval("c_eps_soft"),
              sim.eval("c_eps_hard"));
  EXPECT_GT(sim.eval("c_eps_soft"), 1.0e-3);
  EXPECT_EQ(sim.eval("c_eps_hard"), 0.0);
  EXPECT_NEAR(slo / sup, 1.0, 0.01);
  EXPECT_NEAR((ftop + fbot + damping) / fbot, 0.0, 0.003);
}

// Energy balance (doc/Howto_mca.rst): an isolated, undamped block set stretching by its initial
// velocity yields; kinetic + stored elastic + plastic work (econserve, the fix's ecouple)
// stays constant. Measured: 1.5% of the plastic work, independent of dt (the automaton's
// sigma_pl d eps_pl is not exactly what the pair correction removes near surfaces; see
// doc/fix_mca_plasticity.rst); the elastic block alone keeps it to 0.2% of its KE.
TEST(Plasticity, energy_balance)
{
  const double d = 1.0e-3;
  Sim sim(MPI_COMM_SELF);
  sim.cmd(hex_block_2d(12, 25, d) + "neighbor 1.0e-4 bin\npair_style mca\npair_coeff * * " +
          plastic_file() +
          " BILIN BILIN\nfix plast all mca/plasticity\n"
          "fix 1 all nve/sphere\nfix 2 all enforce2d\ntimestep 1.0e-8\n"
          "variable yc equal 0.5*(bound(all,ymin)+bound(all,ymax))\n"
          "variable vy atom 4000.0*(y-${yc})\nvelocity all set NULL v_vy NULL units box\n"
          "thermo_style custom step ke pe ecouple econserve f_plast[2]\nthermo 100\nrun 0");
  const double e0 = sim.eval("econserve"), k0 = sim.eval("ke");
  double worst = 0.0;
  for (int k = 0; k < 20; k++) {
    sim.cmd("run 200");
    worst = std::max(worst, std::fabs(sim.eval("econserve") - e0));
  }
  const double wpl = sim.eval("ecouple");
  std::printf("[ energy balance ] initial KE %.5g J, plastic work %.5g J (%.1f%% of it), KE %.4g, "
              "PE %.4g; largest |d econserve| %.3g J = %.2f%% of the plastic work\n",
              k0, wpl, 100 * wpl / k0, sim.eval("ke"), sim.eval("pe"), worst, 100 * worst / wpl);
  EXPECT_GT(wpl, 0.2 * k0);
  EXPECT_LT(worst, 0.02 * wpl);
}
