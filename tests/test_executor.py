"""The executor layer: same results in the same order on one process, local processes and dask."""
import os
import time

import numpy as np
import pytest

from panto_mj.identify.abacus import sweep
from panto_mj.model.lattice import Lattice
from panto_mj.parallel import DaskExecutor, ExecutorError, LocalExecutor, get_executor

distributed = pytest.importorskip("distributed")


def _draw(item):
    """A seeded random task that finishes out of order (later items sleep less)."""
    i, seed = item
    time.sleep(0.02 * (5 - i % 5))
    return i, np.random.default_rng(seed).normal(size=3).tolist(), os.getpid()


ITEMS = [(i, 1000 + i) for i in range(10)]


def values(out):
    return [(i, v) for i, v, _pid in out]


@pytest.fixture(scope="module")
def cluster():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False,
                                  dashboard_address=":0") as c:
        yield c


def test_local_processes_return_in_item_order_and_equal_in_process():
    seen = []
    one = LocalExecutor(1).map(_draw, ITEMS)
    two = LocalExecutor(2).map(_draw, ITEMS, progress=lambda d, n, i: seen.append((d, n, i)))
    assert values(one) == values(two)
    assert [i for i, _v, _p in two] == list(range(10))
    assert len({p for _i, _v, p in two}) == 2 and os.getpid() not in {p for _i, _v, p in two}
    assert [d for d, _n, _i in seen] == list(range(1, 11)) and sorted(i for *_, i in seen) == list(range(10))


def test_dask_cluster_gives_the_local_results(cluster):
    got = {}
    with DaskExecutor(cluster) as ex:
        assert ex.workers == 2
        out = ex.map(_draw, ITEMS, on_result=lambda i, r: got.setdefault(i, r))
    assert values(out) == values(LocalExecutor(1).map(_draw, ITEMS))
    assert sorted(got) == list(range(10)) and all(got[i] == out[i] for i in got)


def test_abacus_on_dask_is_identical_to_in_process(cluster):
    lat = Lattice(6, 1, 13.0, 2)
    kw = dict(param="s", values=(0.5, 2.0, 8.0), points=4, method="newton")
    ref = sweep(lat, jobs=1, **kw)
    with DaskExecutor(cluster) as ex:
        dsk = sweep(lat, executor=ex, **kw)
    assert [c.label for c in ref.curves] == [c.label for c in dsk.curves]
    for a, b in zip(ref.curves, dsk.curves):
        assert np.array_equal(a.R, b.R) and np.array_equal(a.u_mm, b.u_mm)
    # physics, not just equality: R(λ=1) grows with the pivot stiffness s
    r1 = [c.R[-1] for c in ref.curves]
    assert r1[0] < r1[1] < r1[2]


def test_environment_variable_selects_the_cluster(cluster, monkeypatch):
    monkeypatch.setenv("DASK_SCHEDULER_ADDRESS", cluster.scheduler_address)
    with get_executor() as ex:
        assert isinstance(ex, DaskExecutor) and ex.address == cluster.scheduler_address
    assert isinstance(get_executor("local", 3), LocalExecutor)
    monkeypatch.delenv("DASK_SCHEDULER_ADDRESS")
    assert isinstance(get_executor(None, 2), LocalExecutor)


def test_bad_settings_are_named():
    with pytest.raises(ExecutorError, match="jobs = 0"):
        LocalExecutor(0)
    with pytest.raises(ExecutorError, match="cannot reach the dask scheduler"):
        DaskExecutor("tcp://127.0.0.1:9", timeout_s=1.0)


@pytest.mark.slow
def test_process_cluster_gives_the_local_results():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=":0") as c, DaskExecutor(c) as ex:
        out = ex.map(_draw, ITEMS)
    assert values(out) == values(LocalExecutor(2).map(_draw, ITEMS))
    assert len({p for _i, _v, p in out}) == 2


class _Timed:
    """A stand-in candidate fit: records when it ran, returns its name."""
    ran = []

    def __init__(self, name, stateful):
        self.name, self.label = name, name
        self.effects = [type("E", (), {"stateful": stateful})()]

    def __call__(self):
        _Timed.ran.append(self.name)
        return self.name


def test_candidate_fits_are_handed_out_history_first_and_returned_in_order():
    from panto_mj.discover.search import run_tasks
    tasks = [_Timed("elastic1", False), _Timed("friction", True), _Timed("elastic2", False),
             _Timed("viscosity", True)]
    _Timed.ran.clear()
    assert run_tasks(tasks, 1) == ["elastic1", "friction", "elastic2", "viscosity"]
    assert _Timed.ran == ["friction", "viscosity", "elastic1", "elastic2"]


@pytest.mark.slow
def test_diagnosis_is_the_same_on_one_and_two_workers():
    """Candidate fits spread over 2 processes give the report of 1 process (timings aside)."""
    from pathlib import Path

    from panto_mj.discover.diagnose import diagnose
    from panto_mj.io.recording import read_recording
    rec = read_recording(Path(__file__).resolve().parents[1] / "data" / "concealed" / "rec_07")

    def untimed(x):
        if isinstance(x, dict):
            return {k: untimed(v) for k, v in x.items() if not str(k).endswith("seconds")}
        return [untimed(v) for v in x] if isinstance(x, list) else x
    one, two = diagnose([rec], jobs=1).report, diagnose([rec], jobs=2).report
    assert untimed(one) == untimed(two)
    assert [e["name"] for e in one["effects"]] == ["pivot_friction"]      # rec_07: τ_f = 0.02 N·mm
