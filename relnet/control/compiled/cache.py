"""The closed loop's program structure: what a compiled loop depends on, and its
capacity. The programs are kept in relnet's cache of compiled programs
(:mod:`relnet.chip.program_cache`, whose names this module also offers: ``relnet
cache`` lists and clears them).
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from typing import TYPE_CHECKING

from relnet.chip.program_cache import (CACHE_ENV, MAX_PROGRAMS, SLOTS, building, cache_dir,
                                       claim_slot, copy_built_program, digest, programs,
                                       prune, seed_from_sibling, stamp)
from relnet.control.settings import MAX_DURATION_S
from relnet.params import STRUCTURE, staged

if TYPE_CHECKING:  # the names of annotations only
    from relnet.chip.model import NeuronModel
    from relnet.chip.profiles import Profile
    from relnet.control.settings import LoopSettings

__all__ = ["AS_BUILT", "CACHE_ENV", "MAX_PROGRAMS", "SLOTS", "Structure", "building",
           "cache_dir", "capacity", "claim_slot", "copy_built_program", "digest",
           "programs", "prune", "seed_from_sibling", "stamp"]


@dataclass(frozen=True)
class Structure:
    """What the compiled program depends on; everything else is a run-time argument."""

    n: int
    without: tuple
    dt_ms: float
    #: the longest trial the program runs: a trial stops at its own duration (a run
    #: argument), so every trial up to this long shares one program
    capacity_s: float
    encode_period_s: float
    decode_period_s: float
    profile: str
    trace_rule: str
    #: the profile's and the neuron model's content digests: an edited profile or
    #: model file is another program
    profile_digest: str = ""
    model_digest: str = ""
    #: the controller whose populations the program holds (relnet.network.extensions)
    controller: str = "p"

    @classmethod
    def of(cls, settings: LoopSettings, profile: Profile,
           model: NeuronModel) -> Structure:
        """The structure of ``settings`` on ``profile`` under the neuron ``model``
        (a :class:`~relnet.chip.model.NeuronModel`): every field they declare of stage
        ``structure`` (:func:`relnet.params.staged`), as the program sees it
        (:data:`AS_BUILT`), and the trial's capacity."""
        values = {}
        for name in staged(settings, STRUCTURE):
            value = getattr(settings, name)
            values.update(AS_BUILT[name](settings, profile, model) if name in AS_BUILT
                          else {name: float(value) if isinstance(value, float) else value})
        return cls(capacity_s=capacity(settings.duration_s), **values)

    def key(self) -> str:
        fields = dict(self.__dict__)
        if fields["controller"] == "p":
            del fields["controller"]       # a P program keeps the key it had before
        text = json.dumps(fields, sort_keys=True, default=list)
        return hashlib.sha1(text.encode()).hexdigest()[:12]


#: How the program sees a structure field that is not its value: the profile and the
#: model by name and contents, the ablation in order, the controller as the chip holds
#: its populations (an extension's terms computed off the chip: P).
AS_BUILT = {
    "profile": lambda s, profile, model: {"profile": profile.name,
                                          "profile_digest": profile.digest},
    "model": lambda s, profile, model: {"model_digest": model.digest},
    "without": lambda s, profile, model: {"without": tuple(sorted(s.without))},
    "controller": lambda s, profile, model: {"controller": s.chip_controller()},
}


def capacity(duration_s: float) -> float:
    """The length (s) of the program that runs a trial of ``duration_s``: one program
    for every trial up to :data:`~relnet.control.settings.MAX_DURATION_S`, one of its own
    for a longer one."""
    return float(max(MAX_DURATION_S, duration_s))


