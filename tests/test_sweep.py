"""Interrupting a sweep and rerunning it loses no finished trial and redoes none."""
import json

import pytest

from relnet.sweep import run_trials

CALLS = []


def square(x, stop_at=None):
    if x == stop_at:
        raise KeyboardInterrupt
    CALLS.append(x)
    return {"x": x, "y": x * x}


def test_interrupted_sweep_resumes_without_redoing(tmp_path):
    CALLS.clear()
    trials = [(f"t{x}", square, {"x": x, "stop_at": 2}) for x in range(4)]
    with pytest.raises(KeyboardInterrupt):
        run_trials(trials, tmp_path, workers=1, progress=False)
    assert CALLS == [0, 1]
    assert sorted(p.name for p in tmp_path.glob("*.json")) == ["t0.json", "t1.json"]
    assert not list(tmp_path.glob(".*tmp"))           # no half-written file
    trials = [(f"t{x}", square, {"x": x}) for x in range(4)]
    results = run_trials(trials, tmp_path, workers=1, progress=False)
    assert CALLS == [0, 1, 2, 3]                      # 0 and 1 were not redone
    assert results["t3"] == {"x": 3, "y": 9}
    assert json.loads((tmp_path / "t0.json").read_text()) == {"x": 0, "y": 0}


def test_parallel_pool_gives_the_same_results(tmp_path):
    trials = [(f"t{x}", square, {"x": x}) for x in range(4)]
    serial = run_trials(trials, tmp_path / "a", workers=1, progress=False)
    parallel = run_trials(trials, tmp_path / "b", workers=2, progress=False)
    assert serial == parallel
