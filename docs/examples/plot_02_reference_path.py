"""
Reference path: Eq. 16 estimates against the best fit
=====================================================

The stiffnesses a (N/mm), b and s (N·mm) from the Saint-Venant estimates of Eq. 16 at
Y = 1700 MPa and Y = 85.53 MPa, and the paper's best-fit set a = 6.5 N/mm, b = 2.0 N·mm,
s = 2.2 N·mm, each solved along the bias-extension path to u = 12 mm by the Riks arc-length
method (seed paper Eqs. 8–15). The right panel is the energy split of the best fit (the
analogue of the paper's Fig. 14).
"""
import matplotlib.pyplot as plt

from panto_mj.model import Stiffness, build_model
from panto_mj.model.estimates import eq16
from panto_mj.model.lattice import paper_specimen
from panto_mj.solve.reference import solve_path
from panto_mj.viz.plots import reaction_and_energy

lat = paper_specimen()
sets = {"Eq. 16, Y = 85.53 MPa": eq16(85.53, 0.4, lat), "best fit": Stiffness(6.5, 2.0, 2.2)}
curves = []
for name, k in sets.items():
    res = solve_path(build_model(lat, k, u_max=12.0), points=20, method="riks", raise_on_failure=True)
    print(f"{name:>22}: a = {k.a:8.4g} N/mm, b = {k.b:7.4g} N·mm, s = {k.s:6.4g} N·mm -> "
          f"R(λ=1) = {res.R[-1]:.4f} N, {int(res.iterations.sum())} Newton loops")
    curves.append((name, res))

print("Eq. 16 at Y = 1700 MPa:", eq16(1700.0, 0.4, lat))
fig = reaction_and_energy(curves, curves[-1][1], "paper specimen, 6×1, u_max = 12 mm")
plt.show()
