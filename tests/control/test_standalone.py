"""The compiled closed loop (cpp_standalone) against the runtime reference."""
import fcntl
import json
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from relnet.chip.profiles import load_profile
from relnet.control.closed_loop import run_closed_loop
from relnet.control.schedules import Step
from relnet.control.settings import LoopSettings
from relnet.study.specs import Protocol
from relnet.study.trials import Selection
from relnet.network.calibration_record import CALIBRATION_ENV

#: every test here simulates for seconds or compiles
pytestmark = [pytest.mark.slow, pytest.mark.standalone]

JOB = Path(__file__).with_name("standalone_job.py")
BASE = {"kp": 100.0, "tau_s": 0.75, "duration_s": 2.0, "profile": "dynapse1_mm10",
        "seed": 3, "chip_seed": 2, "calibration": "raw"}


def _standalone(runs, cache, **env):
    env = {**os.environ, "RELNET_STANDALONE_DIR": str(cache), **env}
    out = subprocess.run([sys.executable, str(JOB), json.dumps({"runs": runs})], env=env,
                         capture_output=True, text=True, timeout=900)
    assert out.returncode == 0, out.stderr[-3000:]
    return json.loads(out.stdout.strip().splitlines()[-1])


def _programs(cache):
    """The loop programs in ``cache`` (not the calibration's bench, kept beside them)."""
    return sorted(p for p in Path(cache).glob("*/slot*/main")
                  if json.loads((p.parent.parent / "structure.json").read_text())
                  .get("program") != "calibration")


def _structures(cache):
    return {program.parent.parent for program in _programs(cache)}


@pytest.fixture(scope="module")
def compiled(tmp_path_factory):
    """One process: a trial, the same trial again, one with other Kp, tau and seeds,
    and the first one shorter (none of the last three may recompile)."""
    cache = tmp_path_factory.mktemp("standalone")
    other = {**BASE, "kp": 150.0, "tau_s": 0.3, "seed": 4, "chip_seed": 5}
    shorter = {**BASE, "duration_s": 1.25}
    return cache, _standalone([dict(BASE), dict(BASE), other, shorter], cache)


def test_standalone_loop_follows_the_runtime_reference(compiled):
    """Same settings and seeds: the compiled plant, encoder and decoder give the runtime
    loop's trajectory and decoded error (the Poisson streams coincide; the compiled
    decoder sees a step's own C spikes one read later), at every control step."""
    _, runs = compiled
    settings = LoopSettings.from_json(BASE)
    ref = run_closed_loop(Step(0.3, 0.85, onset_s=0.5), settings,
                          load_profile(settings.profile), progress=False)
    got = np.asarray(runs[0]["position"])
    want = ref.series["position"]
    assert got.shape == want.shape
    assert np.max(np.abs(got - want)) <= 0.02
    assert want[-1] - want[0] > 0.3          # the head did move: not a trivial match
    c_got = np.array([np.nan if x is None else x for x in runs[0]["c"]])
    ok = np.isfinite(c_got) & np.isfinite(ref.series["c"])
    assert ok.sum() > 20
    assert np.max(np.abs(c_got[ok] - ref.series["c"][ok])) <= 0.05
    assert abs(runs[0]["measures"]["rise_time_s"] - ref.measures["rise_time_s"]) <= 0.1


def test_the_exponential_trace_rule_compiles_and_follows_its_runtime_reference(
        compiled, tmp_path):
    """--trace-rule exponential in the compiled loop: the runtime loop's exponential
    trace, not the literal Eq. 2 the compiled loop uses by default."""
    other = {**BASE, "trace_rule": "exponential"}
    run = _standalone([dict(other)], tmp_path)[0]
    ref = run_closed_loop(Step(0.3, 0.85, onset_s=0.5), LoopSettings.from_json(other),
                          load_profile(BASE["profile"]), progress=False)
    got = np.asarray(run["position"])
    assert np.max(np.abs(got - ref.series["position"])) <= 0.02
    literal = np.asarray(compiled[1][0]["position"])
    assert np.max(np.abs(got - literal)) > 0.02              # the rule made a difference
    assert abs(run["measures"]["rise_time_s"] - ref.measures["rise_time_s"]) <= 0.1


