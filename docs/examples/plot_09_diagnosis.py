"""
Diagnose a recording and read the report
========================================

A synthetic recording of the paper specimen whose grips are compliant (k_grip = 1 N/mm in series
with the sheet, a, b, s at the paper's best fit), 20 samples with σ_R = 0.002 N and the seven
pivots tracked with σ = 0.05 mm, made by the reference model (the concealed recordings of the
blind benchmark come from other code paths). :func:`panto_mj.discover.diagnose.diagnose` fits the
base model, locates the misfit, tries every candidate effect, selects by the per-channel evidence
and refits; ``report`` is the
``panto-diagnosis/2`` dictionary that ``panto-mj diagnose`` writes as JSON
(see :doc:`/formats/report`).

To keep this example to about 20 s of CPU, the defect places are not screened
(``max_defects=0``) and at most one effect is selected (``max_effects=1``); ``panto-mj diagnose``
uses the defaults (24 places, 3 effects).
"""
import matplotlib.pyplot as plt
import numpy as np

from panto_mj.discover.diagnose import diagnose
from panto_mj.identify.synthetic import synthetic_recording
from panto_mj.model.effects import GripCompliance
from panto_mj.model.lattice import paper_specimen
from panto_mj.model.params import ModelSpec
from panto_mj.viz.plots import diagnosis_figure

spec = ModelSpec(paper_specimen(), effects=[GripCompliance()])
u = np.linspace(0.0, 12.0, 20)
rec = synthetic_recording(spec, {"a": 6.5, "b": 2.0, "s": 2.2, "k_grip": 1.0}, u, sigma_R=0.002,
                          nodes="pivots", seed=1, description="grip compliance")
diag = diagnose([rec], jobs=1, max_defects=0, max_effects=1)
report = diag.report

# %%
# The verdict and the selected effects: parameters ± standard error, the evidence ΔBIC and the
# χ²/dof of each channel before and after.
print("verdict:", report["verdict"])
for e in report["effects"]:
    params = ", ".join(f"{k} = {v:.4g} ± {e['stderr'][k]:.2g} {e['units'][k]}" for k, v in e["parameters"].items())
    print(f"  {e['name']} at main nodes {e['where']['nodes']}: {params}")
    print(f"    ΔBIC {e['delta_bic']:.1f} (per channel {e['delta_bic_per_channel']})")
    print(f"    χ²/dof before {e['chi2_dof_before']}, after {e['chi2_dof_after']}")

# %%
# Alternatives the data cannot tell apart (within 6 BIC units), and the paragraph for a lab note.
for alt in report["alternatives"]:
    print("alternative:", alt.get("name"), alt.get("delta_bic"))
print(report["explanation"])

# %%
# The fits before and after, with residuals.
fig = diagnosis_figure(diag)
plt.show()
