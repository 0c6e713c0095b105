// V9 parallel and newton invariance, V10 restart (doc/Howto_mca.rst). Run under mpirun -np 4 (or
// 2): the same deck on 1, 2 and 4 ranks (sub-communicators of MPI_COMM_WORLD), newton on and
// off; positions and per-automaton state agree to round-off, link counts exactly.
#include "mca_test.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

using namespace mca_test;

namespace {

const double D = 1.0e-3;

// plastic: the same collision ten times harder between automata that yield (fix
// mca/plasticity), so the plastic state is compared too; bond: and whose links break and
// whose contacts bond (fix mca/bond), so link counts are compared too
// drift: the uniform x velocity (m/s) on which the deck's velocity field rides
std::string deck(int dim, bool newton, bool plastic = false, bool bond = false,
                 double drift = 1000.0, bool thermal = false)
{
  std::string s = "newton " + std::string(newton ? "on" : "off") + "\n";
  if (dim == 2) {
    s += hex_block_2d(30, 20, D, "p s p");
    s += "variable ymid equal 0.5*(bound(all,ymin)+bound(all,ymax))\n"
         "region rup block INF INF ${ymid} INF INF INF units box\n";
  } else {
    s += fcc_block_3d(8, 4, 4, D, "p s s");
    s += "variable ymid equal 0.5*(bound(all,ymin)+bound(all,ymax))\n"
         "region rup block INF INF ${ymid} INF INF INF units box\n";
  }
  s += "set region rup type 2\n"
       "neighbor 0.0001 bin\nneigh_modify every 1 delay 0 check yes\n"
       "pair_style mca" +
      std::string(bond ? " core 0.99" : "") + "\npair_coeff * * " + repo_dir() +
      (bond ? "/tests/data/plastic.mca WELD WELD\nfix pl all mca/plasticity\nfix bd all mca/bond\n"
           : thermal ? "/tests/data/thermal.mca ALPL ALPL\nfix pl all mca/plasticity\n"
           : plastic ? "/tests/data/plastic.mca BILIN BILIN\nfix pl all mca/plasticity\n"
                     : "/tests/data/elastic.mca NU33 NU33\n") +
      "fix 1 all nve/sphere\ntimestep 1.0e-8\n"
      "variable vx atom " +
      num(drift) + "+0.4*sin(id*0.7)" + std::string(bond ? "+2.0e4*(y-${ymid})" : "") +
      "\n"
      "variable vy atom " +
      std::string(bond          ? "-80.0"
                      : plastic ? "-40.0"
                                : "-0.5") +
      "*(y-${ymid})/abs(y-${ymid}+1e-9)+0.3*cos(id*1.3)\n"
      "variable vz atom " +
      std::string(dim == 2 ? "0.0" : "0.3*sin(id*2.1)") +
      "\n"
      "velocity all set v_vx v_vy " +
      std::string(dim == 2 ? "NULL" : "v_vz") +
      " units box\n"
      "compute s all mca/atom sxx syy szz sxy nlink ncontact\n"
      "compute e all mca/atom epl wpl\n"
      "thermo_modify lost error\n";
  if (dim == 2) s += "fix 2 all enforce2d\n";
  // heat: a non-uniform start, conduction, plastic heating and convection on the free faces
  if (thermal)
    s += "fix tp all property/atom temperature heatflow ghost yes\n"
         "variable T0 atom 300.0+50.0*sin(id*0.37)\nset group all temperature v_T0\n"
         "fix th all mca/thermal boundary all 1.0e5 290.0\n";
  return s;
}

struct State {
  std::vector<double> x, v, s, e;    // e: eps_pl, w_pl
  std::vector<double> links;         // fix mca/bond: broken, formed in total, linked now
  std::vector<double> T, heat;       // fix mca/thermal: temperatures; the heat tallies
};

State snapshot(Sim &sim)
{
  State st{sim.gather("x", 3),
           sim.gather("v", 3),
           sim.gather("c_s", 6),
           sim.gather("c_e", 2),
           {},
           {},
           {}};
  if (sim.eval("is_defined(fix,bd)") != 0.0)
    st.links = {sim.eval("f_bd[3]"), sim.eval("f_bd[4]"), sim.eval("f_bd[5]")};
  if (sim.eval("is_defined(fix,th)") != 0.0) {
    st.T = sim.gather("temperature");
    for (int k = 1; k <= 10; k++) st.heat.push_back(sim.eval("f_th[" + std::to_string(k) + "]"));
  }
  return st;
}

// run fn on a communicator of the first n world ranks; returns true on ranks that took part
template <typename F> bool on_ranks(int n, F fn)
{
  MPI_Comm comm;
  const int me = world_rank();
  MPI_Comm_split(MPI_COMM_WORLD, me < n ? 0 : MPI_UNDEFINED, me, &comm);
  if (comm != MPI_COMM_NULL) {
    fn(comm);
    MPI_Comm_free(&comm);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  return me < n;
}

struct Diff {
  double x = 0, v = 0, s = 0, e = 0;
  long counts = 0;
};

Diff compare(const State &a, const State &b)
{
  Diff d;
  double smax = 0;
  for (size_t k = 0; k < a.s.size(); k++)
    if (k % 6 < 4) smax = std::max(smax, std::fabs(a.s[k]));
  for (size_t k = 0; k < a.x.size(); k++) {
    d.x = std::max(d.x, std::fabs(a.x[k] - b.x[k]));
    d.v = std::max(d.v, std::fabs(a.v[k] - b.v[k]));
  }
  for (size_t k = 0; k < a.s.size(); k++) {
    if (k % 6 < 4)
      d.s = std::max(d.s, std::fabs(a.s[k] - b.s[k]) / smax);
    else
      d.counts += (a.s[k] != b.s[k]);
  }
  double emax = 0;
  for (size_t k = 0; k < a.e.size(); k++) emax = std::max(emax, std::fabs(a.e[k]));
  for (size_t k = 0; k < a.e.size(); k++)
    if (emax > 0) d.e = std::max(d.e, std::fabs(a.e[k] - b.e[k]) / emax);
  return d;
}

void expect_same(const State &ref, const State &got, const std::string &what)
{
  ASSERT_EQ(ref.x.size(), got.x.size()) << what;
  const Diff d = compare(ref, got);
  std::printf("[ %s ] max |dx| %.2e m, |dv| %.2e m/s, |ds|/max|s| %.2e, |d eps_pl, w_pl|/max "
              "%.2e, count mismatches %ld\n",
              what.c_str(), d.x, d.v, d.s, d.e, d.counts);
  // round-off: positions ~1e-2 m carry ~1e-18 m ulps; velocities ~1e3 m/s ~1e-13 m/s ulps
  EXPECT_LT(d.x, 1.0e-14) << what;
  EXPECT_LT(d.v, 1.0e-9) << what;
  EXPECT_LT(d.s, 1.0e-8) << what;
  EXPECT_LT(d.e, 1.0e-8) << what;
  EXPECT_EQ(d.counts, 0) << what;
  // link counts (integers): exact
  ASSERT_EQ(ref.links.size(), got.links.size()) << what;
  for (size_t k = 0; k < ref.links.size(); k++) EXPECT_EQ(ref.links[k], got.links[k]) << what;
  // temperatures (~300 K, ulps ~6e-14 K) and the heat tallies to round-off
  ASSERT_EQ(ref.T.size(), got.T.size()) << what;
  ASSERT_EQ(ref.heat.size(), got.heat.size()) << what;
  double dT = 0.0, dh = 0.0;
  for (size_t k = 0; k < ref.T.size(); k++) dT = std::max(dT, std::fabs(ref.T[k] - got.T[k]));
  for (size_t k = 0; k < ref.heat.size(); k++)
    dh = std::max(dh,
                  std::fabs(ref.heat[k] - got.heat[k]) / std::max(1.0e-30, std::fabs(ref.heat[k])));
  if (!ref.T.empty()) {
    std::printf("[ %s ] max |dT| %.2e K, heat tallies |d|/|value| %.2e (plastic heat %.4g J, "
                "lost %.4g J, max T %.6g K)\n",
                what.c_str(), dT, dh, got.heat[0], got.heat[5], got.heat[7]);
    EXPECT_LT(dT, 1.0e-10) << what;
    EXPECT_LT(dh, 1.0e-9) << what;
  }
  if (!ref.links.empty())
    std::printf(
        "[ %s ] links broken %.0f, formed %.0f, linked now %.0f (reference %.0f %.0f %.0f)\n",
        what.c_str(), got.links[0], got.links[1], got.links[2], ref.links[0], ref.links[1],
        ref.links[2]);
}

const int NSTEPS = 300;

}    // namespace

// parameter: dimension (2, 3), plus 10 for the plastic deck, plus 20 for plastic + bonds (and
// the core of pair_style mca, at 0.99: the colliding halves' contacts reach it), plus 30 for
// plastic + heat
class Parallel : public ::testing::TestWithParam<int> {};

TEST_P(Parallel, V9_rank_count_and_newton_invariance)
{
  const int dim = GetParam() % 10;
  const bool thermal = GetParam() > 30;
  const bool plastic = GetParam() > 10, bond = GetParam() > 20 && !thermal;
  // snapshots while the two halves are in contact (step 100) and after the rebound (300)
  State ref[2];
  on_ranks(1, [&](MPI_Comm comm) {
    Sim sim(comm);
    sim.cmd(deck(dim, true, plastic, bond, 1000.0, thermal) + "run 100");
    ref[0] = snapshot(sim);
    sim.cmd("run " + std::to_string(NSTEPS - 100));
    ref[1] = snapshot(sim);
    // the deck exercises contacts and links
    double nc = 0, nl = 0;
    for (size_t k = 0; k < ref[0].s.size(); k += 6) {
      nl += ref[0].s[k + 4];
      nc += ref[0].s[k + 5];
    }
    EXPECT_GT(nc + (bond ? ref[0].links[1] : 0.0), 10.0);    // contacts (or bonded ones)
    EXPECT_GT(nl, 100.0);
    if (plastic) {    // and plasticity
      double epl = 0;
      for (size_t k = 0; k < ref[1].e.size(); k += 2) epl = std::max(epl, ref[1].e[k]);
      std::printf("[ %dD plastic ] largest eps_pl %.3e\n", dim, epl);
      EXPECT_GT(epl, 1.0e-4);
    }
    if (bond) {    // and links that break and form, and pairs pressed into the core
      std::printf("[ %dD bonds ] broken %.0f, formed %.0f\n", dim, ref[1].links[0],
                  ref[1].links[1]);
      EXPECT_GT(ref[1].links[0], 0.0);
      EXPECT_GT(ref[1].links[1], 0.0);
      Sim bare(comm);
      std::string d = deck(dim, true, plastic, bond, 1000.0, thermal);
      d.replace(d.find(" core 0.99"), 10, "");
      bare.cmd(d + "run 100");
      const State b = snapshot(bare);
      double dx = 0;
      for (size_t k = 0; k < b.x.size(); k++) dx = std::max(dx, std::fabs(b.x[k] - ref[0].x[k]));
      std::printf("[ %dD bonds ] the core moves positions by up to %.3g m in 100 steps\n", dim, dx);
      EXPECT_GT(dx, 1.0e-10);
    }
  });
  for (int n : {1, 2, 4}) {
    if (n > world_size()) continue;
    for (bool newton : {true, false}) {
      if (n == 1 && newton) continue;
      State got[2];
      on_ranks(n, [&](MPI_Comm comm) {
        Sim sim(comm);
        sim.cmd(deck(dim, newton, plastic, bond, 1000.0, thermal) + "run 100");
        got[0] = snapshot(sim);
        sim.cmd("run " + std::to_string(NSTEPS - 100));
        got[1] = snapshot(sim);
      });
      if (world_rank() == 0)
        for (int k = 0; k < 2; k++)
          expect_same(ref[k], got[k],
                      std::to_string(dim) +
                          (thermal       ? "D heat"
                               : bond    ? "D bonds"
                               : plastic ? "D plastic"
                                         : "D") +
                          " np " + std::to_string(n) + " newton " + (newton ? "on" : "off") +
                          (k ? " step 300" : " step 100"));
    }
  }
}

TEST_P(Parallel, V10_restart_equals_continuous_run)
{
  const int dim = GetParam() % 10;
  const bool thermal = GetParam() > 30;
  const bool plastic = GetParam() > 10, bond = GetParam() > 20 && !thermal;
  const int n = world_size();
  const std::string file = std::string(MCA_BINARY_DIR) + "/v10_" + std::to_string(GetParam()) +
      "d_np" + std::to_string(n) + ".restart";
  State cont, restarted;
  on_ranks(n, [&](MPI_Comm comm) {
    Sim sim(comm);
    sim.cmd(deck(dim, true, plastic, bond, 1000.0, thermal) + "run " + std::to_string(NSTEPS / 2) +
            "\nwrite_restart " + file + "\nrun " + std::to_string(NSTEPS / 2));
    cont = snapshot(sim);
  });
  on_ranks(n, [&](MPI_Comm comm) {
    Sim sim(comm);
    sim.cmd("read_restart " + file +
            "\nneighbor 0.0001 bin\nneigh_modify every 1 delay 0 check yes\n"
            "fix 1 all nve/sphere\ncompute s all mca/atom sxx syy szz sxy nlink ncontact\n"
            "compute e all mca/atom epl wpl\n" +
            std::string(plastic ? "fix pl all mca/plasticity\n" : "") +
            std::string(bond ? "fix bd all mca/bond\n" : "") +
            std::string(thermal ? "fix tp all property/atom temperature heatflow ghost yes\n"
                                  "fix th all mca/thermal boundary all 1.0e5 290.0\n"
                                : "") +
            std::string(dim == 2 ? "fix 2 all enforce2d\n" : "") + "run " +
            std::to_string(NSTEPS / 2));
    restarted = snapshot(sim);
  });
  if (world_rank() == 0)
    expect_same(cont, restarted,
                std::to_string(dim) +
                    (thermal       ? "D heat"
                         : bond    ? "D bonds"
                         : plastic ? "D plastic"
                                   : "D") +
                    " restart np " + std::to_string(n));
}

INSTANTIATE_TEST_SUITE_P(Dim, Parallel, ::testing::Values(2, 3, 12, 13, 22, 23, 32, 33));

// Restart in a periodic box is exact: a 2D hex block, periodic in x and y, with plasticity and
// bonds and velocities that carry automata across the boundary within the first step; 1 step,
// write_restart, read_restart, 1 step gives bitwise the state of 2 straight steps with newton
// on. (LAMMPS's FixNeighHistory::write_restart, called after the write_restart command
// renumbers the ghosts, attached the records of those automata's pairs to other atoms: 106
// of 3,600 links lost and positions off by 1.1e-7 d after one step; FixMCAHistory.) With
// newton off each automaton of a pair across a periodic or rank boundary keeps a copy of the
// record of its own, and the state agrees to round-off (measured: |dv| 4.4e-16 m/s, one ulp of
// the 3 m/s velocities; stresses 2.1e-15 of the largest; plastic state and links exact).
TEST(Restart, periodic_box_is_bitwise_exact)
{
  const int n = world_size();
  for (const char *newton : {"on", "off"}) {
    const std::string file = std::string(MCA_BINARY_DIR) + "/periodic_np" + std::to_string(n) +
        "_" + newton + ".restart";
    const std::string dyn = "fix 1 all nve/sphere\nfix 2 all enforce2d\ntimestep 1.0e-8\n";
    const std::string models = "fix pl all mca/plasticity\nfix bd all mca/bond\n";
    const std::string deck = std::string("newton ") + newton + "\n" +
        hex_block_2d(30, 20, D, "p p p") +
        "neighbor 0.0001 bin\nneigh_modify every 1 delay 0 "
        "check yes\npair_style mca\npair_coeff * * " +
        repo_dir() +
        "/tests/data/plastic.mca "
        "WELD WELD\n" +
        models + dyn +
        "variable vx atom 0.4*sin(id*0.7)+3.0*sin(id*2.3)\n"
        "variable vy atom 0.3*cos(id*1.3)+3.0*cos(id*0.37)\n"
        "velocity all set v_vx v_vy 0.0 units box\nset group all omega 0 0 100\n"
        "compute s all mca/atom sxx syy szz sxy nlink ncontact\ncompute e all mca/atom epl wpl\n"
        "run 1\n";
    State straight, restarted;
    on_ranks(n, [&](MPI_Comm comm) {
      Sim sim(comm);
      sim.cmd(deck + "run 1");
      straight = snapshot(sim);
    });
    on_ranks(n, [&](MPI_Comm comm) {
      Sim sim(comm);
      sim.cmd(deck + "write_restart " + file + "\nclear\nread_restart " + file +
              "\nneighbor 0.0001 bin\nneigh_modify every 1 delay 0 check yes\n" + models + dyn +
              "compute s all mca/atom sxx syy szz sxy nlink ncontact\n"
              "compute e all mca/atom epl wpl\nrun 1");
      restarted = snapshot(sim);
    });
    if (world_rank() != 0) continue;
    ASSERT_EQ(straight.x.size(), restarted.x.size());
    const Diff d = compare(straight, restarted);
    std::printf("[ periodic restart np %d newton %s ] max |dx| %.2e m, |dv| %.2e m/s, |ds|/max|s| "
                "%.2e, |d eps_pl, w_pl| %.2e, link counts differing %ld\n",
                n, newton, d.x, d.v, d.s, d.e, d.counts);
    if (std::string(newton) == "on") {
      EXPECT_EQ(straight.x, restarted.x);
      EXPECT_EQ(straight.v, restarted.v);
      EXPECT_EQ(straight.s, restarted.s);
      EXPECT_EQ(straight.e, restarted.e);
    } else {
      double vmax = 0.0;
      for (double v : straight.v) vmax = std::max(vmax, std::fabs(v));
      EXPECT_LE(d.x, 4.0 * std::numeric_limits<double>::epsilon() * 0.03);    // box 30 mm
      EXPECT_LE(d.v, 4.0 * std::numeric_limits<double>::epsilon() * vmax);
      EXPECT_LE(d.s, 1.0e-14);
      EXPECT_LE(d.e, 1.0e-14);
      EXPECT_EQ(d.counts, 0);
    }
    EXPECT_EQ(straight.links, restarted.links) << newton;
  }
}

// Per-pair state survives the neighbour-list rebuilds: the records are canonical (a = lower
// tag) whichever atom's list holds them (PairMCA::transfer_history). Galilean invariance: the
// plastic + bonds deck riding on a uniform drift of 1000 m/s (records handed between the
// atoms' lists and across the periodic boundary at the rebuilds of every few steps) gives
// the state of the same deck without drift (rebuilds seldom): stresses, plastic state and
// link counts, velocities less the drift, positions less the drift's displacement.
TEST(ListRebuilds, pair_state_survives_galilean_invariance)
{
  for (int dim : {2, 3}) {
    const double drift = 1000.0, t = NSTEPS * 1.0e-8;
    State moving, still;
    double lx = 0.0, nbuild[2] = {0.0, 0.0};
    on_ranks(1, [&](MPI_Comm comm) {
      for (int k = 0; k < 2; k++) {
        Sim sim(comm);
        sim.cmd(deck(dim, true, true, true, k ? 0.0 : drift) + "run " + std::to_string(NSTEPS));
        (k ? still : moving) = snapshot(sim);
        lx = sim.eval("lx");
        nbuild[k] = static_cast<double>(lammps_get_thermo(sim.lmp, "nbuild"));
      }
    });
    if (world_rank() != 0) continue;
    std::printf("[ %dD ] list builds: %.0f with drift, %.0f without\n", dim, nbuild[0], nbuild[1]);
    EXPECT_GT(nbuild[0], 5.0 * std::max(nbuild[1], 1.0));    // 60 vs 9 in 2D, 60 vs 5 in 3D
    ASSERT_EQ(moving.x.size(), still.x.size());
    for (size_t k = 0; k < moving.x.size(); k += 3) {
      // x periodic: the drift's displacement less whole box lengths
      const double sx = moving.x[k] - still.x[k] - drift * t;
      moving.x[k] = still.x[k] + sx - lx * std::nearbyint(sx / lx);
      moving.v[k] -= drift;
    }
    // round-off of positions ~1e-2 m shifted by 3 mm and of the relative velocities
    expect_same(still, moving, std::to_string(dim) + "D bonds, drift 1000 m/s vs none");
  }
}

// A run on n ranks with newton on or off: the positions of every automaton and a few global
// values (link counts, tool loads).
using RankRun = std::function<void(int n, State &st, std::vector<double> &g, bool newton)>;

// 1, 2 and 4 ranks (as many as the world has), newton on and off, against 1 rank with newton
// on: positions within dxmax (round-off, or round-off as a stirred weld amplifies it), the
// first `exact` global values equal (counts), the others within 1e-6 relative; returns the
// reference's values (on world rank 0)
std::vector<double> expect_rank_invariance(const char *what, const RankRun &run, size_t exact,
                                           double dxmax = 1.0e-12)
{
  State ref;
  std::vector<double> gref;
  run(1, ref, gref, true);
  if (world_rank() == 0) {
    std::printf("[ %s np 1 newton on (reference) ] values", what);
    for (double v : gref) std::printf(" %.9g", v);
    std::printf("\n");
  }
  for (int n : {1, 2, 4})
    for (bool newton : {true, false}) {
      if (n > world_size() || (n == 1 && newton)) continue;
      State got;
      std::vector<double> g;
      run(n, got, g, newton);
      if (world_rank() != 0) continue;
      EXPECT_EQ(got.x.size(), ref.x.size());
      if (got.x.size() != ref.x.size()) continue;
      double dx = 0.0;
      for (size_t k = 0; k < ref.x.size(); k++) dx = std::max(dx, std::fabs(ref.x[k] - got.x[k]));
      std::printf("[ %s np %d newton %s ] max |dx| vs np 1 newton on %.2e m; values", what, n,
                  newton ? "on" : "off", dx);
      for (double v : g) std::printf(" %.9g", v);
      std::printf("\n");
      EXPECT_LT(dx, dxmax);
      for (size_t k = 0; k < gref.size(); k++)
        if (k < exact)
          EXPECT_EQ(g[k], gref[k]) << what << " value " << k << ", np " << n;
        else
          EXPECT_NEAR(g[k], gref[k], 1.0e-6 * std::fabs(gref[k]) + 1.0e-12)
              << what << " value " << k << ", np " << n;
    }
  return gref;
}

// a deck of examples/ (example_deck) on n ranks: positions and the global values `outputs`
RankRun deck_run(const std::string &deck, const std::string &work, const std::string &vars,
                 const std::vector<std::string> &outputs)
{
  return [=](int n, State &st, std::vector<double> &g, bool newton) {
    on_ranks(n, [&](MPI_Comm comm) {
      Sim sim(comm);
      sim.cmd("newton " + std::string(newton ? "on" : "off") + "\n" +
              example_deck(deck, work + "/np" + std::to_string(n) + (newton ? "" : "_off"), vars));
      st.x = sim.gather("x", 3);
      g.clear();
      for (const auto &o : outputs) g.push_back(sim.eval(o));
    });
  };
}

// the quick FSW deck (examples/fsw/in.fsw), shortened: stages 1-2 of 1 and 0.5 wave
// transits and a 0.1 mm weld; 1, 2 and 4 ranks, newton on and off, give the same link
// counts and positions within round-off (the tool spans ranks)
TEST(ParallelFSW, quick_deck_link_counts_and_positions)
{
  const auto ref = expect_rank_invariance(
      "FSW",
      deck_run("fsw/in.fsw", std::string(MCA_BINARY_DIR) + "/fsw_parallel",
               "variable quick index 1\nvariable t1 index 1\nvariable t2 index 0.5\n"
               "variable travel index 0.1e-3\n",
               {"f_bond[3]", "f_bond[4]", "f_bond[5]", "f_tool[1]"}),
      3);
  if (world_rank() == 0) {
    EXPECT_GT(ref[0] + ref[1], 0.0);    // the weld has begun: links change
  }
}

// the 3D deck at the small size (fsw3d_small_vars): 1, 2 and 4 ranks, newton on and off,
// give the same link counts, the same dwell loads and tool work, and the same positions
// within 1e-9 m = 2e-6 d: the round-off of the force sums (their order differs) grows in the
// stirred zone, to 4e-12 m between newton on and off on one rank at the end of the program
// (with a 0.2 mm deep shoulder and 0.2 mm of travel a link decision flips after 4,500 steps
// and the runs part: a chaotic weld)
TEST(ParallelFSW3D, small_deck_link_counts_loads_and_positions)
{
  const auto ref = expect_rank_invariance(
      "FSW 3D",
      deck_run("fsw3d/in.fsw3d", std::string(MCA_BINARY_DIR) + "/fsw3d_parallel",
               fsw3d_small_vars(),
               {"f_bond[3]", "f_bond[4]", "f_bond[5]", "f_loads[1]", "f_loads[2]", "f_tool[8]"}),
      3, 1.0e-9);
  if (world_rank() == 0) {
    EXPECT_GT(ref[0] + ref[1], 0.0);    // links break and form
    EXPECT_GT(ref[3], 0.0);             // the shoulder presses on the plates in the dwell
    EXPECT_GT(ref[4], 0.0);             // and the spindle drives them
  }
}

// a tilted tool with a motion program (fix rigid-tool: variables of time) plunging and
// turning into a 3D plate that spans the ranks: 1, 2 and 4 ranks, newton on and off, give the
// same positions within round-off and the same axial force and spindle torque
TEST(ParallelTool, tilted_program_plunge)
{
  const auto ref = expect_rank_invariance(
      "tool program",
      [&](int n, State &st, std::vector<double> &g, bool newton) {
        on_ranks(n, [&](MPI_Comm comm) {
          Sim sim(comm);
          sim.cmd("newton " + std::string(newton ? "on" : "off") + "\n" +
                  fcc_block_3d(6, 6, 6, D, "s s s") +
                  "variable xc equal 0.5*(bound(all,xmin)+bound(all,xmax))\n"
                  "variable yc equal 0.5*(bound(all,ymin)+bound(all,ymax))\n"
                  "variable zt equal bound(all,zmax)\n");
          const double xc = sim.eval("v_xc"), yc = sim.eval("v_yc"), zt = sim.eval("v_zt");
          sim.cmd(
              "region rt cylinder z " + num(xc) + " " + num(yc) + " " + num(2.1 * D) + " " +
              num(zt - 0.8 * D) + " INF units box\nset region rt type 2\nregion gap cylinder z " +
              num(xc) + " " + num(yc) + " " + num(3.5 * D) + " " + num(zt - 1.5 * D) + " " +
              num(zt - 0.8 * D) +
              " units box\ndelete_atoms region gap\nreset_atoms id sort yes\ngroup tool type 2\n"
              "group plate type 1\n"
              "neighbor 0.0001 bin\nneigh_modify every 1 delay 0 check yes\n"
              "pair_style mca\npair_coeff * * " +
              repo_dir() +
              "/potentials/duralumin.mca D16T Tool\nfix nve plate nve/sphere\n"
              "variable vz equal -60.0*(time<6.0e-6)\nvariable vx equal 5.0*(time>=6.0e-6)\n"
              "variable wz equal 3000.0*(time/4.0e-6)*(time<4.0e-6)+3000.0*(time>=4.0e-6)\n"
              "fix t tool rigid-tool center " +
              num(xc) + " " + num(yc) + " " + num(zt - 0.35 * D) +
              " vel v_vx 0 v_vz omega 0 0 v_wz tilt -3 0 1 0\n"
              "timestep 2.0e-8\nthermo 100000\nthermo_modify lost error\nrun 400");
          st.x = sim.gather("x", 3);
          g = {sim.eval("f_t[12]"), sim.eval("f_t[13]"), sim.eval("f_t[8]")};
        });
      },
      0);
  if (world_rank() == 0) {
    EXPECT_GT(ref[0], 1.0);    // the plunging tool presses into the plate
    EXPECT_LT(ref[1], 0.0);    // and the plate resists its spin
  }
}

// Automata that cross rank boundaries many times: a linked 2D block flying diagonally through
// a periodic box, ten boundary crossings per automaton on a 2 x 2 rank grid. None is lost
// (thermo_modify lost error), every link survives the migrations, the block moves rigidly
// (displacement = v t for every automaton), and 1, 2 and 4 ranks agree.
TEST(Migration, block_crossing_rank_boundaries_keeps_atoms_and_links)
{
  const double vx = 2000.0, vy = 1500.0, dt = 1.0e-8;
  const int nsteps = 5000;    // 0.1 m in x: five times across the 20 mm box
  auto run = [&](int n, std::vector<double> &disp, double *out) {
    on_ranks(n, [&](MPI_Comm comm) {
      Sim sim(comm);
      sim.cmd("units si\ndimension 2\nboundary p p p\natom_style sphere\natom_modify map array\n"
              "comm_modify vel yes\nlattice hex 0.001\nregion box block 0 20 0 12 -0.5 0.5\n"
              "create_box 1 box\nregion blk block 4 12 3 8 INF INF\ncreate_atoms 1 region blk\n"
              "reset_atoms id sort yes\nset type 1 diameter 0.001\n"
              "neighbor 0.0001 bin\nneigh_modify every 1 delay 0 check yes\n"
              "pair_style mca\npair_coeff * * " +
              repo_dir() +
              "/tests/data/elastic.mca NU33\n"
              "fix 1 all nve/sphere\nfix 2 all enforce2d\ntimestep " +
              num(dt) +
              "\n"
              "velocity all set " +
              num(vx) + " " + num(vy) +
              " 0.0 units box\n"
              "compute a all mca/atom nlink\ncompute nl all reduce sum c_a\n"
              "compute d all displace/atom\nthermo_modify lost error\n"
              "thermo_style custom step c_nl atoms\nrun 0\nvariable nl0 equal $(c_nl)\n"
              "run " +
              std::to_string(nsteps));
      disp = sim.gather("c_d", 4);
      out[0] = sim.eval("v_nl0");
      out[1] = sim.eval("c_nl");
      out[2] = static_cast<double>(lammps_get_natoms(sim.lmp));
      out[3] = sim.eval("count(all)");
    });
  };
  std::vector<double> ref;
  double r[4];
  run(1, ref, r);
  const double t = nsteps * dt;
  for (int n : {1, 2, 4}) {
    if (n > world_size()) continue;
    std::vector<double> got;
    double o[4];
    run(n, got, o);
    if (world_rank() != 0) continue;
    double dev = 0.0, dref = 0.0;
    for (size_t k = 0; k < got.size(); k += 4) {
      dev = std::max(dev, std::hypot(got[k] - vx * t, got[k + 1] - vy * t));
      dref = std::max(dref, std::fabs(got[k] - ref[k]) + std::fabs(got[k + 1] - ref[k + 1]));
    }
    std::printf("[ migration np %d ] %.0f automata, links %.0f -> %.0f, travelled %.3g m; max "
                "|disp - v t| %.2e m, max |disp - disp(np 1)| %.2e m\n",
                n, o[2], o[0] / 2, o[1] / 2, vx * t, dev, dref);
    EXPECT_EQ(o[2], r[2]);
    EXPECT_EQ(o[3], r[2]);
    EXPECT_GT(o[0], 0.0);
    EXPECT_EQ(o[1], o[0]);      // no link lost in the migrations
    EXPECT_LT(dev, 1.0e-12);    // rigid translation (d = 1e-3 m)
    EXPECT_LT(dref, 1.0e-12);
  }
}
