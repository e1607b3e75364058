"""``relnet bench``: how fast the simulation runs, measured, not asserted.

RTF (real-time factor) is wall seconds per simulated second: below 1 the simulation is
faster than the chip, which runs in real time. Measured after the code is compiled
(the cold start is measured separately, in a scratch Cython cache).
"""

from __future__ import annotations

import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from brian2 import second

from relnet.chip.equations import DEFAULT_DT_MS
from relnet.chip.profiles import DEFAULT_PROFILE, load_profile
from relnet.control.closed_loop import run_closed_loop
from relnet.control.compiled.cache import CACHE_ENV
from relnet.control.schedules import Step
from relnet.control.settings import LoopSettings
from relnet.network.calibration_record import CALIBRATION_ENV
from relnet.network.prepare import prepare
from relnet.network.encoding import gaussian_rates
from relnet.study.sweep import run_trials

if TYPE_CHECKING:  # the names of annotations only
    from relnet.network.builder import Built

#: The chip measured: the default one. The bare network carries the chip, its
#: generators at fixed rates, and the one SpikeMonitor the decoder and the figures read.
BENCH_PROFILE = DEFAULT_PROFILE


def cpu_name() -> str:
    """The processor's model name (Linux), or what platform knows."""
    try:
        with open("/proc/cpuinfo") as handle:
            for line in handle:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip() + f" ({os.cpu_count()} cores)"
    except OSError:
        pass
    return platform.processor() or platform.machine()


def _bare_network(profile_name: str = BENCH_PROFILE, dt_ms: float = DEFAULT_DT_MS) -> Built:
    # the bench times the chip as it comes: a calibration changes weights, not the cost
    settings = LoopSettings(profile=profile_name, dt_ms=dt_ms, calibration="raw")
    built = prepare(settings, load_profile(profile_name))
    rates = np.zeros(len(built.inputs))
    rates[built.input_slices["A_in"]] = gaussian_rates(0.6, 16)
    rates[built.input_slices["B_in"]] = gaussian_rates(0.4, 16)
    built.inputs.rates_ = rates
    return built


def rtf_bare(duration_s: float, profile_name: str = BENCH_PROFILE, dt_ms: float = DEFAULT_DT_MS,
             repeats: int = 1) -> tuple[float, int, list[float]]:
    """RTF of the network alone (Cython runtime), after a warm-up run that compiles:
    the median of ``repeats`` runs, and each run's."""
    built = _bare_network(profile_name, dt_ms)
    built.network.run(0.05 * second)
    runs = []
    for _ in range(repeats):
        tick = time.perf_counter()
        built.network.run(duration_s * second)
        runs.append((time.perf_counter() - tick) / duration_s)
    return float(np.median(runs)), built.brian_objects(), runs


def rtf_closed_loop(duration_s: float, profile_name: str = BENCH_PROFILE,
                    dt_ms: float = DEFAULT_DT_MS,
                    repeats: int = 1) -> tuple[float, int, list[float]]:
    """RTF of the whole loop with the pymunk plant (runtime, network_operations): the
    median of ``repeats`` trials (each with its own seed), and each trial's."""
    profile = load_profile(profile_name)
    # a first short loop loads the compiled code, which the measured one then reuses
    warm = LoopSettings(duration_s=0.1, profile=profile_name, dt_ms=dt_ms,
                        calibration="raw")
    run_closed_loop(Step(0.3, 0.85, onset_s=0.05), warm, profile, progress=False)
    runs = []
    for seed in range(1, repeats + 1):
        settings = LoopSettings(duration_s=duration_s,
                                profile=profile_name, dt_ms=dt_ms, seed=seed, chip_seed=seed,
                                calibration="raw")
        result = run_closed_loop(Step(0.3, 0.85, onset_s=0.2), settings, profile,
                                 progress=False)
        runs.append(result.run_wall_s / duration_s)
    return float(np.median(runs)), result.series["built"].brian_objects() + 2, runs


def _subprocess(code: str, scratch: str) -> dict[str, Any]:
    """Run ``code`` in a new interpreter with the folder ``scratch`` for its files (it
    is removed after); return the JSON its last line prints, or ``{"error": ...}``."""
    with tempfile.TemporaryDirectory(prefix=f"relnet_{scratch}_") as folder:
        out = subprocess.run([sys.executable, "-c", code.replace("@SCRATCH@", folder)],
                             capture_output=True, text=True, check=False)
    if out.returncode != 0:
        return {"error": (out.stderr.strip().splitlines() or ["failed"])[-1]}
    return json.loads(out.stdout.strip().splitlines()[-1])


