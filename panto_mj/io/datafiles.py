"""Where the shipped recordings (``data/`` of the checkout) are found."""
from __future__ import annotations

import os
from pathlib import Path

from ..errors import InputError


def data_dir() -> Path:
    """``$PANTO_MJ_DATA``, else ``./data``, else the checkout's ``data/`` beside the package."""
    cands = [os.environ.get("PANTO_MJ_DATA"), Path.cwd() / "data", Path(__file__).resolve().parents[2] / "data"]
    for c in cands:
        if c and (Path(c) / "paper_like.csv").exists():
            return Path(c)
    raise InputError("the shipped recordings (data/paper_like.csv, …) were not found: run from the "
                     "checkout's top folder or set PANTO_MJ_DATA to its data/ folder")
