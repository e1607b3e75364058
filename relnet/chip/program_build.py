"""How a compiled loop's program is built from Brian2's generated project: the edits
relnet makes to its sources and makefile, then ``make``.

The edits change how fast the program runs or builds, never what it computes:

- the chip's state update is vectorised (:func:`vectorised`);
- ``main.cpp`` is written in a stable order, so the same model is not rebuilt
  (:func:`_sorted_sets`);
- the headers every source includes are compiled once, as a precompiled header, instead
  of once per source (:func:`with_precompiled_header`), and ``objects.cpp``, which only
  allocates, loads and writes the arrays, is compiled at ``-O1``. Together they halve
  the first build (docs/notes/quick-reproduction.md). The code of each object is the
  same instruction for instruction (``tests/control/test_build.py``).
"""

from __future__ import annotations

import os
import re
import shlex
import subprocess
import sys
from pathlib import Path
from typing import Any
from collections.abc import Callable

from brian2 import prefs
from brian2.codegen.cpp_prefs import get_compiler_and_args

from relnet.chip.program_cache import digest, stamp

_CLOCK_RESET = re.compile(r"^\s*_array_\w*clock_(timestep\[0\] = 0|t\[0\] = 0\.0);$")
_IDLE_CLOCK = re.compile(r"^\s*\w+\.add\(&\w+, NULL\);$")


def _sorted_sets(text: str) -> str:
    """Put the lines Brian2 writes in a Python set's order (clock resets, idle clocks)
    into sorted order, so that the same model gives the same ``main.cpp`` in every
    process."""
    lines = text.split("\n")
    out, k = [], 0
    while k < len(lines):
        for pattern in (_CLOCK_RESET, _IDLE_CLOCK):
            end = k
            while end < len(lines) and pattern.match(lines[end]):
                end += 1
            if end > k:
                out.extend(sorted(lines[k:end]))
                k = end
                break
        else:
            out.append(lines[k])
            k += 1
    return "\n".join(out)


_NEURON_LOOP = "    for(int _idx=0; _idx<_N; _idx++)\n"
#: Brian2's refractoriness test converts times to int64 steps; AVX2 has no vector
#: double -> int64 conversion, so on a CPU without AVX-512 this one line kept the whole
#: update scalar. The same test in doubles (the step counts are whole numbers far below
#: 2**53, so truncation gives the same integers) vectorises on both.
_REFRACTORY = "_timestep(t - lastspike, dt) >= _timestep(t_refr, dt)"
_REFRACTORY_SIMD = ("trunc((t - lastspike + 1e-3 * dt) / dt) "
                    ">= trunc((t_refr + 1e-3 * dt) / dt)")


def vectorised(text: str) -> str:
    """Let gcc vectorise the chip's state update, most of the run time: Brian2 has no
    switch for it. The loop is marked ``omp simd`` (it is one independent update per
    neuron), ``exp`` is declared to have SIMD versions (glibc's libmvec, within
    4 ulp), which the membrane's feedback sigmoid needs, and the refractoriness test is
    done in doubles (:data:`_REFRACTORY`). Measured (docs/speed.md): per 5 simulated s
    the update takes 0.65 s instead of 1.06 s on an AVX-512 Xeon, and 0.6 s instead of
    1.64 s on an AVX2 AMD EPYC, where only the last change lets it vectorise."""
    if text.count(_NEURON_LOOP) != 1 or "#include<cmath>\n" not in text:
        return text          # not the template this was written for: leave it alone
    text = text.replace("#include<cmath>\n", '#include<cmath>\n#pragma omp declare simd '
                        'notinbranch\nextern "C" double exp(double) throw();\n', 1)
    text = text.replace(_REFRACTORY, _REFRACTORY_SIMD, 1)
    return text.replace(_NEURON_LOOP, "    #pragma omp simd\n" + _NEURON_LOOP, 1)


def _edit_source(path: Path, edit: Callable[[str], str], before: Any) -> None:
    """Apply ``edit`` to the source ``path`` just written; if the result is what the
    last build left there, restore that file's time stamp."""
    if not path.exists():
        return
    text = edit(path.read_text())
    path.write_text(text)
    if before is not None and before[0] == text:
        os.utime(path, ns=(before[1].st_atime_ns, before[1].st_mtime_ns))


