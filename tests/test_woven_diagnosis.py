"""Diagnosis of woven-fabric curves: the woven candidate library and degenerate base fits reported as such."""
import types
from pathlib import Path

import numpy as np
import pytest

from panto_mj.discover.report import degeneracy, fit_block
from panto_mj.discover.search import LIBRARIES, candidate_effects
from panto_mj.errors import InputError
from panto_mj.identify.identifiability import identifiability_flags
from panto_mj.io.recording import read_recording
from panto_mj.model.params import ParamSpec

ROOT = Path(__file__).resolve().parents[1]
REAL = ROOT / "data" / "real" / "cao2008_glass_plain_115x230"


def test_woven_library_swaps_friction_and_locking_and_adds_no_candidate():
    rec = read_recording(REAL)
    default, _, _ = candidate_effects([rec], {}, physics="default")
    woven, _, skipped = candidate_effects([rec], {}, physics="woven")
    assert len(woven) <= len(default)                       # no larger multiple-comparison load on the threshold
    names = {e.name for e in woven}
    assert {"crossing_friction", "shear_locking"} <= names
    assert not names & {"pivot_friction", "pivot_plasticity", "shear_nonlinearity"}
    assert any(s["name"] == "pivot_viscosity" for s in skipped)     # no t_s in the real curve
    with pytest.raises(InputError, match="woven"):
        candidate_effects([rec], {}, physics="fabric")
    assert set(LIBRARIES) == {"default", "woven"}


def _res(x, lo, hi, names):
    """A fit result as far as fit_block reads it, with the identifiability flags a fit would compute."""
    free = [ParamSpec(n, u, l, h) for n, u, l, h in zip(names, ("N/mm", "N·mm", "N·mm"), lo, hi)]
    vals = dict(zip(names, np.exp(x)))
    flags = identifiability_flags(free, np.asarray(x), np.log(lo), np.log(hi), vals, {n: 0.1 * v for n, v in
                                  vals.items()}, names, np.eye(len(names)))
    return types.SimpleNamespace(params=vals, stderr={n: 0.1 * v for n, v in vals.items()}, chi2=90.0, dof=40,
                                 names=names, rms={"R_N": 0.3}, identifiability=flags,
                                 channels=[], specs=[], predictions=[])


def test_a_fit_at_bounds_is_reported_degenerate_not_as_values(monkeypatch):
    import panto_mj.discover.report as report
    monkeypatch.setattr(report, "chi2_dof_per_channel", lambda res: {"R_N": 2.25})
    lo, hi = (1e-3, 1e-3, 1e-3), (1e3, 1e3, 1e3)
    at = _res(np.log([1e-3, 1e-3, 2.2]), lo, hi, ["a", "b", "s"])
    blk = fit_block(at)
    assert blk["status"] == "degenerate"
    assert set(blk["degenerate"]["at_bounds"]) == {"a", "b"}
    assert "lower bound 0.001 N/mm" in blk["degenerate"]["at_bounds"]["a"]
    assert "bounds, not measurements" in blk["degenerate"]["note"]
    inside = _res(np.log([6.5, 2.0, 2.2]), lo, hi, ["a", "b", "s"])
    assert fit_block(inside)["status"] == "determined" and degeneracy(inside) is None


def test_cli_names_the_physics_libraries(capsys, tmp_path):
    from panto_mj.cli import main
    with pytest.raises(SystemExit) as exc:
        main(["diagnose", str(REAL) + ".csv", "--physics", "fabric", "--out", str(tmp_path / "r.json")])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert "woven" in err and "default" in err


def test_locking_composes_with_crossing_friction_not_with_plasticity():
    from panto_mj.model.effects import CrossingFriction, PivotPlasticity, ShearLocking
    from panto_mj.model.effects.compose import compatible, compose
    from panto_mj.model.laws import Jam
    from panto_mj.model.params import ModelSpec
    effs = compose([CrossingFriction(), ShearLocking()])
    assert [e.name for e in effs] == ["shear_locking", "crossing_friction"]          # law first, then parallel
    m = ModelSpec(rec_lattice(), effects=effs).build({"a": 6.5, "b": 2.0, "s": 2.2, "tau_c": 0.1, "psi_c": 0.01,
                                                      "psi_jam": 0.9})
    assert isinstance([f for f in m.families if f.kind == "s"][0].law, Jam) and m.families[-1].kind == "f"
    assert not compatible([PivotPlasticity(), ShearLocking()])
    with pytest.raises(InputError, match="cannot act together"):
        compose([ShearLocking(), PivotPlasticity()])


def rec_lattice():
    return read_recording(REAL).lattice


@pytest.mark.slow
def test_the_real_curve_with_woven_physics_names_crossing_friction_first():
    """data/real/ with --physics woven: degenerate base fit said so; rate-independent crossing friction named
    first; the improved fit at χ²/n ≤ 5 (measured 4.84, 15 min on 2 loaded cores)."""
    from panto_mj.discover.diagnose import diagnose
    r = diagnose([read_recording(REAL)], jobs=2, physics="woven").report
    assert r["selection"]["physics"] == "woven"
    assert r["base_fit"]["status"] == "degenerate" and "has no proper fit" in r["explanation"]
    assert r["verdict"] in ("partial", "explained")
    e = r["effects"][0]
    assert e["name"] == "crossing_friction"
    assert 0.05 < e["parameters"]["tau_c"] < 1.0 and 1e-3 < e["parameters"]["psi_c"] < 0.05   # N·mm, rad
    assert r["improved_fit"]["chi2_dof_per_channel"]["R_N"] <= 5.0
