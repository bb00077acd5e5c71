"""Layer 3, files: the recording format of ``shared/recording-format.md`` (read, write, make) and the
location of the shipped data.  May import :mod:`panto_mj.model` (the lattice) and
:mod:`panto_mj.solve`.
"""
