#!/usr/bin/env python3
"""Friction stir welding sweep of the seed paper (Table 1) with the LAMMPS Python module.

Runs examples/fsw/in.fsw for V_rot/V_trans = 38, 19, 9.5 (V_rot = 7.6 m/s, V_trans = 0.2,
0.4, 0.8 m/s), writes fsw_table.csv (porosity, crack content, seam widths, tool torque,
run time per regime; with --replicas N the mean, standard deviation and 95% confidence
interval over N runs, each perturbed by a random velocity field of 1e-9 m/s from its seed),
fsw_runs.csv (every run), porosity_vs_ratio.png next to the paper's values, and keeps each
run's weld pictures in <outdir>/ratio_<r>[_s<seed>]/.

  PYTHONPATH=build/python python3 examples/fsw/sweep.py [--jobs 2] [--quick] [--d 0.25e-3]
      [--ms 100] [--travel 9e-3] [--ratios 38,19,9.5] [--thermal [--no-softening]] [--replicas N]
      [--outdir fsw_sweep]
  mpirun -np 2 python3 examples/fsw/sweep.py --mpi     (with python3-mpi4py: each regime on
                                                        all ranks, one after the other)
Without --mpi the regimes run as --jobs separate serial LAMMPS instances at once.
"""
import argparse
import csv
import multiprocessing
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
PAPER = {38.0: 4.2, 19.0: 6.5, 9.5: 23.4}    # Table 1, porosity vol.%
VROT = 7.6


def run_dir(outdir, ratio, seed):
    """A run's directory: ratio_<r> (no perturbation) or ratio_<r>_s<seed> (a replica)."""
    return os.path.join(os.path.abspath(outdir), f"ratio_{ratio:g}" + (f"_s{seed}" if seed else ""))


def run_regime(ratio, args, comm=None, seed=0):
    """One regime (one replica): returns a dict of results (rank 0) or None."""
    from lammps import lammps

    out = run_dir(args.outdir, ratio, seed)
    os.makedirs(out, exist_ok=True)
    vtrans = VROT / ratio
    cmd = ["-nocite", "-log", os.path.join(out, "log.lammps"), "-screen", "none",
           "-var", "vtrans", repr(vtrans), "-var", "vrot", repr(VROT), "-var", "out", out,
           "-var", "quick", "1" if args.quick else "0", "-var", "ms", repr(args.ms)]
    if args.d:
        cmd += ["-var", "d", repr(args.d)]
    if args.travel:
        cmd += ["-var", "travel", repr(args.travel)]
    if args.thermal:
        cmd += ["-var", "thermal", "1", "-var", "soften", "0" if args.no_softening else "1"]
    if seed:
        cmd += ["-var", "seed", str(seed)]
    for nv in getattr(args, "var", None) or []:    # further deck variables: name=value
        name, value = nv.split("=", 1)
        cmd += ["-var", name, value]
    if getattr(args, "material", None):
        cmd += ["-var", "pot", os.path.abspath(args.material)]
    t0 = time.time()
    cwd = os.getcwd()
    os.chdir(HERE)    # the deck finds ../../potentials
    lmp = lammps(cmdargs=cmd, comm=comm) if comm is not None else lammps(cmdargs=cmd)
    lmp.file("in.fsw")
    steps = lmp.get_thermo("step")
    ranks = lmp.extract_setting("world_size")
    natoms = lmp.get_natoms()
    lmp.close()
    os.chdir(cwd)
    res = collect(out, ratio)
    res["seed"] = seed
    res["steps"], res["ranks"], res["automata"] = steps, ranks, natoms
    res["wall_s"] = time.time() - t0
    return res


