"""The parser of every ``relnet`` sub-command, one builder each.

Only light modules are imported here, so that ``relnet --help`` and a mistyped option
answer at once; each command's handler is named as ``"module:function"`` and imported by
:func:`relnet.cli.main.main` when it runs.
"""

from __future__ import annotations

import argparse
from typing import TYPE_CHECKING, Any, NoReturn

from relnet.cli.options import (add_chip, add_dt, add_json, add_model, add_network, add_profile,
                                add_run_common)
from relnet.control.compiled.cache import MAX_PROGRAMS
from relnet.control.pacing import PACED_S
from relnet.control.plant import SERVED_ADDRESS, add_plant_options
from relnet.network.extensions import add_control_options
from relnet.control.schedules import EXPERIMENTS
from relnet.control.settings import SWEEP_ENGINE, LoopSettings, OpenLoopSettings
from relnet.network.calibration_record import CalibrationSettings
from relnet.params import add_params
from relnet.study.sweep import SweepOptions

if TYPE_CHECKING:  # the names of annotations only
    from relnet.control.schedules import Experiment

#: What the schedules' options are read into (``args.schedule_start``, ...).
SCHEDULE_PREFIX = "schedule_"



class _Parser(argparse.ArgumentParser):
    """A parser whose usage errors are one line, naming the option and the value, and
    pointing at ``--help`` (argparse's own prints the whole usage first)."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def build_parser() -> argparse.ArgumentParser:
    """Return the argument parser of every sub-command."""
    parser = _Parser(
        prog="relnet", description="DYNAP-SE in Brian2 and the spiking relational "
        "network that controls a robot head in closed loop.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for add in (add_neuron, add_check_and_export, add_run, add_reproduce, add_calibrate,
                add_bench, add_plant, add_cache):
        add(sub)
    return parser


def add_neuron(sub: Any) -> None:
    p = sub.add_parser("neuron", help="simulate one neuron: f-I curve, synaptic kernels, "
                       "refractory limit")
    add_profile(p)
    add_model(p)
    p.add_argument("--set", action="append", default=[], metavar="PARAM=VALUE",
                   help="override a bias or capacitance, e.g. --set Itau_mem=10pA "
                   "(repeatable)")
    add_dt(p)
    p.add_argument("--plot", metavar="FILE", help="write a figure (PNG or PDF)")
    add_json(p)
    p.set_defaults(handler="relnet.cli.neuron:run", front="relnet.cli.front:check_neuron")


def add_check_and_export(sub: Any) -> None:
    p = sub.add_parser("check", help="check that a netlist fits the chip; list every "
                       "violation")
    p.add_argument("--netlist", metavar="FILE", help="netlist JSON (default: the "
                   "relational network); placed by relnet unless it holds a placement")
    p.add_argument("--config", metavar="FILE", help="a board configuration written by "
                   "relnet export-config (either format): read it back into a netlist "
                   "and check that")
    add_params(p, LoopSettings, only=("controller",))
    add_profile(p)
    add_json(p)
    p.set_defaults(handler="relnet.cli.check:run_check")

    p = sub.add_parser("export-config", help="write the checked network as the board's "
                       "configuration: CAMs, SRAMs and biases (docs/deploy.md)")
    p.add_argument("--out", required=True, metavar="FILE")
    p.add_argument("--netlist", metavar="FILE", help="netlist JSON (default: the "
                   "relational network); placed by relnet unless it holds a placement")
    p.add_argument("--format", choices=("samna", "json"), default=None,
                   help="samna (samna's own JSON and a layout beside it; needs samna) or "
                        "json (relnet's); default samna where samna imports, else json")
    add_profile(p)
    add_json(p)
    p.set_defaults(handler="relnet.cli.deploy:run_export_config",
                   front="relnet.cli.front:check_output_file")

    p = sub.add_parser("export-netlist", help="write the relational network's netlist "
                       "with its placement")
    p.add_argument("--out", required=True, metavar="FILE")
    add_profile(p)
    add_network(p)
    add_json(p)
    p.set_defaults(handler="relnet.cli.check:run_export",
                   front="relnet.cli.front:check_output_file")


def add_run(sub: Any) -> None:
    closed = [e for e in EXPERIMENTS.values() if e.on_command_line]
    run = sub.add_parser("run", help=f"run an experiment (openloop, "
                         f"{', '.join(e.kind for e in closed)})")
    runs = run.add_subparsers(dest="experiment", metavar="EXPERIMENT")
    _add_openloop(runs)
    for experiment in closed:
        _add_closed_loop(runs, experiment)
    # no experiment named: main() prints this parser's help
    run.set_defaults(handler=None, parser=run)


def _add_openloop(runs: Any) -> None:
    p = runs.add_parser("openloop", help="hold a and b fixed and decode c from C")
    what = p.add_mutually_exclusive_group()
    what.add_argument("--grid", type=int, metavar="N", help="N x N neuron-centred pairs")
    what.add_argument("--random", type=int, metavar="K", help="K random pairs in [0,1]^2")
    p.add_argument("--a", type=float, help="target value in [0, 1] (with --b)")
    p.add_argument("--b", type=float, help="encoder value in [0, 1] (with --a)")
    add_params(p, OpenLoopSettings)
    add_run_common(p)
    p.set_defaults(handler="relnet.cli.run:run_openloop",
                   front="relnet.cli.front:check_openloop")


def _add_closed_loop(runs: Any, experiment: Experiment) -> None:
    """``relnet run KIND``: the run's options, its controller's and plant's, and those
    its schedule declares."""
    p = runs.add_parser(experiment.kind, help=f"closed loop: {experiment.help}")
    add_params(p, LoopSettings, defaults={"duration_s": experiment.duration_s})
    add_control_options(p)
    add_plant_options(p)
    add_params(p, experiment.schedule, prefix=SCHEDULE_PREFIX)
    add_run_common(p)
    p.set_defaults(handler="relnet.cli.run:run_closed", kind=experiment.kind,
                   front="relnet.cli.front:check_closed")


def add_reproduce(sub: Any) -> None:
    p = sub.add_parser("reproduce", help="run every experiment the paper's figures need "
                       "(skipping finished trials), then make every figure and table")
    p.add_argument("--quick", action="store_true", help="1 trial per setting and a small "
                   "ablation: same protocols")
    p.add_argument("--results", default="results", metavar="DIR")
    p.add_argument("--figures", default=None, metavar="DIR",
                   help="where the figures and tables go (default RESULTS/figures; "
                   "--figures figures/ replaces the published ones)")
    p.add_argument("--figures-only", action="store_true", help="simulate nothing, redraw")
    add_profile(p)
    add_params(p, SweepOptions, only=("chips", "workers", "scheduler"))
    add_params(p, LoopSettings, only=("engine",), defaults={"engine": SWEEP_ENGINE})
    p.add_argument("--raw", action="store_true", help="run the closed-loop experiments on "
                   "the chips as they come (by default a mismatched chip is calibrated "
                   "first, kept in RESULTS/calibrations/)")
    add_json(p)
    p.set_defaults(handler="relnet.cli.reproduce:run", front="relnet.cli.front:check_reproduce")


def add_calibrate(sub: Any) -> None:
    p = sub.add_parser("calibrate", help="calibrate a chip from spikes: trim each hidden "
                       "neuron's A and B weights (CAM multiplicities)")
    add_chip(p, "profile", "model", "chip_seed", "mismatch", "dt_ms", "n", "without")
    add_params(p, CalibrationSettings, only=("duration_s", "input_layer", "rest", "rest_s",
                                              "engine"))
    p.add_argument("--save", metavar="FILE", help="write FILE.npz (every choice and rate) "
                   "and FILE.json (the summary)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    add_json(p)
    p.set_defaults(handler="relnet.cli.calibrate:run", front="relnet.cli.front:check_calibrate")


#: ``relnet bench``'s simulated seconds per measurement, and runs per runtime RTF.
BENCH_DURATION_S = 5.0
BENCH_REPEATS = 3


def add_bench(sub: Any) -> None:
    p = sub.add_parser("bench", help="measure simulation speed (wall s per simulated s)")
    p.add_argument("--duration", type=float, default=None, metavar="S",
                   help=f"simulated seconds per measurement (default {BENCH_DURATION_S:g} s; "
                   f"with --realtime, of the paced step: {PACED_S:g} s)")
    p.add_argument("--quick", action="store_true",
                   help="1 s runs, no standalone build and no cold start (for CI)")
    add_dt(p)
    p.add_argument("--repeat", type=int, default=None, metavar="K",
                   help=f"runs per runtime RTF, of which the median is reported (default "
                   f"{BENCH_REPEATS})")
    p.add_argument("--reproduce", action="store_true",
                   help="also time relnet reproduce --quick from an empty results folder "
                   "and empty relnet caches, in a scratch folder (minutes), as it runs "
                   "by default: --dt, --duration and --profile set the other measurements")
    p.add_argument("--realtime", action="store_true",
                   help="measure whether the loop keeps up with the wall clock: the "
                   "latency of an exchange with a plant served over ZeroMQ on loopback, "
                   "and how late the events of a paced step come (--duration S, --dt; "
                   "needs relnet[plants]); on its own, without --quick, --reproduce or "
                   "--repeat")
    p.add_argument("--plant", default=None, metavar="NAME",
                   help="measure what plant NAME (icub, gym:ENV_ID, ...) adds to the "
                   "runtime loop's wall time: the same steps of --duration S (default 10 "
                   "s) with the rotor and with NAME, --repeat K each (default 3); on its "
                   "own, without --quick, --reproduce or --realtime")
    add_profile(p)
    add_json(p)
    # --realtime's and --plant's benches are the plants' own, named as a handler is
    p.set_defaults(handler="relnet.cli.bench:run", realtime_handler="relnet.plants.bench:run",
                   plant_handler="relnet.plants.plant_bench:run")


def add_plant(sub: Any) -> None:
    p = sub.add_parser("plant", help="serve a plant to a loop in another process")
    actions = p.add_subparsers(dest="action", metavar="ACTION")
    serve = actions.add_parser("serve", help="answer a loop's requests over ZeroMQ "
                               "(relnet run KIND --plant tcp://HOST:PORT)")
    add_params(serve, LoopSettings, only=("plant",))
    add_plant_options(serve)
    serve.add_argument("--bind", default=SERVED_ADDRESS, metavar="ADDRESS",
                       help=f"where to listen (default {SERVED_ADDRESS})")
    serve.add_argument("--allow-remote", action="store_true",
                       help="listen on an address that is not this machine's loopback")
    serve.add_argument("--requests", type=int, default=None, metavar="N",
                       help="stop after N requests (default: until interrupted)")
    add_json(serve)
    serve.set_defaults(handler="relnet.plants.serve:run")
    # no action named: main() prints this parser's help
    p.set_defaults(handler=None, parser=p)


def add_cache(sub: Any) -> None:
    p = sub.add_parser("cache", help="list or clear the compiled loop programs "
                       f"(at most {MAX_PROGRAMS} kept)")
    p.add_argument("action", nargs="?", default="list", choices=("list", "clear"),
                   help="list (default) or clear (every program not in use)")
    add_json(p)
    p.set_defaults(handler="relnet.cli.cache:run")
