"""Controllers beyond the paper's P, found by name: the seam between the core and the
packages that extend it.

The core (chip -> netlist -> network -> control -> study) runs the paper's P loop and
imports no extension. A controller with other terms is provided by a package that
declares it under the ``relnet.controllers`` entry-point group (``relnet.pid`` declares
``pi``, ``pd`` and ``pid`` in setup.cfg); it is imported only when a run names one of
its controllers. The object it declares is a :class:`ControllerExtension`.
"""
from functools import lru_cache
from importlib import import_module
from importlib.metadata import entry_points
from typing import Any, Dict, Optional, Protocol, Tuple

from relnet.errors import UsageError

#: The entry-point group that names the controllers beyond P.
GROUP = "relnet.controllers"
#: The paper's controller, which the core runs itself.
P = "p"


class ControllerExtension(Protocol):
    """What a package provides for its controllers (each method gets the run's
    settings, whose ``controller`` names one of them)."""

    def populations(self, netlist: Any, profile: Any, controller: str,
                    trim: Optional[str] = None) -> Any:
        """The netlist with the controller's populations added and placed (and the
        trim in file ``trim`` applied)."""

    def kept(self, settings: Any, profile: Any, say: Any, fresh_process: bool,
             progress: bool) -> Any:
        """The settings with what the controller keeps beside a chip's calibration."""

    def runtime_terms(self, settings: Any, built: Any) -> Any:
        """An object whose ``read(t, c)`` returns ``{"i": ..., "d": ...}``."""

    def compiled_terms(self, structure: Any, built: Any, controller: Any) -> Any:
        """The Brian2 objects that feed the compiled controller's ``i_term``/``d_term``."""

    def compiled_arguments(self, readers: Any, netlist: Any, settings: Any) -> Dict:
        """Run arguments of those objects for one trial (``netlist``: the program's)."""


@lru_cache(maxsize=1)
def _declared() -> Dict[str, str]:
    return {ep.name: ep.value for ep in entry_points(group=GROUP)}


def controllers() -> Tuple[str, ...]:
    """Every controller a run can name: P, then those the installed extensions declare."""
    return (P, *sorted(name for name in _declared() if name != P))


def check_controller(name: str) -> str:
    """``name`` if it is one of :func:`controllers`, else a UsageError."""
    if name not in controllers():
        raise UsageError(f"--controller {name!r}: one of {', '.join(controllers())}")
    return name


def extension(name: str) -> Optional[ControllerExtension]:
    """The extension that provides controller ``name`` (imported now), or None for P."""
    if check_controller(name) == P:
        return None
    module, _, attribute = _declared()[name].partition(":")
    return getattr(import_module(module), attribute)
