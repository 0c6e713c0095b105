#!/usr/bin/env python3
"""Plot the load-elongation curve and the link count written by in.notched2d.
usage: python3 plot.py [notched2d.dat] [notched2d.png]"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

dat = sys.argv[1] if len(sys.argv) > 1 else "notched2d.dat"
png = sys.argv[2] if len(sys.argv) > 2 else "notched2d.png"
el, snom, broken, links = np.loadtxt(dat, comments="#", unpack=True)

fig, a = plt.subplots(figsize=(6.5, 4))
a.plot(100 * el, snom / 1e6, "b-", label="nominal stress (gross section)")
a.set_xlabel("elongation / plate height (%)")
a.set_ylabel("nominal stress (MPa)", color="b")
b = a.twinx()
b.plot(100 * el, broken, "r--", label="links broken")
b.set_ylabel("links broken", color="r")
a.set_title("notched D16T plate in tension (2D, fix mca/bond)")
fig.tight_layout()
fig.savefig(png, dpi=120)
print(f"peak {snom.max() / 1e6:.1f} MPa at {100 * el[snom.argmax()]:.2f}% elongation; "
      f"{broken[-1]:.0f} links broken; wrote {png}")
