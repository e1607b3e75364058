"""The ``relnet`` command: the front door to every experiment and tool.

Every command that does real work prints a readable table, or one JSON object with
``--json``. Errors in a user's input are caught here, once, and become a one-line
message and exit code 2 (1 when a check or run fails on valid input).
"""
import argparse
import json
import sys

from relnet.equations import DEFAULT_DT_MS
from relnet.errors import RelnetError, UsageError
from relnet.quantities import require_positive as positive_float


def main(argv=None):
    """Entry point of the ``relnet`` console command."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "handler", None):
        parser.print_help()
        return 2
    try:
        return args.handler(args) or 0
    except RelnetError as err:
        print(f"relnet {args.command}: error: {err}", file=sys.stderr)
        return err.exit_code
    except KeyboardInterrupt:
        print(f"relnet {args.command}: interrupted; finished results are kept", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # the reader (head, less) stopped reading: the command did nothing wrong; what
        # is still buffered for stdout goes nowhere instead of failing again at exit
        import os
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0


def build_parser():
    """Return the argument parser of every sub-command."""
    parser = argparse.ArgumentParser(
        prog="relnet", description="DYNAP-SE in Brian2 and the spiking relational "
        "network that controls a robot head in closed loop.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")

    p = sub.add_parser("neuron", help="simulate one neuron: f-I curve, synaptic kernels, "
                       "refractory limit")
    _add_profile(p)
    p.add_argument("--set", action="append", default=[], metavar="PARAM=VALUE",
                   help="override a bias or capacitance, e.g. --set Itau_mem=10pA "
                   "(repeatable)")
    _add_dt(p)
    p.add_argument("--plot", metavar="FILE", help="write a figure (PNG or PDF)")
    _add_json(p)
    p.set_defaults(handler=_cmd_neuron)

    p = sub.add_parser("check", help="check that a netlist fits the chip; list every "
                       "violation")
    p.add_argument("--netlist", metavar="FILE", help="netlist JSON (default: the "
                   "relational network); placed by relnet unless it holds a placement")
    _add_profile(p)
    _add_json(p)
    p.set_defaults(handler=_cmd_check)

    p = sub.add_parser("export-netlist", help="write the relational network's netlist "
                       "with its placement")
    p.add_argument("--out", required=True, metavar="FILE")
    _add_profile(p)
    _add_network(p)
    p.set_defaults(handler=_cmd_export)

    run = sub.add_parser("run", help="run an experiment (openloop, step, dtp, sine)")
    runs = run.add_subparsers(dest="experiment", metavar="EXPERIMENT")
    p = runs.add_parser("openloop", help="hold a and b fixed and decode c from C")
    what = p.add_mutually_exclusive_group()
    what.add_argument("--grid", type=int, metavar="N", help="N x N neuron-centred pairs")
    what.add_argument("--random", type=int, metavar="K", help="K random pairs in [0,1]^2")
    p.add_argument("--a", type=float, help="target value in [0, 1] (with --b)")
    p.add_argument("--b", type=float, help="encoder value in [0, 1] (with --a)")
    p.add_argument("--hold", type=float, default=1.0, metavar="S",
                   help="seconds each pair is held (default 1.0)")
    p.add_argument("--tau", type=float, default=0.1, metavar="S",
                   help="decoder trace time constant in s (default 0.1)")
    _add_run_common(p)
    _add_network(p)
    p.set_defaults(handler=_cmd_openloop)
    for kind, text in (("step", "step response"), ("dtp", "discrete target pursuit (0.3, "
                       "0.85 at 10 s, 0.3 at 16 s)"), ("sine", "sinusoidal pursuit")):
        p = runs.add_parser(kind, help=f"closed loop: {text}")
        p.add_argument("--kp", type=float, default=100.0, help="proportional gain (default 100)")
        p.add_argument("--tau", type=float, default=0.75, metavar="S",
                       help="decoder trace time constant in s (default 0.75)")
        p.add_argument("--duration", type=float, default=None, metavar="S",
                       help="simulated seconds (default: step 41, dtp 26, sine 36)")
        if kind == "step":
            p.add_argument("--from", dest="start", type=float, default=0.3, metavar="A0",
                           help="target before the step (default 0.3)")
            p.add_argument("--to", dest="end", type=float, default=0.85, metavar="A1",
                           help="target after the step at 1 s (default 0.85)")
        if kind == "sine":
            p.add_argument("--period", type=float, default=12.0, metavar="S",
                           help="period of the target in s (default 12)")
        p.add_argument("--engine", default="runtime", metavar="ENGINE",
                       help="runtime (default: Python loop with the pymunk plant, the "
                       "reference) or standalone (the whole loop compiled by Brian2's "
                       "cpp_standalone; compiles once, about 20 s, then runs ~7x faster)")
        p.add_argument("--trace-rule", default="exponential", metavar="RULE",
                       help="how C's traces decay: exponential (default) or paper (Eq. 2 "
                       "read literally: each read decays a trace by the time since its "
                       "neuron's last spike)")
        _add_run_common(p)
        _add_network(p)
        p.set_defaults(handler=_cmd_closed_loop, kind=kind)
    run.set_defaults(handler=lambda args: _missing_experiment(run))

    p = sub.add_parser("reproduce", help="run every experiment the paper's figures need "
                       "(skipping finished trials), then make every figure and table")
    p.add_argument("--quick", action="store_true", help="1 trial per setting and a small "
                   "ablation: same protocols, under 15 minutes on 2 cores")
    p.add_argument("--workers", type=int, default=None, help="parallel processes "
                   "(default: one per core)")
    p.add_argument("--results", default="results", metavar="DIR")
    p.add_argument("--figures", default="figures", metavar="DIR")
    p.add_argument("--profile", default="dynapse1_mm10", metavar="NAME|FILE",
                   help="chip of the closed-loop experiments (default dynapse1_mm10)")
    p.add_argument("--figures-only", action="store_true", help="simulate nothing, redraw")
    p.add_argument("--engine", default="runtime", metavar="ENGINE",
                   help="closed loop on runtime (default, the reference) or standalone "
                   "(compiled, ~7x faster; the open-loop ablation stays on runtime); the "
                   "figures show that engine's trials")
    p.add_argument("--scheduler", metavar="ADDRESS", help="run the trials on a "
                   "dask.distributed cluster (e.g. tcp://10.0.0.5:8786) instead of local "
                   "processes; needs pip install 'relnet[cluster]'")
    p.set_defaults(handler=_cmd_reproduce)

    p = sub.add_parser("calibrate", help="calibrate a chip from spikes: trim each hidden "
                       "neuron's A and B weights (CAM multiplicities)")
    _add_profile(p)
    p.add_argument("--chip-seed", type=int, default=1, help="seed of the device mismatch "
                   "(default 1)")
    p.add_argument("--no-mismatch", action="store_true", help="calibrate the nominal chip")
    p.add_argument("--duration", type=float, default=2.0, metavar="S",
                   help="counting window per weight setting (default 2)")
    p.add_argument("--input-layer", action="store_true",
                   help="also trim each A and B neuron's weight from its generator")
    _add_dt(p)
    p.add_argument("--save", metavar="FILE", help="write FILE.npz (every choice and rate) "
                   "and FILE.json (the summary)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    _add_network(p)
    _add_json(p)
    p.set_defaults(handler=_cmd_calibrate)

    p = sub.add_parser("bench", help="measure simulation speed (wall s per simulated s)")
    p.add_argument("--duration", type=float, default=5.0, metavar="S",
                   help="simulated seconds per measurement (default 5)")
    p.add_argument("--quick", action="store_true",
                   help="1 s runs, no standalone build and no cold start (for CI)")
    _add_dt(p)
    p.add_argument("--repeat", type=int, default=3, metavar="K",
                   help="runs per runtime RTF, of which the median is reported (default 3)")
    _add_json(p)
    p.set_defaults(handler=_cmd_bench)
    return parser


def _time_step(value):
    """``--dt`` in ms: a finite number in (0, 1]."""
    dt = positive_float(value, "--dt")
    if dt > 1.0:
        raise UsageError(f"--dt {value}: at most 1 ms (the synaptic and membrane time "
                         f"constants are a few ms)")
    return dt


def _cmd_bench(args):
    from relnet.bench import run_bench
    duration = 1.0 if args.quick else positive_float(args.duration, "--duration")
    say = None if args.json else (lambda text: print(f"  measuring: {text} ...", flush=True))
    if args.repeat < 1:
        raise UsageError(f"--repeat {args.repeat}: must be at least 1")
    r = run_bench(duration, quick=args.quick, progress=say, dt_ms=_time_step(args.dt),
                  repeats=args.repeat)
    if args.json:
        print(json.dumps(r))
        return 0
    fmt = lambda v, unit="": "n/a" if v is None else f"{v:.3f}{unit}"
    print(f"relnet bench on {r['cpu']}, profile {r['profile']}, dt {r['dt_s'] * 1e3:g} ms, "
          f"{r['duration_s']:g} s simulated per run")
    spread = lambda runs: f"runs {', '.join(f'{v:.3f}' for v in runs)}"
    print(f"  {'bare network, runtime (Cython)':<44} RTF {fmt(r['rtf_bare'])} "
          f"(median; {spread(r['rtf_bare_runs'])})")
    print(f"  {'closed loop with pymunk, runtime':<44} RTF {fmt(r['rtf_closed_loop'])} "
          f"({r['closed_loop_over_bare']:.2f}x bare; {spread(r['rtf_closed_loop_runs'])})")
    print(f"  {'bare network, cpp_standalone':<44} RTF {fmt(r['rtf_standalone_bare'])} "
          f"(compile {fmt(r['standalone_compile_s'], ' s')})")
    if r.get("rtf_standalone_closed_loop") is not None:
        print(f"  {'closed loop, cpp_standalone (compiled loop)':<44} RTF "
              f"{fmt(r['rtf_standalone_closed_loop'])} "
              f"({r.get('standalone_closed_loop_over_bare', float('nan')):.2f}x standalone "
              f"bare; compile {fmt(r['standalone_closed_loop_compile_s'], ' s')})")
        print(f"  {'  second trial, new Kp, tau and seeds':<44} "
              f"{fmt(r['standalone_second_run_s'], ' s')} wall, nothing recompiled")
        print(f"  {'  a new process, same structure':<44} "
              f"{fmt(r['standalone_new_process_build_s'], ' s')} to build (compiler no-op)")
    elif r.get("standalone_closed_loop_error"):
        print(f"  closed loop, cpp_standalone: failed: {r['standalone_closed_loop_error']}")
    print(f"  {'cold start, empty Cython cache':<44} {fmt(r['cold_start_s'], ' s')}")
    print(f"  {'parallel efficiency, 2 local processes':<44} {fmt(r['parallel_efficiency'])}")
    print(f"  Brian2 objects: {r['brian_objects']} (closed loop {r['brian_objects_closed_loop']})")
    if r.get("skipped"):
        print(f"  skipped: {r['skipped']}")
    return 0


def _workers(value):
    import os
    if value is None:
        return max(1, os.cpu_count() or 1)
    if value < 1:
        raise UsageError(f"--workers {value}: must be at least 1")
    return value


def _cmd_reproduce(args):
    import time
    from relnet import experiments, figures
    from relnet.profiles import load_profile

    from relnet.loop import LoopSettings
    load_profile(args.profile)
    LoopSettings(engine=args.engine)        # a bad --engine fails before any work
    workers = _workers(args.workers)
    trials = 1 if args.quick else 3
    t0 = time.perf_counter()
    if not args.figures_only:
        executor = None
        if args.scheduler:
            from relnet.sweep import cluster_executor
            executor = cluster_executor(args.scheduler)
        for kind in ("step", "dtp", "sine"):
            experiments.run_experiment(kind, args.results, trials=trials, chips=1,
                                       profile=args.profile, workers=workers,
                                       executor=executor, engine=args.engine)
        experiments.run_ablation(args.results, seeds=1 if args.quick else 3,
                                 points=8 if args.quick else 16, workers=workers,
                                 executor=executor)
    made = figures.make_all(args.results, args.figures, args.profile, args.engine)
    print(f"made {len(made)} figures and tables in {args.figures}/ from {args.results}/ "
          f"in {time.perf_counter() - t0:.0f} s:")
    for path in made:
        print(f"  {path}")
    return 0




def _missing_experiment(parser):
    parser.print_help(sys.stderr)
    return 2


def _add_run_common(p):
    _add_profile(p)
    p.add_argument("--no-mismatch", action="store_true",
                   help="switch device mismatch off (it is on for dynapse profiles)")
    p.add_argument("--seed", type=int, default=1, help="seed of the Poisson noise (and of "
                   "the chip's mismatch unless --chip-seed is given)")
    p.add_argument("--chip-seed", type=int, default=None, help="seed of the device mismatch")
    _add_dt(p)
    p.add_argument("--save", metavar="DIR", help="write spikes, decoded values and "
                   "parameters (JSON + npz) into DIR")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--calibrate", action="store_true", help="calibrate the chip first: "
                   "trim each hidden neuron's input weights from its spikes (relnet "
                   "calibrate; runtime engine)")
    p.add_argument("--calibration", metavar="FILE", help="run on the chip as calibrated in "
                   "FILE (made by relnet calibrate --save FILE); with --calibrate, measure "
                   "and write FILE unless it exists")
    _add_json(p)


def _add_network(p):
    p.add_argument("--n", type=int, default=16, help="values per input population "
                   "(default 16, the paper's)")
    p.add_argument("--without", default="", metavar="LIST",
                   help="comma-separated counter-measures to switch off: twin, hprime, "
                   "lateral_h, lateral_c, direction")


def network_config(args):
    """Return the RelationalConfig of ``--n`` and ``--without``."""
    from relnet.network import RelationalConfig
    without = tuple(w.strip() for w in args.without.split(",") if w.strip())
    return RelationalConfig(n=args.n, without=without)


def _add_profile(p):
    p.add_argument("--profile", default="dynapse1", metavar="NAME|FILE",
                   help="hardware profile: a shipped name (dynapse1, dynapse2, ideal) or "
                   "a .toml file (default dynapse1)")


def _add_dt(p):
    p.add_argument("--dt", type=float, default=DEFAULT_DT_MS, metavar="MS",
                   help=f"time step in ms (default {DEFAULT_DT_MS:g})")


def _add_json(p):
    p.add_argument("--json", action="store_true", help="print one JSON object")


def _cmd_neuron(args):
    from relnet.characterise import characterise, plot
    from relnet.neuron import parse_overrides
    from relnet.profiles import load_profile

    dt = _time_step(args.dt)
    profile = load_profile(args.profile)
    overrides = parse_overrides(args.set, profile)
    result = characterise(profile, overrides, dt_ms=dt)
    if args.plot:
        plot(result, args.plot)
    if args.json:
        print(json.dumps(result.to_json()))
        return 0
    print(f"profile {result.profile}, dt {result.dt_s * 1e3:g} ms"
          + (f", overrides: {', '.join(args.set)}" if args.set else ""))
    print("\nf-I curve (DC injection)")
    print(f"  {'I_dc (pA)':>10}  {'rate (Hz)':>10}")
    for current, rate in result.fi:
        print(f"  {current * 1e12:10.1f}  {rate:10.1f}")
    print(f"\nrefractory period {result.refractory_s * 1e3:.2f} ms "
          f"(limit {1 / result.refractory_s:.0f} Hz); measured max rate "
          f"{result.max_rate_hz:.0f} Hz")
    print("\nsynapse     chip name  tau expected  tau measured   peak")
    for syn_type, r in result.synapses.items():
        print(f"  {syn_type:<10} {r['chip_name']:<9} {r['tau_expected_s'] * 1e3:9.2f} ms "
              f"{r['tau_measured_s'] * 1e3:10.2f} ms {r['peak_amp'] * 1e12:6.1f} pA")
    if args.plot:
        print(f"\nfigure written to {args.plot}")
    return 0


def _cmd_check(args):
    from relnet import netlist as nl
    from relnet.checker import check
    from relnet.errors import PlacementError
    from relnet.network import relational_netlist
    from relnet.placement import place
    from relnet.profiles import load_profile

    profile = load_profile(args.profile)
    net = nl.load(args.netlist) if args.netlist else relational_netlist()
    placement = net.placement
    try:
        if not placement:
            placement = place(net, profile)
        report = check(net, placement, profile)
    except PlacementError as err:
        report = _unplaceable_report(net, profile, err)
        placement = {}
    data = report.to_json()
    data["netlist"] = args.netlist or net.name
    if args.json:
        print(json.dumps(data))
    else:
        _print_check(net, placement, report, data["netlist"])
    return 0 if report.ok else 1


def _unplaceable_report(net, profile, err):
    from relnet.checker import Report
    return Report(profile=profile.name, neurons=net.neurons, inputs=net.inputs, cores_used=0,
                  chips_used=0, max_fan_in=0, max_fan_out=0, neurons_per_core={},
                  violations=list(err.violations))


def _print_check(net, placement, report, name):
    verdict = "fits" if report.ok else f"does NOT fit: {len(report.violations)} violation(s)"
    print(f"netlist {name} on {report.profile}: {verdict}")
    print(f"  {report.neurons} neurons, {report.inputs} input generators, "
          f"{report.cores_used} cores on {report.chips_used} chip(s), max fan-in "
          f"{report.max_fan_in} CAM, max fan-out {report.max_fan_out} SRAM")
    if placement:
        pops = {p.name: p for p in net.populations}
        rows = {}
        for name_, entries in placement.items():
            if pops[name_].kind == "input":
                continue
            for e in entries:
                rows.setdefault((e.chip, e.core), []).append((e.offset, name_, e.count,
                                                              pops[name_].params))
        print(f"\n  {'chip.core':<9} {'used':>8}  {'parameter set':<14} populations")
        for key in sorted(rows):
            items = sorted(rows[key])
            used = report.neurons_per_core.get(key, 0)
            params = ", ".join(sorted({p for *_, p in items}))
            pops_ = ", ".join(f"{n}[{c}]@{o}" for o, n, c, _ in items)
            print(f"  {key[0]}.{key[1]:<7} {used:>4}/256  {params:<14} {pops_}")
    if report.violations:
        print("\n  violations by kind:")
        by_kind = {}
        for v in report.violations:
            by_kind.setdefault(v.kind, []).append(v)
        for kind, items in by_kind.items():
            print(f"  {kind} ({len(items)}):")
            for v in items[:5]:
                print(f"    - {v.detail}  [{', '.join(f'{k}={x}' for k, x in v.where.items())}]")
            if len(items) > 5:
                print(f"    ... and {len(items) - 5} more (see --json)")


def _cmd_openloop(args):
    from relnet import openloop
    from relnet.profiles import load_profile

    cfg = network_config(args)
    if args.grid is not None:
        points = openloop.grid_points(args.grid, cfg.n)
    elif args.random is not None:
        points = openloop.random_points(args.random, args.seed)
    else:
        if args.a is None or args.b is None:
            raise UsageError("give --a A --b B, --grid N or --random K")
        points = [(args.a, args.b)]
    if (args.a is not None or args.b is not None) and (args.grid or args.random):
        raise UsageError("--a/--b cannot be combined with --grid or --random")
    profile = load_profile(args.profile)
    settings = openloop.OpenLoopSettings(
        profile=args.profile, mismatch=not args.no_mismatch, seed=args.seed,
        chip_seed=args.chip_seed, hold_s=positive_float(args.hold, "--hold"),
        tau_s=positive_float(args.tau, "--tau"), dt_ms=_time_step(args.dt),
        n=cfg.n, without=cfg.without, calibrate=args.calibrate,
        calibration=args.calibration)
    result = openloop.run_openloop(points, settings, profile, progress=not args.quiet)
    if args.save:
        openloop.save(result, args.save)
    if args.json:
        print(json.dumps(result.to_json()))
        return 0
    print(f"open loop on {profile.name} (mismatch {'off' if args.no_mismatch else 'on'}, "
          f"seed {settings.seed}, chip seed {settings.chip_seed}), hold {settings.hold_s} s, "
          f"trace tau {settings.tau_s} s" + (f", without {', '.join(cfg.without)}"
                                             if cfg.without else "")
          + _calibrated(settings))
    print(f"\n  {'a':>6} {'b':>6} {'a-b':>7} {'decoded':>8} {'error':>7}")
    for a, b, c in result.points:
        print(f"  {a:6.3f} {b:6.3f} {a - b:7.3f} {c:8.3f} {c - (a - b):7.3f}")
    print(f"\n  RMSE {result.rmse:.4f}, max |error| {result.max_abs_err:.4f}, median latency "
          f"{result.latency_s:.3f} s")
    print(f"  {result.brian_objects} Brian2 objects; {result.wall_s:.1f} s wall for "
          f"{result.sim_s:.1f} s simulated ({result.wall_s / result.sim_s:.2f} s per s)")
    if args.save:
        print(f"  saved to {args.save}")
    return 0


def _cmd_closed_loop(args):
    from relnet.experiments import DURATIONS, make_schedule, save_trial_arrays
    from relnet.loop import LoopSettings, run_closed_loop
    from relnet.netlist import write_json_atomic
    from relnet.profiles import load_profile

    cfg = network_config(args)
    if args.kind == "step":
        schedule = make_schedule("step", start=args.start, end=args.end)
    elif args.kind == "sine":
        schedule = make_schedule("sine", period_s=positive_float(args.period, "--period"))
    else:
        schedule = make_schedule("dtp")
    duration = DURATIONS[args.kind] if args.duration is None else args.duration
    settings = LoopSettings(kp=args.kp, tau_s=args.tau, duration_s=duration,
                            profile=args.profile, mismatch=not args.no_mismatch,
                            seed=args.seed, chip_seed=args.chip_seed if args.chip_seed
                            is not None else args.seed, dt_ms=_time_step(args.dt), n=cfg.n,
                            without=cfg.without, engine=args.engine,
                            trace_rule=args.trace_rule, calibrate=args.calibrate,
                            calibration=args.calibration)
    profile = load_profile(args.profile)
    result = run_closed_loop(schedule, settings, profile, progress=not args.quiet)
    data = {"experiment": args.kind, **result.to_json()}
    if args.save:
        from pathlib import Path
        save_trial_arrays(result, Path(args.save) / "trial.npz")
        write_json_atomic(Path(args.save) / "trial.json", data)
    if args.json:
        print(json.dumps(data))
        return 0
    m = result.measures
    print(f"{args.kind} on {profile.name}: Kp {settings.kp:g}, trace tau {settings.tau_s:g} s, "
          f"scale {settings.scale_deg_s:g} deg/s, seed {settings.seed}, chip seed "
          f"{settings.chip_seed}, {duration:g} s simulated, {settings.engine} engine"
          + _calibrated(settings))
    rows = [("RMSE (target - encoder, 40 s after onset)", m["rmse"], ""),
            ("rise time to 90 %", m["rise_time_s"], "s"),
            ("overshoot (fraction of the step)", m["overshoot"], ""),
            ("settling time (+-5 % band)", m["settling_time_s"], "s"),
            ("steady-state error", m["steady_state_error"], ""),
            ("final position", m["final_position"], ""),
            ("decoded c vs target - encoder, RMSE", m["decode_rmse"], ""),
            ("velocity commands at the 100 deg/s limit", m["saturated_fraction"], "")]
    for label, value, unit in rows:
        print(f"  {label:<44} {value:8.4f} {unit}")
    print(f"  {result.wall_s:.1f} s wall ({result.run_wall_s / duration:.2f} s per simulated s "
          f"while running)")
    if m.get("build_s"):
        print(f"  of which {m['build_s']:.1f} s generating and compiling the program "
              f"(reused by later runs)")
    if args.save:
        print(f"  saved to {args.save}")
    return 0


def _calibrated(settings):
    """The run header's note on the chip's calibration."""
    if settings.calibration:
        return f", calibrated ({settings.calibration})"
    return ", calibrated" if settings.calibrate else ""


def _cmd_calibrate(args):
    from relnet.calibration import Calibration, CalibrationSettings, calibrate
    from relnet.network import relational_netlist
    from relnet.placement import place
    from relnet.profiles import load_profile

    profile = load_profile(args.profile)
    cfg = CalibrationSettings(duration_s=positive_float(args.duration, "--duration"),
                              input_layer=args.input_layer)
    net = relational_netlist(network_config(args))
    net.placement = place(net, profile)
    seed = profile.mismatch_seed(args.chip_seed, not args.no_mismatch)
    result = calibrate(net, profile, seed, cfg, dt_ms=_time_step(args.dt),
                       progress=not args.quiet)
    if args.save:
        result.save(args.save)
    if args.json:
        print(json.dumps(result.to_json()))
        return 0
    print(f"calibration of {net.name} on {profile.name}, chip seed {seed}: target "
          f"{result.target_hz:.1f} Hz with both inputs (the median at the nominal weights)")
    print(f"\n  {'population':<10} {'neurons':>7} {'off':>4} {'rate before (Hz)':>17} "
          f"{'spread after':>12}  multiplicities used")
    for pop, row in result.summary().items():
        used = ", ".join(f"{k}: {v}" for k, v in row["multiplicities"].items())
        print(f"  {pop:<10} {row['neurons']:>7} {row['off']:>4} "
              f"{row['nominal_hz_mean']:8.1f} ± {row['nominal_hz_std']:<6.1f} "
              f"{row['calibrated_hz_std']:>10.1f}  {used}")
    if args.save:
        saved = Calibration.file(args.save)
        print(f"\n  saved to {saved} and {saved.with_suffix('.json')}")
    return 0


def _cmd_export(args):
    from relnet import netlist as nl
    from relnet.network import relational_netlist
    from relnet.placement import place
    from relnet.profiles import load_profile

    profile = load_profile(args.profile)
    net = relational_netlist(network_config(args))
    net.placement = place(net, profile)
    nl.save(net, args.out)
    print(f"wrote {args.out}: {net.neurons} neurons, {len(net.projections)} projections, "
          f"placed on {profile.name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