def test_a_chip_is_calibrated_on_first_use_before_a_compiled_run(compiled, tmp_path,
                                                                 monkeypatch):
    """With no calibration option the compiled run measures the chip's calibration
    first (in a fresh process: the compiling one must not have run the runtime device),
    keeps it, and follows the runtime loop that reads it back."""
    from relnet.network import calibration, kept_calibration
    kept = tmp_path / "kept"
    settings = {**BASE, "calibration": "auto"}
    cache, (nominal, *_) = compiled
    (run,) = _standalone([dict(settings)], cache, RELNET_CALIBRATION_DIR=str(kept))
    assert len(list(kept.glob("*.npz"))) == 1
    monkeypatch.setenv(CALIBRATION_ENV, str(kept))

    def no_measuring(*args, **kwargs):
        raise AssertionError("the kept calibration was measured again")
    monkeypatch.setattr(calibration, "calibrate", no_measuring)
    monkeypatch.setattr(calibration, "_DONE", {})
    ref = run_closed_loop(Step(0.3, 0.85, onset_s=0.5), LoopSettings.from_json(settings),
                          load_profile(BASE["profile"]), progress=False)
    got = np.asarray(run["position"])
    assert np.max(np.abs(got - ref.series["position"])) <= 0.02
    assert np.max(np.abs(got - np.asarray(nominal["position"]))) > 0.03   # calibrated


def test_same_seed_same_result_and_new_parameters_without_recompiling(compiled):
    cache, (first, again, other, _) = compiled
    assert first["measures"]["build_s"] > 0
    assert again["measures"]["build_s"] == 0 and other["measures"]["build_s"] == 0
    assert again["position"] == first["position"]
    # other Kp, tau and seeds reach the program: the trial differs
    assert np.max(np.abs(np.subtract(other["position"], first["position"]))) > 0.01
    assert len(_structures(cache)) == 1


def test_a_shorter_trial_runs_on_the_same_program_and_stops_at_its_duration(compiled):
    """The duration is a run argument: the shorter trial is not recompiled, ends at its
    own length, and is the longer one's beginning (same seeds, same chip)."""
    cache, (first, *_, shorter) = compiled
    assert shorter["measures"]["build_s"] == 0 and len(_structures(cache)) == 1
    steps = len(shorter["position"])
    assert steps == math.ceil(1.25 / 0.02)             # a sample each encoder period
    assert shorter["position"] == first["position"][:steps]
    assert len(first["position"]) == math.ceil(2.0 / 0.02)


def test_a_second_slot_is_filled_by_copying_the_built_program(compiled):
    """While another process holds the built slot, a new one copies that program into
    its own slot rather than compiling it again: the program keeps its bytes and time
    stamp, and the trial is the same."""
    cache, (first, *_) = compiled
    program = _programs(cache)[0]
    with open(program.parent.with_suffix(".lock"), "w") as held:
        fcntl.flock(held, fcntl.LOCK_EX | fcntl.LOCK_NB)
        (later,) = _standalone([dict(BASE)], cache)
    copies = [p for p in _programs(cache) if p != program]
    assert copies and all(p.parent.parent == program.parent.parent for p in copies)
    assert copies[0].read_bytes() == program.read_bytes()
    assert copies[0].stat().st_mtime_ns == program.stat().st_mtime_ns   # not relinked
    assert later["position"] == first["position"]


def test_a_new_process_reuses_the_compiled_program(compiled):
    """A later process regenerates the code but compiles nothing: the program is not
    rewritten, and the trial is the same."""
    cache, (first, *_) = compiled
    program = _programs(cache)[0]
    before = program.stat().st_mtime_ns
    (later,) = _standalone([dict(BASE)], cache)
    assert program.stat().st_mtime_ns == before
    assert later["position"] == first["position"]


