"""The plant: what the closed loop drives, and the plants a run can name.

The loop only talks to a :class:`Plant`: read the normalised position, command a
velocity, advance time. A run names its plant by a :class:`PlantSettings`: the plant's
own parameters, each a declared run parameter (:func:`relnet.params.param`), and how to
make the plant. The rotor (:mod:`relnet.control.rotor`, the iCub head's yaw joint as a
pymunk rotor) is the default. Another plant is a :class:`PlantSettings` subclass with a
``name``, declared under the ``relnet.plants`` entry-point group of its package
(``lag = mypackage.plants:Lag``) or registered at run time with :func:`register_plant`;
``--plant NAME`` then picks it, and its options appear beside the run's, as Brian2 finds
a device by its name.

The compiled engine has plants as Brian2 equations; a plant without them
(:attr:`PlantSettings.equations` False) runs on the runtime engine only.
"""
import argparse
import warnings
from abc import ABC, abstractmethod
from dataclasses import dataclass, fields, replace
from functools import lru_cache
from importlib import import_module
from importlib.metadata import entry_points
from collections.abc import Mapping
from typing import Any, ClassVar, Dict, List, Optional, Tuple, Type

from relnet.errors import UsageError
from relnet.params import (Declared, add_params, check_declared, declared, given_options,
                           settings_from)

#: The entry-point group that names the plants beyond the built-in ones.
GROUP = "relnet.plants"
#: Where ``relnet plant serve`` listens, and a ``tcp`` plant is looked for, by default.
SERVED_ADDRESS = "tcp://127.0.0.1:5555"
#: The plant a run drives when it names none.
DEFAULT_PLANT = "rotor"
#: The plants relnet ships, by name: ``module:class``, imported when first named.
BUILTIN = {DEFAULT_PLANT: "relnet.control.rotor:Rotor"}


class Plant(ABC):
    """What the closed loop needs from a joint."""

    @abstractmethod
    def position(self) -> float:
        """Encoder reading, normalised to [0, 1]."""

    @abstractmethod
    def command(self, velocity_deg_s: float) -> None:
        """Set the commanded joint velocity (deg/s); it holds until the next command."""

    @abstractmethod
    def advance(self, dt_s: float) -> None:
        """Advance the plant by ``dt_s`` seconds under the current command."""

    def attach(self, built: Any) -> None:
        """Called once with the trial's network before it runs (a
        :class:`~relnet.network.builder.Built`): a plant driven by the chip's own spikes
        (the pointers' pulses, :mod:`relnet.pfm`) reads them from ``built.spikes`` as
        it advances. Nothing for a plant driven by the command."""

    def state(self) -> Dict[str, float]:
        """Return a dict of the plant's state for the results (angle, velocity, ...)."""
        return {}

    def saturated_fraction(self) -> float:
        """The fraction of commands the plant had to limit (0 for a plant without a
        limit)."""
        return 0.0

    def close(self) -> None:
        """Let the plant go when its trial ends, by any path (the run finished, an
        error, an interrupt): a real joint stops, a socket or an environment closes.
        Called once by the loop for a plant it made; nothing for a simulated joint."""


@dataclass(frozen=True)
class PlantSettings(Declared, ABC):
    """A plant's parameters and how to make it: subclass it (a frozen dataclass), name
    it, declare each parameter with :func:`relnet.params.param` and implement
    :meth:`make`.

    Attributes
    ----------
    name : str
        What ``--plant`` calls it (a class attribute).
    equations : bool
        Whether the compiled engine has this plant as Brian2 equations (a class
        attribute; the rotor's only).
    limited : str
        What :meth:`Plant.saturated_fraction` is the fraction of, as a run's table
        says it (a class attribute).
    """

    name: ClassVar[str] = ""
    equations: ClassVar[bool] = False
    limited: ClassVar[str] = "commands the plant limited"

    def __post_init__(self) -> None:
        check_declared(self)

    @abstractmethod
    def make(self, start: float, schedule: Any) -> Plant:
        """The plant of one trial, at normalised position ``start``, for ``schedule``
        (the target a(t); its ``onset_s`` is when a step or pursuit begins)."""

    def notes(self) -> List[str]:
        """What a run header says of these settings (nothing for their defaults)."""
        return []

    def compiled_values(self, schedule: Any) -> Dict[str, Any]:
        """The compiled program's run arguments of this plant for ``schedule``, by the
        name of its equations' parameter: a plant with ``equations`` gives them."""
        raise NotImplementedError(f"plant {self.name!r} has no equations for the compiled "
                                  f"engine")

    def __str__(self) -> str:
        # what --plant says and --help shows as the default: the plant's name
        return self.name


_REGISTERED: Dict[str, Type[PlantSettings]] = {}


@lru_cache(maxsize=1)
def _declared() -> Dict[str, str]:
    return {**{ep.name: ep.value for ep in entry_points(group=GROUP)}, **BUILTIN}


