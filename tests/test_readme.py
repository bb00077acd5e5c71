"""The README's console examples run, exit as shown, and print what it shows."""
import re
import shlex
from pathlib import Path

import pytest

from panto_mj.cli import main

README = Path(__file__).resolve().parents[1] / "README.md"


def _examples():
    text = README.read_text()
    out = []
    for block in re.findall(r"```console\n(.*?)```", text, flags=re.S):
        lines = block.splitlines()
        for i, line in enumerate(lines):
            if line.startswith("$ panto-mj "):
                shown = []
                for nxt in lines[i + 1:]:
                    if nxt.startswith("$ "):
                        break
                    shown.append(nxt)
                out.append((line[2:], shown))
    return out


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    """One folder for all examples, in README order (later ones use earlier ones' files)."""
    d = tmp_path_factory.mktemp("readme")
    (d / "data").symlink_to(README.parent / "data")      # the README runs from the checkout
    return d


@pytest.mark.parametrize("cmd,shown", _examples(), ids=[c for c, _ in _examples()])
def test_readme_example(cmd, shown, workdir, monkeypatch, capsys):
    monkeypatch.chdir(workdir)
    rc = main(shlex.split(cmd)[1:])
    cap = capsys.readouterr()
    printed = (cap.out + cap.err).splitlines()
    is_error = any("error:" in s for s in shown)
    assert (rc != 0) == is_error
    for line in shown:           # every line the README shows is printed (numbers included)
        if "⋯" in line:          # an elided part (a time): the rest of the line must match
            head = line.split("⋯")[0].strip()
            assert any(p.strip().startswith(head) for p in printed), f"README line not printed: {line!r}"
            continue
        assert line.strip() in [p.strip() for p in printed], f"README line not printed: {line!r}"
