"""What each recording alone would tell: standard errors and correlations per recording of a joint fit."""
from __future__ import annotations

import numpy as np

__all__ = ["single_precision"]


def single_precision(J, r, chans, n_recs, free, th, estimated):
    """Standard errors and correlations each recording alone gives at the fitted parameters.

    The joint information matrix JᵀJ is the sum of the recordings' own
    (rows of their channels); each alone, inverted, is the linearised
    precision of a single-test fit at the same parameters (σ as in the joint
    fit; when σ was estimated, scaled by that recording's χ²/dof).
    """
    out, row, off = [], {}, 0
    for c in chans:
        row.setdefault(c.rec, []).extend(range(off, off + len(c.data)))
        off += len(c.data)
    for i in range(n_recs):
        idx = np.array(row.get(i, []), int)
        if len(idx) == 0:
            out.append(None)
            continue
        Ji = J[idx]
        cov = np.linalg.pinv(Ji.T @ Ji)
        if estimated:
            cov *= float(r[idx] @ r[idx]) / max(len(idx) - len(free), 1)
        sd = np.sqrt(np.clip(np.diag(cov), 0, None))
        corr = cov / np.outer(sd, sd) if np.all(sd > 0) else np.full_like(cov, np.nan)
        out.append({"stderr": {q.name: (th[q.name] * v if q.log else v) for q, v in zip(free, sd)},
                    "corr": corr})
    return out
