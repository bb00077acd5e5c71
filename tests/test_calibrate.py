"""Calibration map MJCF → (a, b, s): exact recovery, named non-uniform springs, and the twin check."""
import dataclasses
import json
import re

import mujoco
import numpy as np
import pytest

import panto_mj.twin as mjcf
from panto_mj.twin.calibrate import check, read_stiffness, twin_to_model
from panto_mj.cli import main
from panto_mj.model.lattice import Lattice, paper_specimen
from panto_mj.model.laws import Cosine
from panto_mj.model import build_model

BEST = (6.5, 2.0, 2.2)


@pytest.fixture(scope="module")
def xml():
    return mjcf.to_xml(mjcf.generate(paper_specimen(), *BEST))


def weaken(xml, name, factor):
    """Hand-edit: scale the linear stiffness of the joint or tendon called ``name``."""
    tag = re.search(rf'<(joint|fixed)[^>]*name="{name}"[^>]*>', xml).group(0)
    k = [float(v) for v in re.search(r'stiffness="([^"]*)"', tag).group(1).split()]
    k = [k[0] * factor] + [v * factor for v in k[1:]]
    new = re.sub(r'stiffness="[^"]*"', 'stiffness="' + " ".join(repr(v) for v in k) + '"', tag)
    return xml.replace(tag, new)


def test_recovers_the_generated_set_exactly(xml):
    st = read_stiffness(xml)
    assert st.as_tuple() == BEST and st.uniform
    model, _ = twin_to_model(st)
    ref = build_model(paper_specimen(), BEST)
    assert isinstance(model.families[1].law, Cosine)
    q = np.random.default_rng(2).normal(scale=0.2, size=model.n)
    assert model.evaluate(q, 0.6).E == ref.evaluate(q, 0.6).E      # the same model, bit for bit


def test_a_hand_weakened_pivot_is_named_in_the_shared_numbering(xml):
    # the quadrant springs are family 2; find one spring at the central pivot (main node 6)
    st0 = read_stiffness(xml)
    lat = paper_specimen()
    e = int(np.flatnonzero(lat.quad_pivot == 5)[0])
    kind, i = st0.twin.elements[(2, e)]
    obj = mujoco.mjtObj.mjOBJ_JOINT if kind == "joint" else mujoco.mjtObj.mjOBJ_TENDON
    carrier = mujoco.mj_id2name(st0.twin.m, obj, i)
    st = read_stiffness(weaken(xml, carrier, 0.5))
    assert not st.uniform and len(st.deviations) == 1
    dev = st.deviations[0]
    assert (dev.family, dev.kind, dev.element, dev.name) == (2, "s", e, carrier)
    assert dev.ratio == pytest.approx(0.5)
    assert "pivot at main node 6" in dev.what and "segment to main node" in dev.what
    assert st.s == 2.2                                    # the common value is still recovered


def test_check_passes_for_generated_and_weakened_models_and_names_the_defect(xml, tmp_path, capsys):
    rep = check(xml)
    assert rep.passed and rep.max_R_rel <= 1e-4 and rep.max_xy_mm <= 0.01 and rep.max_gap_mm < 1e-3
    p = tmp_path / "weak.xml"
    p.write_text(weaken(xml, "s2_5", 0.3))
    assert main(["check", str(p), "--points", "10"]) == 0          # MuJoCo and reference still agree
    out = capsys.readouterr().out
    assert "NOT uniform" in out and "'s2_5'" in out and "pivot at main node" in out
    assert main(["check", str(p), "--points", "10", "--strict"]) == 1
    capsys.readouterr()
    assert main(["check", str(p), "--points", "10", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["uniform"] is False and d["deviations"][0]["name"] == "s2_5"
    assert d["a_N_per_mm"] == 6.5 and d["passed"] is True


def test_check_fails_with_nonzero_status_beyond_tolerance(xml, tmp_path, capsys):
    p = tmp_path / "m.xml"
    p.write_text(xml)
    assert main(["check", str(p), "--points", "10", "--tol-R", "1e-9"]) == 1
    assert "FAIL" in capsys.readouterr().out


def test_check_refuses_files_that_are_not_twins(tmp_path, capsys):
    p = tmp_path / "x.xml"
    p.write_text('<mujoco><worldbody><body><joint/><geom size="1"/></body></worldbody></mujoco>')
    assert main(["check", str(p)]) == 2
    assert "not a panto_mj twin" in capsys.readouterr().err


def test_a_missing_spring_is_reported(xml, tmp_path):
    broken = xml.replace('name="a0_3"', 'name="renamed_by_hand"')
    with pytest.raises(mjcf.MjcfError, match="element 3 of family 0 .* no joint or tendon named 'a0_3'"):
        read_stiffness(broken)


def test_nonuniform_defect_model_round_trip_on_a_larger_lattice():
    lat = Lattice(10, 2, 13.0, 4)
    model = build_model(lat, BEST)
    k = model.families[0].k.copy()
    k[[3, 40]] = [1.0, 9.0]
    fams = list(model.families)
    fams[0] = dataclasses.replace(fams[0], k=k)
    st = read_stiffness(mjcf.to_xml(mjcf.model_to_spec(model.replace(families=fams))))
    assert st.a == 6.5 and sorted(d.element for d in st.deviations) == [3, 40]
    assert all("link" in d.what and "segment" in d.what for d in st.deviations)
