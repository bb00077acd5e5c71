"""Identifiability flags: parameters a recording does not determine are said so, with what would."""
import json

import numpy as np

from panto_mj.cli import main
from panto_mj.identify.fit import fit
from panto_mj.identify.identifiability import NOT_IDENTIFIED, identifiability_flags
from panto_mj.identify.synthetic import synthetic_recording
from panto_mj.io.recording import write_recording
from panto_mj.model.effects import GripCompliance
from panto_mj.model.lattice import paper_specimen
from panto_mj.model.params import BASE_PARAMS, ModelSpec

BASE = {"a": 6.5, "b": 2.0, "s": 2.2}


def test_each_rule_flags_and_a_clean_fit_is_not_flagged():
    free = BASE_PARAMS
    lo = np.array([p.to_x(p.lower) for p in free])
    hi = np.array([p.to_x(p.upper) for p in free])
    vals = {"a": 6.5, "b": 1e-4, "s": 2.2}
    x = np.array([p.to_x(vals[p.name]) for p in free])
    corr = np.eye(3)
    corr[0, 2] = corr[2, 0] = 0.995
    flags = identifiability_flags(free, x, lo, hi, vals, {"a": 0.1, "b": 1.9, "s": 3.0}, ["a", "b", "s"], corr)
    assert set(flags) == {"a", "b", "s"}
    assert any("lower bound" in r for r in flags["b"]["reasons"])
    assert any("exceeds the value" in r for r in flags["b"]["reasons"])        # 1.9 > 1e-4
    assert any("exceeds the value" in r for r in flags["s"]["reasons"])        # 3.0 > 2.2
    assert any("correlation +0.9950 with s" in r for r in flags["a"]["reasons"])
    assert all(f["verdict"] == NOT_IDENTIFIED and f["would_identify"] for f in flags.values())
    clean = identifiability_flags(free, x * 0 + np.array([p.to_x(BASE[p.name]) for p in free]), lo, hi, BASE,
                                  {"a": 0.1, "b": 0.04, "s": 0.03}, ["a", "b", "s"], np.eye(3))
    assert clean == {}


def test_a_grip_compliance_on_rigid_grip_data_is_not_identified_and_the_cli_says_so(tmp_path, capsys):
    """Base-model data carry no information on a grip spring: k_grip runs towards infinity (its bound) or
    its standard error exceeds it; a, b, s from positions stay identified."""
    u = np.linspace(0, 12, 30)
    rec = synthetic_recording(ModelSpec(paper_specimen()), BASE, u, seed=11)
    res = fit([rec], ModelSpec(paper_specimen(), effects=[GripCompliance()]), start={**BASE, "k_grip": 50.0})
    assert "k_grip" in res.identifiability
    assert not {"a", "b", "s"} & set(res.identifiability)
    assert "node positions" in res.identifiability["k_grip"]["would_identify"] or \
        "stiffer" in res.identifiability["k_grip"]["would_identify"]
    out = res.to_json()
    assert out["not_identified"] == ["k_grip"]
    # the plain fit of the same data flags nothing, in fit.json and in the printed table
    write_recording(rec, tmp_path / "r")
    assert main(["fit", str(tmp_path / "r.csv"), "--out", str(tmp_path / "fit.json"), "--quiet"]) == 0
    assert json.loads((tmp_path / "fit.json").read_text())["identifiability"] == {}
    assert "NOT IDENTIFIED" not in capsys.readouterr().out
