"""A :class:`~relnet.netlist.hardware_config.HardwareConfig` as samna's own objects,
the host software DYNAP-SE boards are configured with (``pip install "relnet[samna]"``,
samna 0.7.1 on Python 3.10), and back.

samna's ``Dynapse1Configuration`` holds the chips' CAMs, SRAMs and biases; what it has
no place for (the populations' names and placement, the FPGA generators' addresses)
travels beside it as the configuration's layout, in a file of its own
(:func:`layout_path`). Unused CAM entries keep samna's default (core 0, neuron 0, NMDA)
and are not read back: the layout counts the entries in use.
"""
import json
from dataclasses import asdict
from pathlib import Path

from relnet.errors import UsageError
from relnet.netlist.hardware_config import HardwareConfig, from_json
from relnet.storage import write_json_atomic, write_text_atomic

#: samna's synapse types on DYNAP-SE1, by the name the profiles give them.
SYN_TYPES = ("AMPA", "NMDA", "GABA_A", "GABA_B")


def samna_dynapse1():
    """samna's DYNAP-SE1 module, or a UsageError saying how to install it."""
    try:
        import samna.dynapse1 as dynapse1
    except ImportError:
        raise UsageError("--format samna needs samna: pip install \"relnet[samna]\" "
                         "(samna 0.7.1, Python 3.10); --format json needs nothing") from None
    return dynapse1


def layout_path(path: "str | Path") -> Path:
    """The file beside a samna configuration that holds its layout."""
    path = Path(path)
    return path.with_name(path.name + ".layout.json")


def to_samna(config: HardwareConfig) -> object:
    """samna's ``Dynapse1Configuration`` of ``config``."""
    d1 = samna_dynapse1()
    board = d1.Dynapse1Configuration()
    for core in config.cores:
        group = board.chips[core["chip"]].cores[core["core"]].parameter_group
        for name, (coarse, fine) in core["biases"].items():
            group.param_map[name].coarse_value = coarse
            group.param_map[name].fine_value = fine
    for entry in config.neurons:
        neuron = board.chips[entry["chip"]].cores[entry["core"]].neurons[entry["neuron"]]
        synapses = neuron.synapses
        for k, (core, source, kind) in enumerate(entry["cam"]):
            synapses[k].listen_core_id = core
            synapses[k].listen_neuron_id = source
            synapses[k].syn_type = getattr(d1.Dynapse1SynType, kind)
        neuron.synapses = synapses
        neuron.destinations = _destinations(d1, entry, len(neuron.destinations))
    return board


def _destinations(d1, entry, slots):
    """The neuron's SRAM: one entry per target chip; the rest not in use."""
    out = []
    for chip, mask in entry["sram"]:
        dest = d1.Dynapse1Destination()
        dest.target_chip_id, dest.core_mask, dest.virtual_core_id = chip, mask, entry["core"]
        dest.sx, dest.dx, dest.sy, dest.dy = _hops(entry["chip"], chip)
        dest.in_use = True
        out.append(dest)
    while len(out) < slots:
        unused = d1.Dynapse1Destination()
        unused.in_use = False
        out.append(unused)
    return out


def _hops(source, target):
    """``(sx, dx, sy, dy)`` from chip ``source`` to ``target`` on the 2 x 2 board (chip id
    = 2 y + x): the sign (1 = towards lower x or y) and the number of hops on each axis."""
    (sy, sx), (ty, tx) = divmod(source, 2), divmod(target, 2)
    return int(tx < sx), abs(tx - sx), int(ty < sy), abs(ty - sy)


def write(config: HardwareConfig, path: "str | Path") -> None:
    """samna's JSON of ``config`` at ``path`` (samna's ``to_json``), its layout beside it;
    each file written whole or not at all."""
    text = to_samna(config).to_json()
    side = {k: v for k, v in asdict(config).items() if k not in ("cores", "neurons")}
    side["cam_in_use"] = [[n["chip"], n["core"], n["neuron"], len(n["cam"])]
                          for n in config.neurons if n["cam"]]
    write_json_atomic(layout_path(path), {"format": "relnet-samna-layout", **side})
    write_text_atomic(path, text)


def read(path: "str | Path") -> HardwareConfig:
    """The configuration in samna's JSON at ``path`` (read by samna's ``from_json``) and
    its layout."""
    d1 = samna_dynapse1()
    side = _layout(path)
    board = d1.Dynapse1Configuration()
    board.from_json(Path(path).read_text(encoding="utf-8"))
    sites = _sites(side)
    cores = [_core(board, chip, core, side) for chip, core in sorted({s[:2] for s in sites})]
    in_use = {(c, k, n): m for c, k, n, m in side["cam_in_use"]}
    neurons = [_neuron(board, site, in_use.get(site, 0)) for site in sites]
    data = {"format": "relnet-hardware-config", "version": 1, **side,
            "cores": cores, "neurons": neurons}
    return from_json({k: v for k, v in data.items() if k != "cam_in_use"}, str(path))


def _layout(path):
    side = layout_path(path)
    try:
        data = json.loads(side.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise UsageError(f"{path}: no layout beside it ({side}): relnet writes it with "
                         f"the samna configuration") from None
    data.pop("format", None)
    return data


def _sites(side):
    """Every chip neuron the layout places, as (chip, core, neuron id)."""
    sites = set()
    for pop, entries in side["layout"]["placement"].items():
        kind = next(p["kind"] for p in side["layout"]["populations"] if p["name"] == pop)
        if kind != "input":
            sites |= {(e["chip"], e["core"], e["offset"] + k)
                      for e in entries for k in range(e["count"])}
    return sorted(sites)


def _core(board, chip, core, side):
    params = board.chips[chip].cores[core].parameter_group.param_map
    names = {p["name"]: p["params"] for p in side["layout"]["populations"]}
    placed = [names[pop] for pop, entries in side["layout"]["placement"].items()
              if any((e["chip"], e["core"]) == (chip, core) for e in entries)]
    return {"chip": chip, "core": core, "parameter_set": placed[0],
            "biases": {name: [params[name].coarse_value, params[name].fine_value]
                       for name in sorted(params)}}


def _neuron(board, site, in_use):
    """The neuron's first ``in_use`` CAM entries and its SRAM routes in use."""
    chip, core, number = site
    neuron = board.chips[chip].cores[core].neurons[number]
    cam = sorted([s.listen_core_id, s.listen_neuron_id, s.syn_type.name]
                 for s in list(neuron.synapses)[:in_use])
    sram = sorted([d.target_chip_id, d.core_mask] for d in neuron.destinations if d.in_use)
    return {"chip": chip, "core": core, "neuron": number, "cam": cam, "sram": sram}
