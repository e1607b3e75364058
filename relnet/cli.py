"""The ``relnet`` command: the front door to every experiment and tool.

Every command that does real work prints a readable table, or one JSON object with
``--json``. Errors in a user's input are caught here, once, and become a one-line
message and exit code 2 (1 when a check or run fails on valid input).
"""
import argparse
import json
import math
import sys

from relnet.errors import RelnetError, UsageError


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
    p.add_argument("--dt", type=float, default=0.1, metavar="MS",
                   help="time step in ms (default 0.1)")
    p.add_argument("--plot", metavar="FILE", help="write a figure (PNG or PDF)")
    _add_json(p)
    p.set_defaults(handler=_cmd_neuron)
    return parser


def _add_profile(p):
    p.add_argument("--profile", default="dynapse1", metavar="NAME|FILE",
                   help="hardware profile: a shipped name (dynapse1, dynapse2, ideal) or "
                   "a .toml file (default dynapse1)")


def _add_json(p):
    p.add_argument("--json", action="store_true", help="print one JSON object")


def positive_float(value, option):
    """Return ``value`` as a finite float > 0, or raise a UsageError naming ``option``."""
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise UsageError(f"{option} {value!r}: expected a number") from None
    if not math.isfinite(number) or number <= 0:
        raise UsageError(f"{option} {value!r}: must be a finite number > 0")
    return number


def _cmd_neuron(args):
    from relnet.characterise import characterise, plot
    from relnet.neuron import parse_overrides
    from relnet.profiles import load_profile

    dt = positive_float(args.dt, "--dt")
    if dt > 1.0:
        raise UsageError(f"--dt {args.dt}: at most 1 ms (the synaptic and membrane time "
                         f"constants are a few ms)")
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


if __name__ == "__main__":
    sys.exit(main())