def standalone_bare(duration_s: float, profile_name: str = BENCH_PROFILE,
                    dt_ms: float = DEFAULT_DT_MS) -> dict[str, Any]:
    """RTF of the same bare network in Brian2's cpp_standalone (the reference limit), and
    its compile time; in a subprocess, since a device is chosen once per process. Built
    as the compiled loop is (:func:`relnet.chip.program_build.compile_program`),
    so that the two differ only by the plant, encoder and decoder."""
    code = f"""
import json, time
from brian2 import second
from relnet.chip.device import standalone_device
from relnet.chip.program_build import compile_program
from relnet.study.bench import _bare_network
project = "@SCRATCH@"
with standalone_device(project) as device:
    built = _bare_network({profile_name!r}, {dt_ms!r})
    built.network.run({duration_s} * second)
    tick = time.perf_counter()
    compile_program(device, project, built.neurons.name)   # as the compiled loop is built
    compile_s = time.perf_counter() - tick
device.run(directory=project, with_output=False)
print(json.dumps({{"rtf": device._last_run_time / {duration_s}, "compile_s": compile_s}}))
"""
    return _subprocess(code, "sa")


def standalone_closed_loop(duration_s: float, profile_name: str = BENCH_PROFILE,
                           dt_ms: float = DEFAULT_DT_MS) -> dict[str, Any]:
    """The whole loop as one compiled program (:mod:`relnet.control.compiled`), in a scratch
    cache: the build (code generation and compilation), the RTF of a first trial, a
    second trial in the same process with other Kp, tau and seeds (no recompilation),
    and a new process building the same structure again (the compiler finds it done)."""
    with tempfile.TemporaryDirectory(prefix="relnet_sa_loop_") as cache:
        return _standalone_closed_loop(duration_s, profile_name, dt_ms, cache)


def _standalone_closed_loop(duration_s: float, profile_name: str, dt_ms: float,
                            cache: str | Path) -> dict[str, Any]:
    code = f"""
import json, os, time
os.environ["RELNET_STANDALONE_DIR"] = {cache!r}
from relnet.control.closed_loop import run_closed_loop
from relnet.control.compiled.cache import CACHE_ENV
from relnet.control.schedules import Step
from relnet.control.settings import LoopSettings
from relnet.chip.profiles import load_profile
profile = load_profile({profile_name!r})
out = {{}}
for name, kp, tau, seed in (("first", 100, 0.75, 1), ("second", 150, 0.3, 2)):
    settings = LoopSettings(kp=kp, tau_s=tau, duration_s={duration_s}, profile={profile_name!r},
                            seed=seed, chip_seed=seed, engine="standalone", dt_ms={dt_ms!r},
                            calibration="raw")
    tick = time.perf_counter()
    r = run_closed_loop(Step(0.3, 0.85, onset_s=0.2), settings, profile, progress=False)
    out[name] = {{"wall_s": time.perf_counter() - tick, "build_s": r.measures["build_s"],
                  "loop_s": r.measures["program_loop_s"], "objects": r.series["built"].brian_objects()}}
print(json.dumps(out))
"""
    first = _subprocess(code, "loop")
    if "error" in first:
        return first
    again = _subprocess(code, "loop")
    if "error" in again:
        return again
    return {"rtf": first["first"]["loop_s"] / duration_s,
            "rtf_second": first["second"]["loop_s"] / duration_s,
            "compile_s": first["first"]["build_s"],
            "second_run_s": first["second"]["wall_s"],
            "second_run_build_s": first["second"]["build_s"],
            "new_process_build_s": again["first"]["build_s"],
            "brian_objects": first["first"]["objects"]}


def cold_start(profile_name: str = BENCH_PROFILE,
               dt_ms: float = DEFAULT_DT_MS) -> dict[str, Any]:
    """Seconds from nothing to a first 0.1 s run, with an empty Cython cache."""
    code = f"""
import json, time
tick = time.perf_counter()
from brian2 import prefs, second
prefs.codegen.runtime.cython.cache_dir = "@SCRATCH@"
from relnet.study.bench import _bare_network
built = _bare_network({profile_name!r}, {dt_ms!r})
built.network.run(0.1 * second)
print(json.dumps({{"cold_start_s": time.perf_counter() - tick}}))
"""
    return _subprocess(code, "cold_cache")


