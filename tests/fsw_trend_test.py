#!/usr/bin/env python3
"""V11: the trend of the seed paper's Table 1 as an ensemble. examples/fsw/sweep.py runs the
three regimes (V_rot/V_trans = 38, 19, 9.5) at the coarse geometry (d = 0.5 mm, S = 100,
9 mm of travel), three replicas each (seeds 1-3, the first three of the README's ensembles);
the mean porosities must rise 38 -> 19 -> 9.5 and the largest must be at least three times
the smallest (the paper: 4.2 / 6.5 / 23.4 vol.%, a factor 5.6).

  PYTHONPATH=build/python python3 tests/fsw_trend_test.py WORKDIR
"""
import csv
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SWEEP = os.path.join(HERE, "..", "examples", "fsw", "sweep.py")


def main():
    work = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "fsw_trend")
    cmd = [sys.executable, SWEEP, "--jobs", "2", "--d", "0.5e-3", "--replicas", "3",
           "--outdir", work]
    if subprocess.call(cmd) != 0:
        return "V11: sweep.py failed"
    rows = {float(r["ratio"]): r for r in csv.DictReader(open(os.path.join(work, "fsw_table.csv")))}
    por = [float(rows[r]["porosity_pct"]) for r in (38.0, 19.0, 9.5)]
    ci = [float(rows[r]["porosity_pct_ci95"]) for r in (38.0, 19.0, 9.5)]
    for r, p, c in zip((38, 19, 9.5), por, ci):
        print(f"V11: V_rot/V_trans = {r:g}: porosity {p:.2f} +- {c:.2f} vol.% (mean of 3, 95% CI)")
    rise = por[0] < por[1] < por[2]
    factor = max(por) / max(min(por), 1e-30)
    print(f"V11: means rise 38 -> 19 -> 9.5: {rise}; largest / smallest = {factor:.2f} (>= 3)")
    if not rise:
        return "V11: the ensemble means do not rise with the travel speed"
    if factor < 3.0:
        return f"V11: largest / smallest mean porosity {factor:.2f} < 3"
    return 0


if __name__ == "__main__":
    sys.exit(main())
