"""The shipped models: load, step without MuJoCo warnings, carry their generator command, regenerate."""
import functools
import shlex
from pathlib import Path

import mujoco
import numpy as np
import pytest

from panto_mj.twin.calibrate import read_stiffness
from panto_mj.cli import main

ROOT = Path(__file__).resolve().parents[1] / "models"
MODELS = sorted(p.name for p in ROOT.iterdir() if p.is_dir())
FILES = sorted(str(p.relative_to(ROOT)) for p in ROOT.glob("*/*.xml"))


def test_the_three_models_are_shipped():
    assert {"paper_specimen", "lattice_20x3", "lattice_60x10"} <= set(MODELS)
    for name in MODELS:
        for f in ("model.xml", "scene.xml", "README.md"):
            assert (ROOT / name / f).is_file(), f"models/{name}/{f} missing"


@pytest.mark.parametrize("rel", FILES)
def test_every_file_loads_and_steps_without_warning(rel):
    m = mujoco.MjModel.from_xml_path(str(ROOT / rel))
    d = mujoco.MjData(m)
    for i in range(3):
        d.ctrl[m.actuator("grip_drive").id] = 0.2 * (i + 1)     # mm
        mujoco.mj_step(m, d)
    assert sum(w.number for w in d.warning) == 0, [(i, w.number) for i, w in enumerate(d.warning) if w.number]
    assert np.isfinite(d.qpos).all()
    if rel.endswith("scene.xml"):
        assert m.nlight >= 1 and m.ncam >= 1


@functools.lru_cache(maxsize=None)
def stiffness_of(name):
    return read_stiffness(ROOT / name / "model.xml")


def readme_command(name):
    text = (ROOT / name / "README.md").read_text()
    cmds = [ln.strip() for ln in text.splitlines() if ln.strip().startswith("panto-mj generate")]
    assert len(cmds) == 1, f"models/{name}/README.md must give exactly one `panto-mj generate` line"
    return shlex.split(cmds[0])[1:]


@pytest.mark.parametrize("name", MODELS)
def test_readme_command_names_the_file_and_the_best_fit_set(name):
    argv = readme_command(name)
    assert argv[argv.index("-o") + 1] == f"models/{name}/model.xml"
    st = stiffness_of(name)
    assert st.uniform and st.as_tuple() == (6.5, 2.0, 2.2)
    tw = st.twin
    nx = int(argv[argv.index("--nx") + 1]) if "--nx" in argv else 6
    ny = int(argv[argv.index("--ny") + 1]) if "--ny" in argv else 1
    assert (tw.lattice.nx, tw.lattice.ny) == (nx, ny)


def _regenerates(name, tmp_path):
    argv = readme_command(name)
    i = argv.index("-o")
    argv[i + 1] = str(tmp_path / "model.xml")
    assert main(argv) == 0
    assert (tmp_path / "model.xml").read_text() == (ROOT / name / "model.xml").read_text()
    assert (tmp_path / "scene.xml").read_text() == (ROOT / name / "scene.xml").read_text()


@pytest.mark.parametrize("name", ["paper_specimen", "lattice_20x3"])
def test_readme_command_reproduces_the_file(name, tmp_path):
    _regenerates(name, tmp_path)


@pytest.mark.slow
def test_readme_command_reproduces_the_60x10_file(tmp_path):
    _regenerates("lattice_60x10", tmp_path)
