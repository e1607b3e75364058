"""Faults survived: a worker killed mid-trial, a full disk, two sweeps on one folder, a
damaged cache."""
import errno
import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from relnet import storage
from relnet.cli.main import main
from relnet.errors import SimulationError, StorageError, UsageError
from relnet.study.sweep import run_trials


def logged(x, log, die_at=None, marker=None, hold_s=0.05):
    """A trial that notes each run in ``log`` and, once, kills its own process."""
    with open(log, "a") as handle:
        handle.write(f"{x}\n")
    if x == die_at and not os.path.exists(marker):
        open(marker, "w").close()
        os.kill(os.getpid(), signal.SIGKILL)
    time.sleep(hold_s)
    return {"x": x}


def _runs(log):
    return sorted(int(line) for line in open(log)) if os.path.exists(log) else []


def test_a_worker_killed_mid_trial_loses_only_its_trials(tmp_path):
    log, marker = tmp_path / "log", tmp_path / "killed"
    trials = [(f"t{x}", logged, {"x": x, "log": str(log), "die_at": 3, "marker": str(marker)})
              for x in range(8)]
    with pytest.raises(SimulationError, match="worker process died"):
        run_trials(trials, tmp_path / "out", workers=2, progress=False)
    kept = sorted((tmp_path / "out").glob("t*.json"))
    assert "t3.json" not in {p.name for p in kept}
    for path in kept:                                       # no torn file
        assert json.loads(path.read_text())["x"] == int(path.stem[1:])
    assert not list((tmp_path / "out").glob(".*tmp*"))
    before = _runs(log)
    results = run_trials(trials, tmp_path / "out", workers=2, progress=False)
    assert sorted(results) == [f"t{x}" for x in range(8)]
    rerun = [x for x in _runs(log)]
    for x in range(8):                                      # finished ones not redone
        finished_first = f"t{x}.json" in {p.name for p in kept}
        assert rerun.count(x) == before.count(x) + (0 if finished_first else 1)


def _full_disk(*args, **kwargs):
    handle = args[1] if len(args) > 1 else None
    if hasattr(handle, "write"):
        handle.write('{"half": ')                          # a partial write first
    raise OSError(errno.ENOSPC, "No space left on device")


def test_a_write_that_runs_out_of_space_leaves_the_old_file_and_nothing_partial(
        tmp_path, monkeypatch):
    path = tmp_path / "r.json"
    storage.write_json_atomic(path, {"old": 1})
    monkeypatch.setattr(storage.json, "dump", _full_disk)
    with pytest.raises(StorageError, match="No space left on device"):
        storage.write_json_atomic(path, {"new": 2})
    assert json.loads(path.read_text()) == {"old": 1}
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.json"]

    def full_npz(file, **arrays):
        open(file, "wb").write(b"PK\x03\x04 torn")
        raise OSError(errno.ENOSPC, "No space left on device")
    monkeypatch.setattr(storage.np, "savez_compressed", full_npz)
    with pytest.raises(StorageError):
        storage.save_npz_atomic(tmp_path / "a.npz", x=np.arange(3))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.json"]


def test_the_cli_says_a_full_disk_in_one_line(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(storage.json, "dump", _full_disk)
    code = main(["run", "openloop", "--profile", "ideal", "--n", "4", "--a", "0.5", "--b",
                 "0.5", "--hold", "0.1", "--quiet", "--save", str(tmp_path / "out")])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 1 and len(err) == 1 and "No space left" in err[0]
    assert not list((tmp_path / "out").glob("*.json"))


def test_a_second_sweep_on_a_busy_folder_is_refused_and_runs_nothing(tmp_path, capsys):
    """Two ``relnet reproduce`` on one results folder: while the first sweeps, the
    second is refused in one line, so no trial runs twice; afterwards it resumes."""
    folder = tmp_path / "results" / "step"
    child = subprocess.Popen([sys.executable, "-c", (
        "import sys, time; sys.path.insert(0, %r)\n"
        "from test_faults import logged\n"
        "from relnet.study.sweep import run_trials\n"
        "run_trials([('slow', logged, {'x': 1, 'log': %r, 'hold_s': 6})], %r, progress=False)\n"
        "time.sleep(0)") % (os.path.dirname(__file__), str(tmp_path / "log"), str(folder))],
        env={**os.environ, "PYTHONPATH": os.path.dirname(__file__)})
    try:
        deadline = time.time() + 60         # until the child holds the lock
        lock = folder / ".sweep.lock"
        while time.time() < deadline and not (
                lock.exists() and lock.read_text().strip() == str(child.pid)):
            time.sleep(0.01)
        code = main(["reproduce", "--quick", "--results", str(tmp_path / "results"),
                     "--profile", "ideal", "--workers", "1"])
        err = capsys.readouterr().err.strip().splitlines()
    finally:
        child.wait(timeout=60)
    assert code == 2 and len(err) == 1 and f"process {child.pid}" in err[0]
    assert _runs(tmp_path / "log") == [1]


def test_the_sweep_lock_refuses_while_held(tmp_path):
    folder = tmp_path / "out"
    folder.mkdir()
    import fcntl
    with open(folder / ".sweep.lock", "a+") as held:
        fcntl.flock(held, fcntl.LOCK_EX | fcntl.LOCK_NB)
        held.write("4242")
        held.flush()
        with pytest.raises(UsageError, match="process 4242"):
            run_trials([("t", logged, {"x": 1, "log": str(tmp_path / "log")})], folder,
                       progress=False)
    got = run_trials([("t", logged, {"x": 1, "log": str(tmp_path / "log")})], folder,
                     progress=False)
    assert got["t"]["x"] == 1


def test_a_damaged_compiled_program_is_dropped_and_said(tmp_path, capsys):
    from relnet.chip import program_build as build
    binary = tmp_path / "main"
    binary.write_bytes(b"\x7fELF a program")
    build.stamp(binary).write_text(build.digest(binary))
    build._drop_if_damaged(binary)
    assert binary.exists() and capsys.readouterr().err == ""
    binary.write_bytes(b"\x7fELF a prog")                   # truncated
    build._drop_if_damaged(binary)
    assert not binary.exists() and "damaged" in capsys.readouterr().err
    binary.write_bytes(b"\x7fELF unstamped")
    build.stamp(binary).unlink()
    build._drop_if_damaged(binary)
    assert not binary.exists()
