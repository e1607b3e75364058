"""``relnet bench``: how fast the simulation runs on this machine."""
from relnet.chip.quantities import require_positive
from relnet.cli.options import print_json, time_step
from relnet.errors import UsageError
from relnet.study.bench import run_bench


def run(args):
    duration = 1.0 if args.quick else require_positive(args.duration, "--duration")
    say = None if args.json else (lambda text: print(f"  measuring: {text} ...", flush=True))
    if args.repeat < 1:
        raise UsageError(f"--repeat {args.repeat}: must be at least 1")
    r = run_bench(duration, quick=args.quick, progress=say, dt_ms=time_step(args.dt),
                  repeats=args.repeat)
    if args.json:
        print_json(r)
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
