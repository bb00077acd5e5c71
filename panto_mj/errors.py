"""Errors a user can fix.  Every message says what was wrong and what is allowed."""


class InputError(ValueError):
    """A parameter outside what the model allows (a negative stiffness, a bad option…)."""


class NumericalWarnings:
    """Counts NumPy floating-point warnings (overflow, invalid value, divide by zero, underflow) raised
    inside ``with``, instead of printing each: a fit exploring extreme parameters may overflow in a
    trial solve that it then rejects, which is not the user's business, but the count is reported.

    The error state is NumPy's (context-local), so counters nest and leave the caller's state as it was.
    ``counts`` maps the kind ('overflow', ...) to its number; :meth:`summary` is one line or ''.
    """

    def __init__(self):
        self.counts = {}

    def __call__(self, kind, flag):                 # NumPy's error callback
        key = kind.replace("encountered in ", "").strip()
        self.counts[key] = self.counts.get(key, 0) + 1

    @property
    def total(self) -> int:
        return sum(self.counts.values())

    def __enter__(self):
        import numpy as np
        self._state = np.errstate(all="call", call=self)
        self._state.__enter__()
        return self

    def __exit__(self, *exc):
        self._state.__exit__(*exc)
        return False

    def merge(self, counts: dict) -> None:
        """Add counts gathered elsewhere (e.g. by worker processes)."""
        for k, v in (counts or {}).items():
            self.counts[k] = self.counts.get(k, 0) + int(v)

    def summary(self, what: str = "the fit") -> str:
        if not self.total:
            return ""
        parts = ", ".join(f"{k} {v}" for k, v in sorted(self.counts.items(), key=lambda kv: -kv[1]))
        return (f"{self.total} floating-point warnings ({parts}) while {what} explored its parameters "
                f"(counted, not printed one by one)")
