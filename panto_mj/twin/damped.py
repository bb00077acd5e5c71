"""The damped settling driver of :class:`panto_mj.twin.quasistatic.Simulator` (``SimOptions.driver = 'damped'``).

:class:`DampedSettling` (mixed into the Simulator) holds :meth:`~DampedSettling.settle`: plain damped
MuJoCo steps until the static residual is within the tolerance, with stagnation detection (the
quasi-static driver retries a stalled point with τ ten times larger).  Units as in
:mod:`panto_mj.twin`: mm, N, s.  The adaptive driver is :mod:`panto_mj.twin.anderson`.
"""
from __future__ import annotations

import numpy as np

__all__ = ["DampedSettling"]


class DampedSettling:
    """Mixin of :class:`~panto_mj.twin.quasistatic.Simulator`: the damped driver (see the module docstring)."""

    def settle(self, u_mm: float, R_guess: float | None = None, max_steps: int | None = None,
               stall: bool = True):
        """Drive the grip to ``u_mm`` (mm) and step until settled.

        The servo target is u + R/kp so the grip sits at u under the reaction R
        (N; ``R_guess`` for the first step, then the latest measured).  Returns
        (steps, residual N, outcome) with outcome 'settled', 'stalled' (no
        progress: see ``SimOptions.stall_steps``), 'max_steps' or 'unstable'.
        """
        o, m, d = self.opt, self.m, self.d
        res, ok_run, n = np.inf, 0, 0
        hist = []
        self.consistent = False
        if R_guess is not None and np.isfinite(R_guess):
            self.R = float(R_guess)
        for n in range(1, (max_steps or o.max_steps) + 1):
            pre = (d.qpos.copy(), d.qvel.copy(), m.eq_data[self.C, 3:6].copy(), d.time)
            d.ctrl[self.tw.grip_act] = u_mm + self.R / self.kp
            self.step()
            res = self.residual()            # of the state this step started from
            if not (np.isfinite(res) and np.isfinite(d.qpos).all()):
                return n, np.inf, "unstable"
            self.R = self.reaction()
            grip_ok = abs(pre[0][self.grip_q] - m.qpos0[self.grip_q] - u_mm) <= o.grip_tol_mm
            tol = o.tol_N + o.tol_rel * abs(self.R)
            ok_run = ok_run + 1 if (res <= tol and grip_ok) else 0
            if n >= o.min_steps and ok_run >= o.settle_steps and not o.keep_last:
                # the state the step started from is settled, and everything MuJoCo
                # computed in the step (positions, forces, tendon lengths) belongs to
                # it: go back to it, no extra forward pass needed.  The state the step
                # reached (one more step closer to equilibrium) is kept in self.post as
                # a better base for extrapolating to the next points
                if o.anchor_correction:
                    self._correct_anchors()
                self.post = (d.qpos.copy(), np.zeros(m.nv), m.eq_data[self.C, 3:6].copy(), self.R, d.time)
                d.qpos[:], d.qvel[:], d.time = pre[0], pre[1], pre[3]
                if len(self.C):
                    m.eq_data[self.C, 3:6] = pre[2]
                self.consistent = True
                return n, res, "settled"
            if n >= o.min_steps and ok_run >= o.settle_steps:
                return n, res, "settled"
            if o.anchor_correction:
                self._correct_anchors()
            hist.append(res)
            if stall and n >= o.stall_steps and res > hist[-o.stall_steps] / o.stall_factor:
                return n, res, "stalled"
        return n, res, "max_steps"

