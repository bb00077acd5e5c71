"""
Identify a, b, s from a recording
=================================

``data/paper_like`` is a synthetic bias-extension recording of the paper specimen made with
a = 6.5 N/mm, b = 2.0 N·mm, s = 2.2 N·mm (force σ = 0.002 N and seven tracked pivots,
σ = 0.05 mm; see ``data/README.md``). :func:`panto_mj.identify.fit.fit` starts from Eq. 16,
scales the three stiffnesses together so R matches at the largest travel, then runs weighted
least squares on every channel (seed paper §3, Eq. 17), with standard errors and correlations.
"""
import matplotlib.pyplot as plt

from panto_mj.identify.fit import fit
from panto_mj.io.datafiles import data_dir
from panto_mj.io.recording import read_recording
from panto_mj.viz.plots import fit_figure

rec = read_recording(data_dir() / "paper_like")
print(rec.lattice.describe())
print(f"{len(rec.u_mm)} samples, tracked nodes {list(rec.tracked_nodes)}, σ = {rec.sigma}")

res = fit([rec])
print(f"status {res.status.value}: {res.n_solves} forward solves, χ²/dof = {res.chi2_dof:.3f}")
truth = {"a": 6.5, "b": 2.0, "s": 2.2}
for k in ("a", "b", "s"):
    z = (res.params[k] - truth[k]) / res.stderr[k]
    print(f"  {k} = {res.params[k]:.4f} ± {res.stderr[k]:.3f} {res.units[k]}  (truth {truth[k]}, {z:+.1f} SE)")
print("correlations:\n", res.corr.round(3))
print("flagged as not identified:", res.identifiability or "none")

# %%
# The fitted curve against the data, and the positions of the tracked pivots.
fig = fit_figure(res, [rec], title="paper_like: force and pivot positions")
plt.show()
