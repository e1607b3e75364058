"""``relnet neuron``: one neuron of a profile, under its equations or a user's."""
from relnet.chip.characterise import characterise, plot
from relnet.chip.groups import parse_overrides
from relnet.chip.model import load_model
from relnet.chip.profiles import load_profile
from relnet.cli.options import add_dt, add_json, add_model, add_profile, print_json, time_step


def add_parser(sub):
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
    p.set_defaults(handler=run)


def run(args):
    dt = time_step(args.dt)
    profile = load_profile(args.profile)
    model = load_model(args.model)
    overrides = parse_overrides(args.set, profile)
    result = characterise(profile, overrides, dt_ms=dt, model=model)
    if args.plot:
        plot(result, args.plot)
    if args.json:
        print_json(result.to_json())
        return 0
    print(result.table(args.set))
    if args.plot:
        print(f"\nfigure written to {args.plot}")
    return 0
