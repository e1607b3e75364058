"""Options shared by several ``relnet`` commands, and their checks."""
import os

from relnet.chip.equations import DEFAULT_DT_MS
from relnet.chip.profiles import DEFAULT_PROFILE, available_profiles
from relnet.chip.quantities import require_positive
from relnet.errors import UsageError
from relnet.network.relational import RelationalConfig
from relnet.storage import dumps_strict


def add_profile(p):
    p.add_argument("--profile", default=DEFAULT_PROFILE, metavar="NAME|FILE",
                   help=f"hardware profile: a shipped name ({', '.join(available_profiles())})"
                   f" or a .toml file (default {DEFAULT_PROFILE})")


def add_model(p):
    p.add_argument("--model", metavar="FILE|NAME", help="the neuron's equations from "
                   "FILE, a Python module that sets any of NEURON_EQUATIONS, THRESHOLD, "
                   "RESET, DERIVED, or a shipped model (rockpool: DynapSim's membrane); "
                   "default relnet.chip.equations")


def add_dt(p):
    p.add_argument("--dt", type=float, default=DEFAULT_DT_MS, metavar="MS",
                   help=f"time step in ms (default {DEFAULT_DT_MS:g})")


def add_json(p):
    p.add_argument("--json", action="store_true", help="print one JSON object (strict: "
                   "an undefined measure is null)")


def add_network(p):
    p.add_argument("--n", type=int, default=16, help="values per input population "
                   "(default 16, the paper's)")
    p.add_argument("--without", default="", metavar="LIST",
                   help="comma-separated counter-measures to switch off: twin, hprime, "
                   "lateral_h, lateral_c, direction")


def add_run_common(p):
    """The options of every ``relnet run`` experiment."""
    add_profile(p)
    add_model(p)
    p.add_argument("--no-mismatch", action="store_true",
                   help="switch device mismatch off (it is on for dynapse profiles)")
    p.add_argument("--seed", type=int, default=1, help="seed of the Poisson noise (and of "
                   "the chip's mismatch unless --chip-seed is given), 0 to 2**32 - 1")
    p.add_argument("--chip-seed", type=int, default=None, help="seed of the device mismatch, "
                   "0 to 2**32 - 1")
    add_dt(p)
    p.add_argument("--save", metavar="DIR", help="write spikes, decoded values and "
                   "parameters (JSON + npz) into DIR")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--calibrate", action="store_true", help="calibrate the chip first: "
                   "trim each hidden neuron's input weights from its spikes (relnet "
                   "calibrate; runtime engine) and do not keep it. Without it (and without "
                   "--raw or --calibration) a mismatched chip is calibrated on first use "
                   "and kept in the user cache")
    p.add_argument("--raw", action="store_true", help="run the chip uncalibrated, as it "
                   "comes (no calibration on first use)")
    p.add_argument("--calibration", metavar="FILE", help="run on the chip as calibrated in "
                   "FILE (made by relnet calibrate --save FILE); with --calibrate, measure "
                   "and write FILE unless it exists")
    add_json(p)


def network_config(args):
    """The RelationalConfig of ``--n`` and ``--without``."""
    without = tuple(w.strip() for w in args.without.split(",") if w.strip())
    return RelationalConfig(n=args.n, without=without)


def time_step(value):
    """``--dt`` in ms: a finite number in (0, 1]."""
    dt = require_positive(value, "--dt")
    if dt > 1.0:
        raise UsageError(f"--dt {value}: at most 1 ms (the synaptic and membrane time "
                         f"constants are a few ms)")
    return dt


def workers(value):
    """``--workers``: default one per core."""
    if value is None:
        return max(1, os.cpu_count() or 1)
    if value < 1:
        raise UsageError(f"--workers {value}: must be at least 1")
    return value


def print_json(data):
    """Print ``data`` as one line of strict JSON."""
    print(dumps_strict(data))


def report(args, data, table, note=None):
    """Print ``data`` as one line of strict JSON with ``--json``, else the readable
    ``table`` and then ``note`` (where something was written); return exit code 0."""
    if args.json:
        print_json(data)
    else:
        print(table)
        if note:
            print(note)
    return 0
