#!/usr/bin/env python3
"""Plot the stress-strain curve written by in.tension2d next to the input response curve.
usage: python3 plot.py [tension2d.dat] [tension2d.png]"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

dat = sys.argv[1] if len(sys.argv) > 1 else "tension2d.dat"
png = sys.argv[2] if len(sys.argv) > 2 else "tension2d.png"
eps, syy, seq, epl, wpl, spl = np.loadtxt(dat, comments="#", unpack=True)
Y, H = 3.3e8, 8.7e8    # potentials/duralumin.mca, material D16T

fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
a.plot(100 * eps, syy / 1e6, "o-", ms=3, label=r"core $\sigma_{yy}$")
a.plot(100 * eps, seq / 1e6, "s-", ms=3, label=r"core $\sigma_{eq}$ (von Mises, with $\sigma_{zz}$)")
a.set_xlabel("engineering strain (%)")
a.set_ylabel("stress (MPa)")
a.set_title("2D plane-strain tension, D16T automata")
a.legend()
e = np.linspace(0, max(epl.max(), 1e-4), 50)
b.plot(100 * e, (Y + H * e) / 1e6, "k-", label="input curve: yield + hardening")
yielded = epl > 0
b.plot(100 * epl[yielded], seq[yielded] / 1e6, "o", ms=4,
       label=r"core $\sigma_{eq}$ vs $\varepsilon_{pl}$")
b.set_xlabel(r"equivalent plastic strain $\varepsilon_{pl}$ (%)")
b.set_ylabel("stress (MPa)")
b.set_title("response curve")
b.legend()
fig.tight_layout()
fig.savefig(png, dpi=100)
print(f"wrote {png}")