def test_a_process_that_built_another_program_returns_to_this_one_compiling_nothing(
        compiled, tmp_path):
    """A worker that ran another structure (here the exponential trace) and comes back:
    the objects it builds get the names they had, so the sources are the same and no
    object is compiled again (Brian2 names an object after the living ones: with the
    other program's objects alive every source was renamed and recompiled, 17 s)."""
    shared, (first, *_) = compiled
    cache = tmp_path / "programs"                 # the module's cache keeps one structure
    shutil.copytree(shared, cache, ignore=shutil.ignore_patterns("*.lock"))
    program = _programs(cache)[0]
    built = [program, *program.parent.rglob("*.o")]
    before = {p: p.stat().st_mtime_ns for p in built}
    sources = sorted(p.name for p in program.parent.glob("code_objects/*.cpp"))
    other, back = _standalone([{**BASE, "trace_rule": "exponential"}, dict(BASE)], cache)
    assert other["measures"]["build_s"] > 0 and len(_structures(cache)) == 2
    assert sorted(p.name for p in program.parent.glob("code_objects/*.cpp")) == sources
    assert {p: p.stat().st_mtime_ns for p in built} == before
    assert back["position"] == first["position"]


def test_a_calibrated_chip_runs_compiled_as_on_the_runtime_engine(compiled, tmp_path):
    """A calibration changes weights only: the compiled program of the nominal network
    takes them as run arguments, and follows the runtime loop on the calibrated chip,
    whose rest trim (the target's encoding, the command's gain) both engines apply."""
    from relnet.netlist.placement import place
    from relnet.network import calibration
    from relnet.network.relational import RelationalConfig, relational_netlist
    profile = load_profile(BASE["profile"])
    net = relational_netlist(RelationalConfig())
    net.placement = place(net, profile)
    calibration.calibrate(net, profile, BASE["chip_seed"],
                          calibration.CalibrationSettings(duration_s=0.5, rest_points=5,
                                                          rest_settle_s=0.3, rest_s=0.5),
                          progress=False).save(tmp_path / "chip")
    trim = calibration.Calibration.load(tmp_path / "chip").rest_trim()
    assert not trim.is_identity
    settings = {**BASE, "calibration": str(tmp_path / "chip")}
    cache, (nominal, *_) = compiled
    program = _programs(cache)[0]
    before = program.stat().st_mtime_ns
    (run,) = _standalone([dict(settings)], cache)
    assert program.stat().st_mtime_ns == before          # not recompiled
    ref = run_closed_loop(Step(0.3, 0.85, onset_s=0.5), LoopSettings.from_json(settings), profile,
                          progress=False)
    got = np.asarray(run["position"])
    assert np.max(np.abs(got - ref.series["position"])) <= 0.02
    # the weights reached the program: the nominal chip's trial differs (by 0.09)
    assert np.max(np.abs(got - np.asarray(nominal["position"]))) > 0.03


def test_standalone_refuses_a_python_plant():
    from relnet.control.rotor import PymunkYaw
    from relnet.errors import UsageError
    settings = LoopSettings.from_json({**BASE, "engine": "standalone"})
    with pytest.raises(UsageError, match="standalone engine"):
        run_closed_loop(Step(), settings, load_profile("ideal"), plant=PymunkYaw())


@pytest.mark.parametrize("engine", ["runtime", "standalone"])
def test_a_calibration_file_that_cannot_serve_the_chip_is_refused_before_any_build(
        engine, tmp_path, monkeypatch):
    from relnet.control import runtime_loop
    from relnet.control.compiled import runner
    from relnet.errors import UsageError

    def never(*args, **kwargs):
        raise AssertionError("built a network for a calibration it cannot use")
    monkeypatch.setattr(runner, "compiled_loop", never)
    monkeypatch.setattr(runtime_loop, "build_chip", never)
    damaged = tmp_path / "chip1.npz"
    damaged.write_bytes(b"not numpy")
    for path, why in ((tmp_path / "none.npz", "no such calibration"),
                      (damaged, "not a calibration file")):
        settings = LoopSettings.from_json({**BASE, "engine": engine, "calibration": str(path)})
        with pytest.raises(UsageError, match=why):
            run_closed_loop(Step(), settings, load_profile("dynapse1_mm10"), progress=False)


def test_unknown_engine_is_a_usage_error():
    from relnet.errors import UsageError
    with pytest.raises(UsageError, match="--engine 'gpu'"):
        LoopSettings(engine="gpu")


