"""Figures and tables from results: made, traceable, and honest about what is missing."""
import json
import shutil

import pytest
from conftest import use_quick_calibration

from relnet.cli.main import main
from relnet.study import experiments, figures, openloop_studies
from relnet.study.experiments import calibration_file
from relnet.study.specs import Ablation, Protocol
from relnet.study.trials import Selection

EXPECTED = ["connectivity", "tuning_curves", "raster_dtp", "raster_sine", "step_kp",
            "step_tau", "dtp_kp", "sine_trajectories", "rmse_vs_kp", "rmse_vs_tau",
            "ablation"]


@pytest.fixture(scope="module")
def tiny_results(tmp_path_factory):
    """Every protocol, 1 trial of 2 s on the ideal chip: small, but the real pipeline."""
    root = tmp_path_factory.mktemp("results")
    for kind in ("step", "dtp", "sine"):
        experiments.run_experiment(Protocol(kind, trials=1, profile="ideal", duration_s=2.0),
                                   root, progress=False)
    openloop_studies.run_ablation(Ablation(profiles=("ideal",), seeds=1, points=2), root,
                                  progress=False)
    return root


@pytest.fixture(scope="module")
def made(tiny_results, tmp_path_factory):
    out = tmp_path_factory.mktemp("figures")
    return out, figures.make_all(tiny_results, out, Selection("ideal"))


@pytest.mark.slow
def test_every_figure_and_table_is_made(made):
    out, _ = made
    for name in EXPECTED:
        assert (out / f"{name}.png").stat().st_size > 5000, name
        assert (out / f"{name}.pdf").exists(), name
    for table in ("rise_time_vs_kp", "rise_time_vs_tau"):
        md = (out / f"{table}.md").read_text()
        assert md.count("\n") == 5 and "paper_rise_time_s" in md
        assert (out / f"{table}.csv").read_text().count("\n") == 4
    assert "without hprime" in (out / "ablation.md").read_text()


@pytest.mark.slow
def test_figures_record_their_sources(made, tiny_results):
    out, _ = made
    side = json.loads((out / "step_kp.sources.json").read_text())
    assert len(side["results"]) == 3
    for path in side["results"]:
        assert str(tiny_results) in path and json.loads(open(path).read())["settings"]
    assert len(json.loads((out / "rmse_vs_tau.sources.json").read_text())["results"]) >= 5


@pytest.mark.slow
def test_rerun_simulates_nothing(tiny_results, monkeypatch):
    # the simulations behind the trials, not the trial functions: those are part of
    # each trial's spec, and another function is another spec
    def boom(*args, **kwargs):
        raise AssertionError("a finished trial was run again")
    monkeypatch.setattr(experiments, "run_closed_loop", boom)
    monkeypatch.setattr(openloop_studies, "run_openloop", boom)
    again = experiments.run_experiment(Protocol("step", trials=1, profile="ideal",
                                                duration_s=2.0), tiny_results, progress=False)
    assert len(again) == 5
    openloop_studies.run_ablation(Ablation(profiles=("ideal",), seeds=1, points=2),
                                  tiny_results, progress=False)


@pytest.mark.slow
def test_a_calibrated_ablation_keeps_a_calibration_per_variant_and_its_own_table(
        tmp_path, monkeypatch, quick_calibration):
    # what is checked is the bookkeeping: two variants and the smallest calibration do
    monkeypatch.setattr(openloop_studies, "ABLATION_VARIANTS", ("full", "hprime"))
    results = openloop_studies.run_ablation(
        Ablation(profiles=("ideal",), seeds=1, points=2, calibrate=True), tmp_path,
        progress=False)
    assert len(results) == 2
    assert all(k.endswith("_calibrated") and r["calibrate"] for k, r in results.items())
    kept = sorted(p.name for p in (tmp_path / "calibrations").glob("*.npz"))
    # one file per variant, named as the user cache names a kept calibration
    assert kept == sorted(f"{calibration_file(tmp_path, 'ideal', 1, without=v).name}.npz"
                          for v in [(), ("hprime",)])
    assert all(k.startswith("ideal-") and "_chip1_relational_n16" in k for k in kept)
    out = tmp_path / "figures"
    figures.fig_ablation(tmp_path, out, calibrated=True)
    assert "without hprime" in (out / "ablation_calibrated.md").read_text()
    with pytest.raises(figures.MissingResults, match="openloop_accuracy.py"):
        figures.fig_ablation(tmp_path, out)          # no uncalibrated rows here


@pytest.mark.slow
def test_missing_results_say_what_and_how(tmp_path, tiny_results):
    with pytest.raises(figures.MissingResults) as err:
        figures.fig_step_kp(tmp_path, tmp_path, Selection("ideal"))
    assert "Kp=50" in str(err.value) and "relnet reproduce" in str(err.value)
    partial = tmp_path / "partial"
    shutil.copytree(tiny_results, partial)
    for path in (partial / "step").glob("*kp100_tau0.75*.json"):
        path.unlink()
    with pytest.raises(figures.MissingResults) as err:
        figures.fig_step_kp(partial, tmp_path, Selection("ideal"))
    message = str(err.value)
    assert "Kp=100 tau=0.75" in message and "Kp=50" not in message
    assert "experiments/step_response.py" in message


