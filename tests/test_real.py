"""The real curve (data/real/: Cao et al. 2008 bias-extension benchmark, digitised): data, citation, diagnosis."""
import json
from pathlib import Path

import numpy as np
import pytest

from panto_mj.cli import main
from panto_mj.discover.locate import estimate_sigma
from panto_mj.discover.selection import CHI2_ADEQUATE
from panto_mj.io.recording import read_recording

ROOT = Path(__file__).resolve().parents[1]
REAL = ROOT / "data" / "real" / "cao2008_glass_plain_115x230"


def test_the_real_curve_is_shipped_with_its_citation_and_has_no_sigma():
    rec = read_recording(REAL)
    assert rec.n_samples == 43 and rec.t_s is None and rec.xy is None and rec.sigma == {}
    assert rec.lattice.spec() == {"nx": 20, "ny": 5, "pitch_mm": 11.5, "subdivisions": 2}
    assert rec.u_mm[0] > 0 and np.all(np.diff(rec.u_mm) > 0)          # digitised: not from (0, 0)
    text = (ROOT / "data" / "real" / "README.md").read_text()
    assert "Composites Part A 39(6):1037" in text and "Cao" in text
    # σ is estimated from the digitised scatter: well above the 1e-6 N rounding, far below the 18 N range
    s = estimate_sigma(rec)["R_N"]
    assert 1e-3 < s < 0.01 * np.nanmax(rec.R_N)


@pytest.mark.slow
def test_the_real_curve_gets_an_honest_report(tmp_path):
    out = tmp_path / "report.json"
    assert main(["diagnose", str(REAL) + ".csv", "--out", str(out), "--plots", str(tmp_path / "plots"),
                 "--quiet"]) == 0
    r = json.loads(out.read_text())
    assert r["format"] == "panto-diagnosis/2"
    assert r["noise"]["estimated"] == ["R_N"] and "estimated from the data" in r["explanation"]
    assert r["located"]["u_ranges_mm"]                                 # where along u the base model fails
    assert r["verdict"] in ("partial", "explained")
    chi = r["improved_fit"]["chi2_dof_per_channel"]["R_N"]
    assert (r["verdict"] == "explained") == (chi <= CHI2_ADEQUATE)      # consistent with its own χ²
    assert chi < r["base_fit"]["chi2_dof_per_channel"]["R_N"]
    assert r["removed_fraction"]["R_N"] > 0.5                           # the named physics explains most of it
    e = r["effects"][0]
    assert all(np.isfinite(v) and np.isfinite(e["stderr"][k]) for k, v in e["parameters"].items())
    if r["verdict"] == "partial":
        assert r["located_after"] is not None and "partial" in r["explanation"]
    assert (tmp_path / "plots" / "fits.png").stat().st_size > 10_000
