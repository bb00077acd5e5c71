"""Local pool workers die with their parent: no orphan keeps computing after a kill or an interrupt."""
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from panto_mj.parallel.lifetime import parent_death_signal

ROOT = Path(__file__).resolve().parents[1]

SPIN = textwrap.dedent('''
    import sys, time
    from panto_mj.parallel import LocalExecutor

    def spin(i):
        """A task that never ends on its own, at full CPU."""
        x = 0
        while True:
            x += 1

    if __name__ == "__main__":
        LocalExecutor(2).map(spin, range(4))
''')


def _stat(pid):
    """(state, ppid, start time) of a process from /proc, None when it is gone."""
    try:
        text = Path(f"/proc/{pid}/stat").read_text()
    except (FileNotFoundError, ProcessLookupError):
        return None
    f = text[text.rindex(")") + 2:].split()
    return f[0], int(f[1]), int(f[19])


def _children(pid):
    out = {}
    for d in os.listdir("/proc"):
        if d.isdigit():
            st = _stat(int(d))
            if st is not None and st[1] == pid:
                out[int(d)] = st[2]
    return out


def _wait_children(pid, n, timeout_s=60.0):
    t = time.monotonic() + timeout_s
    while time.monotonic() < t:
        kids = _children(pid)
        if len(kids) >= n:
            return kids
        time.sleep(0.1)
    raise AssertionError(f"process {pid} started {len(_children(pid))} workers, expected {n}")


def _survivors(kids, timeout_s=5.0):
    """The processes of ``kids`` (pid → start time) still running (not gone, not zombie) after timeout_s."""
    t = time.monotonic() + timeout_s
    while True:
        alive = [p for p, start in kids.items()
                 if (st := _stat(p)) is not None and st[2] == start and st[0] not in "ZX"]
        if not alive or time.monotonic() > t:
            return alive
        time.sleep(0.1)


def _start(cmd, tmp_path):
    env = dict(os.environ, PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""),
               OMP_NUM_THREADS="1")
    # SIGINT at its default in the child: a shell without job control starts background jobs (a CI
    # script under nohup … &) with SIGINT ignored, and Python then installs no KeyboardInterrupt handler
    return subprocess.Popen(cmd, cwd=tmp_path, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))


def _kill_all(kids):
    for p, start in kids.items():
        st = _stat(p)
        if st is not None and st[2] == start:
            os.kill(p, signal.SIGKILL)


pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")


@pytest.mark.parametrize("sig", [signal.SIGKILL, signal.SIGTERM])
def test_killed_parent_leaves_no_worker(tmp_path, sig):
    (tmp_path / "spin.py").write_text(SPIN)
    proc = _start([sys.executable, "spin.py"], tmp_path)
    kids = _wait_children(proc.pid, 2)
    try:
        time.sleep(0.3)                                  # the workers are in their tasks
        proc.send_signal(sig)
        proc.wait(10)
        assert _survivors(kids) == []
    finally:
        _kill_all(kids)


def test_interrupted_parent_stops_its_workers_and_exits(tmp_path):
    (tmp_path / "spin.py").write_text(SPIN)
    proc = _start([sys.executable, "spin.py"], tmp_path)
    kids = _wait_children(proc.pid, 2)
    try:
        time.sleep(0.3)
        proc.send_signal(signal.SIGINT)                  # KeyboardInterrupt in the parent only
        rc = proc.wait(10)                               # it does not wait for the endless tasks
        assert rc != 0 and b"KeyboardInterrupt" in proc.stderr.read()
        assert _survivors(kids, 2.0) == []
    finally:
        _kill_all(kids)
        if proc.poll() is None:
            proc.kill()


def test_workers_ask_for_a_death_signal_and_ignore_ctrl_c():
    from panto_mj.parallel import LocalExecutor
    got = LocalExecutor(2).map(_probe, [0, 1])
    assert got == [(int(signal.SIGKILL), signal.SIG_IGN)] * 2


def _probe(_):
    return parent_death_signal(), signal.getsignal(signal.SIGINT)


@pytest.mark.slow
def test_killed_diagnose_leaves_no_worker(tmp_path):
    rec = ROOT / "data" / "concealed" / "rec_04.csv"            # a history effect: long candidate fits
    proc = _start([sys.executable, "-m", "panto_mj", "diagnose", str(rec), "--jobs", "2", "--quiet",
                   "--out", str(tmp_path / "r.json")], tmp_path)
    kids = _wait_children(proc.pid, 2, timeout_s=240)
    try:
        time.sleep(1.0)
        proc.kill()
        proc.wait(10)
        assert _survivors(kids) == []
    finally:
        _kill_all(kids)
