"""panto-mj sweep: every grid combination, the reference path at each, the same table on every executor."""
import csv

import numpy as np
import pytest

from panto_mj.cli import main
from panto_mj.identify.grid import GridError, expand, run_grid
from panto_mj.model.effects import EFFECTS
from panto_mj.model.lattice import Lattice
from panto_mj.model.params import ModelSpec
from panto_mj.parallel import DaskExecutor, LocalExecutor
from panto_mj.solve.reference import solve_path

VALUES = {"a": [6.5], "b": [2.0], "s": [0.5, 2.2], "k_grip": [1.0, 10.0]}


def test_grid_is_every_combination_in_a_fixed_order():
    g = expand([(6, 1), (8, 2)], VALUES, ["grip_compliance"], points=3)
    assert len(g) == 8 and [p.index for p in g] == list(range(8))
    assert g[0].lattice[:2] == (6, 1) and g[-1].lattice[:2] == (8, 2)
    assert [dict(p.theta)["k_grip"] for p in g[:4]] == [1.0, 10.0, 1.0, 10.0]
    assert [dict(p.theta)["s"] for p in g[:4]] == [0.5, 0.5, 2.2, 2.2]


@pytest.mark.parametrize("bad, match", [
    (dict(values={"a": [1], "b": [1], "s": [1]}, effects=["pivot_viscosity"]), "loading history"),
    (dict(values={"a": [1], "b": [1], "s": [1], "k_grip": [1]}, effects=[]), "belong to no chosen effect"),
    (dict(values={"a": [1], "b": [-1], "s": [1]}, effects=[]), "b = "),
    (dict(values={"a": [1], "b": [1], "s": [1]}, effects=["nope"]), "effect 'nope'"),
])
def test_bad_grids_are_named(bad, match):
    with pytest.raises(GridError, match=match):
        expand([(6, 1)], bad["values"], bad["effects"])


def test_points_are_the_reference_path_and_stiffer_pivots_pull_harder():
    g = expand([(6, 1)], VALUES, ["grip_compliance"], points=4)
    res = run_grid(g)
    for p, r, (lam, _u, R) in zip(g, res.rows, res.curves):
        th = dict(p.theta)
        ref = solve_path(ModelSpec(Lattice(6, 1, 13.0, 4), effects=[EFFECTS["grip_compliance"]()]).build(th),
                         4, "newton")
        assert r["status"] == "converged"
        np.testing.assert_array_equal(R, ref.R)
        assert r["R_end_N"] == ref.R[-1] and r["Es_end_Nmm"] == ref.Es[-1]
    by = {(r["s"], r["k_grip"]): r["R_end_N"] for r in res.rows}
    assert by[(2.2, 1.0)] > by[(0.5, 1.0)] and by[(2.2, 10.0)] > by[(2.2, 1.0)]


def test_table_is_identical_on_local_processes_and_a_dask_cluster(tmp_path):
    distributed = pytest.importorskip("distributed")
    g = expand([(6, 1), (8, 2)], {"a": [6.5], "b": [1.0, 2.0], "s": [2.2]}, points=3,
               tests=["bias_extension", "shear"])
    run_grid(g, LocalExecutor(1)).write_csv(tmp_path / "one.csv")
    run_grid(g, LocalExecutor(2)).write_csv(tmp_path / "two.csv")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False,
                                  dashboard_address=":0") as c, DaskExecutor(c) as ex:
        run_grid(g, ex).write_csv(tmp_path / "dask.csv")
    one = (tmp_path / "one.csv").read_text()
    assert one == (tmp_path / "two.csv").read_text() == (tmp_path / "dask.csv").read_text()
    assert len(one.splitlines()) == 1 + len(g)


