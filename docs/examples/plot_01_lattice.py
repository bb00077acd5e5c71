"""
The lattice and its numbering
=============================

The paper's specimen (seed paper, Fig. 1): nx = 6 pitches along x, ny = 1, pitch p = 13 mm, four
links per fiber segment. Main nodes are numbered 1, 2, … by reference x, ties by decreasing y
(the numbering of the recording format); nodes at i = 0 and i = nx are held by the grips, every
other main node is a pivot.
"""
import matplotlib.pyplot as plt

from panto_mj.model.lattice import Lattice, paper_specimen
from panto_mj.viz.plots import draw_lattice

lat = paper_specimen()
print(lat.describe())
print(f"link length ℓ = {lat.link_length_mm:.3f} mm, segment length L = {lat.segment_length_mm:.3f} mm")

fig, ax = plt.subplots(figsize=(7, 3))
draw_lattice(ax, lat, lat.X0)
for k, (x, y) in enumerate(lat.X0[: lat.n_main], start=1):
    ax.annotate(str(k), (x, y), textcoords="offset points", xytext=(4, 4), fontsize=9)
ax.set_title("paper specimen, 6×1, α = 90°: main nodes numbered, grips red", fontsize=10)
fig.tight_layout()
plt.show()

# %%
# The same numbering on a lattice whose fibers meet at α = 60°: node (i, j) sits at
# (i·p, j·p·tan(α/2)), the pitch keeps its meaning as the x spacing of node columns.
lat60 = Lattice(nx=6, ny=2, pitch_mm=13.0, subdivisions=2, fiber_angle_deg=60.0)
print(lat60.describe())
fig, ax = plt.subplots(figsize=(7, 3))
draw_lattice(ax, lat60, lat60.X0)
for k, (x, y) in enumerate(lat60.X0[: lat60.n_main], start=1):
    ax.annotate(str(k), (x, y), textcoords="offset points", xytext=(4, 4), fontsize=9)
ax.set_title("6×2, α = 60°, 2 links per segment", fontsize=10)
fig.tight_layout()
plt.show()
