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
    g = expand([(6, 1), (8, 2)], {"a": [6.5], "b": [1.0, 2.0], "s": [2.2]}, points=3)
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
