"""Floating-point warnings of trial solves are counted and summarised in one line, never printed one by one."""
import warnings

import numpy as np

from panto_mj.errors import NumericalWarnings
from panto_mj.identify.fit import fit
from panto_mj.identify.forward import Forward
from panto_mj.io.datafiles import data_dir
from panto_mj.io.recording import read_recording


def test_counter_counts_by_kind_nests_and_restores_the_error_state():
    before = np.geterr()
    with warnings.catch_warnings():
        warnings.simplefilter("error")                    # a printed warning would fail here
        with NumericalWarnings() as outer:
            np.exp(np.array([1e3]))
            with NumericalWarnings() as inner:
                np.zeros(1) / np.zeros(1)
            np.log(-np.ones(2))
    assert inner.counts == {"invalid value": 1}
    assert outer.counts == {"overflow": 1, "invalid value": 1} and outer.total == 2
    assert np.geterr() == before
    assert NumericalWarnings().summary() == ""
    line = outer.summary("the diagnosis")
    assert "\n" not in line and line.startswith("2 floating-point warnings") and "the diagnosis" in line


class _Plain(Forward):
    """The reference forward model with predict() replaced (so the fit takes finite differences)."""

    def predict(self, theta, warm=None):
        return super().predict(theta, warm)


class _Overflowing(Forward):
    """As _Plain, overflowing in a harmless branch whenever a > 6.6 N/mm (counted)."""

    calls = 0

    def predict(self, theta, warm=None):
        if theta["a"] > 6.6:
            type(self).calls += 1
            np.exp(np.array([1e3]))
        return super().predict(theta, warm)


def test_fit_counts_the_warnings_of_its_solves_and_the_result_is_unchanged():
    rec = read_recording(data_dir() / "paper_like_force_only")
    plain = fit([rec], start={"a": 7.0, "b": 2.0, "s": 2.2}, max_nfev=12, forward=_Plain)
    _Overflowing.calls = 0
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        res = fit([rec], start={"a": 7.0, "b": 2.0, "s": 2.2}, max_nfev=12, forward=_Overflowing)
    assert _Overflowing.calls > 0 and res.numerical_warnings == {"overflow": _Overflowing.calls}
    assert res.to_json()["numerical_warnings"] == res.numerical_warnings
    assert plain.numerical_warnings == {}
    assert res.params == plain.params


def test_a_diagnosis_sums_the_warnings_of_its_fits_once_each():
    from types import SimpleNamespace

    from panto_mj.discover.diagnose import _warnings
    a = SimpleNamespace(numerical_warnings={"overflow": 3})
    b = SimpleNamespace(numerical_warnings={"overflow": 1, "invalid value": 2})
    out = _warnings([a, None, b, a])                      # the improved fit is also one of the pool's
    assert out["counts"] == {"overflow": 4, "invalid value": 2}
    assert out["summary"].startswith("6 floating-point warnings") and "candidate fits" in out["summary"]
    assert _warnings([None, SimpleNamespace(numerical_warnings={})]) == {"counts": {}, "summary": ""}
