"""Forces the compiled twin gets slightly wrong, put right on every step (``qfrc_applied``).

Measured on 20×3 bias extension (p = 13 mm, 4 links per segment, a = 6.5
N/mm, b = 2.0 N·mm, s = 2.2 N·mm): the reference model's residual at the
twin's settled state grew with the travel (1e-5 N at u = 42 mm, the twin's
own 1e-6 N), R drifting 1.2e-5 of max R.  Two causes, each measured by
evaluating the reference model at the twin's states (``docs/results/robustness.md``):

1. **The bending law.**  MuJoCo's spring is a cubic polynomial of the
   strain, so the cosine law b(1 − cos x) of the seed paper (Eq. 1) is
   written as its Taylor expansion b(x²/2 − x⁴/24) (:mod:`panto_mj.twin.springs`).
   The torque error b(sin x − x + x³/6) ≈ b·x⁵/120 grows like the fifth
   power of the turning angle: it is most of the drift at large u (a model
   with the Taylor law instead of the cosine has a residual 3× smaller at the
   twin's state at u = 42 mm).  :class:`Exact` adds the remainder
   −b(sin x − x + x³/6) along every cosine element's coordinate (joint or
   fixed tendon) — only where the polynomial is still that Taylor expansion
   (k₂ = 0, k₃ = −k₁/6), so a spring edited by hand is left as it is.
2. **The moved connect anchor.**  The anchor correction of
   :mod:`panto_mj.twin.quasistatic` moves each connect's anchor on its second
   body by the soft gap d, so the pin force f acts at a point off by d: an
   extra moment d × f on the second body the model does not have.  With
   ``connect_compliance`` = 1e-2 it is small but ∝ f², the rest of the drift
   (residual of the Taylor-law model at the twin's state 4.9e-6 N at u =
   39 mm with 1e-2, 5.5e-7 with 1e-3).  :class:`Exact` adds the opposite
   moment −d × f on the hinges of the second body's tree (Jᵣᵀ(d × f), all
   planar hinges turn about z).

Both are explicit corrections from the state the step starts from (the
forces of the step before for the moment); they vanish as the state settles
into the exact equilibrium, so the settled state is an equilibrium of the
paper's model, not of its MuJoCo approximation.  The static residual of the
driver includes ``qfrc_applied``.
"""
from __future__ import annotations

import mujoco
import numpy as np
import scipy.sparse as sp

__all__ = ["Exact"]

_HINGE = int(mujoco.mjtJoint.mjJNT_HINGE)
_EQ = int(mujoco.mjtConstraint.mjCNSTR_EQUALITY)