def collect(out, ratio):
    """A regime's results from its files: the RESULT lines of log.lammps, tool.dat, fsw.dump."""
    vals = {}
    for line in open(os.path.join(out, "log.lammps")):
        if line.startswith("RESULT"):
            f = line.split()[1:]
            for k in range(0, len(f) - 1, 2):
                try:
                    vals[f[k]] = float(f[k + 1])
                except ValueError:    # a word (trace_from)
                    vals[f[k]] = f[k + 1]
    res = {
        "ratio": ratio,
        "V_trans_m_s": VROT / ratio,
        "porosity_pct": 100.0 * vals["porosity"],
        "crack_pct": 100.0 * vals["crack"],
        "automata_in_seam": vals["automata"],
        "seam_above_mm": 1e3 * vals["seam_above"],
        "seam_below_mm": 1e3 * vals["seam_below"],
        "tool_work_J": vals["tool_work"],
        "energy_residual": vals["residual_fraction"],
        "links_broken": vals["links_broken"],
        "links_formed": vals["links_formed"],
    }
    res["seam_below_over_above"] = res["seam_below_mm"] / max(res["seam_above_mm"], 1e-30)
    # with heat (-var thermal 1): peak temperature, heat input and partition, thermocouples
    for k in ("peak_T", "peak_over_Tmelt", "peak_dx_from_tool", "peak_dy_from_joint", "molten",
              "heat_input", "torque_x_omega", "heat_plastic", "heat_friction", "cold_work",
              "heat_in_tool", "heat_lost_to_frame", "T_above_1mm", "T_below_1mm"):
        if k in vals:
            res[k] = vals[k]
    # the spindle's torque and the travel force, means over every step of the steady weld
    # (the deck's RESULT torque, force_travel: after the tool has left its start footprint)
    res["torque_N_m"] = vals["torque"]
    res["Fx_N"] = vals["force_travel"]
    res["trace_mm"] = 1e3 * (vals["trace_x1"] - vals["trace_x0"])
    res["paper_porosity_pct"] = PAPER.get(ratio, float("nan"))
    res.update(analyse(out))
    return res


def last_frame(dump):
    """The last frame of fsw.dump as a dict of numpy columns."""
    import numpy as np

    text = open(dump).read().split("ITEM: TIMESTEP")[-1].splitlines()
    head = [k for k, line in enumerate(text) if line.startswith("ITEM: ATOMS")][0]
    names = text[head].split()[2:]
    data = np.array([list(map(float, line.split())) for line in text[head + 1:] if line.strip()])
    return {n: data[:, k] for k, n in enumerate(names)}


def analyse(out, R=1.5e-3):
    """Mixing behind the tool and the material in front of it, from the final frame."""
    import numpy as np

    f = last_frame(os.path.join(out, "fsw.dump"))
    rows = [list(map(float, line.split())) for line in open(os.path.join(out, "tool.dat"))
            if line.strip() and not line.startswith("#")]
    xc = rows[-1][1]
    plates = f["type"] < 3
    y, x = f["y"], f["x"]
    tool = f["type"] == 3
    yj = 0.5 * (y[tool].max() + y[tool].min())
    band = plates & (np.abs(y - yj) < R)
    res = {}
    # mixing index behind the tool: share of the "foreign" plate on each side of the joint
    # line (Me1 below it, Me2 above it), in slices of R/3 from the tool's rear edge
    prof = []
    for k in range(9):
        x1, x0 = xc - R - k * R / 3, xc - R - (k + 1) * R / 3
        sl = band & (x < x1) & (x >= x0)
        above, below = sl & (y > yj), sl & (y < yj)
        fa = np.mean(f["type"][above] == 2) if above.any() else float("nan")
        fb = np.mean(f["type"][below] == 1) if below.any() else float("nan")
        prof.append(((k + 0.5) / 3, fa, fb))
    res["mixing_profile"] = prof
    # in front of the tool: automata per lattice site (1 = perfect packing) and pressure
    front = plates & (x > xc + R) & (x < xc + 2 * R) & (np.abs(y - yj) < R)
    ref = plates & (x > xc + 3 * R) & (x < xc + 4 * R) & (np.abs(y - yj) < R)
    res["front_density"] = front.sum() / max(ref.sum(), 1)
    res["front_pressure_MPa"] = -1e-6 * np.mean(0.5 * (f["sxx"][front] + f["syy"][front]))
    res["rear_pressure_MPa"] = -1e-6 * np.mean(0.5 * (f["sxx"][band & (x < xc - R) & (x > xc - 2 * R)]
                                                      + f["syy"][band & (x < xc - R) & (x > xc - 2 * R)]))
    return res


