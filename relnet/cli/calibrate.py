"""``relnet calibrate``: trim a mismatched chip's weights from its spikes."""
from relnet.chip.model import load_model
from relnet.chip.profiles import load_profile
from relnet.chip.quantities import require_positive
from relnet.cli.options import (add_dt, add_json, add_model, add_network, add_profile,
                                network_config, print_json, time_step)
from relnet.network.calibration import CalibrationSettings, calibrate
from relnet.network.calibration_record import Calibration
from relnet.network.chip_settings import placed_netlist


def add_parser(sub):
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
    p.set_defaults(handler=run)


def run(args):
    profile = load_profile(args.profile)
    model = load_model(args.model)
    cfg = CalibrationSettings(duration_s=require_positive(args.duration, "--duration"),
                              input_layer=args.input_layer)
    net = placed_netlist(profile, network_config(args))
    seed = profile.mismatch_seed(args.chip_seed, not args.no_mismatch)
    result = calibrate(net, profile, seed, cfg, dt_ms=time_step(args.dt),
                       progress=not args.quiet, model=model)
    if args.save:
        result.save(args.save)
    if args.json:
        print_json(result.to_json())
        return 0
    print(result.table())
    if args.save:
        saved = Calibration.file(args.save)
        print(f"\n  saved to {saved} and {saved.with_suffix('.json')}")
    return 0
