"""panto_mj: pantographic sheets — the enhanced Piola–Hencky model, its MuJoCo twin, identification, discovery.

BLAS threads are limited to one (override with ``PANTO_MJ_BLAS_THREADS``):
the work is many small factorisations, which threads only slow down when
processes share cores — a 284 × 284 LU took 250 ms with OpenBLAS threads on
2 busy cores against 3 ms on one thread (measured).
"""
import os as _os

_n = _os.environ.get("PANTO_MJ_BLAS_THREADS", "1")
for _v in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    _os.environ.setdefault(_v, _n)      # for processes started from here

from threadpoolctl import threadpool_limits as _limits  # noqa: E402

_limits(int(_n), user_api="blas")       # for this one, if numpy is already loaded

from . import _legacy  # noqa: E402

_legacy.install()       # old flat module paths (panto_mj.mjcf, panto_mj.fit, …) still import
