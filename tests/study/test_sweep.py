"""Interrupting a sweep and rerunning it loses no finished trial and redoes none."""
import json

import pytest
from conftest import optional_package

from relnet.study.sweep import (Executors, prepare_dask_workers, run_trials, shared_pool,
                                spec_digest)

CALLS = []
#: the trial at which square() is interrupted (a Ctrl-C from outside, not an argument)
STOP_AT = [None]


def square(x):
    if x == STOP_AT[0]:
        raise KeyboardInterrupt
    CALLS.append(x)
    return {"x": x, "y": x * x}


def test_interrupted_sweep_resumes_without_redoing(tmp_path):
    CALLS.clear()
    trials = [(f"t{x}", square, {"x": x}) for x in range(4)]
    STOP_AT[0] = 2
    try:
        with pytest.raises(KeyboardInterrupt):
            run_trials(trials, tmp_path, workers=1, progress=False)
    finally:
        STOP_AT[0] = None
    assert CALLS == [0, 1]
    assert sorted(p.name for p in tmp_path.glob("*.json")) == ["t0.json", "t1.json"]
    assert not list(tmp_path.glob(".*tmp"))           # no half-written file
    results = run_trials(trials, tmp_path, workers=1, progress=False)
    assert CALLS == [0, 1, 2, 3]                      # 0 and 1 were not redone
    assert {k: results["t3"][k] for k in ("x", "y")} == {"x": 3, "y": 9}
    stored = json.loads((tmp_path / "t0.json").read_text())
    assert stored == {"x": 0, "y": 0, "spec_digest": spec_digest(square, {"x": 0})}


def cube(x, power=3):
    CALLS.append(x)
    return {"x": x, "y": x ** power}


def test_a_result_made_from_another_spec_is_run_again(tmp_path, monkeypatch):
    """Another argument, or another default of the trial function, is another spec: the
    stored result is not reused (a trial without settings, as the latency study's)."""
    CALLS.clear()
    run_trials([("t", cube, {"x": 2})], tmp_path, progress=False)
    run_trials([("t", cube, {"x": 2})], tmp_path, progress=False)
    assert CALLS == [2]                               # the same spec: reused
    assert run_trials([("t", cube, {"x": 2, "power": 2})], tmp_path,
                      progress=False)["t"]["y"] == 4
    assert CALLS == [2, 2]
    run_trials([("t", cube, {"x": 2})], tmp_path, progress=False)
    assert CALLS == [2, 2, 2]
    monkeypatch.setattr(cube, "__defaults__", (4,))   # the function's default changed
    assert run_trials([("t", cube, {"x": 2})], tmp_path, progress=False)["t"]["y"] == 16
    assert CALLS == [2, 2, 2, 2]


def placed(x, directory=None, key=None):
    return {"x": x}


def test_where_a_trial_writes_is_not_part_of_its_spec():
    assert spec_digest(placed, {"x": 1, "directory": "a", "key": "k"}) == spec_digest(
        placed, {"x": 1, "directory": "b", "key": "j"}) != spec_digest(placed, {"x": 2})


def recorded(settings):
    CALLS.append(settings["kp"])
    return {"settings": {**settings, "duration_s": 41.0}}


def test_a_result_made_with_other_settings_is_run_again(tmp_path):
    CALLS.clear()
    made = [("t", recorded, {"settings": {"kp": 50, "trace_rule": "exponential"}})]
    run_trials(made, tmp_path, progress=False)
    run_trials(made, tmp_path, progress=False)        # the same: resumed, not redone
    assert CALLS == [50]
    changed = [("t", recorded, {"settings": {"kp": 50, "trace_rule": "paper"}})]
    result = run_trials(changed, tmp_path, progress=False)
    assert CALLS == [50, 50]
    assert result["t"]["settings"]["trace_rule"] == "paper"


def made(x, made_with=None):
    CALLS.append(x)
    return {"x": x, "made_with": made_with}


def test_a_result_made_with_something_else_is_run_again(tmp_path):
    CALLS.clear()
    first = [("t", made, {"x": 1, "made_with": {"terms": "aaaa"}})]
    run_trials(first, tmp_path, progress=False)
    run_trials(first, tmp_path, progress=False)       # the same: resumed
    assert CALLS == [1]
    run_trials([("t", made, {"x": 1, "made_with": {"terms": "bbbb"}})], tmp_path,
               progress=False)
    assert CALLS == [1, 1]
    # a trial that names nothing it was made with is another spec: run again
    assert run_trials([("t", made, {"x": 1})], tmp_path, progress=False)["t"][
        "made_with"] is None and CALLS == [1, 1, 1]


