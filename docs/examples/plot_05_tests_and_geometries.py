"""
Several tests of one material
=============================

A test is a boundary-condition set of the same model (:class:`panto_mj.model.loading.LoadCase`):
bias extension, shear (right grip along +y), point load (one main node pulled along a direction,
no right grip) and compression (u < 0; a small misalignment turns the symmetric buckling into the
limit point a real test shows). R is always the work-conjugate of the machine travel u.
"""
import matplotlib.pyplot as plt

from panto_mj.model import build_model
from panto_mj.model.lattice import Lattice
from panto_mj.model.loading import LoadCase
from panto_mj.solve.reference import solve_path
from panto_mj.viz.plots import draw_lattice

k = (6.5, 2.0, 2.2)               # a N/mm, b N·mm, s N·mm
cases = [("bias extension", Lattice(6, 1), LoadCase("bias_extension"), 12.0),
         ("shear", Lattice(6, 1), LoadCase("shear"), 6.0),
         ("point load, node 17, +y", Lattice(6, 2), LoadCase("point_load", node=17, direction_deg=90), 6.0),
         ("bias extension, α = 60°", Lattice(6, 1, fiber_angle_deg=60.0), LoadCase("bias_extension"), 12.0)]

fig, axes = plt.subplots(2, len(cases), figsize=(13, 5.6), gridspec_kw={"height_ratios": [1.2, 1]})
for col, (name, lat, test, u_max) in enumerate(cases):
    model = build_model(lat, k, u_max=u_max, test=test)
    res = solve_path(model, points=12, method="newton", raise_on_failure=True)
    print(f"{name:>26}: {res.status.value}, R(u = {res.u_mm[-1]:.0f} mm) = {res.R[-1]:.4f} N")
    axes[0, col].plot(res.u_mm, res.R, "-o", ms=3)
    axes[0, col].set_title(name, fontsize=10)
    axes[0, col].set_xlabel("u (mm)")
    axes[0, col].grid(alpha=0.3)
    draw_lattice(axes[1, col], res.model.lattice, res.X[-1], link_values=res.link_energy(len(res.lam) - 1),
                 lw=1.6)
    axes[1, col].set_title("deformed at the last point (colour: link energy)", fontsize=8)
axes[0, 0].set_ylabel("R (N)")
fig.tight_layout()
plt.show()

# %%
# Compression of a slender 16×1 sheet with a 0.5° misalignment: the force passes a maximum as
# the fibres buckle in plane (a limit point of R(u)); the arc-length method follows it.
lat = Lattice(16, 1, subdivisions=2)
model = build_model(lat, (184.9, 7.7, 4.888), u_max=-60.0, test=LoadCase("compression", misalignment_deg=0.5))
res = solve_path(model, points=12, method="riks", raise_on_failure=True)
fig, ax = plt.subplots(figsize=(6, 3.4))
ax.plot(-res.u_mm, -res.R, "-o", ms=3, label="|R|")
ax2 = ax.twinx()
ax2.plot(-res.u_mm, res.Eb, "--", color="tab:red", label="bending energy")
ax.set_xlabel("shortening −u (mm)"), ax.set_ylabel("compressive force −R (N)")
ax2.set_ylabel("E_b (N·mm)", color="tab:red")
ax.set_title("16×1 compression: a limit point as the fibers buckle", fontsize=10)
ax.grid(alpha=0.3)
fig.tight_layout()
plt.show()
