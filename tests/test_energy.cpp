// The energy balance of pair mca (doc/Howto_mca.rst, "Energy"): stored elastic energy as a
// function of the current state (the continuum energy of a uniformly strained block; nothing
// left once a contact is released or a link is gone), and the dissipation channels of
// compute mca/energy against their closed form (Coulomb slip mu N x) or the work done on the
// automata (a block yielding). The rigid tool's chord velocity: a
// ring linked to a spinning tool co-rotates without drifting.
#include "mca_test.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace mca_test;

namespace {

const double D = 1.0e-3;
const double E = 72.0e9, NU = 0.33;    // NU33, FRAC, BILIN of tests/data

std::string elastic_file()
{
  return repo_dir() + "/tests/data/elastic.mca";
}

std::string plastic_file()
{
  return repo_dir() + "/tests/data/plastic.mca";
}

// two automata along x in a 2D box, a at 0 (type 1), b at x (type tb; the same type makes
// them linked, types 1 and 2 a contact); pair: the pair_style mca options; mats: the
// materials of types 1 and 2
std::string two_automata(double x, const std::string &pair, const std::string &mats, int tb = 2)
{
  return "units si\ndimension 2\nboundary s s p\natom_style sphere\natom_modify map array\n"
         "comm_modify vel yes\nregion box block -0.01 0.01 -0.01 0.01 -0.0005 0.0005 units "
         "box\ncreate_box 2 box\ncreate_atoms 1 single 0 0 0 units box\ncreate_atoms " +
      std::to_string(tb) + " single " + num(x) + " 0 0 units box\nset type * diameter " + num(D) +
      "\nneighbor 1.0e-4 nsq\npair_style mca packing hex " + pair + "\npair_coeff * * " +
      elastic_file() + " " + mats + "\nfix 2 all enforce2d\n";
}

// Stored energy of a uniformly strained block against the continuum: G e:e + lambda theta^2 / 2
// per volume for the applied small strain (plane strain in 2D: eps_zz = 0), on the interior
// automata (per-atom energy, compute pe/atom: half of each pair and the automaton's own part)
double interior_energy_error(int dim, const double eps[3][3])
{
  Sim sim(MPI_COMM_SELF);
  sim.cmd((dim == 2 ? hex_block_2d(20, 24, D) : fcc_block_3d(6, 6, 6, D)) +
          "pair_style mca\npair_coeff * * " + elastic_file() + " NU33 NU33\ntimestep 1.0e-8\n");
  const int nsteps = 1000;
  const double T = nsteps * 1.0e-8;
  double L[3][3];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) L[i][j] = eps[i][j] / T;
  affine_motion(sim, dim, L);
  const char *c[3] = {"x", "y", "z"};
  std::string in = "region rin block ";
  for (int k = 0; k < 3; k++)
    in += (k < dim) ? num(sim.eval(std::string("bound(all,") + c[k] + "min)") + 2.1 * D) + " " +
            num(sim.eval(std::string("bound(all,") + c[k] + "max)") - 2.1 * D) + " "
                    : "INF INF ";
  sim.cmd(in +
          "units box\ngroup inner region rin\ncompute ea all pe/atom pair\n"
          "compute e inner reduce sum c_ea\nthermo_style custom step pe c_e\nrun " +
          std::to_string(nsteps));
  const double G = E / (2 * (1 + NU)), lam = 2 * G * NU / (1 - 2 * NU);
  double theta = 0.0, ee = 0.0;
  for (int i = 0; i < 3; i++) theta += eps[i][i];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) ee += eps[i][j] * eps[j][i];
  // the affine motion over T of the small strain: its end state is eps (to first order; the
  // motion's rotation part is zero for a symmetric eps)
  const double w = G * ee + 0.5 * lam * theta * theta;
  const double omega = (dim == 2) ? std::sqrt(3.0) / 2.0 * D * D * D : D * D * D / std::sqrt(2.0);
  const double n = sim.eval("count(inner)");
  const double got = sim.eval("c_e") / (n * omega);
  std::printf("[ stored energy %dD ] interior %.6g J/m^3, continuum %.6g J/m^3 (%+.4f%%), %g "
              "automata\n",
              dim, got, w, 100 * (got / w - 1), n);
  return got / w - 1.0;
}

}    // namespace

