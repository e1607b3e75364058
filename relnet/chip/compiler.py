"""Whether the compiled loop can be built here: a C++ compiler and ``make`` that build a
program with the flags it uses. Asked without importing Brian2, so that the front door
can choose the engine before any simulator is loaded."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
from typing import Dict

#: gcc flag that honours the ``omp simd`` pragma the compiled loop adds to the chip's
#: state update (see :func:`relnet.chip.program_build.vectorised`).
SIMD_FLAG = "-fopenmp-simd"



#: Whether this process found a working C++ compiler (None: not yet asked).
_COMPILER: Dict[str, bool] = {}

_PROBE = "#include <cmath>\nint main() { return (int) std::exp(0.0) - 1; }\n"


def compiler_works() -> bool:
    """True if ``make`` and the C++ compiler Brian2's cpp_standalone calls (``$CXX``,
    default ``g++``) build a program here, with the flags the compiled loop uses; asked
    once per process. When they do not, one line on stderr says why."""
    if "ok" not in _COMPILER:
        _COMPILER["ok"], why = _probe_compiler()
        if not _COMPILER["ok"]:
            print(f"relnet: no working C++ compiler ({why}): the runtime engine runs "
                  f"instead, several times slower", file=sys.stderr, flush=True)
    return _COMPILER["ok"]


def _probe_compiler() -> tuple[bool, str]:
    compiler = os.environ.get("CXX", "g++")
    for tool in ("make", compiler):
        if shutil.which(tool) is None:
            return False, f"{tool} not found"
    with tempfile.TemporaryDirectory(prefix="relnet_cxx_") as folder:
        source = os.path.join(folder, "probe.cpp")
        with open(source, "w") as handle:
            handle.write(_PROBE)
        try:
            done = subprocess.run([compiler, "-O3", "-march=native", SIMD_FLAG, source, "-o",
                                   os.path.join(folder, "probe")], capture_output=True,
                                  text=True, timeout=120)
        except (OSError, subprocess.TimeoutExpired) as err:
            return False, f"{compiler}: {err}"
    if done.returncode != 0:
        return False, f"{compiler} failed: {(done.stderr.strip().splitlines() or ['?'])[-1]}"
    return True, ""