def test_cli_reproduce_figures_only_without_results(tmp_path, capsys):
    code = main(["reproduce", "--figures-only", "--results", str(tmp_path / "none"),
                 "--figures", str(tmp_path / "figs"), "--profile", "ideal"])
    assert code == 1
    err = capsys.readouterr().err
    assert "relnet reproduce" in err and err.count("\n") == 1


@pytest.mark.slow
def test_figures_keep_the_engines_apart(tiny_results, tmp_path):
    """Only runtime trials exist: the standalone engine's figures find none, and say how
    to make them."""
    assert len(figures.load_trials(tiny_results, "step", Selection("ideal"))) == 5
    assert figures.load_trials(tiny_results, "step", Selection("ideal", "standalone")) == {}
    with pytest.raises(figures.MissingResults) as err:
        figures.fig_step_kp(tiny_results, tmp_path, Selection("ideal", "standalone"))
    assert "--engine standalone" in str(err.value)


@pytest.mark.slow
def test_figures_leave_matplotlib_as_they_found_it(tiny_results, tmp_path):
    import matplotlib
    backend = matplotlib.get_backend()
    before = {k: v for k, v in matplotlib.rcParams.items() if k != "backend"}
    figures.fig_step_kp(tiny_results, tmp_path, Selection("ideal"))
    assert matplotlib.get_backend() == backend
    assert {k: v for k, v in matplotlib.rcParams.items() if k != "backend"} == before


def test_importing_the_figure_code_chooses_no_backend():
    import subprocess
    import sys
    code = ("import matplotlib\nimport relnet, relnet.study.figures, relnet.chip.characterise\n"
            "print(matplotlib.rcParams._get_backend_or_none())")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env={k: v for k, v in __import__("os").environ.items()
                              if k != "MPLBACKEND"}, check=True)
    assert out.stdout.strip() == "None"


@pytest.mark.slow
def test_reproduce_writes_its_figures_under_the_results_unless_told(tiny_results, tmp_path,
                                                                    capsys):
    results = tmp_path / "results"
    shutil.copytree(tiny_results, results)
    assert main(["reproduce", "--figures-only", "--results", str(results), "--profile",
                 "ideal"]) == 0
    assert (results / "figures" / "step_kp.png").exists()
    assert f"in {results / 'figures'}/" in capsys.readouterr().out
    elsewhere = tmp_path / "published"
    assert main(["reproduce", "--figures-only", "--results", str(results), "--profile",
                 "ideal", "--figures", str(elsewhere)]) == 0
    assert (elsewhere / "step_kp.png").exists()


@pytest.fixture(scope="module")
def compiled_steps(tmp_path_factory):
    """The step protocol as `relnet reproduce` stores it (compiled, a mismatched chip
    calibrated first), and the same chip raw, 1 s trials: both kinds side by side."""
    root = tmp_path_factory.mktemp("reproduced")
    with pytest.MonkeyPatch.context() as mp:     # the smallest calibration: what is drawn
        use_quick_calibration(mp)
        for calibrate in (True, False):
            experiments.run_experiment(Protocol(
                "step", trials=1, profile="dynapse1_mm10", duration_s=1.0,
                engine="standalone", calibrate=calibrate), root, progress=False)
    return root


def _figure_script(results, out, *flags):
    """Run figures/step_kp.py; the result files it drew (into ``out``, or by default)."""
    import subprocess
    import sys
    from pathlib import Path
    script = Path(__file__).parents[2] / "figures" / "step_kp.py"
    where = ["--out", str(out)] if out else []
    done = subprocess.run([sys.executable, str(script), "--results", str(results), *where,
                           "--profile", "dynapse1_mm10", *flags],
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    out = out or results / "figures"
    return json.loads((out / "step_kp.sources.json").read_text())["results"]


@pytest.mark.slow
def test_a_figure_script_draws_what_reproduce_stored(compiled_steps, tmp_path):
    """After `relnet reproduce` (compiled trials on a calibrated chip), the figure script
    with its defaults draws those trials; with --raw, the raw ones run beside them."""
    drawn = _figure_script(compiled_steps, tmp_path / "calibrated")
    assert len(drawn) == 3 and all(p.endswith("_standalone_calibrated.json") for p in drawn)
    # by default under the results, not over the published figures
    raw = _figure_script(compiled_steps, None, "--raw")
    assert len(raw) == 3 and not any("_calibrated" in p for p in raw)
    assert all(p.endswith("_standalone.json") for p in raw)


@pytest.mark.slow
def test_reproduce_raw_draws_the_raw_trials(compiled_steps):
    from relnet.cli.reproduce import _selection
    from argparse import Namespace
    args = Namespace(profile="dynapse1_mm10", engine="standalone", raw=True,
                     figures_only=True, results=str(compiled_steps))
    raw = figures.load_trials(compiled_steps, "step", _selection(args))
    assert len(raw) == 5 and not any(k.endswith("_calibrated") for k in raw)
    calibrated = figures.load_trials(compiled_steps, "step",
                                     _selection(Namespace(**{**vars(args), "raw": False})))
    assert len(calibrated) == 5 and all(k.endswith("_calibrated") for k in calibrated)