TEST(StoredEnergy, uniform_strain_is_the_continuum_energy)
{
  // biaxial with shear (2D: in plane); uniaxial-like and volumetric (3D)
  const double e2[3][3] = {{4.0e-4, 1.5e-4, 0}, {1.5e-4, -2.0e-4, 0}, {0, 0, 0}};
  const double e3[3][3] = {{3.0e-4, 1.0e-4, 0}, {1.0e-4, -1.0e-4, 0.5e-4}, {0, 0.5e-4, 2.0e-4}};
  EXPECT_NEAR(interior_energy_error(2, e2), 0.0, 0.01);
  EXPECT_NEAR(interior_energy_error(3, e3), 0.0, 0.01);
}

// A contact pressed to ~165 MPa and released, and a link pulled apart until it is gone: once
// the pair has separated its automata carry no stress, sigma_zz included, and store nothing.
TEST(StoredEnergy, released_contact_and_dropped_link_leave_nothing)
{
  for (const bool linked : {false, true}) {
    Sim sim(MPI_COMM_SELF);
    // two automata along x: a contact (NU33 VISC has an interface, no initial links) or a
    // link (the same type)
    sim.cmd(two_automata(D, "cutoff 1.5", "NU33 VISC", linked ? 1 : 2) +
            "timestep 1.0e-8\ncompute s all mca/atom sxx syy szz\n"
            "compute sz all reduce max c_s[3]\ncompute sn all reduce min c_s[3]\n"
            "compute sx all reduce min c_s[1]\nthermo_style custom step pe c_sx c_sz\n"
            "group b id 2\n");
    // press (contact) or stretch (link), then pull b away beyond the range
    const double v = linked ? 2.0 : -2.0;
    sim.cmd("velocity b set " + num(v) + " 0 0 units box\nfix mv b move linear " + num(v) +
            " 0 0 units box\nrun 1500");
    const double sx = sim.eval("c_sx"), szz = sim.eval(linked ? "c_sz" : "c_sn");
    const double pe_loaded = sim.eval("pe");
    sim.cmd("unfix mv\nfix mv b move linear 20 0 0 units box\nrun 5000");
    std::printf("[ released %s ] loaded: sigma_xx %.4g Pa, sigma_zz %.4g Pa, pe %.4g J; after: "
                "sigma_zz %.3g Pa, pe %.3g J\n",
                linked ? "link" : "contact", sx, szz, pe_loaded, sim.eval("c_sz"), sim.eval("pe"));
    EXPECT_GT(std::fabs(szz), 1.0e7);    // the pair did load them
    EXPECT_GT(pe_loaded, 0.0);
    EXPECT_EQ(sim.eval("c_sz"), 0.0);
    EXPECT_EQ(sim.eval("c_sn"), 0.0);
    EXPECT_EQ(sim.eval("pe"), 0.0);
  }
}

// The core (pair_style mca core s): two automata closer than s r0 are pressed apart by
// -M (s - r / r0), M the P-wave moduli K + 4G/3 of their half cells in series, a potential of
// the distance alone with the energy S0 r0 M (s - r / r0)^2 / 2. A contact made at
// r = 0.7 r0 starts stress-free, so with the core at 0.8 its force and energy are the core's
// alone; at 0.85 r0 there is none.

