"""Layer 7, pictures: matplotlib figures (R–λ, energy split, fits, residual maps, the abacus) and
offscreen MuJoCo rendering of deformation histories.  May import every layer below it
(model, solve, io, twin, identify, discover).
"""
