"""Layer 5, identification: forward models of a recording (reference and MuJoCo), fits of a, b, s and
effect parameters, multi-start search, the abacus sweep and synthetic recordings.  May import
model, solve, io and twin.
"""