TEST(Core, force_and_energy_are_the_closed_form)
{
  // NU33: E 72 GPa, nu 0.33; STIFF: K 175 GPa, G 81 GPa (tests/data/elastic.mca)
  const double K1 = E / (3 * (1 - 2 * NU)), G1 = E / (2 * (1 + NU));
  const double M1 = K1 + 4 * G1 / 3, M2 = 175.0e9 + 4 * 81.0e9 / 3;
  const double M = 2 * M1 * M2 / (M1 + M2), S0 = D * D / std::sqrt(3.0);
  for (const double s : {0.7, 0.85}) {
    Sim sim(MPI_COMM_SELF);
    sim.cmd(two_automata(s * D, "core 0.8", "NU33 STIFF") +
            "timestep 1.0e-9\nthermo_style custom step pe ke\nrun 0");
    const double gap = (s < 0.8) ? 0.8 - s : 0.0;
    const double F = S0 * M * gap, W = 0.5 * S0 * D * M * gap * gap;
    std::printf("[ core ] r = %.2f r0: force on a %.8g N (closed form %.8g), pe %.8g J (%.8g)\n", s,
                sim.eval("fx[1]"), -F, sim.eval("pe"), W);
    EXPECT_NEAR(sim.eval("fx[1]"), -F, 1.0e-12 * S0 * M);
    EXPECT_NEAR(sim.eval("fx[2]"), F, 1.0e-12 * S0 * M);
    EXPECT_NEAR(sim.eval("pe"), W, 1.0e-12 * S0 * D * M);
  }
}

// Two automata thrown at each other fast enough to pass r = 0.8 r0 as a bare contact rebound;
// with the core at 0.8 they turn back at a larger distance. Both collisions are elastic (the
// head-on contact has no slip): the kinetic energy after the rebound is the one before, to the
// integrator's O(dt^2) (0.1%), so the core's forces are the gradient of its energy.
TEST(Core, head_on_rebound_conserves_energy)
{
  double smin[2];
  for (const int with_core : {0, 1}) {
    Sim sim(MPI_COMM_SELF);
    sim.cmd(two_automata(D, with_core ? "core 0.8" : "core 0", "NU33 STIFF") +
            "timestep 1.0e-9\nthermo_style custom step pe ke\nfix 1 all nve/sphere\ngroup a id "
            "1\ngroup b id 2\nvelocity a set 1000 0 0 units "
            "box\nvelocity b set -1000 0 0 units box\nrun 0");
    const double ke0 = sim.eval("ke");
    double s = 1.0, lo = 1.0;
    for (int k = 0; k < 400 && !(s > 1.0 && lo < 1.0); k++) {
      sim.cmd("run 10 pre no post no");
      s = (sim.eval("x[2]") - sim.eval("x[1]")) / D;
      lo = std::min(lo, s);
    }
    smin[with_core] = lo;
    std::printf("[ core rebound ] core %s: closest r = %.4f r0, kinetic energy after / before "
                "%.6f, pe after %.3g J\n",
                with_core ? "0.8" : "off", lo, sim.eval("ke") / ke0, sim.eval("pe"));
    ASSERT_GT(s, 1.0) << "the automata did not separate";
    EXPECT_NEAR(sim.eval("ke") / ke0, 1.0, 1.0e-3);
    EXPECT_EQ(sim.eval("pe"), 0.0);
  }
  EXPECT_LT(smin[0], 0.8);        // the bare contact lets them pass the core's distance
  EXPECT_GT(smin[1], smin[0]);    // the core turns them back earlier
}

// Coulomb slip: a row slid over an unlinked block under the normal load N dissipates mu N x
// (compute mca/energy [3]) for the slip x, once it slides steadily.
TEST(Dissipation, coulomb_slip_work_is_mu_N_x)
{
  const double mu = 0.3, p = 1.0e7;
  Sim sim(MPI_COMM_SELF);
  const double fy = -p * D * D;
  sim.cmd(slip_rig(D, p, elastic_file(), "NU33"));
  const double w0 = sim.eval("c_en[3]"), x0 = sim.eval("xcm(top,x)");
  const double b0 = sim.eval("xcm(block,x)");
  sim.cmd("run 20000");
  const double slip = (sim.eval("xcm(top,x)") - x0) - (sim.eval("xcm(block,x)") - b0);
  const double N = -fy * sim.eval("count(top)");
  const double w = sim.eval("c_en[3]") - w0, want = mu * N * slip;
  std::printf("[ slip work ] %.6g J over a slip of %.4g m under N = %.4g N: mu N x = %.6g J "
              "(%+.3f%%)\n",
              w, slip, N, want, 100 * (w / want - 1));
  EXPECT_NEAR(w / want, 1.0, 0.01);
}

