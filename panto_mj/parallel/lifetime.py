"""Worker processes that die with their parent.

A ``diagnose`` killed by a batch scheduler's or CI's timeout (SIGKILL, or SIGTERM
with its default action) runs no clean-up code, so its process-pool workers
would be orphaned and keep computing their fits at full CPU.  Each local worker
therefore runs :func:`worker_init` when it starts:

* on Linux it asks the kernel to send it SIGKILL when its parent dies
  (``prctl(PR_SET_PDEATHSIG)``, through :mod:`ctypes`), immediate and needing no
  cooperation of the worker (it fires even inside a C call of MuJoCo or LAPACK);
* on every platform a daemon thread checks the parent once every
  :data:`WATCH_PERIOD_S` seconds and ends the worker (``os._exit``) when the parent
  is gone: the portable fallback, which acts at the next bytecode the thread
  gets to run (within a few periods, as numpy and scipy release the GIL);
* it ignores SIGINT: Ctrl+C in a terminal goes to the whole process group, and
  the parent alone decides (it stops the workers, :func:`stop_workers`), so no
  worker prints a traceback or dies half-way through a result.

Dask workers are not started by panto_mj (``--scheduler`` connects to a running
cluster); a ``dask worker`` or ``LocalCluster`` has its own nanny for this.
"""
from __future__ import annotations

import ctypes
import os
import signal
import sys
import threading
import time

__all__ = ["worker_init", "stop_workers", "WATCH_PERIOD_S", "parent_death_signal"]

WATCH_PERIOD_S = 0.5        # s, how often the fallback watchdog looks for the parent
PR_SET_PDEATHSIG = 1        # <linux/prctl.h>
PR_GET_PDEATHSIG = 2


def _libc():
    try:
        return ctypes.CDLL(None, use_errno=True)
    except OSError:           # pragma: no cover - no C library to load
        return None


def parent_death_signal() -> int:
    """The signal this process gets when its parent dies (0: none, or not Linux)."""
    libc = _libc() if sys.platform.startswith("linux") else None
    if libc is None:
        return 0
    sig = ctypes.c_int(0)
    if libc.prctl(PR_GET_PDEATHSIG, ctypes.byref(sig), 0, 0, 0) != 0:
        return 0
    return int(sig.value)


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:   # pragma: no cover - exists, owned by someone else
        return True
    return True


def _watch(parent_pid: int, ppid: int) -> None:
    while True:
        time.sleep(WATCH_PERIOD_S)
        # reparented (to init or a subreaper): the process that forked us is gone; with a fork
        # server in between, the parent we were given is looked for directly
        if os.getppid() != ppid or (parent_pid != ppid and not _alive(parent_pid)):
            os._exit(1)


def worker_init(parent_pid: int) -> None:
    """Initializer of a local pool worker whose pool belongs to process ``parent_pid``."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    ppid = os.getppid()
    if sys.platform.startswith("linux"):
        libc = _libc()
        if libc is not None:
            libc.prctl(PR_SET_PDEATHSIG, int(signal.SIGKILL), 0, 0, 0)
    # the parent may have died before the request above: then no signal would ever come
    if ppid == 1 or not _alive(parent_pid):
        os._exit(1)
    threading.Thread(target=_watch, args=(parent_pid, ppid), daemon=True, name="panto-parent-watch").start()


def stop_workers(pool, timeout_s: float = 2.0) -> None:
    """Stop a ``ProcessPoolExecutor`` now: queued tasks cancelled, running workers terminated.

    Used when the parent is interrupted (KeyboardInterrupt) or a task failed: waiting for the
    other workers' fits to finish, as ``shutdown(wait=True)`` would, can take minutes.
    """
    procs = list((getattr(pool, "_processes", None) or {}).values())
    pool.shutdown(wait=False, cancel_futures=True)
    for p in procs:
        if p.is_alive():
            p.terminate()
    deadline = time.monotonic() + timeout_s
    for p in procs:
        p.join(max(0.0, deadline - time.monotonic()))
        if p.is_alive():       # pragma: no cover - SIGTERM is not ignored by a worker
            p.kill()
            p.join(timeout_s)
