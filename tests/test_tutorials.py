"""The tutorials (docs/tutorials/*.md, MyST notebooks) run: their code cells, in order,
in a fresh Python with matplotlib off screen; each asserts what it shows."""
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

TUTORIALS = Path(__file__).resolve().parents[1] / "docs" / "tutorials"
CELL = re.compile(r"```\{code-cell\}[^\n]*\n(.*?)```", re.S)
HEAVY = {"neuron", "closed_loop", "sweep"}          # a simulation each: the slow suite


def cells(path: Path) -> str:
    """The tutorial's code cells as one script."""
    return "\n\n".join(CELL.findall(path.read_text(encoding="utf-8")))


@pytest.mark.parametrize("name", [pytest.param(p.stem, marks=pytest.mark.slow)
                                  if p.stem in HEAVY else p.stem
                                  for p in sorted(TUTORIALS.glob("*.md"))])
def test_the_tutorial_runs(name, tmp_path):
    script = cells(TUTORIALS / f"{name}.md")
    assert script.count("assert ") >= 1, "a tutorial checks what it shows"
    env = dict(os.environ, MPLBACKEND="Agg")
    done = subprocess.run([sys.executable, "-c", script], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-4000:]


def test_there_are_the_four_tutorials():
    assert {p.stem for p in TUTORIALS.glob("*.md")} == {"neuron", "netlist", "closed_loop",
                                                       "sweep"}
