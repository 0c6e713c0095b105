#!/usr/bin/env python3
"""Sensitivity of the FSW weld's porosity to the open parameters, and a process map.

  tornado: every open parameter of examples/fsw/README.md ("Choices the paper leaves open")
           one at a time at x0.5 and x2 of its value, each setting with --replicas runs at one
           V_rot/V_trans (default 19), the coarse geometry (d = 0.5 mm, S = 100, 9 mm travel);
           writes sensitivity.csv (mean, std, 95% CI of porosity and crack content per
           setting, the change against the unchanged model and whether its CI excludes zero)
           and tornado.png (parameters ranked by the larger of their two changes).
  map:     porosity (mean of --replicas runs) over V_rot/V_trans and the pre-compression
           pressure; writes processmap.csv and processmap.png with the seed paper's three
           points marked.

  PYTHONPATH=build/python python3 examples/fsw/sensitivity.py tornado --jobs 2 --replicas 3 \\
      --outdir sens
  PYTHONPATH=build/python python3 examples/fsw/sensitivity.py map --jobs 2 --replicas 2 \\
      --ratios 38,27,19,13.4,9.5 --pre 0.1,0.2,0.4 --outdir map

The runs are those of sweep.py (same deck, same seeds: seed k of a setting is perturbed by
the same 1e-9 m/s velocity field as seed k of the sweep). --report rebuilds the tables and
plots from the runs in --outdir; runs whose log is complete are not run again (a study
resumes where it stopped).
"""
import argparse
import copy
import csv
import multiprocessing
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import sweep  # noqa: E402

MATERIAL = os.path.join(HERE, "..", "..", "potentials", "duralumin.mca")
AL, ALTOOL = "interface D16T D16T", "interface D16T Tool"

# name, what is scaled: material keys as (block, key), or a deck variable and its value
PARAMS = [
    ("sigma_link_min", {"keys": [(AL, "sigma_link_min"), (ALTOOL, "sigma_link_min")]}),
    ("W_min, W_max", {"keys": [(AL, "W_min"), (AL, "W_max"), (ALTOOL, "W_min"), (ALTOOL, "W_max")]}),
    ("mu", {"keys": [(AL, "mu"), (ALTOOL, "mu")]}),
    ("eps_max", {"keys": [("material D16T", "eps_max")]}),
    ("sigma_t, sigma_c", {"keys": [("material D16T", "sigma_t"), ("material D16T", "sigma_c")]}),
    ("pre-compression", {"var": "pre", "value": 0.2}),
    # the damping coefficient: its time constant (the deck's damp, in transits) the inverse
    ("damping", {"var": "damp", "value": 20.0, "inverse": True}),
    ("automaton size d", {"var": "d", "value": 0.5e-3}),
    ("mass scaling S", {"var": "ms", "value": 100.0}),
]
FACTORS = (0.5, 2.0)


def scaled_material(dst, scale):
    """Write the FSW material file with each (block, key) of scale multiplied by its factor."""
    block, out = None, []
    for line in open(MATERIAL):
        tok = line.split()
        if tok and tok[0] in ("material", "interface"):
            block = " ".join(tok[:3] if tok[0] == "interface" else tok[:2])
        elif tok and tok[0] == "end":
            block = None
        elif tok and (block, tok[0]) in scale:
            value = float(tok[1]) * scale[(block, tok[0])]
            comment = line[line.index("#"):] if "#" in line else "\n"
            line = f"  {tok[0]} {value:.6g}    {comment}"
        out.append(line)
    with open(dst, "w") as f:
        f.writelines(out)


def setting_args(base, outdir, param=None, factor=1.0):
    """sweep.py's arguments for one setting: its run directory, deck variables, material."""
    a = copy.copy(base)
    a.var, a.material = [f"d={base.d!r}"], None
    tag = "base"
    if param is not None:
        name, how = param
        tag = name.split()[0].replace(",", "") + f"_x{factor:g}"
        if "keys" in how:
            os.makedirs(os.path.join(outdir, tag), exist_ok=True)
            a.material = os.path.join(outdir, tag, "material.mca")
            scaled_material(a.material, {k: factor for k in how["keys"]})
        else:
            value = how["value"] / factor if how.get("inverse") else how["value"] * factor
            if how["var"] == "ms":    # sweep.py passes the mass scaling itself
                a.ms = value
            else:
                a.var = [v for v in a.var if not v.startswith(how["var"] + "=")]
                a.var.append(f"{how['var']}={value!r}")
    a.outdir = os.path.join(outdir, tag)
    a.d = None    # passed through a.var
    return tag, a