def _bench_trial(seed: int, duration_s: float, dt_ms: float = DEFAULT_DT_MS,
                 profile_name: str = BENCH_PROFILE) -> dict[str, float]:
    settings = LoopSettings(duration_s=duration_s, profile=profile_name, seed=seed,
                            chip_seed=seed, dt_ms=dt_ms, calibration="raw")
    result = run_closed_loop(Step(0.3, 0.85, onset_s=0.2), settings,
                             load_profile(profile_name), progress=False)
    return {"rmse": result.measures["rmse"]}


def parallel_efficiency(workers: int = 2, trials: int = 4, duration_s: float = 3.0,
                        dt_ms: float = DEFAULT_DT_MS,
                        profile_name: str = BENCH_PROFILE) -> tuple[float, dict[int, float]]:
    """Speed-up of ``trials`` independent trials on ``workers`` local processes over one
    process, divided by ``workers`` (1.0 = perfect)."""
    tasks = [(f"t{k}", _bench_trial, {"seed": k, "duration_s": duration_s, "dt_ms": dt_ms,
                                      "profile_name": profile_name})
             for k in range(trials)]
    walls = {}
    for n in (1, workers):
        with tempfile.TemporaryDirectory() as tmp:
            tick = time.perf_counter()
            run_trials(tasks, tmp, workers=n, progress=False)
            walls[n] = time.perf_counter() - tick
    return walls[1] / (workers * walls[workers]), walls


def reproduce_quick(engine: str | None = None) -> dict[str, Any]:
    """Wall seconds of ``relnet reproduce --quick`` (on ``engine``, default its own) from
    an empty results folder and empty relnet caches (kept calibrations, compiled
    programs), all in a scratch folder; Brian2's compiled-code cache is left as it is,
    warm after the first run. ``{"reproduce_quick_s": s}``, or ``{"error": ...}``."""
    with tempfile.TemporaryDirectory(prefix="relnet-bench-") as scratch:
        env = {**os.environ, CALIBRATION_ENV: os.path.join(scratch, "calibrations"),
               CACHE_ENV: os.path.join(scratch, "standalone")}
        command = ["reproduce", "--quick", "--results", os.path.join(scratch, "results")]
        command += ["--engine", engine] if engine else []
        code = ("import sys\nfrom relnet.cli.main import main\n"
                f"sys.exit(main({command!r}))")
        tick = time.perf_counter()
        done = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True,
                              text=True)
        wall = time.perf_counter() - tick
    if done.returncode != 0:
        return {"error": (done.stderr.strip().splitlines() or ["no output"])[-1]}
    return {"reproduce_quick_s": wall}


def run_bench(duration_s: float = 5.0, quick: bool = False,
              progress: Callable[[str], None] | None = None, dt_ms: float = DEFAULT_DT_MS,
              repeats: int = 3, profile_name: str = BENCH_PROFILE) -> dict[str, Any]:
    """Measure everything ``relnet bench`` reports on chip ``profile_name`` at time step
    ``dt_ms``; return one dict. The runtime RTFs are medians of ``repeats`` runs: on a
    shared virtual machine one run can be 20 % off the next."""
    say = progress or (lambda text: None)
    chip: dict[str, Any] = dict(profile_name=profile_name, dt_ms=dt_ms)
    result: dict[str, Any] = {"profile": profile_name, "duration_s": duration_s,
                              "dt_s": dt_ms * 1e-3, "cpu": cpu_name(), "quick": quick,
                              "repeats": repeats}
    say(f"bare network (runtime, Cython), {repeats} runs")
    result["rtf_bare"], result["brian_objects"], result["rtf_bare_runs"] = rtf_bare(
        duration_s, repeats=repeats, **chip)
    say(f"closed loop with the pymunk plant, {repeats} runs")
    (result["rtf_closed_loop"], result["brian_objects_closed_loop"],
     result["rtf_closed_loop_runs"]) = rtf_closed_loop(duration_s, repeats=repeats, **chip)
    result["closed_loop_over_bare"] = result["rtf_closed_loop"] / result["rtf_bare"]
    if quick:
        result["rtf_standalone_bare"] = result["standalone_compile_s"] = None
        result["rtf_standalone_closed_loop"] = None
        result["cold_start_s"] = result["parallel_efficiency"] = None
        result["skipped"] = ("standalone builds, parallel efficiency and cold start "
                             "(quick mode)")
        return result
    say("bare network in cpp_standalone (compiles)")
    sa = standalone_bare(duration_s, **chip)
    result["rtf_standalone_bare"] = sa.get("rtf")
    result["standalone_compile_s"] = sa.get("compile_s")
    if "error" in sa:
        result["standalone_error"] = sa["error"]
    say("closed loop in cpp_standalone (compiles, then reruns with new Kp, tau, seeds)")
    loop = standalone_closed_loop(duration_s, **chip)
    if "error" in loop:
        result["standalone_closed_loop_error"] = loop["error"]
    else:
        result["rtf_standalone_closed_loop"] = loop["rtf"]
        result["standalone_closed_loop_compile_s"] = loop["compile_s"]
        result["standalone_second_run_s"] = loop["second_run_s"]
        result["standalone_new_process_build_s"] = loop["new_process_build_s"]
        result["brian_objects_standalone_closed_loop"] = loop["brian_objects"]
        if result.get("rtf_standalone_bare"):
            result["standalone_closed_loop_over_bare"] = (loop["rtf"]
                                                          / result["rtf_standalone_bare"])
    say("parallel efficiency (4 trials, 1 vs 2 processes)")
    eff, walls = parallel_efficiency(workers=min(2, os.cpu_count() or 1), **chip)
    result["parallel_efficiency"] = eff
    result["parallel_walls_s"] = {str(k): v for k, v in walls.items()}
    say("cold start with an empty Cython cache")
    cold = cold_start(**chip)
    result["cold_start_s"] = cold.get("cold_start_s")
    if "error" in cold:
        result["cold_start_error"] = cold["error"]
    return result


