"""Subcommands of ``panto-mj``; see :mod:`panto_mj.cli`."""