def finished(item):
    """A run whose log is complete (an earlier, interrupted study): it is not run again."""
    log = os.path.join(sweep.run_dir(item[2].outdir, item[0], item[1]), "log.lammps")
    return os.path.exists(log) and "Total wall time" in open(log).read()


def run_all(items, jobs):
    """items: (ratio, seed, args) for sweep.worker, the finished ones collected instead."""
    todo = [it for it in items if not finished(it)]
    if jobs > 1 and todo:
        with multiprocessing.get_context("spawn").Pool(jobs) as pool:
            pool.map(sweep.worker, todo, chunksize=1)
    else:
        for it in todo:
            sweep.worker(it)
    return collect_all(items)


def collect_all(items):
    runs = []
    for ratio, seed, a in items:
        r = sweep.collect(sweep.run_dir(a.outdir, ratio, seed), ratio)
        r["seed"] = seed
        runs.append(r)
    return runs


def stats(runs, key="porosity_pct"):
    """Mean, standard deviation and 95% confidence half-width of key over runs (sweep.ensemble)."""
    e = sweep.ensemble(runs, [key])
    return e[key], e[key + "_std"], e[key + "_ci95"]


def tornado(args):
    settings = [setting_args(args, args.outdir)]
    for p in PARAMS:
        for f in FACTORS:
            settings.append(setting_args(args, args.outdir, p, f))
    seeds = list(range(1, args.replicas + 1))
    items = [(args.ratio, sd, a) for _, a in settings for sd in seeds]
    # the finest automata first (the longest runs), so that the jobs end together
    items.sort(key=lambda it: 0 if "d=0.00025" in it[2].var else 1)
    runs = collect_all(items) if args.report else run_all(items, args.jobs)
    by_tag = {}
    for it, r in zip(items, runs):
        by_tag.setdefault(os.path.basename(it[2].outdir), []).append(r)
    keys = ["porosity_pct", "crack_pct"]
    base = sweep.ensemble(by_tag["base"], keys)
    bm, bci = base["porosity_pct"], base["porosity_pct_ci95"]
    rows = [{"parameter": "(unchanged)", "factor": 1.0, "replicas": base["replicas"],
             "porosity_pct": bm, "porosity_pct_std": base["porosity_pct_std"],
             "porosity_pct_ci95": bci, "crack_pct": base["crack_pct"], "change_pct": 0.0,
             "change_ci95": float("nan"), "significant": ""}]
    for (name, how) in PARAMS:
        for f in FACTORS:
            tag = name.split()[0].replace(",", "") + f"_x{f:g}"
            e = sweep.ensemble(by_tag[tag], keys)
            # the change against the unchanged model, its 95% CI (Welch's t)
            diff, dci, _ = sweep.welch(base, e, "porosity_pct")
            rows.append({"parameter": name, "factor": f, "replicas": e["replicas"],
                         "porosity_pct": e["porosity_pct"],
                         "porosity_pct_std": e["porosity_pct_std"],
                         "porosity_pct_ci95": e["porosity_pct_ci95"], "crack_pct": e["crack_pct"],
                         "change_pct": diff, "change_ci95": dci,
                         "significant": "yes" if abs(diff) > dci else "no"})
    with open(os.path.join(args.outdir, "sensitivity.csv"), "w", newline="") as fcsv:
        w = csv.DictWriter(fcsv, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    # ranked by the larger of the two changes
    ranked = sorted(PARAMS, key=lambda p: -max(abs(r["change_pct"]) for r in rows
                                               if r["parameter"] == p[0]))
    print(f"[sensitivity] V_rot/V_trans = {args.ratio:g}: porosity {bm:.2f} +- {bci:.2f} vol.% "
          f"unchanged ({base['replicas']} replicas)")
    for name, _ in ranked:
        lo, hi = [r for r in rows if r["parameter"] == name]
        print(f"[sensitivity] {name:18s} x0.5: {lo['change_pct']:+6.2f} +- {lo['change_ci95']:.2f}"
              f" ({lo['significant']})   x2: {hi['change_pct']:+6.2f} +- {hi['change_ci95']:.2f}"
              f" ({hi['significant']})")
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(7, 4.5))
        for k, (name, _) in enumerate(reversed(ranked)):
            lo, hi = [r for r in rows if r["parameter"] == name]
            for r, c, lab in ((lo, "tab:blue", "x0.5"), (hi, "tab:red", "x2")):
                ax.barh(k + (0.2 if c == "tab:red" else -0.2), r["change_pct"], height=0.4,
                        color=c, xerr=r["change_ci95"], capsize=3, label=lab if k == 0 else None)
        ax.axvline(0, color="k", lw=0.8)
        ax.axvspan(-bci, bci, color="0.85", zorder=0, label="95% CI of the unchanged model")
        ax.set_yticks(range(len(ranked)))
        ax.set_yticklabels([n for n, _ in reversed(ranked)])
        ax.set_xlabel(f"change of porosity (vol.%) at V_rot/V_trans = {args.ratio:g} "
                      f"(unchanged: {bm:.2f} vol.%)")
        ax.set_title(f"one at a time, {base['replicas']} replicas each, 95% CI of the change")
        ax.legend(loc="lower right", fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(args.outdir, "tornado.png"), dpi=120)
    except ImportError:
        print("[sensitivity] matplotlib missing: no plot")


