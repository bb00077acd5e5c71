"""Tests of panto_mj.identify.abacus and ``panto-mj abacus``: physics of the R(λ) families, not snapshots."""
import csv

import numpy as np
import pytest

import panto_mj.identify.abacus as abacus_mod
from panto_mj.identify.abacus import AbacusError, SweepError, parse_values, sweep, sweep_values
from panto_mj.cli import main
from panto_mj.model.lattice import paper_specimen
from panto_mj.model import Stiffness

LAT = paper_specimen()
BASE = (6.5, 2.0, 2.2)          # a N/mm, b N·mm, s N·mm
VALUES = [0.5, 2.0, 8.0, 32.0]  # absolute, in each parameter's unit
POINTS = 10


@pytest.fixture(scope="module")
def par():
    """The three-panel abacus, solved over 2 worker processes."""
    return sweep(LAT, "all", VALUES, BASE, points=POINTS, jobs=2)


def test_layout(par):
    assert par.params == ["a", "b", "s"] and len(par.curves) == 3 * len(VALUES)
    for c in par.curves:
        assert c.ok and c.lam.shape == (POINTS + 1,)
        assert np.allclose(c.lam, np.linspace(0, 1, POINTS + 1)) and np.allclose(c.u_mm, 12 * c.lam)
        assert abs(c.R[0]) < 1e-9                       # no load at λ = 0
        assert (c.R[1:] > 0).all()                      # tension along the whole path
        k = c.stiffness.as_tuple()
        i = "abs".index(c.param)
        assert k[i] == c.value and all(k[j] == BASE[j] for j in range(3) if j != i)
    assert [c.value for c in par.by_param("b")] == VALUES
    assert par.curve("s", 8.0).label == "s = 8 N·mm"


@pytest.mark.parametrize("p", ["a", "b", "s"])
def test_reaction_increases_with_every_stiffness(par, p):
    """Stiffer links, joints or pivots: a larger reaction at every λ > 0."""
    R = np.array([c.R[1:] for c in par.by_param(p)])   # (values, λ > 0)
    assert (np.diff(R, axis=0) > 0).all()


def test_paper_deductions(par):
    """§3 reading of Fig. 12 that this model reproduces.

    R(λ = 1) saturates in a (the inextensible limit: diminishing returns), and
    a larger b makes the second part of log R(λ) less steep (deduction 2).
    """
    Ra = np.array([c.R[-1] for c in par.by_param("a")])
    assert (np.diff(Ra)[1:] < np.diff(Ra)[:-1]).all()
    i5 = POINTS // 2
    slope2 = np.array([np.log(c.R[-1] / c.R[i5]) for c in par.by_param("b")])
    assert (np.diff(slope2) < 0).all()


@pytest.mark.parametrize("relative", [False, True])
def test_scaling_all_stiffnesses_scales_R(relative):
    """E is linear in (a, b, s): multiplying all three by c leaves the path and multiplies R by c."""
    c = 7.3
    vals = [0.5, 3.0]
    one = sweep(LAT, "all", vals, BASE, relative=relative, points=POINTS, jobs=1)
    big = sweep(LAT, "all", vals if relative else [c * v for v in vals],
                tuple(c * k for k in BASE), relative=relative, points=POINTS, jobs=1)
    for c1, c2 in zip(one.curves, big.curves):
        assert np.allclose(np.array(c2.stiffness.as_tuple()), c * np.array(c1.stiffness.as_tuple()))
        np.testing.assert_allclose(c2.R[1:], c * c1.R[1:], rtol=1e-8)
        np.testing.assert_array_equal(c2.lam, c1.lam)


def test_parallel_equals_serial(par):
    ser = sweep(LAT, "all", VALUES, BASE, points=POINTS, jobs=1)
    assert [(c.param, c.value) for c in ser.curves] == [(c.param, c.value) for c in par.curves]
    for a, b in zip(ser.curves, par.curves):
        np.testing.assert_array_equal(a.R, b.R)
        np.testing.assert_array_equal(a.lam, b.lam)