def worker(item):
    ratio, seed, args = item
    tag = f"V_rot/V_trans = {ratio:g}" + (f", replica {seed}" if seed else "")
    print(f"[sweep] {tag}: started", flush=True)
    r = run_regime(ratio, args, seed=seed)
    print(f"[sweep] {tag}: porosity {r['porosity_pct']:.2f} vol.% (paper "
          f"{r['paper_porosity_pct']}), crack {r['crack_pct']:.2f}%, {r['wall_s']:.0f} s", flush=True)
    return r


# two-sided 95% points of Student's t for 1..30 degrees of freedom (then the normal's 1.96)
T95 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179,
       2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
       2.060, 2.056, 2.052, 2.048, 2.045, 2.042]


def ensemble(runs, keys):
    """Mean, sample standard deviation and 95% confidence half-width of the mean of each key
    over the replicas of one regime (a single run: std and CI are nan)."""
    import math

    out = {"ratio": runs[0]["ratio"], "replicas": len(runs)}
    n = len(runs)
    for k in keys:
        v = [r[k] for r in runs if k in r and isinstance(r[k], (int, float)) and math.isfinite(r[k])]
        if not v:
            continue
        m = sum(v) / len(v)
        out[k] = m
        if len(v) > 1:
            sd = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1))
            t = T95[len(v) - 2] if len(v) - 1 <= len(T95) else 1.96
            out[k + "_std"], out[k + "_ci95"] = sd, t * sd / math.sqrt(len(v))
        else:
            out[k + "_std"] = out[k + "_ci95"] = float("nan")
    out["replicas"] = n
    return out


def welch(a, b, key):
    """Difference of two ensemble means (b - a), its 95% confidence half-width (Welch's t with
    the Welch-Satterthwaite degrees of freedom) and those degrees of freedom."""
    import math

    va, vb = a[key + "_std"] ** 2 / a["replicas"], b[key + "_std"] ** 2 / b["replicas"]
    df = (va + vb) ** 2 / (va ** 2 / (a["replicas"] - 1) + vb ** 2 / (b["replicas"] - 1))
    t = T95[min(max(int(df), 1), len(T95)) - 1] if df < len(T95) else 1.96
    return b[key] - a[key], t * math.sqrt(va + vb), df