def process_map(args):
    ratios = sorted((float(r) for r in args.ratios.split(",")), reverse=True)
    pres = [float(p) for p in args.pre.split(",")]
    seeds = list(range(1, args.replicas + 1))
    items = []
    for p in pres:
        a = copy.copy(args)
        a.var, a.material, a.d = [f"d={args.d!r}", f"pre={p!r}"], None, None
        a.outdir = os.path.join(args.outdir, f"pre_{p:g}")
        items += [(r, sd, a) for r in ratios for sd in seeds]
    items.sort(key=lambda it: -it[0])
    runs = collect_all(items) if args.report else run_all(items, args.jobs)
    cells = {}
    for it, r in zip(items, runs):
        p = float(os.path.basename(it[2].outdir)[4:])
        cells.setdefault((r["ratio"], p), []).append(r)
    with open(os.path.join(args.outdir, "processmap.csv"), "w", newline="") as fcsv:
        w = csv.writer(fcsv)
        w.writerow(["ratio", "pre_over_yield", "replicas", "porosity_pct", "porosity_pct_std",
                    "porosity_pct_ci95"])
        for (r, p), v in sorted(cells.items()):
            w.writerow([r, p, len(v), *stats(v)])
    for p in pres:
        print(f"[map] pre {p:g}: " + "  ".join(f"{r:g}: {stats(cells[(r, p)])[0]:.2f}"
                                                for r in ratios))
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import numpy as np

        z = np.array([[stats(cells[(r, p)])[0] for r in sorted(ratios)] for p in pres])
        fig, ax = plt.subplots(figsize=(7, 4))
        im = ax.imshow(z, origin="lower", cmap="viridis", aspect="auto")
        for i, p in enumerate(pres):
            for j, r in enumerate(sorted(ratios)):
                ax.text(j, i, f"{z[i, j]:.1f}", ha="center", va="center",
                        color="w" if z[i, j] < 0.6 * z.max() else "k", fontsize=9)
                if abs(p - 0.2) < 1e-12 and r in sweep.PAPER:
                    ax.plot(j, i, marker="s", ms=30, mfc="none", mec="r", mew=2)
                    ax.text(j, i - 0.32, f"paper {sweep.PAPER[r]:g}", ha="center", color="r",
                            fontsize=8)
        ax.set_xticks(range(len(ratios)))
        ax.set_xticklabels([f"{r:g}" for r in sorted(ratios)])
        ax.set_yticks(range(len(pres)))
        ax.set_yticklabels([f"{p:g}" for p in pres])
        ax.set_xlabel(r"$V_{rot}/V_{trans}$ ($V_{rot}$ = 7.6 m/s)")
        ax.set_ylabel("pre-compression / yield stress")
        fig.colorbar(im, label=f"porosity (vol.%), mean of {len(seeds)} replicas")
        ax.set_title("porosity of the weld; red: the seed paper's three points")
        fig.tight_layout()
        fig.savefig(os.path.join(args.outdir, "processmap.png"), dpi=120)
    except ImportError:
        print("[map] matplotlib missing: no plot")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("study", choices=["tornado", "map"])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--replicas", type=int, default=3)
    ap.add_argument("--ratio", type=float, default=19.0, help="tornado: V_rot/V_trans")
    ap.add_argument("--ratios", default="38,27,19,13.4,9.5", help="map: V_rot/V_trans values")
    ap.add_argument("--pre", default="0.1,0.2,0.4", help="map: pre-compression / yield stress")
    ap.add_argument("--d", type=float, default=0.5e-3, help="automaton size (m)")
    ap.add_argument("--outdir", default="fsw_sensitivity")
    ap.add_argument("--report", action="store_true", help="no runs: tables and plots from --outdir")
    args = ap.parse_args()
    # what sweep.run_regime reads besides the deck variables
    args.quick, args.travel, args.ms, args.thermal, args.no_softening = False, None, 100.0, False, False
    args.outdir = os.path.abspath(args.outdir)
    os.makedirs(args.outdir, exist_ok=True)
    t0 = time.time()
    tornado(args) if args.study == "tornado" else process_map(args)
    print(f"[{args.study}] {time.time() - t0:.0f} s")


if __name__ == "__main__":
    sys.exit(main())
