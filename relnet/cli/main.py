"""The ``relnet`` command: the front door to every experiment and tool.

Every command that does real work prints a readable table, or one JSON object with
``--json``. Errors in a user's input are caught here, once, and become a one-line
message and exit code 2 (1 when a check or run fails on valid input).
"""
import argparse
import os
import sys

from relnet.cli import bench, cache, calibrate, check, neuron, reproduce, run
from relnet.errors import RelnetError


def build_parser():
    """Return the argument parser of every sub-command (each module adds its own)."""
    parser = argparse.ArgumentParser(
        prog="relnet", description="DYNAP-SE in Brian2 and the spiking relational "
        "network that controls a robot head in closed loop.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    neuron.add_parser(sub)
    check.add_parsers(sub)
    run.add_parser(sub)
    reproduce.add_parser(sub)
    calibrate.add_parser(sub)
    bench.add_parser(sub)
    cache.add_parser(sub)
    return parser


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
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0


if __name__ == "__main__":
    sys.exit(main())