def test_compare_engines_flags_means_apart_by_more_than_the_spread():
    from relnet.study.compare import compare_engines
    def trials(values):
        return {f"k{s}": {"settings": {"seed": s, "chip_seed": 1}, "rise_time_s": v,
                          "rmse": 0.1, "overshoot": 0.0, "steady_state_error": 0.0,
                          "decode_rmse": 0.1}
                for s, v in enumerate(values)}

    same = compare_engines(trials([1.0, 1.1, 0.9]), trials([1.05, 0.95, 1.0]))
    rise = {r["measure"]: r for r in same}["rise_time_s"]
    assert rise["agree"] and rise["paired_max_abs_diff"] == pytest.approx(0.15)
    assert {r["measure"]: r for r in same}["rmse"]["welch_p"] == 1.0
    apart = compare_engines(trials([1.0, 1.1, 0.9]), trials([1.5, 1.6, 1.4]))
    assert not {r["measure"]: r for r in apart}["rise_time_s"]["agree"]


def test_a_standalone_sweep_stores_its_trials_beside_the_runtime_ones(tmp_path, monkeypatch,
                                                                     capsys, quick_calibration):
    """run_experiment on the standalone engine: a fresh worker process compiles the loop,
    the trial is stored under its own key with its engine, spikes and trajectories."""
    from relnet.study import experiments, figures
    results = experiments.run_experiment(
        Protocol("step", trials=1, profile="ideal", duration_s=1.0, kp_values=(100.0,),
                 tau_values=(), engine="standalone"), tmp_path, progress=False)
    (key, summary), = results.items()
    assert key.endswith("_standalone") and summary["settings"]["engine"] == "standalone"
    arrays = np.load(tmp_path / "step" / f"{key}.npz")
    assert len(arrays["position"]) == 50 and len(arrays["spikes_C_t"]) > 0
    assert list(figures.load_trials(tmp_path, "step", Selection("ideal", "standalone"))) == [key]
    assert figures.load_trials(tmp_path, "step", Selection("ideal")) == {}
    # a mismatched chip is calibrated (the default): measured once in this (runtime)
    # process, before the compiled trial, which reads it from the file its settings name
    calibrated = experiments.run_experiment(
        Protocol("step", trials=1, profile="dynapse1_mm10", duration_s=1.0,
                 kp_values=(100.0,), tau_values=(), engine="standalone"), tmp_path,
        progress=False)
    (key, summary), = calibrated.items()
    assert key.endswith("_standalone_calibrated")
    assert "chip 1 of dynapse1_mm10: calibrated on first use" in capsys.readouterr().err
    kept = experiments.calibration_file(tmp_path, "dynapse1_mm10", 1)
    assert kept.parent == tmp_path / "calibrations"
    assert summary["settings"]["calibration"] == str(kept)
    assert kept.with_suffix(".npz").exists()


def test_a_velocity_offset_runs_compiled_as_on_the_runtime_engine(compiled):
    """The disturbance is a run argument: no recompile, and the compiled plant moves as
    the pymunk one under the same offset."""
    cache, (nominal, *_) = compiled
    program = _programs(cache)[0]
    before = program.stat().st_mtime_ns
    pushed = {**BASE, "disturbance_deg_s": 30.0, "disturbance_from_s": 1.0}
    (run,) = _standalone([dict(pushed)], cache)
    assert program.stat().st_mtime_ns == before
    ref = run_closed_loop(Step(0.3, 0.85, onset_s=0.5), LoopSettings.from_json(pushed),
                          load_profile(BASE["profile"]), progress=False)
    got = np.asarray(run["position"])
    assert np.max(np.abs(got - ref.series["position"])) <= 0.02
    assert np.max(np.abs(got - np.asarray(nominal["position"]))) > 0.03


def test_a_damaged_compiled_program_is_rebuilt_and_runs_the_same(compiled):
    """(Last in this file: it rewrites the program the tests above reuse.)"""
    cache, (first, *_) = compiled
    program = _programs(cache)[0]
    program.write_bytes(program.read_bytes()[:4096])         # a torn copy
    (later,) = _standalone([dict(BASE)], cache)
    assert later["position"] == first["position"]
    assert program.stat().st_size > 4096

