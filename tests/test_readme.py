"""The README's console examples run, exit as shown, and print what it shows; its commands are CI's.

The guide's examples are the gallery scripts in docs/examples/, run by the documentation build.
"""
import re
import shlex
from pathlib import Path

import pytest

from panto_mj.cli import main

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"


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


def _sh_lines():
    """Every line of the README's ```sh blocks."""
    return [ln.strip() for block in re.findall(r"```sh\n(.*?)```", README.read_text(), flags=re.S)
            for ln in block.splitlines() if ln.strip()]


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    """One folder for all examples, in README order (later ones use earlier ones' files)."""
    d = tmp_path_factory.mktemp("readme")
    (d / "data").symlink_to(README.parent / "data")      # the README runs from the checkout
    return d


def test_the_readme_has_console_examples():
    assert len(_examples()) >= 5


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


def test_ci_runs_the_readmes_install_test_and_docs_commands():
    ci = [ln.strip().replace(" --quiet", "") for ln in (ROOT / ".ci" / "run").read_text().splitlines()]
    sh = _sh_lines()
    install = next(ln for ln in sh if ln.startswith("python -m pip install \".[test"))
    assert install.split(" && ")[0] in ci
    assert "python -m pytest -q" in sh and "python -m pytest -q" in ci
    docs = next(ln for ln in sh if "python -m sphinx" in ln)
    build = docs.split(" && ")[-1]
    assert build.startswith("python -m sphinx -W ") and build in ci      # warnings are errors in CI
    assert ci.index("python -m pytest -q") < ci.index(build)             # the docs build after the tests
    extra = docs.split(" && ")[0]
    assert extra == 'python -m pip install ".[docs]"' and extra in ci


def test_readme_links_and_images_exist():
    text = README.read_text()
    targets = re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", text)
    local = [t for t in targets if not re.match(r"[a-z]+://", t)]
    assert local, "the README links into the guide"
    missing = [t for t in local if not (ROOT / t).exists()]
    assert not missing, f"README links to files that do not exist: {missing}"
