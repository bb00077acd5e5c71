"""
An abacus of the shear stiffness (the paper's Fig. 12)
======================================================

:func:`panto_mj.identify.abacus.sweep` solves the reference path for each value of one stiffness
with the others fixed, in parallel processes or on a ``dask.distributed`` cluster
(``executor=``); here with one local worker.
"""
import matplotlib.pyplot as plt

from panto_mj.identify.abacus import sweep
from panto_mj.model.lattice import paper_specimen
from panto_mj.viz.plots import abacus_figure

ab = sweep(paper_specimen(), param="s", values=(0.5, 1.0, 2.2, 4.0, 8.0), points=10, jobs=1)
for c in ab.by_param("s"):
    print(f"s = {c.value:4g} N·mm: R(λ = 1) = {c.R[-1]:.4f} N")
fig = abacus_figure(ab, title="abacus of s, a = 6.5 N/mm, b = 2.0 N·mm")
plt.show()
