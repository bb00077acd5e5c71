"""Layer 6, discrepancy discovery: locate a misfit, fit candidate effects, select, refit.
May import model, solve, io, twin and identify.
"""
