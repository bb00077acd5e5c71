"""A progress line on stderr for long task lists (overwritten in place on a terminal)."""
from __future__ import annotations

import sys
import time

__all__ = ["ProgressLine"]


class ProgressLine:
    """``progress(done, total, index)`` callback printing ``what: done/total, elapsed, eta``."""

    def __init__(self, what: str, stream=None, label=None):
        self.what, self.t0 = what, time.perf_counter()
        self.stream = stream or sys.stderr
        self.label = label                       # callable(index) -> str, optional
        self.tty = hasattr(self.stream, "isatty") and self.stream.isatty()

    def __call__(self, done: int, total: int, index: int) -> None:
        el = time.perf_counter() - self.t0
        eta = el / done * (total - done) if done else 0.0
        tag = f"  ({self.label(index)})" if self.label else ""
        cr, end = ("\r", "" if done < total else "\n") if self.tty else ("", "\n")
        print(f"{cr}{self.what}: {done}/{total}, {el:.1f} s, eta {eta:.0f} s{tag}", end=end,
              file=self.stream, flush=True)
