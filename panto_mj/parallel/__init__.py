"""Layer 0½, running independent tasks: local processes or a ``dask.distributed`` cluster.

Imports nothing of panto_mj but :mod:`panto_mj.errors`, so every layer above
(identify: the abacus; discover: candidate fits; cli: sweep, batch diagnosis)
uses the same executor.  ``executor``: :func:`get_executor`,
:class:`LocalExecutor`, :class:`DaskExecutor`; ``progress``: a progress line.
"""
from .executor import DaskExecutor, Executor, ExecutorError, LocalExecutor, get_executor, map_tasks
from .progress import ProgressLine

__all__ = ["Executor", "LocalExecutor", "DaskExecutor", "get_executor", "map_tasks", "ExecutorError", "ProgressLine"]
