"""One way to run a list of independent tasks, whichever machine runs them.

``get_executor(scheduler=None, jobs=None)`` returns

* a :class:`LocalExecutor` (default, no setup): ``jobs`` worker processes of
  this machine (``jobs=1`` runs in this process);
* a :class:`DaskExecutor` when ``scheduler`` is given (``tcp://HOST:8786``,
  a ``distributed.Client`` or ``LocalCluster``) or the environment variable
  ``DASK_SCHEDULER_ADDRESS`` is set: the same tasks go to the workers of a
  running ``dask.distributed`` cluster (``pip install "panto_mj[dask]"``; the
  workers need panto_mj installed too).

``Executor.map(fn, items, progress=None)`` returns ``[fn(x) for x in items]``
in the order of ``items`` whatever order the workers finish in, so a table
built from it is identical on every executor as long as ``fn`` is a pure
function of its item (seeds travel inside the items).  ``progress(done,
total, index)`` and ``on_result(index, result)`` are called in this process
as each task finishes (in the order they finish).

Local worker processes die with their parent (:mod:`panto_mj.parallel.lifetime`): a
run killed by a batch scheduler or CI (SIGKILL, SIGTERM) or interrupted (Ctrl+C,
SIGINT) leaves no worker behind.
"""
from __future__ import annotations

import os
from concurrent.futures import ProcessPoolExecutor, as_completed

from ..errors import InputError
from .lifetime import stop_workers, worker_init

__all__ = ["Executor", "LocalExecutor", "DaskExecutor", "get_executor", "map_tasks", "ExecutorError", "ENV"]

ENV = "DASK_SCHEDULER_ADDRESS"


class ExecutorError(InputError):
    """An executor that cannot be made (bad jobs, dask missing, scheduler unreachable); says how to fix it."""


class Executor:
    """Runs ``fn`` over items; subclasses say where.  ``workers``: how many tasks run at once."""

    name = "executor"
    workers = 1

    def map(self, fn, items, progress=None, on_result=None) -> list:  # pragma: no cover - abstract
        raise NotImplementedError

    def describe(self) -> str:
        return f"{self.name} ({self.workers} worker{'s' if self.workers != 1 else ''})"

    def close(self) -> None:
        """Release what the executor holds (a dask client it opened)."""

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


class LocalExecutor(Executor):
    """``jobs`` processes of this machine (None: every CPU; 1: in this process, no pickling)."""

    name = "local"

    def __init__(self, jobs: int | None = None):
        if jobs is None:
            jobs = os.cpu_count() or 1
        if isinstance(jobs, bool) or not isinstance(jobs, int) or jobs < 1:
            raise ExecutorError(f"jobs = {jobs!r}: need an integer ≥ 1 (1 runs in this process)")
        self.workers = int(jobs)

    def map(self, fn, items, progress=None, on_result=None) -> list:
        items = list(items)
        n = len(items)
        out = [None] * n
        if self.workers == 1 or n <= 1:
            for i, x in enumerate(items):
                out[i] = fn(x)
                _report(progress, on_result, i + 1, n, i, out[i])
            return out
        ex = ProcessPoolExecutor(max_workers=min(self.workers, n), initializer=worker_init,
                                 initargs=(os.getpid(),))
        try:
            futs = {ex.submit(fn, x): i for i, x in enumerate(items)}
            for done, f in enumerate(as_completed(futs), 1):
                i = futs[f]
                out[i] = f.result()
                _report(progress, on_result, done, n, i, out[i])
        except BaseException:
            # an error, Ctrl+C or SIGINT here: the workers still running other tasks are stopped,
            # not waited for (a plain ``with`` would wait for every queued task)
            stop_workers(ex)
            raise
        ex.shutdown(wait=True)
        return out


def _report(progress, on_result, done, n, i, result):
    if on_result:
        on_result(i, result)
    if progress:
        progress(done, n, i)


def _distributed():
    try:
        import distributed
    except ImportError:
        raise ExecutorError("a dask scheduler was asked for (--scheduler or DASK_SCHEDULER_ADDRESS) but "
                            "dask.distributed is not installed: pip install \"panto_mj[dask]\" "
                            "(or unset DASK_SCHEDULER_ADDRESS to run on local processes)") from None
    return distributed


class DaskExecutor(Executor):
    """The workers of a ``dask.distributed`` cluster.

    ``scheduler``: an address (``tcp://HOST:8786``), a ``distributed.Client``
    (used as is, not closed) or a cluster object such as ``LocalCluster``
    (a client is opened on it and closed by :meth:`close`).
    """

    name = "dask"

    def __init__(self, scheduler, timeout_s: float = 10.0):
        distributed = _distributed()
        self._own = True
        if isinstance(scheduler, distributed.Client):
            self.client, self._own = scheduler, False
        else:
            try:
                self.client = distributed.Client(scheduler, timeout=timeout_s)
            except (OSError, TimeoutError) as exc:
                raise ExecutorError(f"cannot reach the dask scheduler {scheduler!r} ({exc}); start one with "
                                    f"`dask scheduler` and workers with `dask worker tcp://HOST:8786`, or "
                                    f"leave --scheduler out to run on local processes") from None
        self.address = self.client.scheduler.address
        self.workers = max(1, sum(w.get("nthreads", 1) for w in
                                  self.client.scheduler_info().get("workers", {}).values()))

    def describe(self) -> str:
        return f"dask at {self.address} ({self.workers} worker thread{'s' if self.workers != 1 else ''})"

    def map(self, fn, items, progress=None, on_result=None) -> list:
        distributed = _distributed()
        items = list(items)
        n = len(items)
        # pure=False: every item is its own task even when two items are equal
        futs = self.client.map(fn, items, pure=False)
        index = {f.key: i for i, f in enumerate(futs)}
        out = [None] * n
        for done, f in enumerate(distributed.as_completed(futs), 1):
            i = index[f.key]
            out[i] = f.result()
            _report(progress, on_result, done, n, i, out[i])
        return out

    def close(self) -> None:
        if self._own:
            self.client.close()


def get_executor(scheduler=None, jobs: int | None = None) -> Executor:
    """The executor for ``scheduler`` (or ``$DASK_SCHEDULER_ADDRESS``), else ``jobs`` local processes."""
    if isinstance(scheduler, Executor):
        return scheduler
    if scheduler is None:
        scheduler = os.environ.get(ENV) or None
    if scheduler is None or (isinstance(scheduler, str) and scheduler.strip().lower() == "local"):
        return LocalExecutor(jobs)
    return DaskExecutor(scheduler)


def map_tasks(fn, tasks, executor=None, jobs: int | None = None, progress=None) -> tuple[list, str]:
    """``fn`` over ``tasks`` on ``executor``: (results in task order, the executor's description).

    An :class:`Executor` is used as given and left open; anything else (a scheduler address, None) is
    passed to :func:`get_executor` with ``jobs`` local processes (default: one per task, at most one per
    core) and the executor made for the call is closed after it.
    """
    if isinstance(executor, Executor):
        return executor.map(fn, tasks, progress=progress), executor.describe()
    ex = get_executor(executor, jobs if jobs is not None else min(len(tasks), os.cpu_count() or 1))
    try:
        return ex.map(fn, tasks, progress=progress), ex.describe()
    finally:
        ex.close()
