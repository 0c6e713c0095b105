#!/usr/bin/env python3
"""Friction stir welding sweep of the seed paper (Table 1) with the LAMMPS Python module.

Runs examples/fsw/in.fsw for V_rot/V_trans = 38, 19, 9.5 (V_rot = 7.6 m/s, V_trans = 0.2,
0.4, 0.8 m/s), writes fsw_table.csv (porosity, crack content, seam widths, tool torque,
run time per regime), porosity_vs_ratio.png next to the paper's values, and keeps each
regime's weld pictures in <outdir>/ratio_<r>/.

  PYTHONPATH=build/python python3 examples/fsw/sweep.py [--jobs 2] [--quick] [--d 0.25e-3]
      [--ms 100] [--travel 9e-3] [--ratios 38,19,9.5] [--outdir fsw_sweep]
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


def run_regime(ratio, args, comm=None):
    """One regime: returns a dict of results (rank 0) or None."""
    from lammps import lammps

    out = os.path.join(os.path.abspath(args.outdir), f"ratio_{ratio:g}")
    os.makedirs(out, exist_ok=True)
    vtrans = VROT / ratio
    cmd = ["-nocite", "-log", os.path.join(out, "log.lammps"), "-screen", "none",
           "-var", "vtrans", repr(vtrans), "-var", "vrot", repr(VROT), "-var", "out", out,
           "-var", "quick", "1" if args.quick else "0", "-var", "ms", repr(args.ms)]
    if args.d:
        cmd += ["-var", "d", repr(args.d)]
    if args.travel:
        cmd += ["-var", "travel", repr(args.travel)]
    t0 = time.time()
    cwd = os.getcwd()
    os.chdir(HERE)    # the deck finds ../../potentials
    lmp = lammps(cmdargs=cmd, comm=comm) if comm is not None else lammps(cmdargs=cmd)
    lmp.file("in.fsw")
    res = {
        "ratio": ratio,
        "V_trans_m_s": vtrans,
        "porosity_pct": 100.0 * lmp.extract_compute("por", 0, 1)[0],
        "crack_pct": 100.0 * lmp.extract_compute("por", 0, 1)[1],
        "automata_in_seam": lmp.extract_compute("por", 0, 1)[2],
        "seam_above_mm": 1e3 * lmp.extract_variable("wup"),
        "seam_below_mm": 1e3 * lmp.extract_variable("wlo"),
        "tool_work_J": lmp.extract_variable("wtool"),
        "energy_residual": lmp.extract_variable("resid") / max(lmp.extract_variable("wtool"), 1e-30),
        "links_broken": lmp.extract_fix("bond", 0, 1, 2),
        "links_formed": lmp.extract_fix("bond", 0, 1, 3),
        "automata": lmp.get_natoms(),
        "steps": lmp.get_thermo("step"),
        "ranks": lmp.extract_setting("world_size"),
    }
    lmp.close()
    os.chdir(cwd)
    res["seam_below_over_above"] = res["seam_below_mm"] / max(res["seam_above_mm"], 1e-30)
    # mean tool torque over the second half of the weld (tool.dat: time x Fx Fy Tz ...)
    rows = [list(map(float, line.split())) for line in open(os.path.join(out, "tool.dat"))
            if line.strip() and not line.startswith("#")]
    half = rows[len(rows) // 2:]
    res["torque_N_m"] = sum(r[4] for r in half) / max(len(half), 1)
    res["Fx_N"] = sum(r[2] for r in half) / max(len(half), 1)
    res["wall_s"] = time.time() - t0
    res["paper_porosity_pct"] = PAPER.get(ratio, float("nan"))
    return res


def worker(item):
    ratio, args = item
    print(f"[sweep] V_rot/V_trans = {ratio:g}: started", flush=True)
    r = run_regime(ratio, args)
    print(f"[sweep] V_rot/V_trans = {ratio:g}: porosity {r['porosity_pct']:.2f} vol.% (paper "
          f"{r['paper_porosity_pct']}), crack {r['crack_pct']:.2f}%, {r['wall_s']:.0f} s", flush=True)
    return r


def plot(results, outdir):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rs = sorted(results, key=lambda r: r["ratio"])
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot([r["ratio"] for r in rs], [r["porosity_pct"] for r in rs], "o-", label="MCA (this package)")
    ax.plot(sorted(PAPER), [PAPER[k] for k in sorted(PAPER)], "s--", label="seed paper, Table 1")
    ax.set_xlabel(r"$V_{rot}/V_{trans}$")
    ax.set_ylabel("porosity of the weld (vol.%)")
    ax.set_xscale("log")
    ax.set_xticks(sorted(PAPER))
    ax.set_xticklabels([f"{k:g}" for k in sorted(PAPER)])
    ax.legend()
    fig.tight_layout()
    png = os.path.join(outdir, "porosity_vs_ratio.png")
    fig.savefig(png, dpi=120)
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
    ap.add_argument("--outdir", default="fsw_sweep")
    args = ap.parse_args()
    args.outdir = os.path.abspath(args.outdir)
    os.makedirs(args.outdir, exist_ok=True)
    ratios = [float(r) for r in args.ratios.split(",")]
    # longest regime first, so that parallel jobs finish together
    ratios.sort(reverse=True)

    t0 = time.time()
    if args.mpi:
        from mpi4py import MPI

        comm = MPI.COMM_WORLD
        results = []
        for r in ratios:
            if comm.rank == 0:
                print(f"[sweep] V_rot/V_trans = {r:g}: started on {comm.size} ranks", flush=True)
            res = run_regime(r, args, comm)
            if comm.rank == 0:
                print(f"[sweep] V_rot/V_trans = {r:g}: porosity {res['porosity_pct']:.2f} vol.%, "
                      f"{res['wall_s']:.0f} s", flush=True)
            results.append(res)
        if comm.rank != 0:
            return
    elif args.jobs > 1:
        with multiprocessing.get_context("spawn").Pool(args.jobs) as pool:
            results = pool.map(worker, [(r, args) for r in ratios], chunksize=1)
    else:
        results = [worker((r, args)) for r in ratios]

    table = os.path.join(args.outdir, "fsw_table.csv")
    keys = ["ratio", "V_trans_m_s", "porosity_pct", "paper_porosity_pct", "crack_pct",
            "seam_above_mm", "seam_below_mm", "seam_below_over_above", "torque_N_m", "Fx_N",
            "tool_work_J", "energy_residual", "links_broken", "links_formed", "automata",
            "automata_in_seam", "steps", "ranks", "wall_s"]
    with open(table, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys, extrasaction="ignore")
        w.writeheader()
        for r in sorted(results, key=lambda r: -r["ratio"]):
            w.writerow(r)
    print(f"[sweep] table: {table}")
    try:
        print(f"[sweep] plot: {plot(results, args.outdir)}")
    except ImportError:
        print("[sweep] matplotlib missing: no plot (apt-get install python3-matplotlib)")
    por = [r["porosity_pct"] for r in sorted(results, key=lambda r: -r["ratio"])]
    mono = all(a < b for a, b in zip(por, por[1:]))
    print(f"[sweep] porosity {' / '.join(f'{p:.2f}' for p in por)} vol.% for ratios "
          f"{' / '.join(f'{r:g}' for r in sorted(ratios, reverse=True))}; monotonic rise: {mono}; "
          f"total {time.time() - t0:.0f} s")


if __name__ == "__main__":
    sys.exit(main())