// A block set stretching by its initial velocity yields, undamped: kinetic + stored + plastic
// dissipation (compute mca/energy) stays constant. Measured: 0.37% of the dissipation (the
// J2 work sigma_pl d eps_pl of the automata, Plasticity.energy_balance: 1.5%); what remains is
// the stored energy's inexactness in the non-uniform field (Conservation.V8_energy_drift).
TEST(Dissipation, plastic_block_balances)
{
  Sim sim(MPI_COMM_SELF);
  sim.cmd(hex_block_2d(12, 25, D) + "neighbor 1.0e-4 bin\npair_style mca\npair_coeff * * " +
          plastic_file() +
          " BILIN BILIN\nfix plast all mca/plasticity\nfix 1 all nve/sphere\nfix 2 all "
          "enforce2d\ntimestep 1.0e-8\nvariable yc equal 0.5*(bound(all,ymin)+bound(all,ymax))\n"
          "variable vy atom 4000.0*(y-${yc})\nvelocity all set NULL v_vy NULL units box\n"
          "compute en all mca/energy\ncompute k all ke\ncompute re all erotate/sphere\n"
          "variable etot equal c_k+c_re+c_en[1]+c_en[6]\nthermo_style custom step v_etot\n"
          "thermo 100\nrun 0");
  const double e0 = sim.eval("v_etot"), k0 = sim.eval("c_k");
  double worst = 0.0;
  for (int n = 0; n < 20; n++) {
    sim.cmd("run 200");
    worst = std::max(worst, std::fabs(sim.eval("v_etot") - e0));
  }
  const double wpl = sim.eval("c_en[2]");
  std::printf("[ plastic balance ] initial KE %.5g J, plastic dissipation %.5g J (J2 work %.5g "
              "J), largest |d E| %.3g J = %.3f%% of the dissipation\n",
              k0, wpl, sim.eval("f_plast"), worst, 100 * worst / wpl);
  EXPECT_GT(wpl, 0.2 * k0);
  EXPECT_LT(worst, 0.01 * wpl);
}

