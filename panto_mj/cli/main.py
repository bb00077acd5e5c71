"""``panto-mj`` command line: one subcommand per module of :mod:`panto_mj.cli`.

Each command module defines ``NAME``, ``HELP``, ``add_arguments(parser)`` and
``run(args) -> int``.  Errors a user can fix (:class:`UserError` and the
project's ValueError subclasses) are printed as one message and exit 2, never
as a traceback.
"""
from __future__ import annotations

import argparse
import importlib
import pkgutil
import sys

from pathlib import Path

from ..model.lattice import LatticeError
from ._common import UserError

__all__ = ["main", "UserError"]


def _command_modules():
    here = Path(__file__).parent
    mods = [importlib.import_module(f"{__package__}.{m.name}")
            for m in pkgutil.iter_modules([str(here)]) if not m.name.startswith("_") and m.name != "main"]
    return sorted((m for m in mods if hasattr(m, "NAME")), key=lambda m: getattr(m, "ORDER", 50))


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="panto-mj", description=(
        "Pantographic sheets: the enhanced Piola-Hencky model, its MuJoCo twin, "
        "identification and discrepancy discovery."))
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for mod in _command_modules():
        p = sub.add_parser(mod.NAME, help=mod.HELP, description=mod.HELP)
        mod.add_arguments(p)
        p.set_defaults(_run=mod.run)
    return parser


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)

    try:
        return int(args._run(args) or 0)
    except (UserError, LatticeError) as exc:
        print(f"panto-mj {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except Exception as exc:  # project errors carry a fixable message
        if type(exc).__module__.startswith("panto_mj") and isinstance(exc, ValueError):
            print(f"panto-mj {args.command}: error: {exc}", file=sys.stderr)
            return 2
        raise


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
