"""The chip's compiled state update vectorises on AVX2 as on AVX-512: the edits of
:func:`relnet.chip.program_build.vectorised` on Brian2's generated code."""
import shutil
import subprocess
import sys

import pytest

from relnet.chip.program_build import _REFRACTORY, vectorised

GENERATE = """
import sys
from brian2 import ms
from relnet.chip.device import standalone_device
from relnet.chip.groups import make_neuron_group
from relnet.chip.profiles import load_profile
with standalone_device(sys.argv[1]) as device:
    group = make_neuron_group(1000, load_profile("ideal"), name="chip")
    from brian2 import Network
    Network(group).run(1 * ms)
    device.build(directory=sys.argv[1], compile=False, run=False, with_output=False)
"""


@pytest.fixture(scope="module")
def update_source(tmp_path_factory):
    folder = tmp_path_factory.mktemp("program")
    done = subprocess.run([sys.executable, "-c", GENERATE, str(folder)], capture_output=True,
                          text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    return (folder / "code_objects" / "chip_stateupdater_codeobject.cpp").read_text(), folder


def test_the_refractoriness_test_is_done_in_doubles(update_source):
    text, _ = update_source
    assert _REFRACTORY in text                   # what Brian2 writes, int64 steps
    edited = vectorised(text)
    assert _REFRACTORY not in edited and "#pragma omp simd" in edited
    assert vectorised("int main() {}") == "int main() {}"    # another template: untouched


@pytest.mark.skipif(shutil.which("g++") is None, reason="needs g++")
@pytest.mark.parametrize("edit, vectorises", [(vectorised, True), (lambda t: t, False)])
def test_the_update_loop_vectorises_for_avx2(update_source, edit, vectorises):
    text, folder = update_source
    source = folder / "edited.cpp"
    source.write_text(edit(text))
    flags = ["-O3", "-ffast-math", "-fno-finite-math-only", "-march=haswell",
             "-fopenmp-simd", "-std=c++11", "-w", f"-I{folder}", "-c", "-o", "/dev/null",
             "-fopt-info-vec-optimized"]
    done = subprocess.run(["g++", *flags, str(source)], capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    assert ("loop vectorized using 32 byte vectors" in done.stderr) == vectorises
