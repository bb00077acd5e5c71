"""The ``--scheduler``/``--jobs`` options shared by the commands that run many independent tasks."""
from __future__ import annotations

from ..parallel.executor import ENV, ExecutorError, get_executor
from ._common import UserError


def add_executor_args(p, jobs_help="worker processes (default: the number of CPUs; 1 runs in-process)"):
    p.add_argument("--jobs", type=int, default=None, help=jobs_help)
    p.add_argument("--scheduler", default=None, metavar="tcp://HOST:8786",
                   help=f"run the tasks on a dask.distributed cluster at this address (default: "
                        f"${ENV} if set, else local processes; 'local' forces local; needs "
                        f"pip install \"panto_mj[dask]\"); the results are the same either way")


def executor_from_args(args):
    """The executor of ``--scheduler``/``--jobs``; a bad value is a one-line :class:`UserError`."""
    if args.jobs is not None and args.jobs < 1:
        raise UserError(f"--jobs {args.jobs}: need at least 1 worker (1 runs in-process)")
    try:
        return get_executor(args.scheduler, args.jobs)
    except ExecutorError as e:
        raise UserError(str(e)) from None