// The tallies of the corrections are the stored energy's exact drop. A block bent and sheared
// elastically far past yield, at rest, then one step with plasticity on: the radial return
// relaxes it at once, and kinetic + stored + dissipated energy is what was stored before, to
// the step's O(dt^2) (measured -0.18% of the dissipation in 2D, -0.045% at half the step;
// -0.08% in 3D). The corrections also move the automata's mean stresses (the mean rule, the 2D
// plastic sigma_zz), which changes every pair's mean-stress part and the automata's own
// energy; without that part of the tally the 3D block is off by +1.3%.
double correction_step_error(int dim)
{
  Sim sim(MPI_COMM_SELF);
  sim.cmd((dim == 2 ? hex_block_2d(12, 25, D) : fcc_block_3d(5, 5, 5, D)) +
          "neighbor 1.0e-4 bin\npair_style mca\npair_coeff * * " + plastic_file() +
          " BILIN BILIN\ntimestep 1.0e-8\n" + (dim == 2 ? "fix 2 all enforce2d\n" : ""));
  std::string c[3];
  const char *xyz[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; k++)
    c[k] = num(0.5 *
               (sim.eval(std::string("bound(all,") + xyz[k] + "min)") +
                sim.eval(std::string("bound(all,") + xyz[k] + "max)")));
  // dilation, shear and a bend over T = 1e-5 s (1000 steps)
  const std::string X = "(f_x0[1]-" + c[0] + ")", Y = "(f_x0[2]-" + c[1] + ")",
                    Z = "(f_x0[3]-" + c[2] + ")";
  sim.cmd("fix x0 all store/state 0 x y z\nvariable vx atom (4e-3*" + X + "+3e-3*" + Y + "+0.3*" +
          Y + "^2)/1.0e-5\nvariable vy atom (-1e-3*" + Y + "+2e-3*" + X + "+0.2*" + X +
          "^2)/1.0e-5\nvariable vz atom 2e-3*" + Z +
          "/1.0e-5\nvariable dx atom time*v_vx\nvariable dy atom time*v_vy\nvariable dz atom "
          "time*v_vz\n" +
          (dim == 3 ? "fix mv all move variable v_dx v_dy v_dz v_vx v_vy v_vz\n"
                    : "fix mv all move variable v_dx v_dy NULL v_vx v_vy NULL\n") +
          "compute en all mca/energy\ncompute k all ke\ncompute re all erotate/sphere\n"
          "thermo_style custom step pe c_en[6]\nrun 1000\nunfix mv\nvelocity all set 0 0 0\n"
          "fix 1 all nve/sphere\nrun 0");
  const double e0 = sim.eval("pe+c_en[6]");
  sim.cmd("fix plast all mca/plasticity\nthermo_style custom step pe c_k c_re c_en[6]\nrun 1");
  const double dis = sim.eval("c_en[6]");
  const double e1 = sim.eval("c_k+c_re+pe+c_en[6]");
  std::printf("[ correction step %dD ] stored before %.6g J; after: kinetic %.3g J, stored %.6g "
              "J, dissipated %.6g J: off by %+.4f%% of the dissipation\n",
              dim, e0, sim.eval("c_k+c_re"), sim.eval("pe"), dis, 100 * (e1 - e0) / dis);
  EXPECT_GT(dis, 0.2 * e0);
  return (e1 - e0) / dis;
}

TEST(Dissipation, correction_step_tallies_the_exact_energy_drop)
{
  EXPECT_NEAR(correction_step_error(2), 0.0, 0.003);
  EXPECT_NEAR(correction_step_error(3), 0.0, 0.003);
}

// Plastic flow in an isochoric pure shear: a periodic block, pressed hydrostatically to about
// 600 MPa (3D; 2D plane strain 0.3% biaxial), then sheared by the box (fix deform, true strain
// rate 2000 /s) to a true strain of 0.14 with perfect plasticity past 1%. The box's work,
// -P:D V dt summed each step, is kinetic + stored + dissipated energy. Measured -0.8% (2D) and
// -0.14% (3D) of the work; with the current contact arm as the weight of d theta instead of
// the pair law's share (doc/pair_mca.rst) -6.1% and -4.2%: the stretched faces' extra weight
// adds a volume change the flow does not have, and energy the stored energy does not hold.
double isochoric_flow_error(int dim)
{
  Sim sim(MPI_COMM_SELF);
  sim.cmd((dim == 2 ? hex_block_2d(10, 12, D, "p p p") : fcc_block_3d(5, 5, 5, D, "p p p")) +
          "neighbor 1.0e-4 bin\npair_style mca\npair_coeff * * " + plastic_file() +
          " BILIN BILIN\nfix 1 all nve/sphere\n" + (dim == 2 ? "fix 2 all enforce2d\n" : "") +
          "timestep 1.0e-8\ncompute en all mca/energy\ncompute k all ke\ncompute re all "
          "erotate/sphere\ncompute p all pressure NULL virial\nthermo_style custom step pe\n" +
          (dim == 2 ? "fix d all deform 1 x trate -300 y trate -300 remap v\n"
                    : "fix d all deform 1 x trate -300 y trate -300 z trate -300 remap v\n") +
          "run 1000\nunfix d\nfix plast all mca/plasticity\nvariable pw equal "
          "-(c_p[1]-c_p[2])*2000*vol\nfix wk all ave/time 1 1 1 v_pw ave running\nrun 0");
  const double e0 = sim.eval("c_k+c_re+pe+c_en[6]"), t0 = sim.eval("time");
  const double p0 = -(sim.eval("c_p[1]") + sim.eval("c_p[2]")) / 2.0;
  sim.cmd("fix d all deform 1 x trate 2000 y trate -2000 remap v\nthermo_style custom step pe "
          "c_en[6] f_wk\nrun 7000");
  const double w = sim.eval("f_wk") * (sim.eval("time") - t0);
  const double de = sim.eval("c_k+c_re+pe+c_en[6]") - e0;
  std::printf("[ isochoric flow %dD ] mean stress after pressing %.3g Pa (2D: per length, N/m); "
              "box work %.5g J, kinetic + stored + "
              "dissipated %.5g J (plastic %.5g J, J2 work %.5g J): off by %+.3f%% of the work\n",
              dim, p0, w, de, sim.eval("c_en[2]"), sim.eval("f_plast"), 100 * (w - de) / w);
  EXPECT_GT(sim.eval("c_en[6]"), 0.5 * w);
  return (w - de) / w;
}

