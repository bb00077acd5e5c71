"""Write the ``--help`` of every ``panto-mj`` command as a Markdown page (run by conf.py at build time).

The page is generated from the parser itself, so it cannot drift from the code.
"""
from __future__ import annotations

import argparse
import os
from pathlib import Path


def _subparsers(parser: argparse.ArgumentParser):
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            return action
    raise RuntimeError("panto-mj has no subcommands")


def write(path: Path) -> None:
    from panto_mj.cli import build_parser
    old = os.environ.get("COLUMNS")
    os.environ["COLUMNS"] = "100"               # argparse wraps at this width
    try:
        parser = build_parser()
        sub = _subparsers(parser)
        helps = {a.dest: (a.help or "").replace("|", "\\|") for a in sub._choices_actions}
        lines = ["| command | what it does |", "|---|---|"]
        lines += [f"| [`{name}`](#panto-mj-{name}) | {helps.get(name, '')} |" for name in sub.choices]
        for name, p in sub.choices.items():
            lines += ["", f"### panto-mj {name}", "", "```text", p.format_help().rstrip(), "```"]
    finally:
        if old is None:
            os.environ.pop("COLUMNS", None)
        else:
            os.environ["COLUMNS"] = old
    text = "\n".join(lines) + "\n"
    path.parent.mkdir(parents=True, exist_ok=True)
    if not path.exists() or path.read_text() != text:     # unchanged: no rebuild of the page
        path.write_text(text)