def table(r: dict[str, Any]) -> str:
    """The readable report of ``relnet bench`` for the result ``r`` of :func:`run_bench`."""
    row = lambda label, text: f"  {label:<44} {text}"
    lines = [f"relnet bench on {r['cpu']}, profile {r['profile']}, dt {r['dt_s'] * 1e3:g} ms, "
             f"{r['duration_s']:g} s simulated per run",
             row("bare network, runtime (Cython)", f"RTF {fmt(r['rtf_bare'])} (median; "
                 f"{spread(r['rtf_bare_runs'])})"),
             row("closed loop with pymunk, runtime", f"RTF {fmt(r['rtf_closed_loop'])} "
                 f"({r['closed_loop_over_bare']:.2f}x bare; "
                 f"{spread(r['rtf_closed_loop_runs'])})"),
             row("bare network, cpp_standalone", f"RTF {fmt(r['rtf_standalone_bare'])} "
                 f"(compile {fmt(r['standalone_compile_s'], ' s')})")]
    if r.get("rtf_standalone_closed_loop") is not None:
        over = r.get("standalone_closed_loop_over_bare", float("nan"))
        lines += [row("closed loop, cpp_standalone (compiled loop)",
                      f"RTF {fmt(r['rtf_standalone_closed_loop'])} ({over:.2f}x standalone "
                      f"bare; compile {fmt(r['standalone_closed_loop_compile_s'], ' s')})"),
                  row("  second trial, new Kp, tau and seeds",
                      f"{fmt(r['standalone_second_run_s'], ' s')} wall, nothing recompiled"),
                  row("  a new process, same structure",
                      f"{fmt(r['standalone_new_process_build_s'], ' s')} to build "
                      f"(compiler no-op)")]
    elif r.get("standalone_closed_loop_error"):
        lines.append(f"  closed loop, cpp_standalone: failed: "
                     f"{r['standalone_closed_loop_error']}")
    lines += [row("cold start, empty Cython cache", fmt(r["cold_start_s"], " s")),
              row("parallel efficiency, 2 local processes", fmt(r["parallel_efficiency"])),
              f"  Brian2 objects: {r['brian_objects']} (closed loop "
              f"{r['brian_objects_closed_loop']})"]
    if "reproduce_quick_s" in r:
        lines.append(row("relnet reproduce --quick, empty caches",
                         fmt(r["reproduce_quick_s"], " s") if r["reproduce_quick_s"] is not None
                         else f"failed: {r.get('reproduce_quick_error')}"))
    if r.get("skipped"):
        lines.append(f"  skipped: {r['skipped']}")
    return "\n".join(lines)


def fmt(value: float | None, unit: str = "") -> str:
    """A measured number (three decimals), or n/a where it was not measured."""
    return "n/a" if value is None else f"{value:.3f}{unit}"


def spread(runs: Sequence[float]) -> str:
    """Each run's figure, for the spread behind a median."""
    return f"runs {', '.join(f'{v:.3f}' for v in runs)}"
