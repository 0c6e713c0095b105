"""The LAMMPS Python module (Debian's /usr/bin/python3, numpy) runs an MCA deck."""
import os
import sys

import numpy as np
from lammps import lammps

repo = os.environ["MCA_REPO_DIR"]
lmp = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
styles = lmp.available_styles("pair")
assert "mca" in styles, "pair mca missing from the Python module's LAMMPS"
lmp.commands_string(f"""
units si
dimension 2
boundary s s p
atom_style sphere
atom_modify map array
comm_modify vel yes
neighbor 1.0e-4 bin
lattice hex 0.001
region box block 0 10 0 6 -0.5 0.5
create_box 1 box
create_atoms 1 box
set type 1 diameter 0.001
pair_style mca
pair_coeff * * {repo}/potentials/duralumin.mca D16T
compute s all mca/atom syy nlink
fix 1 all nve/sphere
fix 2 all enforce2d
variable vy atom -10.0*(y-0.0025)/0.0025
velocity all set 0.0 v_vy 0.0 units box
timestep 1.0e-8
run 50
""")
s = lmp.numpy.extract_compute("s", 1, 2)   # per-atom array
n = lmp.get_natoms()
assert s.shape == (n, 2), s.shape
assert np.all(s[:, 1] >= 2) and np.all(s[:, 1] <= 6), "link counts of a hexagonal block"
assert np.mean(s[:, 0]) < 0.0, "compressed along y: mean syy must be negative"
pe = lmp.get_thermo("pe")
assert pe > 0.0
print(f"python: {n} automata, mean syy {np.mean(s[:, 0]):.4g} Pa, pe {pe:.4g} J")
lmp.close()
sys.exit(0)
