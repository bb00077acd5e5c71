"""The dynamics commands (issue 20): panto-mj modes, panto-mj reference --dynamic, fit on a dynamic recording."""
import csv
import json

import numpy as np
import pytest

from panto_mj.cli.main import main
from panto_mj.model.assembly import build_model
from panto_mj.model.dynamic import with_dynamics
from panto_mj.model.inertia import SPECIMEN_INERTIA, Damping
from panto_mj.model.lattice import Lattice
from panto_mj.model.motion import Motion, ramp_and_hold
from panto_mj.solve.dynamics import solve_dynamic
from panto_mj.solve.modes import modes

SMALL = ["--nx", "4", "--ny", "1", "--pitch", "10", "--subdivisions", "2"]
MASS = ["--line-density", "0.00101", "--pivot-mass", "0.00128"]


def test_modes_command_writes_ascending_frequencies(tmp_path, capsys):
    out = tmp_path / "modes.json"
    assert main(["modes", *SMALL, *MASS, "--count", "5", "--at-u", "1.0", "--out", str(out),
                 "--path-plot", str(tmp_path / "path.png"), "--path-u", "2", "--path-points", "3"]) == 0
    d = json.loads(out.read_text())
    f = np.array(d["frequencies_Hz"])
    assert len(f) == 5 and np.all(np.diff(f) > 0)
    m = with_dynamics(build_model(Lattice(4, 1, 10.0, 2), u_max=1.0), SPECIMEN_INERTIA)
    assert np.allclose(f, modes(m, 5, 1.0).frequencies_Hz, rtol=1e-9)
    assert len(d["shapes_main_nodes"]["values"]) == 5 and len(d["shapes_dofs"][0]) == m.n
    assert (tmp_path / "path.png").stat().st_size > 1000
    assert "Hz" in capsys.readouterr().out


def test_modes_montage_renders(tmp_path):
    pytest.importorskip("mujoco")
    png = tmp_path / "m.png"
    rc = main(["modes", *SMALL, *MASS, "--count", "3", "--out", str(tmp_path / "m.json"), "--montage", str(png),
               "--montage-count", "2"])
    assert rc == 0
    from PIL import Image
    img = np.asarray(Image.open(png))
    assert img.shape[1] == 1280 and img.std() > 5          # two panels, not a blank image


def test_reference_dynamic_csv(tmp_path, capsys):
    mo = ramp_and_hold(1.0, 0.004, 0.002, 2e-4)
    mo.write_csv(tmp_path / "motion.csv")
    out = tmp_path / "run.csv"
    rc = main(["reference", *SMALL, "--dynamic", "--motion", str(tmp_path / "motion.csv"), *MASS,
               "--alpha", "20", "--beta", "1e-5", "--substeps", "2", "--out", str(out)])
    assert rc == 0
    rows = list(csv.reader(out.open()))
    assert rows[0][:3] == ["t_s", "u_mm", "R_N"]
    assert {"W_grip_Nmm", "T_kinetic_Nmm", "V_stored_Nmm", "D_damping_Nmm", "balance_Nmm"} <= set(rows[0])
    data = np.array(rows[1:], float)
    assert np.allclose(data[:, 0], mo.t_s) and np.allclose(data[:, 1], mo.u_mm)
    m = with_dynamics(build_model(Lattice(4, 1, 10.0, 2), u_max=12.0), SPECIMEN_INERTIA, Damping(20.0, 1e-5))
    ref = solve_dynamic(m, Motion(mo.t_s, mo.u_mm), substeps=2)
    assert np.allclose(data[:, 2], ref.R_N, rtol=1e-8, atol=1e-12)


def test_reference_dynamic_protocols(tmp_path):
    for proto in (["--protocol", "harmonic", "--amplitude", "0.05", "--frequency", "300", "--duration", "0.004"],
                  ["--protocol", "sweep", "--amplitude", "0.05", "--f0", "100", "--f1", "800", "--duration", "0.004"]):
        out = tmp_path / "p.csv"
        assert main(["reference", *SMALL, "--dynamic", *proto, "--rows-dt", "2e-4", *MASS, "--out", str(out)]) == 0
        assert out.read_text().startswith("t_s,u_mm,R_N")


@pytest.mark.parametrize("args,msg", [
    (["--motion", "MOTION"], "line density"),
    (["--motion", "MOTION", "--line-density", "-1"], "line density"),
    (["--motion", "MOTION", *MASS, "--pivot-mass", "-0.1"], "pivot mass"),
    (["--motion", "BAD", *MASS], "not increasing in time"),
    ([*MASS], "give the grip motion"),
    (["--motion", "NOCOL", *MASS], "no column 't_s'"),
])
def test_reference_dynamic_bad_input(tmp_path, capsys, args, msg):
    ramp_and_hold(1.0, 0.004, 0.0, 1e-3).write_csv(tmp_path / "motion.csv")
    (tmp_path / "bad.csv").write_text("t_s,u_mm\n0,0\n0.002,0.1\n0.001,0.2\n")
    (tmp_path / "nocol.csv").write_text("time,u_mm\n0,0\n0.002,0.1\n")
    sub = {"MOTION": str(tmp_path / "motion.csv"), "BAD": str(tmp_path / "bad.csv"), "NOCOL": str(tmp_path / "nocol.csv")}
    args = [sub.get(a, a) for a in args]
    rc = main(["reference", *SMALL, "--dynamic", *args, "--out", str(tmp_path / "x.csv")])
    assert rc == 2
    assert msg in capsys.readouterr().err


@pytest.mark.slow
def test_fit_command_on_a_dynamic_recording(tmp_path):
    from test_dynamics_identify import dynamic_recording
    from panto_mj.io.recording import write_recording
    write_recording(dynamic_recording(), tmp_path / "dyn")
    out = tmp_path / "fit.json"
    assert main(["fit", str(tmp_path / "dyn"), "--channels", "force", "--out", str(out), "--quiet"]) == 0
    d = json.loads(out.read_text())
    assert {"alpha", "beta"} <= set(d["params"]) and d["units"]["alpha"] == "1/s" and d["units"]["beta"] == "s"
    assert {"alpha", "beta"} <= set(d["stderr"])
    assert d["note"].startswith("dynamic model")
