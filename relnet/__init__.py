"""relnet: the DYNAP-SE neuromorphic processor in Brian2, and the spiking relational
network that controls the yaw of a humanoid robot head in closed loop.

The package follows the data flow, one subpackage a room, each importing only from the
rooms before it:

    chip     equations, hardware profiles, mismatch, neuron groups   (relnet.chip)
    netlist  populations and projections, checker, placement         (relnet.netlist)
    network  the relational network, Brian2 builder, encoding,
             calibration                                             (relnet.network)
    control  plant, schedules, P controller, open and closed loops   (relnet.control)
    study    experiments, sweeps, figures, bench                     (relnet.study)
    pid      beyond the paper: spiking I and D terms, an extension
             the core finds by name and does not import              (relnet.pid)
    cli      the ``relnet`` command                                  (relnet.cli)

Below them, ``relnet.errors``, ``relnet.params`` (each run parameter declared once) and
``relnet.storage`` (atomic results, kept files) serve every room.

The names a notebook starts from are here::

    import relnet
    profile = relnet.load_profile("dynapse1_mm10")
    settings = relnet.LoopSettings(kp=50, duration_s=5)
    result = relnet.run_closed_loop(relnet.Step(0.3, 0.85), settings)
    print(result.measures["rise_time_s"])
"""
from relnet.lazy import exports

__version__ = "0.3.0"

_EXPORTS = {
    "DEFAULT_PROFILE": "relnet.chip.profiles",
    "NeuronModel": "relnet.chip.model",
    "Profile": "relnet.chip.profiles",
    "available_profiles": "relnet.chip.profiles",
    "characterise": "relnet.chip.characterise",
    "load_model": "relnet.chip.model",
    "load_profile": "relnet.chip.profiles",
    "make_neuron_group": "relnet.chip.groups",
    "DiscretePursuit": "relnet.control.schedules",
    "LoopResult": "relnet.control.results",
    "LoopSettings": "relnet.control.settings",
    "OpenLoopResult": "relnet.control.openloop",
    "OpenLoopSettings": "relnet.control.settings",
    "Plant": "relnet.control.plant",
    "PlantSettings": "relnet.control.plant",
    "register_plant": "relnet.control.plant",
    "PymunkYaw": "relnet.control.rotor",
    "Rotor": "relnet.control.rotor",
    "Sine": "relnet.control.schedules",
    "Step": "relnet.control.schedules",
    "run_closed_loop": "relnet.control.closed_loop",
    "run_openloop": "relnet.control.openloop",
    "RelnetError": "relnet.errors",
    "UsageError": "relnet.errors",
    "Netlist": "relnet.netlist.netlist",
    "check": "relnet.netlist.checker",
    "place": "relnet.netlist.placement",
    "Calibration": "relnet.network.calibration_record",
    "ChipSettings": "relnet.network.chip_settings",
    "RelationalConfig": "relnet.network.relational",
    "build": "relnet.network.builder",
    "calibrate": "relnet.network.calibration",
    "prepare": "relnet.network.prepare",
    "relational_netlist": "relnet.network.relational",
}
__all__ = list(_EXPORTS)
__getattr__, __dir__ = exports(__name__, _EXPORTS)
