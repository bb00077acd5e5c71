"""
The MuJoCo twin against the reference solver
============================================

:func:`panto_mj.twin.spec.generate` builds the twin of a lattice model with :class:`mujoco.MjSpec`
(capsule links, hinge stiffness and fixed tendons for bending and pivot torsion, slide joints for
stretch, a position-driven grip). :func:`panto_mj.twin.quasistatic.simulate` settles it at each
load point; the reaction is compared with the reference path of the same model.
"""
import matplotlib.pyplot as plt
import mujoco
import numpy as np

from panto_mj.model import build_model
from panto_mj.model.lattice import paper_specimen
from panto_mj.solve.reference import solve_path
from panto_mj.twin import generate
from panto_mj.twin.quasistatic import simulate

lat = paper_specimen()
spec = generate(lat, 6.5, 2.0, 2.2, u_max=12.0)
model = spec.compile()
print(f"twin: {model.nbody} bodies, {model.njnt} joints, {model.ntendon} tendons, nv = {model.nv}")

sim = simulate(spec, points=10)
print(f"MuJoCo run: {sim.status.value}, {sum(p.steps for p in sim.log)} steps")
ref = solve_path(build_model(lat, (6.5, 2.0, 2.2), u_max=12.0), lams=sim.lam, method="newton")
err = np.max(np.abs(sim.R - ref.R)) / np.max(np.abs(ref.R))
print(f"max |R_MuJoCo − R_reference| / max R = {err:.1e}")

fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10, 3.8))
ax.plot(ref.u_mm, ref.R, "-", lw=2, label="reference (Newton)")
ax.plot(sim.u_mm, sim.R, "o", ms=5, label="MuJoCo twin")
ax.set_xlabel("u (mm)"), ax.set_ylabel("R (N)"), ax.legend(), ax.grid(alpha=0.3)
ax2.semilogy(sim.u_mm[1:], np.abs(sim.R - ref.R)[1:] / np.max(np.abs(ref.R)), "s-")
ax2.set_xlabel("u (mm)"), ax2.set_ylabel("|ΔR| / max R"), ax2.grid(alpha=0.3, which="both")
ax2.set_title("twin against reference", fontsize=10)
fig.tight_layout()
plt.show()
