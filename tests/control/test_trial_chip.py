"""A trial's chip resolved once (relnet.control.closed_loop.trial_chip), and run by the
engine on what was resolved."""
import numpy as np
import pytest

from relnet.control import closed_loop
from relnet.control.schedules import Step
from relnet.control.settings import LoopSettings
from relnet.errors import UsageError
from relnet.network import calibration
from relnet.network.calibration_record import Calibration
from relnet.network.run_chip import placed_netlist
from relnet.pid import kept_trim

N = 6


@pytest.fixture
def chip2_file(tmp_path, dynapse1, quick_calibration):
    """A calibration file of dynapse1's chip 2 (the smallest calibration)."""
    settings = LoopSettings(n=N, chip_seed=2, profile="dynapse1")
    netlist = placed_netlist(dynapse1, settings.network())
    path = tmp_path / "chip2.npz"
    calibration.calibrated(netlist, dynapse1, settings.mismatch_seed(dynapse1), path=path,
                           progress=False)
    return path


def _counting(monkeypatch, module, name):
    calls = []
    real = getattr(module, name)

    def counted(*args, **kwargs):
        calls.append(args)
        return real(*args, **kwargs)
    monkeypatch.setattr(module, name, counted)
    return calls


def test_a_trial_reads_its_calibration_file_once_and_runs_its_weights(dynapse1, chip2_file,
                                                                      monkeypatch):
    loads = _counting(monkeypatch, Calibration, "load")
    settings = LoopSettings(profile="dynapse1", n=N,
                            chip_seed=2, calibration=str(chip2_file), duration_s=0.3)
    result = closed_loop.run_closed_loop(Step(0.3, 0.8, onset_s=0.1), settings, dynapse1,
                                         progress=False)
    assert len(loads) == 1
    # the network that ran carries the file's multiplicities, not the nominal ones
    ran = result.series["built"].netlist
    nominal = placed_netlist(dynapse1, settings.network())
    chosen = Calibration.load(chip2_file).apply(nominal)
    ours = [np.asarray(p.multiplicity) for p in ran.projections]
    # every projection compared: zip alone would stop at the shorter list
    assert len(ours) == len(chosen.projections) == len(nominal.projections) > 0
    assert all(np.array_equal(a, np.asarray(b.multiplicity))
               for a, b in zip(ours, chosen.projections))
    assert not all(np.array_equal(a, np.asarray(b.multiplicity))
                   for a, b in zip(ours, nominal.projections))


def test_another_chips_file_is_refused_before_the_d_trim_is_measured(dynapse1, chip2_file,
                                                                    monkeypatch):
    def no_trim(*args, **kwargs):
        raise AssertionError("the D trim was measured on a refused calibration")
    monkeypatch.setattr(kept_trim, "measure_trim_into", no_trim)
    settings = LoopSettings(profile="dynapse1", n=N,
                            chip_seed=1, calibration=str(chip2_file), controller="pd",
                            duration_s=0.3)
    with pytest.raises(UsageError, match=r"chip2\.npz: mismatch seed is 2"):
        closed_loop.trial_chip(settings, dynapse1)


def test_the_chip_is_placed_only_when_its_netlist_is_asked_for(dynapse1, chip2_file,
                                                              monkeypatch):
    """The compiled engine places its own netlist once a program: resolving a trial's
    chip places nothing; the runtime engine's first look at the netlist places it once."""
    from relnet.network import run_chip
    placed = _counting(monkeypatch, run_chip, "placed_netlist")
    settings = LoopSettings(profile="dynapse1", n=N,
                            chip_seed=2, calibration=str(chip2_file), controller="pi")
    settings, chip = closed_loop.trial_chip(settings, dynapse1)
    assert chip.calibration is not None and placed == []
    names = {p.name for p in chip.netlist.populations}
    assert len(placed) == 1 and chip.netlist is chip.netlist and len(placed) == 1
    # the controller's populations are added to the calibrated relational network
    assert names > {p.name for p in placed_netlist(dynapse1, settings.network()).populations}


def test_a_kept_calibrations_run_records_a_model_given_as_an_object(dynapse1, tmp_path,
                                                                   monkeypatch,
                                                                   quick_calibration):
    """The settings a run returns are copies (the kept file named in them): they still
    name a model given as an object by its source and digest."""
    from relnet.chip.model import load_model
    from relnet.network.calibration_record import CALIBRATION_ENV
    monkeypatch.setenv(CALIBRATION_ENV, str(tmp_path / "kept"))
    model = load_model(None)
    settings = LoopSettings(profile="dynapse1", n=N, chip_seed=1, model=model, duration_s=0.3)
    result = closed_loop.run_closed_loop(Step(0.3, 0.8, onset_s=0.1), settings, dynapse1,
                                         progress=False)
    assert result.settings["calibration"].startswith(str(tmp_path / "kept"))
    assert result.settings["model"] == f"{model.source} ({model.digest})"


def test_a_profile_given_beside_settings_naming_another_is_refused(dynapse1, monkeypatch):
    """The run would record the settings' chip and run the given one (and a compiled run
    calibrates the settings' chip in a new interpreter): refused before any work."""
    def no_work(*args, **kwargs):
        raise AssertionError("work began")
    monkeypatch.setattr(closed_loop, "run_runtime", no_work)
    monkeypatch.setattr(closed_loop, "run_compiled", no_work)
    with pytest.raises(UsageError, match=r"dynapse1, .*--profile dynapse1_mm10") as err:
        closed_loop.run_closed_loop(Step(), LoopSettings(duration_s=1.0), dynapse1,
                                    progress=False)
    assert "\n" not in str(err.value)
    import dataclasses
    edited = dataclasses.replace(dynapse1, constants={**dynapse1.constants, "Cmem": 1e-12})
    with pytest.raises(UsageError, match="not the one the settings name"):
        closed_loop.run_closed_loop(Step(), LoopSettings(profile="dynapse1", duration_s=1.0),
                                    edited, progress=False)
