"""
Offscreen rendering of a deformation history
============================================

:func:`panto_mj.viz.history.history_from_path` turns a reference path into the states to draw;
:func:`panto_mj.viz.frames.render_montage` renders them with MuJoCo's offscreen renderer
(``MUJOCO_GL=egl`` or ``osmesa``), links coloured by their strain-energy density, one panel per
load factor — the analogue of the seed paper's Fig. 15.
"""
import matplotlib.pyplot as plt

from panto_mj.model import build_model
from panto_mj.model.lattice import paper_specimen
from panto_mj.solve.reference import solve_path
from panto_mj.viz.frames import render_montage
from panto_mj.viz.history import history_from_path

path = solve_path(build_model(paper_specimen(), (6.5, 2.0, 2.2), u_max=12.0), points=20, method="riks")
history = history_from_path(path, lams=(0.25, 0.5, 0.75, 1.0))
image = render_montage(history, width=900)
print(f"montage {image.shape[1]}×{image.shape[0]} pixels")

fig, ax = plt.subplots(figsize=(7, 7 * image.shape[0] / image.shape[1]))
ax.imshow(image)
ax.set_axis_off()
fig.tight_layout(pad=0)
plt.show()