def plot(results, outdir):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker

    rs = sorted(results, key=lambda r: r["ratio"])
    fig, ax = plt.subplots(figsize=(6, 4))
    ci = [r.get("porosity_pct_ci95", float("nan")) for r in rs]
    n = rs[0].get("replicas", 1)
    ax.errorbar([r["ratio"] for r in rs], [r["porosity_pct"] for r in rs],
                yerr=None if n < 2 else ci, fmt="o-", capsize=4,
                label="MCA (this package)" + (f": mean of {n} replicas, 95% CI" if n > 1 else ""))
    ax.plot(sorted(PAPER), [PAPER[k] for k in sorted(PAPER)], "s--", label="seed paper, Table 1")
    ax.set_xlabel(r"$V_{rot}/V_{trans}$")
    ax.set_ylabel("porosity of the weld (vol.%)")
    ax.set_xscale("log")
    ax.set_xticks(sorted(PAPER))
    ax.set_xticklabels([f"{k:g}" for k in sorted(PAPER)])
    ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.legend()
    fig.tight_layout()
    png = os.path.join(outdir, "porosity_vs_ratio.png")
    fig.savefig(png, dpi=120)
    # mixing behind the tool: the foreign plate's share on each side of the joint line
    fig, axes = plt.subplots(1, len(rs), figsize=(4 * len(rs), 3.5), sharey=True, squeeze=False)
    for ax, r in zip(axes[0], sorted(rs, key=lambda r: -r["ratio"])):
        d = [p[0] for p in r["mixing_profile"]]
        ax.plot(d, [p[1] for p in r["mixing_profile"]], "o-", color="r", label="Me2 above the joint line")
        ax.plot(d, [p[2] for p in r["mixing_profile"]], "s-", color="b", label="Me1 below it")
        ax.set_title(f"V_rot/V_trans = {r['ratio']:g}")
        ax.set_xlabel("distance behind the tool's rear edge / R")
        ax.set_ylim(0, 1)
    axes[0][0].set_ylabel("share of the other plate's material")
    axes[0][0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, "mixing_behind_tool.png"), dpi=120)
    return png


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ratios", default="38,19,9.5")
    ap.add_argument("--jobs", type=int, default=min(3, os.cpu_count() or 1))
    ap.add_argument("--mpi", action="store_true", help="run each regime on all MPI ranks (mpi4py)")
    ap.add_argument("--quick", action="store_true", help="the deck's quick variant (d = 0.5 mm, 2 mm)")
    ap.add_argument("--d", type=float, default=None, help="automaton size (m)")
    ap.add_argument("--travel", type=float, default=None, help="tool travel (m)")
    ap.add_argument("--ms", type=float, default=100.0, help="mass scaling factor")
    ap.add_argument("--thermal", action="store_true", help="with heat (in.fsw -var thermal 1)")
    ap.add_argument("--no-softening", action="store_true",
                    help="with --thermal: no Johnson-Cook softening (in.fsw -var soften 0)")
    ap.add_argument("--replicas", type=int, default=1,
                    help="runs per regime, each perturbed by its seed (in.fsw -var seed)")
    ap.add_argument("--var", action="append", metavar="NAME=VALUE",
                    help="a further deck variable (in.fsw -var NAME VALUE); repeatable")
    ap.add_argument("--material", default=None, help="material file instead of duralumin.mca")
    ap.add_argument("--outdir", default="fsw_sweep")
    ap.add_argument("--report", action="store_true",
                    help="no runs: rebuild the table and plots from the regimes in --outdir")
    args = ap.parse_args()
    try:    # every regime's analysis needs numpy: say so now, not after the runs
        import numpy  # noqa: F401
    except ImportError:
        return f"sweep.py: numpy is missing for {sys.executable} (apt-get install python3-numpy)"
    args.outdir = os.path.abspath(args.outdir)
    os.makedirs(args.outdir, exist_ok=True)
    ratios = [float(r) for r in args.ratios.split(",")]
    # longest regime first, so that parallel jobs finish together
    ratios.sort(reverse=True)

    seeds = list(range(1, args.replicas + 1)) if args.replicas > 1 else [0]
    jobs = [(r, sd) for r in ratios for sd in seeds]
    t0 = time.time()
    if args.report:
        runs = []
        for r, sd in jobs:
            out = run_dir(args.outdir, r, sd)
            res = collect(out, r)
            res["seed"], res["wall_s"] = sd, float("nan")
            for line in open(os.path.join(out, "log.lammps")):
                if line.startswith("Total wall time:"):
                    h, m, sec = map(int, line.split()[-1].split(":"))
                    res["wall_s"] = 3600 * h + 60 * m + sec
            runs.append(res)
    elif args.mpi:
        from mpi4py import MPI

        comm = MPI.COMM_WORLD
        runs = []
        for r, sd in jobs:
            if comm.rank == 0:
                print(f"[sweep] V_rot/V_trans = {r:g}, seed {sd}: started on {comm.size} ranks",
                      flush=True)
            res = run_regime(r, args, comm, seed=sd)
            if comm.rank == 0:
                print(f"[sweep] V_rot/V_trans = {r:g}, seed {sd}: porosity "
                      f"{res['porosity_pct']:.2f} vol.%, {res['wall_s']:.0f} s", flush=True)
            runs.append(res)
        if comm.rank != 0:
            return
    elif args.jobs > 1:
        with multiprocessing.get_context("spawn").Pool(args.jobs) as pool:
            runs = pool.map(worker, [(r, sd, args) for r, sd in jobs], chunksize=1)
    else:
        runs = [worker((r, sd, args)) for r, sd in jobs]

    keys = ["V_trans_m_s", "porosity_pct", "paper_porosity_pct", "crack_pct",
            "seam_above_mm", "seam_below_mm", "seam_below_over_above", "torque_N_m", "Fx_N", "trace_mm",
            "front_density", "front_pressure_MPa", "rear_pressure_MPa",
            "tool_work_J", "energy_residual", "links_broken", "links_formed", "automata",
            "automata_in_seam", "steps", "ranks", "wall_s"]
    if args.thermal:
        keys[-3:-3] = ["peak_T", "peak_over_Tmelt", "peak_dx_from_tool", "peak_dy_from_joint",
                       "molten", "heat_input", "torque_x_omega", "heat_plastic", "heat_friction",
                       "cold_work", "heat_in_tool", "heat_lost_to_frame", "T_above_1mm",
                       "T_below_1mm"]
    # every run, then per regime the ensemble: mean, std and 95% CI of every measure
    with open(os.path.join(args.outdir, "fsw_runs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["ratio", "seed"] + keys, extrasaction="ignore")
        w.writeheader()
        for r in sorted(runs, key=lambda r: (-r["ratio"], r["seed"])):
            w.writerow(r)
    results = []
    for r in sorted(ratios, reverse=True):
        mine = [x for x in runs if x["ratio"] == r]
        e = ensemble(mine, keys)
        e["mixing_profile"] = mine[0]["mixing_profile"]
        results.append(e)
    table = os.path.join(args.outdir, "fsw_table.csv")
    cols = ["ratio", "replicas"]
    for k in keys:
        cols += [k] if args.replicas < 2 else [k, k + "_std", k + "_ci95"]
    with open(table, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols, extrasaction="ignore")
        w.writeheader()
        for r in results:
            w.writerow(r)
    print(f"[sweep] table: {table} (every run: fsw_runs.csv)")
    with open(os.path.join(args.outdir, "mixing_behind_tool.csv"), "w") as f:
        f.write("ratio,distance_behind_rear_edge_over_R,Me2_share_above_joint,Me1_share_below_joint\n")
        for r in results:
            for dist, fa, fb in r["mixing_profile"]:
                f.write(f"{r['ratio']:g},{dist:.3f},{fa:.4f},{fb:.4f}\n")
    try:
        print(f"[sweep] plot: {plot(results, args.outdir)}")
    except ImportError:
        print("[sweep] matplotlib missing: no plot (apt-get install python3-matplotlib)")
    if args.replicas > 1:    # consecutive regimes: is the change of the mean porosity significant?
        for a, b in zip(results, results[1:]):
            diff, ci, df = welch(a, b, "porosity_pct")
            print(f"[sweep] {a['ratio']:g} -> {b['ratio']:g}: porosity {diff:+.2f} +- {ci:.2f} "
                  f"vol.% (95% CI, Welch, {df:.1f} dof): "
                  f"{'significant' if abs(diff) > ci else 'not significant'}")
    por = [r["porosity_pct"] for r in results]
    ci = [r.get("porosity_pct_ci95", float("nan")) for r in results]
    mono = all(a < b for a, b in zip(por, por[1:]))
    pm = " / ".join(f"{p:.2f}" + (f" +- {c:.2f}" if c == c else "") for p, c in zip(por, ci))
    print(f"[sweep] porosity {pm} vol.% for ratios "
          f"{' / '.join(f'{r:g}' for r in sorted(ratios, reverse=True))} "
          f"({results[0]['replicas']} run(s) each{', mean +- 95% CI' if args.replicas > 1 else ''}); "
          f"means rise monotonically: {mono}; total {time.time() - t0:.0f} s")


if __name__ == "__main__":
    sys.exit(main())
