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
    cli      the ``relnet`` command                                  (relnet.cli)

The names a notebook starts from are here::

    import relnet
    profile = relnet.load_profile("dynapse1_mm10")
    settings = relnet.LoopSettings(kp=50, duration_s=5)
    result = relnet.run_closed_loop(relnet.Step(0.3, 0.85), settings)
    print(result.measures["rise_time_s"])
"""
from relnet.chip import (DEFAULT_PROFILE, NeuronModel, Profile, available_profiles, characterise,
                         load_model, load_profile, make_neuron_group)
from relnet.control import (DiscretePursuit, LoopResult, LoopSettings, OpenLoopResult,
                            OpenLoopSettings, Plant, PymunkYaw, Sine, Step, run_closed_loop,
                            run_openloop)
from relnet.errors import RelnetError, UsageError
from relnet.netlist import Netlist, check, place
from relnet.network import (Calibration, ChipSettings, RelationalConfig, build, calibrate, prepare,
                            relational_netlist)

__version__ = "0.2.0"

__all__ = ["DEFAULT_PROFILE", "NeuronModel", "Profile", "available_profiles",
           "characterise", "load_model", "load_profile", "make_neuron_group",
           "DiscretePursuit", "LoopResult", "LoopSettings", "OpenLoopResult",
           "OpenLoopSettings", "Plant", "PymunkYaw", "Sine", "Step", "run_closed_loop",
           "run_openloop", "RelnetError", "UsageError", "Netlist", "check", "place",
           "Calibration", "ChipSettings", "RelationalConfig", "build", "calibrate",
           "prepare", "relational_netlist"]
