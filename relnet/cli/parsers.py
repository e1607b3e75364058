"""The parser of every ``relnet`` sub-command, one builder each.

Only light modules are imported here, so that ``relnet --help`` and a mistyped option
answer at once; each command's handler is named as ``"module:function"`` and imported by
:func:`relnet.cli.main.main` when it runs.
"""
import argparse

from relnet.chip.profiles import DEFAULT_PROFILE
from relnet.cli.options import add_dt, add_json, add_model, add_network, add_profile, add_run_common
from relnet.control.compiled.cache import MAX_PROGRAMS

#: The closed-loop experiments of ``relnet run``.
CLOSED_LOOPS = (("step", "step response"),
                ("dtp", "discrete target pursuit (0.3, 0.85 at 10 s, 0.3 at 16 s)"),
                ("sine", "sinusoidal pursuit"))


class _Parser(argparse.ArgumentParser):
    """A parser whose usage errors are one line, naming the option and the value, and
    pointing at ``--help`` (argparse's own prints the whole usage first)."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def build_parser():
    """Return the argument parser of every sub-command."""
    parser = _Parser(
        prog="relnet", description="DYNAP-SE in Brian2 and the spiking relational "
        "network that controls a robot head in closed loop.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for add in (add_neuron, add_check_and_export, add_run, add_reproduce, add_calibrate,
                add_bench, add_cache):
        add(sub)
    return parser


def add_neuron(sub):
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
    p.set_defaults(handler="relnet.cli.neuron:run")


def add_check_and_export(sub):
    p = sub.add_parser("check", help="check that a netlist fits the chip; list every "
                       "violation")
    p.add_argument("--netlist", metavar="FILE", help="netlist JSON (default: the "
                   "relational network); placed by relnet unless it holds a placement")
    p.add_argument("--controller", default="p", metavar="NAME",
                   help="with the I and D populations of this controller: p (default), "
                   "pi, pd or pid")
    add_profile(p)
    add_json(p)
    p.set_defaults(handler="relnet.cli.check:run_check")

    p = sub.add_parser("export-netlist", help="write the relational network's netlist "
                       "with its placement")
    p.add_argument("--out", required=True, metavar="FILE")
    add_profile(p)
    add_network(p)
    p.set_defaults(handler="relnet.cli.check:run_export")


def add_controller(p):
    """``--controller``, ``--ki``, ``--kd``, ``--terms``: the closed loops' controller."""
    p.add_argument("--controller", default="p", metavar="NAME",
                   help="p (default, the paper's), pi, pd or pid: the I and D terms are "
                   "populations on the chip reading C (docs/pid.md)")
    p.add_argument("--ki", type=float, default=None,
                   help="integral gain, per unit of the I term (default 5; pi, pid)")
    p.add_argument("--kd", type=float, default=None,
                   help="derivative gain, per unit of the D term (default 30; pd, pid)")
    p.add_argument("--terms", default="spiking", metavar="SOURCE",
                   help="spiking (default: the chip's I and D populations) or reference "
                   "(an ideal integral and difference of the decoded c, computed in "
                   "Python: what the spiking terms cost; runtime engine)")


def add_run(sub):
    run = sub.add_parser("run", help="run an experiment (openloop, step, dtp, sine)")
    runs = run.add_subparsers(dest="experiment", metavar="EXPERIMENT")
    _add_openloop(runs)
    for kind, text in CLOSED_LOOPS:
        _add_closed_loop(runs, kind, text)
    # no experiment named: main() prints this parser's help
    run.set_defaults(handler=None, parser=run)


def _add_openloop(runs):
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
    add_run_common(p)
    add_network(p)
    p.set_defaults(handler="relnet.cli.run:run_openloop")


def _add_closed_loop(runs, kind, text):
    p = runs.add_parser(kind, help=f"closed loop: {text}")
    p.add_argument("--kp", type=float, default=100.0, help="proportional gain (default 100)")
    p.add_argument("--tau", type=float, default=0.75, metavar="S",
                   help="decoder trace time constant in s (default 0.75)")
    p.add_argument("--duration", type=float, default=None, metavar="S",
                   help="simulated seconds (default: step 41, dtp 26, sine 36)")
    p.add_argument("--long-run", action="store_true", help="allow a --duration above "
                   "3600 s simulated")
    p.add_argument("--disturbance", type=float, default=0.0, metavar="DEG_S",
                   help="a velocity offset (deg/s) added to the command, as a motor "
                   "offset would, from --disturbance-from on (default 0: none)")
    p.add_argument("--disturbance-from", type=float, default=None, metavar="S",
                   help="when the disturbance starts (s; default: the step's onset)")
    p.add_argument("--load-torque", type=float, default=0.0, metavar="N_M",
                   help="a constant torque on the head (N m, + towards +yaw) from "
                   "--disturbance-from on; the motor becomes a finite velocity loop "
                   "(default 0: none)")
    p.add_argument("--friction", type=float, default=0.0, metavar="N_M",
                   help="the joint's Coulomb friction (N m; default 0: none)")
    add_controller(p)
    p.add_argument("--rmse-window", type=float, default=40.0, metavar="S",
                   help="the RMSE is over the S seconds after the onset (default 40, the "
                   "paper's for the step)")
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
    p.add_argument("--trace-rule", default="paper", metavar="RULE",
                   help="how C's traces decay: paper (default; Eq. 2 read literally: "
                   "each read decays a trace by the time since its neuron's last spike) "
                   "or exponential (a trace that jumps at each spike and decays with tau)")
    add_run_common(p)
    add_network(p)
    p.set_defaults(handler="relnet.cli.run:run_closed", kind=kind)


