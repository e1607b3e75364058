"""Running closed-loop trials as compiled programs: this process's program, reused for
every trial of its structure."""

from __future__ import annotations

import sys
from typing import Any, Dict, TYPE_CHECKING

import numpy as np

from relnet.chip.device import standalone_generation
from relnet.control.compiled.cache import Structure
from relnet.control.compiled.program import CompiledLoop
from relnet.control.yaw import YawParameters

if TYPE_CHECKING:  # the names of annotations only
    from relnet.chip.model import NeuronModel
    from relnet.chip.profiles import Profile
    from relnet.control.schedules import HeldPairs, Schedule
    from relnet.control.settings import LoopSettings
    from relnet.network.run_chip import RunChip

#: This process's compiled loop (Brian2 has one cpp_standalone device per process).
_CURRENT: Dict[str, Any] = {}


def compiled_loop(structure: Structure, profile: Profile, model: NeuronModel,
                  progress: bool = False) -> CompiledLoop:
    """This process's compiled program of ``structure`` (building it if this is the
    first trial of that structure here; the compiler only redoes what changed)."""
    loop = _CURRENT.get("loop")
    # another program built since (a compiled calibration's) ended this one's device
    if loop is None or loop.structure != structure or loop.generation != standalone_generation():
        if progress:
            print(f"building the compiled loop for trials up to {structure.capacity_s:g} s "
                  f"on {structure.profile} (the first build compiles, about 10 s)",
                  file=sys.stderr, flush=True)
        if loop is not None:
            loop.close()            # another structure: free the old slot
        loop = CompiledLoop(structure, profile, model).compile()
        _CURRENT["loop"] = loop
    return loop


def run_compiled(schedule: Schedule | HeldPairs, settings: LoopSettings, chip: RunChip,
                 progress: bool = True) -> tuple[dict[str, Any], dict[str, Any], float]:
    """Run one closed-loop trial on ``chip`` (a :class:`~relnet.network.run_chip.RunChip`)
    as a compiled program; the standalone twin of
    :func:`relnet.control.runtime_loop.run_runtime`: its series (``series["built"]`` is
    the program's network), its own measures (``build_s``: the time spent generating
    and compiling the program in this call, 0 when it was reused) and the seconds the
    program ran."""
    fresh = _CURRENT.get("loop")
    loop = compiled_loop(Structure.of(settings, chip.profile, chip.model), chip.profile,
                         chip.model, progress=progress)
    build_s = loop.build_s if loop is not fresh else 0.0
    series, run_wall = loop.run(schedule, settings, chip)
    series["built"] = loop.built
    cap = YawParameters().velocity_limit_deg_s
    return series, {"saturated_fraction": float(np.mean(np.abs(series["command"]) > cap)),
                    "build_s": build_s, "program_loop_s": loop.last_loop_s}, run_wall
