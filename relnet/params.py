"""One declaration per run parameter: default, unit, allowed range, help and the flag.

A settings field (:class:`~relnet.network.chip_settings.ChipSettings`,
:class:`~relnet.control.settings.LoopSettings`, a schedule) is declared with
:func:`param`, in the manner of Brian2's preferences: the declaration carries the
default, what the value means, what it may be and the command-line flag that sets it.
From it the command line and the experiment scripts build their options, and
:func:`check_declared`
checks a settings object, naming the flag in its message; :func:`add_params` builds
the command-line options of a settings class and :func:`settings_from` reads them back.
Adding a run parameter is its declaration plus the code that uses it.
"""

from __future__ import annotations

import argparse
import math
from dataclasses import dataclass, field, fields, is_dataclass
from typing import Any, Callable, Dict, Iterable, Iterator, Optional, Tuple

from relnet.errors import UsageError

#: Where a declared parameter acts (:attr:`Param.stage`).
STRUCTURE, RUN, PLANT, STUDY = "structure", "run", "plant", "study"
STAGES = (STRUCTURE, RUN, PLANT, STUDY)


@dataclass(frozen=True)
class Param:
    """What a settings field is and may be.

    Attributes
    ----------
    flag : str
        The command-line option that sets it (``"--kp"``); ``aliases`` are deprecated
        spellings still accepted.
    help : str
        One phrase for ``--help``; the default and unit are appended from the declaration.
    kind : type
        ``float``, ``int``, ``str``, ``bool`` or ``tuple`` (a comma-separated list).
    unit : str
        The unit of a number (``"s"``, ``"deg/s"``), empty for a pure number.
    low, high : float, optional
        The allowed range; ``low_open`` excludes ``low`` itself (a value > ``low``).
    choices : tuple of str
        The allowed values of a ``str`` (or of each item of a ``tuple``).
    optional : bool
        ``None`` is allowed (it means what ``help`` says).
    negate : bool
        A ``bool`` set off by its flag (``--no-mismatch`` sets ``mismatch`` False).
    metavar : str, optional
        The value's name in ``--help``.
    shorthands : tuple of (flag, value, help)
        Flags that set the field to one value (``--raw`` for ``--calibration raw``).
    stage : str
        Where the value acts (:data:`STAGES`): ``structure``, what a compiled program
        is built from (its cache key, :class:`relnet.control.compiled.cache.Structure`);
        ``run``, an argument of one trial; ``plant``, the plant's; ``study``, how trials
        are run and measured, not what one simulates.
    """

    flag: str
    help: str
    kind: type = float
    unit: str = ""
    low: Optional[float] = None
    high: Optional[float] = None
    low_open: bool = False
    choices: Tuple[str, ...] = ()
    optional: bool = False
    negate: bool = False
    metavar: Optional[str] = None
    aliases: Tuple[str, ...] = ()
    shorthands: Tuple[Tuple[str, Any, str], ...] = ()
    stage: str = "run"

    def __post_init__(self) -> None:
        if self.stage not in STAGES:
            raise ValueError(f"{self.flag}: stage {self.stage!r}, not one of {STAGES}")

    def range_text(self) -> str:
        """The allowed values, as a message says them."""
        if self.choices:
            return "one of " + ", ".join(self.choices)
        unit = f" {self.unit}" if self.unit else ""
        shown = (lambda x: f"{int(x)}") if self.kind is int else (lambda x: f"{x:g}")
        low = None if self.low is None else shown(self.low)
        high = None if self.high is None else shown(self.high)
        what = "a whole number" if self.kind is int else "a number"
        if low is not None and high is not None:
            if self.low_open:
                return f"{what} above {low}, at most {high}{unit}"
            return f"{what} from {low} to {high}{unit}"
        if low is not None:
            return f"{what} {'>' if self.low_open else '>='} {low}{unit}"
        if high is not None:
            return f"{what} <= {high}{unit}"
        return f"a finite {what[2:]}"

    def check(self, value: Any) -> Any:
        """Return ``value`` as this parameter's kind, or raise a UsageError naming the
        flag, the value and what is allowed."""
        if (value is None and self.optional) or self.kind is object:
            return value
        if self.kind is bool:
            return bool(value)
        if self.kind is tuple:
            items = tuple(v.strip() for v in value.split(",") if v.strip()) \
                if isinstance(value, str) else tuple(value)
            bad = [v for v in items if self.choices and v not in self.choices]
            if bad:
                raise UsageError(f"{self.flag} {','.join(map(str, bad))}: unknown; "
                                 f"{self.range_text()}")
            return items
        if self.kind is str:
            if not isinstance(value, str) or (self.choices and value not in self.choices):
                raise UsageError(f"{self.flag} {value!r}: {self.range_text()}")
            return value
        return self._number(value)

    def _number(self, value: Any) -> float:
        try:
            number = self.kind(value)
        except (TypeError, ValueError, OverflowError):
            raise UsageError(f"{self.flag} {value!r}: {self.range_text()}") from None
        if (isinstance(value, bool) or not math.isfinite(number)
                or (self.kind is int and number != value)):
            raise UsageError(f"{self.flag} {value!r}: {self.range_text()}")
        below = self.low is not None and (number <= self.low if self.low_open
                                          else number < self.low)
        above = self.high is not None and number > self.high
        if below or above:
            raise UsageError(f"{self.flag} {value!r}: {self.range_text()}")
        return number

    def help_text(self, default: Any) -> str:
        """``help`` with the default appended, for ``--help``."""
        if self.kind is bool or default is None or default == "" or "(default" in self.help:
            return self.help
        shown = ",".join(default) if self.kind is tuple else f"{default:g}" \
            if isinstance(default, float) else str(default)
        if self.kind is tuple and not default:
            return self.help
        unit = f" {self.unit}" if self.unit and self.kind is not str else ""
        return f"{self.help} (default {shown}{unit})"


