"""Which Brian2 device runs a model, chosen for one job and handed back after it.

Brian2 keeps one active device per process. The runtime device (the default) runs
Python ``network_operation`` callbacks; cpp_standalone compiles the whole model into a
program and skips those callbacks silently. A relnet function that needs the compiled
device takes it inside :func:`standalone_device` and gives back what was there before,
so a runtime run after a compiled one, in the same process, works.
"""

from __future__ import annotations

import gc
from contextlib import contextmanager
from collections.abc import Iterator
from pathlib import Path

from brian2 import get_device, prefs, set_device
from brian2.devices.cpp_standalone.device import CPPStandaloneDevice
from brian2.devices.device import RuntimeDevice, all_devices, reset_device

from relnet.chip.compiler import SIMD_FLAG
from relnet.errors import UsageError

#: How many times this process has started Brian2's cpp_standalone device afresh: a
#: program built at another count can no longer be run (:func:`standalone_generation`).
_STARTS = [0]


def standalone_generation() -> int:
    """The number of programs this process has begun to build on the cpp_standalone
    device (:func:`standalone_device`). Brian2 has one such device per process, and a
    program can be run only until the next is begun, so a program kept for reuse keeps
    this number and is built again when it has changed."""
    return _STARTS[0]


def require_runtime(what: str) -> None:
    """Raise unless Brian2's device is the runtime one: a standalone device would skip
    ``network_operation`` callbacks silently, and ``what`` (its plant, encoder, decoder)
    would not run at all."""
    if not isinstance(get_device(), RuntimeDevice):
        raise UsageError(f"{what} runs its plant, encoder and decoder in network_operation "
                         f"callbacks, which Brian2's {type(get_device()).__name__} skips "
                         f"silently; use the runtime device (the default)")


@contextmanager
def standalone_device(directory: str | Path) -> Iterator[CPPStandaloneDevice]:
    """Make Brian2's cpp_standalone device, fresh, the active one for a program in
    ``directory``; on leaving, the device and compiler flags are the caller's again.

    Yields
    ------
    CPPStandaloneDevice
        The device: a compiled program is run later with ``device.run(...)``, which
        does not need it to be the active one.
    """
    previous = get_device()
    flags = list(prefs.codegen.cpp.extra_compile_args_gcc)
    if SIMD_FLAG not in flags:
        prefs.codegen.cpp.extra_compile_args_gcc = flags + [SIMD_FLAG]
    switched = not isinstance(previous, CPPStandaloneDevice)
    # Brian2 has one cpp_standalone device per process: a new program starts it afresh
    # (a program built on it before can no longer be run)
    all_devices["cpp_standalone"].reinit()
    _STARTS[0] += 1
    # Brian2 names an object after the living ones ("acted_codeobject_1" while an
    # "acted_codeobject" lives): with the old program's objects collected, a program
    # gets the names, and so the sources, it has in a new process, and its cached
    # objects are not compiled again
    gc.collect()
    try:
        if switched:
            set_device("cpp_standalone", directory=str(directory), build_on_run=False)
        else:
            previous.activate(directory=str(directory), build_on_run=False)
        yield get_device()
    finally:
        prefs.codegen.cpp.extra_compile_args_gcc = flags
        if switched:
            reset_device()          # pops what set_device pushed: the caller's device