class Exact:
    """Exact-force corrections of a compiled twin (see the module docstring).

    Parameters
    ----------
    tw : :class:`~panto_mj.twin.read.Twin`
        The twin (its metadata names the cosine families).
    connects : (n,) int
        Equality ids of the connects whose second anchor the driver moves.
    a0 : (n, 3) float
        Their original second anchors, mm (body frame).
    cosine, lever : bool
        Which corrections to apply.
    """

    def __init__(self, tw, connects, a0, cosine: bool = True, lever: bool = True):
        m = tw.m
        self.m = m
        self.C = np.asarray(connects, int)
        self.a0 = np.asarray(a0, float)
        self.b2 = m.eq_obj2id[self.C] if len(self.C) else np.zeros(0, int)
        self.cosine = cosine and self._cosine_elements(tw)
        self.lever = lever and len(self.C) > 0
        if self.lever:
            self.JzT = self._hinge_rows(m, self.b2).T.tocsr()   # (nv, n_connects): z-rotation rows of body 2
            Jc = self.JzT.tocoo()
            self._lev = (Jc.row.astype(np.intp), Jc.col.astype(np.intp), Jc.data.copy())   # (dof, connect, axis z)
        # the connects' constraint rows are the first 3n rows, in order, whenever every equality of the model
        # is one of them and all are active (d.ne == 3n): checked once here instead of on every step
        self.all_eq = bool(len(self.C) and m.neq == len(self.C) and np.array_equal(self.C, np.arange(m.neq)))
        self.f = None                                       # last connect forces (n, 3), N
        self.refresh()

    # ------------------------------------------------------------------ setup
    def _cosine_elements(self, tw) -> bool:
        m = self.m
        joints, tendons, self.kind_j, self.kind_t = [], [], [], []
        for f in tw.meta.get("families", ()):
            if f.get("law") != "Cosine":
                continue
            for e in range(int(f["n"])):
                kind, i = tw.elements[(f["index"], e)]
                (joints if kind == "joint" else tendons).append(i)
                (self.kind_j if kind == "joint" else self.kind_t).append(f["kind"])
        self.kind_j, self.kind_t = np.array(self.kind_j, object), np.array(self.kind_t, object)
        self.jq = m.jnt_qposadr[np.array(joints, int)] if joints else np.zeros(0, int)
        self.jv = m.jnt_dofadr[np.array(joints, int)] if joints else np.zeros(0, int)
        self.jid = np.array(joints, int)
        self.jv_unique = len(np.unique(self.jv)) == len(self.jv)
        self.tid = np.array(tendons, int)
        if len(self.tid):
            # fixed tendons: length = Σ coef·qpos (MuJoCo's wrap_prm on joints); force coefᵀ
            rows, cq, cv, val = [], [], [], []
            for r, t in enumerate(self.tid):
                a, n = m.tendon_adr[t], m.tendon_num[t]
                for w in range(a, a + n):
                    if m.wrap_type[w] != mujoco.mjtWrap.mjWRAP_JOINT:
                        continue
                    j = m.wrap_objid[w]
                    rows.append(r), cq.append(m.jnt_qposadr[j]), cv.append(m.jnt_dofadr[j])
                    val.append(m.wrap_prm[w])
            self._wraps = (np.asarray(rows, np.intp), np.asarray(cq, np.intp), np.asarray(cv, np.intp),
                           np.asarray(val, float))                              # (tendon, qpos, dof, coef)
            self.Tq = sp.csr_matrix((val, (rows, cq)), shape=(len(self.tid), m.nq))
            self.Tv = sp.csr_matrix((val, (rows, cv)), shape=(len(self.tid), m.nv)).T.tocsr()
        return bool(len(self.jid) or len(self.tid))

    @staticmethod
    def _hinge_rows(m, bodies):
        """Sparse (len(bodies), nv): the z component of each body's rotational Jacobian (planar twin)."""
        rows, cols, vals = [], [], []
        for r, b in enumerate(bodies):
            b = int(b)
            while b > 0 and m.body_dofnum[b] == 0:
                b = int(m.body_parentid[b])
            dof = int(m.body_dofadr[b] + m.body_dofnum[b] - 1) if b > 0 else -1
            while dof >= 0:
                j = m.dof_jntid[dof]
                if m.jnt_type[j] == _HINGE:
                    rows.append(r), cols.append(dof), vals.append(float(m.jnt_axis[j, 2]))
                dof = int(m.dof_parentid[dof])
        return sp.csr_matrix((vals, (rows, cols)), shape=(len(bodies), m.nv))

    def refresh(self) -> None:
        """Re-read the spring coefficients of the cosine elements from the model (after its stiffnesses were
        edited: :meth:`panto_mj.twin.quasistatic.Simulator.set_tau` calls it).

        :meth:`cosine_force` runs on every MuJoCo step, so it works on a flat list of the Taylor-law
        elements' coordinate entries (a joint one entry of weight 1, a fixed tendon one per joint it
        couples) gathered here: x = Σ w·qpos − x₀ per element, force −Σ w·r on the dofs, two
        ``bincount`` calls instead of a sparse product per kind."""
        m = self.m
        self._cos = None
        if not self.cosine:
            return
        el, q, v, w, k, x0 = [], [], [], [], [], []
        ne = 0
        if len(self.jid):
            k1, k2, k3 = m.jnt_stiffness[self.jid], m.jnt_stiffnesspoly[self.jid, 0], m.jnt_stiffnesspoly[self.jid, 1]
            t = np.flatnonzero(self._taylor(k1, k2, k3) & (k1 != 0))
            el.append(np.arange(len(t))), q.append(self.jq[t]), v.append(self.jv[t]), w.append(np.ones(len(t)))
            k.append(np.stack([k1[t], k2[t], k3[t]])), x0.append(m.qpos_spring[self.jq[t]])
            ne = len(t)
        if len(self.tid):
            k1, k2, k3 = (m.tendon_stiffness[self.tid], m.tendon_stiffnesspoly[self.tid, 0],
                          m.tendon_stiffnesspoly[self.tid, 1])
            t = self._taylor(k1, k2, k3) & (k1 != 0)
            rows, cq, cv, val = self._wraps
            keep = t[rows]
            new_id = np.cumsum(t) - 1 + ne
            el.append(new_id[rows[keep]]), q.append(cq[keep]), v.append(cv[keep]), w.append(val[keep])
            tt = np.flatnonzero(t)
            k.append(np.stack([k1[tt], k2[tt], k3[tt]])), x0.append(m.tendon_lengthspring[self.tid[tt], 0])
            ne += len(tt)
        if ne:
            cat = np.concatenate
            self._cos = (ne, cat(el).astype(np.intp), cat(q).astype(np.intp), cat(v).astype(np.intp),
                         cat(w).astype(float), np.concatenate(k, axis=1), cat(x0).astype(float))

    # ------------------------------------------------------------------ forces
    @staticmethod
    def _taylor(k1, k2, k3):
        return (k2 == 0) & (np.abs(k3 + k1 / 6.0) <= 1e-9 * np.abs(k1))

    @staticmethod
    def _remainder(x, k1, k2, k3):
        """k₁·sin x − (k₁x + k₂x² + k₃x³) where the polynomial is the Taylor one of the cosine law, else 0."""
        taylor = (k2 == 0) & (np.abs(k3 + k1 / 6.0) <= 1e-9 * np.abs(k1))
        return np.where(taylor, k1 * np.sin(x) - x * (k1 + x * (k2 + x * k3)), 0.0)

    def cosine_force(self, qpos) -> np.ndarray:
        """(nv,) generalized force turning the Taylor springs into the cosine law at ``qpos``, N or N·mm
        (with the coefficients read by :meth:`refresh`)."""
        nv = self.m.nv
        c = self._cos
        if c is None:
            return np.zeros(nv)
        ne, el, q, v, w, (k1, k2, k3), x0 = c
        x = np.bincount(el, weights=w * qpos[q], minlength=ne) - x0
        r = k1 * np.sin(x) - x * (k1 + x * (k2 + x * k3))
        return -np.bincount(v, weights=w * r[el], minlength=nv)

    def cosine_energy(self, qpos) -> dict:
        """Energy the cosine law adds to the Taylor polynomials per channel, N·mm:
        k₁(1 − cos x) − (k₁x²/2 + k₃x⁴/4) on every Taylor-law cosine element."""
        out = {}
        if not self.cosine:
            return out
        for kinds, (x, k1, k2, k3) in self._coords(qpos):
            taylor = (k2 == 0) & (np.abs(k3 + k1 / 6.0) <= 1e-9 * np.abs(k1))
            x2 = x * x
            e = np.where(taylor, k1 * (1 - np.cos(x)) - x2 * (k1 / 2 + x2 * k3 / 4), 0.0)
            for kind in set(kinds):
                out[kind] = out.get(kind, 0.0) + float(np.sum(e[kinds == kind]))
        return out

    def _coords(self, qpos):
        m = self.m
        if len(self.jid):
            yield self.kind_j, (qpos[self.jq] - m.qpos_spring[self.jq], m.jnt_stiffness[self.jid],
                                m.jnt_stiffnesspoly[self.jid, 0], m.jnt_stiffnesspoly[self.jid, 1])
        if len(self.tid):
            yield self.kind_t, (self.Tq @ qpos - m.tendon_lengthspring[self.tid, 0], m.tendon_stiffness[self.tid],
                                m.tendon_stiffnesspoly[self.tid, 0], m.tendon_stiffnesspoly[self.tid, 1])

    def read_forces(self, d) -> None:
        """Remember the connect forces (world frame, N) of the step just taken."""
        if not self.lever:
            return
        n = 3 * len(self.C)
        if (self.all_eq and d.ne == n) or (d.nefc >= n and self._in_order(d, n)):
            self.f = d.efc_force[:n].reshape(-1, 3).copy()      # the usual layout: connect rows first, in order
            return
        rows = np.flatnonzero(d.efc_type[:d.nefc] == _EQ)
        f = np.zeros((len(self.C), 3))
        if len(rows) % 3 == 0 and len(rows):
            ids = d.efc_id[rows[::3]]
            pos = np.searchsorted(self.C, ids)
            ok = (pos < len(self.C)) & (self.C[np.minimum(pos, len(self.C) - 1)] == ids)
            f[pos[ok]] = d.efc_force[rows].reshape(-1, 3)[ok]
        self.f = f

    def _in_order(self, d, n) -> bool:
        return bool(np.all(d.efc_type[:n] == _EQ) and np.array_equal(d.efc_id[:n:3], self.C))

    def lever_force(self, d) -> np.ndarray:
        """(nv,) generalized force removing the moment d × f of the moved anchors, N·mm on hinges."""
        m = self.m
        if not self.lever or self.f is None:
            return np.zeros(m.nv)
        xm = d.xmat[self.b2]
        c, s = xm[:, 0], xm[:, 3]                                 # planar rotation of body 2
        sh = m.eq_data[self.C, 3:5] - self.a0[:, :2]
        dx, dy = c * sh[:, 0] - s * sh[:, 1], s * sh[:, 0] + c * sh[:, 1]
        tz = dx * self.f[:, 1] - dy * self.f[:, 0]
        # MuJoCo applies −Jp2(x + d)ᵀf = −Jp2(x)ᵀf − Jrᵀ(d × f) on body 2: add back Jrᵀ(d × f)
        dof, con, val = self._lev
        return np.bincount(dof, weights=val * tz[con], minlength=m.nv)

    def apply(self, d) -> None:
        """Set ``d.qfrc_applied`` to the corrections at the current state (before a step)."""
        q = self.cosine_force(d.qpos)
        if self.lever and self.f is not None:
            q += self.lever_force(d)
        d.qfrc_applied[:] = q

    @property
    def active(self) -> bool:
        return bool(self.cosine or self.lever)