def register_plant(cls: Type[PlantSettings]) -> Type[PlantSettings]:
    """Make ``cls`` a plant a run can name, as its entry point would (usable as a
    decorator). Its name and its parameters' flags and field names must be its own."""
    if not (isinstance(cls, type) and issubclass(cls, PlantSettings) and cls.name):
        raise TypeError(f"{cls!r}: a plant is a PlantSettings subclass with a name")
    others = [plant_class(other) for other in plant_names() if other != cls.name]
    taken = {(name, p.flag) for other in others for name, p, _ in declared(other)}
    clash = [p.flag for name, p, _ in declared(cls)
             if any(name == n or p.flag == f for n, f in taken)]
    if clash:
        raise TypeError(f"plant {cls.name!r}: {', '.join(clash)} already belong to "
                        f"another plant")
    _REGISTERED[cls.name] = cls
    return cls


def plant_names() -> Tuple[str, ...]:
    """Every plant a run can name: the default, then the others by name."""
    names = set(_declared()) | set(_REGISTERED)
    return (DEFAULT_PLANT, *sorted(names - {DEFAULT_PLANT}))


def plant_class(name: str) -> Type[PlantSettings]:
    """The :class:`PlantSettings` subclass of plant ``name`` (imported now), or a
    UsageError naming the plants there are."""
    if name in _REGISTERED:
        return _REGISTERED[name]
    if name not in _declared():
        raise UsageError(f"--plant {name!r}: one of {', '.join(plant_names())}")
    module, _, attribute = _declared()[name].partition(":")
    cls = getattr(import_module(module), attribute)
    _REGISTERED[name] = cls
    return cls


def split_plant(text: str) -> Tuple[str, Optional[str]]:
    """``--plant``'s value as (plant, address): a plant's name alone; ``NAME:ADDRESS``
    (``gym:relnet/HeadYaw-v0``); or an address whose scheme is a plant's name, whole
    (``tcp://127.0.0.1:5555``). An addressed plant has a field ``address``."""
    if ":" not in text or text in plant_names():
        return text, None
    if "://" in text:
        return text.split("://", 1)[0], text
    name, _, address = text.partition(":")
    return name, address


def _addressed(cls: Type[PlantSettings], name: str, address: Optional[str],
               values: Dict[str, Any]) -> Dict[str, Any]:
    """``values`` with ``address``, or a UsageError if plant ``name`` takes none."""
    if address is None:
        return values
    if "address" not in {f.name for f in fields(cls)}:
        raise UsageError(f"--plant {name}:{address}: plant {name!r} takes no address")
    return {**values, "address": address}


def plant_of(name: str, values: Optional[Dict[str, Any]] = None) -> PlantSettings:
    """Plant ``name``'s settings (``NAME:ADDRESS`` for an addressed one,
    :func:`split_plant`) from ``values`` (its fields by name; another's are refused,
    naming them)."""
    name, address = split_plant(name)
    cls = plant_class(name)
    values = _addressed(cls, name, address, dict(values or {}))
    own = {f.name for f in fields(cls)}
    unknown = sorted(set(values) - own)
    if unknown:
        raise UsageError(f"--plant {name}: it has no parameter {', '.join(unknown)} "
                         f"(it has {', '.join(sorted(own)) or 'none'})")
    return cls(**values)


def recorded_plant(data: Mapping[str, Any]) -> PlantSettings:
    """The plant a run's recorded settings name (``data["plant"]``, the rotor in records
    older than the choice), from its fields among ``data``'s."""
    cls = plant_class(data.get("plant") or DEFAULT_PLANT)
    return cls(**{f.name: data[f.name] for f in fields(cls) if f.name in data})


#: What the plants' options are read into (``args.plant_friction_n_m``, ...).
OPTION_PREFIX = "plant_"


def check_plants_apart() -> None:
    """Refuse two plants that declare a parameter of one name or flag: their options
    would share a destination, and one plant's default would be the other's (a
    TypeError naming both, for the plant's author)."""
    owner: Dict[str, str] = {}
    for name in plant_names():
        for field_name, p, _ in declared(plant_class(name)):
            for key in (field_name, p.flag):
                if owner.setdefault(key, name) != name:
                    raise TypeError(f"plants {owner[key]!r} and {name!r} both declare "
                                    f"{key}: name it for the plant")


def add_plant_options(parser: argparse.ArgumentParser) -> None:
    """The options of every plant's parameters (``--plant`` itself is the run's)."""
    check_plants_apart()
    for name in plant_names():
        add_params(parser, plant_class(name), prefix=OPTION_PREFIX)


def plant_from_options(args: argparse.Namespace) -> PlantSettings:
    """The plant ``args.plant`` names, from its options; another plant's option given
    is refused, naming it and its plant."""
    chosen, address = (split_plant(args.plant) if isinstance(args.plant, str)
                       else (args.plant.name, None))
    cls = plant_class(chosen)
    for other in plant_names():
        for p in given_options(plant_class(other), args, OPTION_PREFIX) if other != chosen else ():
            raise UsageError(f"{p.flag} is an option of --plant {other}, not of "
                             f"--plant {chosen}")
    settings = settings_from(cls, args, prefix=OPTION_PREFIX)
    return replace(settings, **_addressed(cls, chosen, address, {}))


#: Names this module held before the rotor had a module of its own.
_MOVED = ("PymunkYaw", "YawParameters", "PLANT_MODEL", "PLANT_STEP", "plant_namespace",
          "servo_values", "NO_FRICTION")


def __getattr__(name: str) -> Any:
    if name in _MOVED:
        warnings.warn(f"relnet.control.plant.{name} is relnet.control.rotor.{name}",
                      DeprecationWarning, stacklevel=2)
        return getattr(import_module("relnet.control.rotor"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