def compile_program(device: Any, directory: str | Path, chip_name: str) -> None:
    """Generate and compile the program of the current cpp_standalone device into
    ``directory`` (inside :func:`relnet.chip.device.standalone_device`), with the
    chip's state update vectorised, ``main.cpp`` in a stable order and, on a first
    build, the common headers precompiled; only what changed is recompiled."""
    directory = Path(directory)
    # Brian2 rewrites its sources on every build; those edited here get back their
    # old time stamps if nothing else changed, so make finds nothing to do
    edits = {directory / "main.cpp": _sorted_sets,
             directory / "code_objects" / f"{chip_name}_stateupdater_codeobject.cpp":
                 vectorised,
             directory / "makefile": with_precompiled_header}
    before = {path: (path.read_text(), path.stat()) for path in edits if path.exists()}
    device.build(directory=str(directory), compile=False, run=False, with_output=False)
    for path, edit in edits.items():
        _edit_source(path, edit, before.get(path))
    _drop_if_damaged(directory / "main")
    if not (directory / "main.o").exists():       # a first build: most sources to compile
        _precompile_headers(directory)
    try:
        device.compile_source(str(directory), get_compiler_and_args()[0], debug=False,
                              clean=False)
    finally:
        # 47 MB, needed only while compiling; without it, make compiles as Brian2 would
        (directory / f"{PCH}.gch").unlink(missing_ok=True)
    stamp(directory / "main").write_text(digest(directory / "main"))


#: The precompiled header's name in the project.
PCH = "relnet_pch.h"
#: What every code object of Brian2's templates includes first: about 70 000 lines
#: that cost 0.55 s of the compiler's time per source, parsed once into ``PCH``.
_COMMON_HEADERS = ('"objects.h"', '"brianlib/common_math.h"', '"brianlib/stdint_compat.h"',
                   "<cmath>", "<ctime>", "<iostream>", "<fstream>", "<climits>")
_RULE = "%.o : %.cpp makefile\n\t$(CXX) $(CXXFLAGS) $< -o $@"
_RULES = f"""# relnet: the common headers precompiled, when {PCH}.gch is there
RELNET_PCH = $(if $(wildcard {PCH}.gch),-include {PCH},)
%.o : %.cpp makefile
\t$(CXX) $(CXXFLAGS) $(RELNET_PCH) $< -o $@

# relnet: objects.cpp only allocates, loads and writes the arrays
objects.o : objects.cpp makefile
\t$(CXX) $(CXXFLAGS) -O1 $< -o $@

{PCH}.gch : {PCH}
\t$(CXX) $(CXXFLAGS) -x c++-header $< -o $@
"""


def with_precompiled_header(text: str) -> str:
    """Brian2's makefile with its compile rule including :data:`PCH` when it is
    precompiled, and ``objects.cpp`` compiled at ``-O1`` (it holds no per-step code).
    Another makefile than the one this was written for is left alone."""
    if text.count(_RULE) != 1:
        return text
    return text.replace(_RULE, _RULES, 1)


def _precompile_headers(directory: Path) -> None:
    """Compile :data:`_COMMON_HEADERS` into ``directory``'s :data:`PCH` with the
    makefile's own flags. If that fails, the build goes on without it."""
    if _RULES not in (directory / "makefile").read_text():
        return
    lines = [f"#include {name}" for name in _COMMON_HEADERS
             if not name.startswith('"') or (directory / name.strip('"')).exists()]
    (directory / PCH).write_text("\n".join(lines) + "\n")
    make = shlex.split(prefs.devices.cpp_standalone.make_cmd_unix)
    done = subprocess.run([*make, f"{PCH}.gch"], cwd=directory, capture_output=True)
    if done.returncode != 0:
        (directory / f"{PCH}.gch").unlink(missing_ok=True)


def _drop_if_damaged(binary: Path) -> None:
    """Remove a compiled program whose bytes are not those it was built with (a
    damaged cache, an interrupted copy), so that make links it anew; say so."""
    kept = stamp(binary)
    if binary.exists() and (not kept.exists() or kept.read_text() != digest(binary)):
        binary.unlink()
        print(f"relnet: the compiled program {binary} was damaged (its checksum changed); "
              f"rebuilding it", file=sys.stderr, flush=True)