def add_reproduce(sub):
    p = sub.add_parser("reproduce", help="run every experiment the paper's figures need "
                       "(skipping finished trials), then make every figure and table")
    p.add_argument("--quick", action="store_true", help="1 trial per setting and a small "
                   "ablation: same protocols, under 15 minutes on 2 cores")
    p.add_argument("--workers", type=int, default=None, help="parallel processes "
                   "(default: one per core)")
    p.add_argument("--results", default="results", metavar="DIR")
    p.add_argument("--figures", default=None, metavar="DIR",
                   help="where the figures and tables go (default RESULTS/figures; "
                   "--figures figures/ replaces the published ones)")
    p.add_argument("--profile", default=DEFAULT_PROFILE, metavar="NAME|FILE",
                   help=f"chip of the closed-loop experiments (default {DEFAULT_PROFILE})")
    p.add_argument("--figures-only", action="store_true", help="simulate nothing, redraw")
    p.add_argument("--chips", type=int, default=1, help="chips (mismatch seeds 1..N) of the "
                   "closed-loop experiments, each calibrated (default 1; the published "
                   "figures: 3)")
    p.add_argument("--raw", action="store_true", help="run the closed-loop experiments on "
                   "the chip uncalibrated (by default a mismatched chip is calibrated "
                   "first, kept in RESULTS/calibrations/)")
    p.add_argument("--engine", default="runtime", metavar="ENGINE",
                   help="closed loop on runtime (default, the reference) or standalone "
                   "(compiled, ~7x faster; the open-loop ablation stays on runtime); the "
                   "figures show that engine's trials")
    p.add_argument("--scheduler", metavar="ADDRESS", help="run the trials on a "
                   "dask.distributed cluster (e.g. tcp://10.0.0.5:8786) instead of local "
                   "processes; needs pip install 'relnet[cluster]'")
    p.set_defaults(handler="relnet.cli.reproduce:run")


def add_calibrate(sub):
    p = sub.add_parser("calibrate", help="calibrate a chip from spikes: trim each hidden "
                       "neuron's A and B weights (CAM multiplicities)")
    add_profile(p)
    add_model(p)
    p.add_argument("--chip-seed", type=int, default=1, help="seed of the device mismatch "
                   "(default 1)")
    p.add_argument("--no-mismatch", action="store_true", help="calibrate the nominal chip")
    p.add_argument("--duration", type=float, default=2.0, metavar="S",
                   help="counting window per weight setting (default 2)")
    p.add_argument("--input-layer", action="store_true",
                   help="also trim each A and B neuron's weight from its generator")
    add_dt(p)
    p.add_argument("--save", metavar="FILE", help="write FILE.npz (every choice and rate) "
                   "and FILE.json (the summary)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    add_network(p)
    add_json(p)
    p.set_defaults(handler="relnet.cli.calibrate:run")


def add_bench(sub):
    p = sub.add_parser("bench", help="measure simulation speed (wall s per simulated s)")
    p.add_argument("--duration", type=float, default=5.0, metavar="S",
                   help="simulated seconds per measurement (default 5)")
    p.add_argument("--quick", action="store_true",
                   help="1 s runs, no standalone build and no cold start (for CI)")
    add_dt(p)
    p.add_argument("--repeat", type=int, default=3, metavar="K",
                   help="runs per runtime RTF, of which the median is reported (default 3)")
    add_json(p)
    p.set_defaults(handler="relnet.cli.bench:run")


def add_cache(sub):
    p = sub.add_parser("cache", help="list or clear the compiled loop programs "
                       f"(at most {MAX_PROGRAMS} kept)")
    p.add_argument("action", nargs="?", default="list", choices=("list", "clear"),
                   help="list (default) or clear (every program not in use)")
    add_json(p)
    p.set_defaults(handler="relnet.cli.cache:run")
