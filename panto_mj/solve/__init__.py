"""Layer 2, the solvers: Newton and Riks arc-length (seed paper Eqs. 4–15), the reference path,
history stepping of dissipative models, parameter sensitivities, and the prediction type of a
forward model.  May import :mod:`panto_mj.model`.
"""
