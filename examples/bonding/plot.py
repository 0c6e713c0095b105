#!/usr/bin/env python3
"""Plot the force-displacement curve written by in.weld2d (pressing, then pulling).
usage: python3 plot.py [weld2d.dat] [weld2d.png]"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

dat = sys.argv[1] if len(sys.argv) > 1 else "weld2d.dat"
png = sys.argv[2] if len(sys.argv) > 2 else "weld2d.png"
uy, s, welded, broken, formed = np.loadtxt(dat, comments="#", unpack=True)

fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
n = np.arange(len(uy))
press = n <= np.argmin(uy)
a.plot(1e3 * uy[press], s[press] / 1e6, "b-", label="pressing (with shear)")
a.plot(1e3 * uy[~press], s[~press] / 1e6, "r-", label="pulling apart")
a.axhline(0.0, color="k", lw=0.5)
a.set_xlabel("top displacement (mm)")
a.set_ylabel("nominal stress on the top rows (MPa), tension > 0")
a.set_title("two D16T blocks: press, weld, pull")
a.legend()
b.plot(n, np.clip(welded, 0, None), "g-", label="joint: -2 x damage = mean k_link across\n(while the in-block links hold)")
b.plot(n, formed / max(formed.max(), 1), "k:", label="pairs formed / max")
b.set_xlabel("sample (every 200 steps)")
b.set_ylabel("fraction")
b.legend()
fig.tight_layout()
fig.savefig(png, dpi=120)
print(f"peak tension {s.max() / 1e6:.1f} MPa, welded fraction {welded.max():.3f}; wrote {png}")