TEST(Dissipation, isochoric_plastic_flow_balances)
{
  EXPECT_NEAR(isochoric_flow_error(2), 0.0, 0.015);
  EXPECT_NEAR(isochoric_flow_error(3), 0.0, 0.015);
}

// The rigid tool moves the pair with its chord velocity: a ring of automata linked to a
// spinning tool disk co-rotates with it; its mean radius after 10 revolutions is the one after
// the spin-up (the end-of-step velocity drifted it inward by ~omega^2 dt^2 / 2 of the radius
// per step, 0.12 d here).
TEST(RigidTool, linked_ring_corotates_without_drift)
{
  Sim sim(MPI_COMM_SELF);
  const double dt = 2.4e-7, w = 1.0e-3 / dt;    // omega dt = 1e-3
  const int rev = static_cast<int>(std::lround(2.0 * M_PI / (w * dt)));
  sim.cmd("units si\ndimension 2\nboundary s s p\natom_style sphere\natom_modify map array\n"
          "comm_modify vel yes\nlattice hex " +
          num(D) +
          "\nregion box block -10 10 -10 10 -0.5 0.5\ncreate_box 2 box\nregion disk cylinder z 0 "
          "0 " +
          num(4.3 * D) +
          " INF INF units box\ncreate_atoms 1 region disk\nregion core cylinder z 0 0 " +
          num(3.2 * D) + " INF INF units box\nset region core type 2\nset type * diameter " +
          num(D) + "\nneighbor 1.0e-4 bin\npair_style mca mass_scale 100\npair_coeff * * " +
          elastic_file() + " NU33 TOOLR\ngroup tool type 2\ngroup ring type 1\ntimestep " +
          num(dt) + "\nfix t tool rigid-tool center 0 0 0 vel 0 0 0 omega 0 0 " + num(w) +
          " ramp " + num(2 * rev * dt) +
          "\nfix 1 ring nve/sphere\nfix 2 all enforce2d\nvariable r atom sqrt(x*x+y*y)\n"
          "compute r ring reduce ave v_r\nthermo_style custom step c_r\nthermo " +
          std::to_string(rev) + "\nrun 0");
  const double r_rest = sim.eval("c_r");
  sim.cmd("run " + std::to_string(3 * rev));
  const double r0 = sim.eval("c_r");
  sim.cmd("run " + std::to_string(10 * rev));
  const double r1 = sim.eval("c_r");
  std::printf("[ ring ] mean radius at rest %.6g m, after spin-up %.6g m, 10 revolutions later "
              "%.6g m: drift %.3g d\n",
              r_rest, r0, r1, (r1 - r0) / D);
  EXPECT_NEAR(r0, r_rest, 0.01 * D);    // linked: the ring stays on the tool
  EXPECT_LT(std::fabs(r1 - r0), 1.0e-3 * D);
}
