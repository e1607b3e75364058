"""The compiled program's build (:mod:`relnet.chip.program_build`): the common headers
precompiled on a first build and gone after it, nothing rebuilt when nothing changed,
and each object's code the same instruction for instruction with or without them."""
import json
import shutil
import subprocess
import sys

import pytest

from relnet.chip.program_build import PCH, with_precompiled_header

pytestmark = pytest.mark.skipif(shutil.which("g++") is None or shutil.which("objdump") is None,
                                reason="needs g++ and objdump")

BUILD = """
import json, sys
from pathlib import Path
from brian2 import Network, ms
from relnet.chip.device import standalone_device
from relnet.chip.groups import make_neuron_group
from relnet.chip.profiles import load_profile
from relnet.chip.program_build import compile_program
folder = Path(sys.argv[1])
with standalone_device(folder) as device:
    group = make_neuron_group(100, load_profile("ideal"), name="chip")
    Network(group).run(1 * ms)
    compile_program(device, folder, "chip")
print(json.dumps((folder / "main").stat().st_mtime_ns))
"""
UPDATE = "code_objects/chip_stateupdater_codeobject"


@pytest.fixture(scope="module")
def project(tmp_path_factory):
    folder = tmp_path_factory.mktemp("program")
    stamps = []
    for _ in range(2):             # a second process builds the same model in the folder
        done = subprocess.run([sys.executable, "-c", BUILD, str(folder)], capture_output=True,
                              text=True, timeout=600)
        assert done.returncode == 0, done.stderr[-2000:]
        stamps.append(json.loads(done.stdout.strip().splitlines()[-1]))
    return folder, stamps


def _compile_command(folder):
    """The command make would run for the state update, as it stands."""
    done = subprocess.run(["make", "-n", "-B", f"{UPDATE}.o"], cwd=folder, capture_output=True,
                          text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    return [line for line in done.stdout.splitlines() if f"{UPDATE}.cpp" in line][-1]


def _disassembly(folder, command):
    subprocess.run(command, shell=True, cwd=folder, check=True, timeout=300)
    done = subprocess.run(["objdump", "-d", "--no-show-raw-insn", f"{UPDATE}.o"], cwd=folder,
                          capture_output=True, text=True, check=True)
    return done.stdout.split("\n", 3)[3]            # without the file's name and format


@pytest.mark.slow
def test_a_first_build_precompiles_the_headers_and_removes_them(project):
    folder, _ = project
    assert (folder / PCH).exists() and not (folder / f"{PCH}.gch").exists()
    assert "objects.o : objects.cpp makefile" in (folder / "makefile").read_text()
    assert f"-include {PCH}" not in _compile_command(folder)   # without it: as Brian2's


@pytest.mark.slow
def test_a_second_build_of_the_same_model_rebuilds_nothing(project):
    _, (first, second) = project
    assert first == second


@pytest.mark.slow
def test_the_objects_code_is_the_same_with_the_precompiled_header(project):
    folder, _ = project
    plain = _disassembly(folder, _compile_command(folder))
    subprocess.run(["make", f"{PCH}.gch"], cwd=folder, check=True, capture_output=True,
                   timeout=300)
    try:
        command = _compile_command(folder)
        assert f"-include {PCH}" in command
        assert _disassembly(folder, command) == plain
    finally:
        (folder / f"{PCH}.gch").unlink()
    assert "vmovupd" in plain or "vmovapd" in plain or "movsd" in plain   # real code


def test_another_makefile_is_left_alone():
    other = "all:\n\tcc main.c\n"
    assert with_precompiled_header(other) == other
    brian2_rule = "%.o : %.cpp makefile\n\t$(CXX) $(CXXFLAGS) $< -o $@"
    once = with_precompiled_header("x\n" + brian2_rule)
    assert once != "x\n" + brian2_rule and with_precompiled_header(once) == once