def test_values_rules():
    assert parse_values("30, 1,3,1") == [1.0, 3.0, 30.0]
    trip = sweep_values("s", "0.5,2", Stiffness(6.5, 2.0, 2.2), relative=True)
    assert [(p, v) for p, v, _ in trip] == [("s", 1.1), ("s", 4.4)]
    assert trip[0][2] == Stiffness(6.5, 2.0, 1.1)
    assert [p for p, _, _ in sweep_values("a,s", [1])] == ["a", "s"]
    for bad in ("", "1,,3", "1,x", "0", "-2", "nan", "inf"):
        with pytest.raises(AbacusError, match="values"):
            parse_values(bad)
    for bad in ("q", "ab", "a,q", ""):
        with pytest.raises(AbacusError, match="param"):
            sweep_values(bad, [1])


def _fail_at(monkeypatch, param, value):
    """Make the solve of ``param = value`` stop early (in-process runs only)."""
    real = abacus_mod.solve_path

    def fake(model, points, method):
        res = real(model, points, method)
        if np.isclose(model.meta[{"a": "a_N_per_mm", "b": "b_Nmm", "s": "s_Nmm"}[param]], value):
            from panto_mj.solve.solvers import Status
            keep = slice(0, 4)
            res.lam, res.u_mm, res.R = res.lam[keep], res.u_mm[keep], res.R[keep]
            res.status, res.message = Status.MAX_ITERATIONS, "no equilibrium near λ = 0.4 (test)"
        return res
    monkeypatch.setattr(abacus_mod, "solve_path", fake)


def test_non_convergence_names_the_value(monkeypatch, tmp_path, capsys):
    _fail_at(monkeypatch, "b", 8.0)
    with pytest.raises(SweepError, match=r"b = 8 N·mm .*λ = 0.3.*no equilibrium") as ei:
        sweep(LAT, "all", VALUES, BASE, points=POINTS, jobs=1)
    assert [(c.param, c.value) for c in ei.value.failures] == [("b", 8.0)]
    ab = sweep(LAT, "b", VALUES, BASE, points=POINTS, jobs=1, raise_on_failure=False)
    assert [c.ok for c in ab.curves] == [True, True, False, True]
    rc = main(["abacus", "--param", "b", "--values", "2,8", "--points", str(POINTS), "--jobs", "1",
               "--quiet", "--out", str(tmp_path / "x.png")])
    err = capsys.readouterr().err
    assert rc == 2 and "b = 8 N·mm" in err and "did not converge" in err
    assert not (tmp_path / "x.png").exists()


def test_cli_writes_plot_and_csv(tmp_path, capsys):
    png, out = tmp_path / "ab.png", tmp_path / "ab.csv"
    rc = main(["abacus", "--param", "a,s", "--values", "1,4", "--relative", "--points", "4",
               "--jobs", "2", "--out", str(png), "--csv", str(out)])
    cap = capsys.readouterr()
    assert rc == 0 and png.stat().st_size > 10_000
    assert "abacus: 4/4 curves" in cap.err                 # progress on stderr
    with open(out) as fh:
        rows = list(csv.DictReader(fh))
    assert list(rows[0]) == ["param", "value", "lam", "u_mm", "R_N"] and len(rows) == 4 * 5
    assert sorted({(r["param"], float(r["value"])) for r in rows}) == [
        ("a", 6.5), ("a", 26.0), ("s", 2.2), ("s", 8.8)]
    ref = sweep(LAT, "s", [8.8], BASE, points=4, jobs=1).curves[0]
    got = [float(r["R_N"]) for r in rows if r["param"] == "s" and float(r["value"]) == 8.8]
    np.testing.assert_array_equal(got, ref.R)


@pytest.mark.parametrize("argv, needle", [
    (["--param", "q"], "param = 'q'"),
    (["--param", "all", "--values", "1,0,3"], "0 is not a finite stiffness > 0"),
    (["--values", "-1"], "-1 is not a finite stiffness > 0"),
    (["--values", "1,x"], "cannot read 'x'"),
    (["--a", "0"], "stiffness a = 0.0 must be finite and > 0"),
    (["--jobs", "0"], "--jobs 0"),
    (["--points", "0"], "--points 0"),
    (["--nx", "5"], "nx = 5"),
])
def test_cli_bad_input_exit_2(tmp_path, capsys, argv, needle):
    rc = main(["abacus", *argv, "--quiet", "--out", str(tmp_path / "x.png")])
    err = capsys.readouterr().err
    assert rc == 2 and needle in err and "Traceback" not in err
    assert err.startswith("panto-mj abacus: error: ")
    assert not (tmp_path / "x.png").exists()
