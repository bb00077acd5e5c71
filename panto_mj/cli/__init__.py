"""Layer 8, the command line: ``panto-mj COMMAND``, one module per command.

Each command module defines ``NAME``, ``HELP``, ``add_arguments(parser)`` and
``run(args) -> int``; :mod:`.main` collects them.  May import every layer
below (model, solve, io, twin, identify, discover, viz).
"""
from .main import UserError, build_parser, main

__all__ = ["main", "build_parser", "UserError"]