def test_cli_writes_table_curves_and_plot(tmp_path, capsys):
    out = tmp_path / "sw"
    assert main(["sweep", "--sizes", "6x1", "--s", "1,4", "--points", "3", "--jobs", "1", "--quiet",
                 "--out", str(out)]) == 0
    rows = list(csv.DictReader(open(out / "sweep.csv")))
    assert [float(r["s"]) for r in rows] == [1.0, 4.0] and all(r["status"] == "converged" for r in rows)
    assert (out / "sweep.png").stat().st_size > 0
    assert len((out / "curves.csv").read_text().splitlines()) == 1 + 2 * 4
    assert main(["sweep", "--sizes", "6by1", "--out", str(out)]) == 2
    assert "NXxNY" in capsys.readouterr().err


def test_tests_are_a_grid_dimension_between_sizes_and_stiffnesses():
    from panto_mj.model.loading import LoadCase
    tests = ["bias_extension", "shear", LoadCase("point_load", direction_deg=60.0),
             LoadCase("compression", misalignment_deg=0.5)]
    g = expand([(6, 1), (8, 2)], {"a": [6.5], "b": [2.0], "s": [1.0, 4.0]}, points=3, tests=tests)
    assert len(g) == 16
    assert [p.test.kind for p in g[:8]] == ["bias_extension"] * 2 + ["shear"] * 2 + ["point_load"] * 2 \
        + ["compression"] * 2
    assert [dict(p.theta)["s"] for p in g[:4]] == [1.0, 4.0, 1.0, 4.0] and g[8].lattice[:2] == (8, 2)
    res = run_grid(g)
    for p, r, (_lam, u, R) in zip(g, res.rows, res.curves):
        umax = -12.0 if p.test.kind == "compression" else 12.0
        ref = solve_path(ModelSpec(Lattice(*p.lattice), u_max=umax, test=p.test).build(dict(p.theta)), 3, "newton")
        assert r["status"] == "converged" and r["test"] == p.test.label()
        np.testing.assert_array_equal(R, ref.R)
        assert u[-1] == pytest.approx(umax)
    with pytest.raises(GridError, match="tension"):
        expand([(6, 1)], {"a": [1], "b": [1], "s": [1]}, tests=["tension"])
    with pytest.raises(GridError, match="once"):
        expand([(6, 1)], {"a": [1], "b": [1], "s": [1]}, tests=["shear", "shear"])


def test_compression_mirrors_extension_for_a_small_travel():
    """R(u) = k₁u + k₂u² + …: compression (−u) mirrors extension to first order, and their asymmetry
    (R(u) + R(−u))/(R(u) − R(−u)) = k₂u/k₁ + O(u²) halves with the travel."""
    asym = []
    for u in (0.04, 0.02, 0.01):
        g = expand([(8, 2)], {"a": [6.5], "b": [2.0], "s": [2.2]}, u_max=u, points=2,
                   tests=["bias_extension", "compression"])
        ext, comp = run_grid(g).rows
        assert ext["R_end_N"] > 0 > comp["R_end_N"]
        asym.append((ext["R_end_N"] + comp["R_end_N"]) / (ext["R_end_N"] - comp["R_end_N"]))
    assert abs(asym[0]) < 5e-3
    slope = np.polyfit(np.log([0.04, 0.02, 0.01]), np.log(np.abs(asym)), 1)[0]
    assert slope == pytest.approx(1.0, abs=0.05)


def test_cli_sweeps_tests_and_names_a_misplaced_option(tmp_path, capsys):
    out = tmp_path / "sw"
    assert main(["sweep", "--sizes", "6x1", "--tests", "bias_extension,compression", "--misalignment", "0.5",
                 "--points", "3", "--jobs", "1", "--quiet", "--out", str(out)]) == 0
    rows = list(csv.DictReader(open(out / "sweep.csv")))
    assert [r["test"] for r in rows] == ["bias_extension", "compression (misaligned 0.5°)"]
    assert float(rows[0]["R_end_N"]) > 0 > float(rows[1]["R_end_N"])
    assert main(["sweep", "--sizes", "6x1", "--tests", "shear", "--node", "3", "--out", str(out)]) == 2
    assert "--node applies to point_load" in capsys.readouterr().err
    assert main(["sweep", "--sizes", "6x1", "--tests", "bias,shear", "--out", str(out)]) == 2
    assert "bias" in capsys.readouterr().err
