"""
Rupture: a sawtooth through breaking pivots
===========================================

Rupture is a model modifier (:func:`panto_mj.model.rupture.with_rupture`): a pivot breaks when the
magnitude of its shear angle ψ (rad) or torque reaches its threshold, a link at an axial strain or
force; thresholds are uniform, per element or drawn from a Weibull law with a seed. :func:`panto_mj.solve.rupture.path.solve_rupture_path`
follows the path in displacement control and locates every break in u to a tolerance.
"""
import matplotlib.pyplot as plt

from panto_mj.model import build_model
from panto_mj.model.lattice import paper_specimen
from panto_mj.model.rupture import FiberRupture, PivotRupture, with_rupture
from panto_mj.solve.rupture.path import solve_rupture_path
from panto_mj.viz.sawtooth import broken_lattice, sawtooth

lat = paper_specimen()
model = with_rupture(build_model(lat, (6.5, 2.0, 2.2), u_max=40.0),
                     PivotRupture("angle", threshold=0.55, distribution="weibull", modulus=6, seed=1),
                     FiberRupture("strain", threshold=0.12, distribution="weibull", modulus=6, seed=2))
path = solve_rupture_path(model, points=40)
print(f"{path.status.value}: {path.message}")
for ev in path.events:
    what = ", ".join(f"pivot {e['node']}" if e["kind"] == "pivot" else f"link of {e['segment']}" for e in ev.elements)
    print(f"event {ev.index}: u = {ev.u_mm:.3f} mm, R {ev.R_before_N:.4f} -> {ev.R_after_N:.4f} N, "
          f"released {ev.energy_released_Nmm:.3f} N·mm: {what}")

fig = sawtooth([("reference, Weibull thresholds", path)], path.events, title="paper specimen through rupture")
plt.show()

# %%
# The sheet after the last event: a broken pivot's two fibre layers part (red rings).
fig, ax = plt.subplots(figsize=(7, 3))
broken_lattice(path, -1, ax=ax)
fig.tight_layout()
plt.show()