def test_parallel_pool_gives_the_same_results(tmp_path):
    trials = [(f"t{x}", square, {"x": x}) for x in range(4)]
    serial = run_trials(trials, tmp_path / "a", workers=1, progress=False)
    parallel = run_trials(trials, tmp_path / "b", workers=2, progress=False)
    assert serial == parallel


def worker_pid(x):
    import os
    return {"x": x, "pid": os.getpid()}


def test_sweeps_on_a_shared_pool_run_in_its_processes_and_warm_it_first(tmp_path):
    warmed = []
    with shared_pool(2) as pool:
        first = run_trials([(f"t{x}", worker_pid, {"x": x}) for x in range(4)], tmp_path / "a",
                           executor=pool, progress=False, before_pool=lambda: warmed.append(1))
        second = run_trials([(f"t{x}", worker_pid, {"x": x}) for x in range(4)],
                            tmp_path / "b", executor=pool, progress=False)
        pids = {r["pid"] for r in first.values()} | {r["pid"] for r in second.values()}
        assert pids <= {p.pid for p in pool._processes.values()} and len(pids) <= 2
    assert warmed == [1]
    assert {r["x"] for r in second.values()} == {0, 1, 2, 3}
    # done already: nothing to warm for
    run_trials([("t0", worker_pid, {"x": 0})], tmp_path / "a", executor=pool, progress=False,
               before_pool=lambda: warmed.append(2))
    assert warmed == [1]


def test_a_run_has_one_local_pool_for_compiled_sweeps_and_none_for_one_worker():
    from contextlib import ExitStack
    with ExitStack() as stack:
        two = Executors(None, 2, stack)
        pool = two.get("standalone")
        assert pool is two.get("standalone") and two.get("runtime") is None
        assert Executors(None, 1, stack).get("standalone") is None
    with pytest.raises(RuntimeError):                  # shut with the run
        pool.submit(print)


def _loop_trial(seed):
    """A real (tiny) closed-loop trial: its measures must not depend on where it runs."""
    from relnet.chip.profiles import load_profile
    from relnet.control.closed_loop import run_closed_loop
    from relnet.control.schedules import Step
    from relnet.control.settings import LoopSettings
    settings = LoopSettings(kp=100, duration_s=0.6, profile="ideal", seed=seed)
    result = run_closed_loop(Step(0.3, 0.85, onset_s=0.1), settings, load_profile("ideal"),
                             progress=False)
    return {k: result.measures[k] for k in ("rmse", "final_position", "decode_rmse")}


@pytest.mark.slow
def test_dask_local_cluster_gives_the_local_results(tmp_path):
    distributed = optional_package("dask.distributed")
    _loop_trial(1)       # compile here once, so the workers find a warm cache
    trials = [(f"t{s}", _loop_trial, {"seed": s}) for s in (1, 2)]
    local = run_trials(trials, tmp_path / "local", workers=1, progress=False)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  host="127.0.0.1", dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            prepare_dask_workers(client)
            remote = run_trials(trials, tmp_path / "dask", progress=False,
                                executor=client.get_executor())
    assert remote == local
    assert local["t1"] != local["t2"]          # different seeds, different trials


def test_a_trial_at_another_dt_runs_at_it(tmp_path):
    """dt_convergence's trials: the protocol records the dt, the trial runs at it, and the
    open-loop trial holds every grid point."""
    from brian2 import ms

    from relnet.chip.profiles import load_profile
    from relnet.control.closed_loop import run_closed_loop
    from relnet.control.schedules import make_schedule
    from relnet.control.settings import LoopSettings
    from relnet.study.experiments import protocol
    from relnet.study.specs import Protocol
    from relnet.study.openloop_studies import ablation_trial
    from relnet.study.specs import AblationTrial
    spec = protocol(Protocol("step", trials=1, profile="ideal", kp_values=(100.0,),
                             tau_values=(), duration_s=0.3, dt_ms=0.2))[0]
    settings, schedule = spec.settings, spec.schedule
    assert settings["dt_ms"] == 0.2
    # as experiments.trial runs it; the network's own clock says the step it ran at
    result = run_closed_loop(make_schedule("step", **schedule), LoopSettings.from_json(settings),
                             load_profile("ideal"), progress=False)
    assert result.series["built"].neurons.clock.dt == 0.2 * ms
    assert float(result.series["built"].network.t / ms) == pytest.approx(300.0)
    assert "dt_ms" not in protocol(Protocol("step", trials=1, profile="ideal"))[0].settings
    grid = ablation_trial(AblationTrial("ideal", seed=1, points=0, hold_s=0.2, grid=2,
                                        dt_ms=0.2))
    assert [p[:2] for p in grid["points"]] == [[0.0, 0.0], [0.0, 1.0], [1.0, 0.0], [1.0, 1.0]]
    assert grid["settings"]["dt_ms"] == 0.2