def param(default: Any, flag: str, help: str, **what: Any) -> Any:
    """A dataclass field declared as a run parameter (:class:`Param`'s attributes as
    keywords)."""
    factory = None
    if isinstance(default, (list, dict, set)):
        factory, default = (lambda d=default: type(d)(d)), None
    declared = Param(flag=flag, help=help, **what)
    if factory is not None:
        return field(default_factory=factory, metadata={"param": declared})
    return field(default=default, metadata={"param": declared})


def declared(cls_or_obj: Any) -> Iterator[Tuple[str, Param, Any]]:
    """``(field name, Param, default)`` of every declared field, in order."""
    if not is_dataclass(cls_or_obj):
        raise TypeError(f"{cls_or_obj!r} is not a dataclass")
    for f in fields(cls_or_obj):
        if "param" in f.metadata:
            default = f.default_factory() if callable(f.default_factory) else f.default
            yield f.name, f.metadata["param"], default


def declaration(cls_or_obj: Any, name: str) -> Param:
    """The :class:`Param` of field ``name``."""
    for field_name, p, _ in declared(cls_or_obj):
        if field_name == name:
            return p
    raise KeyError(f"{name!r} is not a declared parameter of {cls_or_obj!r}")


def default_of(cls_or_obj: Any, name: str) -> Any:
    """The declared default of field ``name`` (for a spec that takes it as its own)."""
    for field_name, _, default in declared(cls_or_obj):
        if field_name == name:
            return default
    raise KeyError(f"{name!r} is not a declared parameter of {cls_or_obj!r}")


def flag_of(cls_or_obj: Any, name: str) -> str:
    """The command-line flag that sets field ``name`` (for messages)."""
    return declaration(cls_or_obj, name).flag


def staged(cls_or_obj: Any, stage: str) -> Tuple[str, ...]:
    """The names of the declared fields of ``stage``, in order."""
    return tuple(name for name, p, _ in declared(cls_or_obj) if p.stage == stage)


def check_declared(obj: Any, skip: Callable[[str], bool] = lambda name: False) -> None:
    """Check (and coerce to their kinds) every declared field of ``obj`` in place,
    except those ``skip(name)`` leaves to the object's own checks."""
    for name, p, _ in declared(obj):
        if not skip(name):
            object.__setattr__(obj, name, p.check(getattr(obj, name)))


def add_params(parser: argparse.ArgumentParser, cls: Any, only: Optional[Iterable[str]] = None,
               defaults: Optional[Dict[str, Any]] = None, prefix: str = "") -> None:
    """Add to ``parser`` the option of each declared field of ``cls`` (of ``only``, if
    given), its dest the field's name after ``prefix``; ``defaults`` replaces a field's
    default for this command (the duration of each experiment)."""
    defaults = defaults or {}
    wanted = None if only is None else set(only)
    for name, p, default in declared(cls):
        if wanted is None or name in wanted:
            _add_option(parser, prefix + name, p, defaults.get(name, default),
                        metavar=p.metavar or name.upper())


def _add_option(parser: argparse.ArgumentParser, dest: str, p: Param, default: Any,
                metavar: str | None = None) -> None:
    names = (p.flag, *p.aliases)
    helped = p.help_text(default)
    if p.aliases:
        helped += f" ({', '.join(p.aliases)}: the former spelling)"
    if p.kind is bool:
        action = "store_false" if p.negate else "store_true"
        parser.add_argument(*names, dest=dest, action=action, help=helped)
        return
    kind = p.kind if p.kind in (int, float) else str
    # a shorthand and the flag it stands for set one field: one of them, not both
    where = parser.add_mutually_exclusive_group() if p.shorthands else parser
    # the value's name is the field's, not the prefixed dest's
    where.add_argument(*names, dest=dest, type=kind, default=default, help=helped,
                       metavar=metavar)
    for flag, value, text in p.shorthands:
        where.add_argument(flag, dest=dest, action="store_const", const=value, help=text)


def given_options(cls: Any, args: argparse.Namespace, prefix: str = "") -> Iterator[Param]:
    """The declared options of ``cls`` that ``args`` holds at another value than the
    default: given on the command line (for refusing them where they do nothing)."""
    for name, p, default in declared(cls):
        if getattr(args, prefix + name, default) != default:
            yield p


class Declared:
    """What settings made of declared fields share: their values and their flags (a
    mixin of a dataclass whose fields are declared with :func:`param`)."""

    def values(self) -> Dict[str, Any]:
        """Every field, by name."""
        return {f.name: getattr(self, f.name) for f in fields(self)}  # type: ignore[arg-type]

    def flag(self, name: str) -> str:
        """The command-line flag that sets field ``name`` (for messages)."""
        return flag_of(self, name)


def settings_from(cls: Any, args: argparse.Namespace, prefix: str = "", **fixed: Any) -> Any:
    """``cls`` built from the options :func:`add_params` added (those ``args`` holds),
    with ``fixed`` fields on top."""
    values = {name: getattr(args, prefix + name) for name, _, _ in declared(cls)
              if hasattr(args, prefix + name)}
    return cls(**{**values, **fixed})
