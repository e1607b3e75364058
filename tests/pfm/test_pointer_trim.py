"""The pointers' entries fitted to a chip: where C's bump is higher at some places than
at others, the fitted entries make the pointers' summed input straight in a - b where
the graded ones bend; a trim file is read only when whole, and its entries are the CAM
entries the chip is given."""
import json

import numpy as np
import pytest

from relnet.chip.profiles import load_profile
from relnet.control.settings import LoopSettings
from relnet.errors import UsageError
from relnet.netlist.checker import check
from relnet.network.relational import RelationalConfig
from relnet.network.run_chip import placed_netlist
from relnet.pfm.extension import EXTENSION
from relnet.pfm.motor import DCMotor
from relnet.pfm.pointer_trim import MOST_ENTRIES, TRIM_ERRORS, read_entries, trim_record
from relnet.pfm.pointers import graded_entries
from relnet.pfm.settings import PFMSettings

N, REACH = 16, 12


def _uneven_bump(errors, seed=3):
    """C's rates of a chip whose neurons fire 15-70 Hz at the bump's top: a bump of two
    neurons shared by the error's place between them."""
    heights = np.random.default_rng(seed).uniform(15, 70, 2 * N - 1)
    place = np.asarray(errors) * (N - 1) + (N - 1)
    rates = np.zeros((len(errors), 2 * N - 1))
    for row, x in enumerate(place):
        low = int(np.floor(x))
        for k, share in ((low, 1 - (x - low)), (low + 1, x - low)):
            if 0 <= k < 2 * N - 1:
                rates[row, k] = heights[k] * share
    return rates


def _departure(errors, values):
    gain, offset = np.polyfit(errors, values, 1)
    return np.max(np.abs(values - gain * errors - offset)) / np.ptp(values)


def _input(rates, entries_pos, entries_neg):
    return rates @ np.asarray(entries_pos) - rates @ np.asarray(entries_neg)


def test_fitted_entries_straighten_what_an_uneven_bump_bends():
    errors = np.asarray(TRIM_ERRORS)
    rates = _uneven_bump(errors)
    fitted = trim_record(errors, rates, REACH)["entries"]
    graded = [graded_entries(N, side, 1, REACH)[:, 0] for side in (1, -1)]
    # checked between the fitted errors too: the place between two held ones
    between = (errors[:-1] + errors[1:]) / 2
    held_out = _uneven_bump(between)
    bent = _departure(between, _input(held_out, *graded))
    straight = _departure(between, _input(held_out, fitted["P_pos"], fitted["P_neg"]))
    # what is left is the rounding to whole entries (one entry of a neuron near the
    # centre is a third of its weight)
    assert bent > 0.1 and straight < 0.05 and straight < bent / 3
    assert all(0 <= v <= MOST_ENTRIES for side in fitted.values() for v in side)
    # each side reads only its own half of C
    assert not any(fitted["P_pos"][:N]) and not any(fitted["P_neg"][N - 1:])


def _trim_file(tmp_path, **change):
    errors = np.asarray(TRIM_ERRORS)
    record = trim_record(errors, _uneven_bump(errors), REACH)
    record["entries"].update(change)
    path = tmp_path / "trim.json"
    path.write_text(json.dumps(record))
    return path, record


@pytest.mark.parametrize("change, culprit", [
    ({"P_pos": [1] * 5}, "31 whole numbers"), ({"P_neg": [-1] * 31}, "from 0 to"),
    ({"P_pos": [0.5] * 31}, "whole numbers")])
def test_a_trim_file_that_is_not_whole_is_refused_naming_it(tmp_path, change, culprit):
    path, _ = _trim_file(tmp_path, **change)
    with pytest.raises(UsageError, match=culprit) as err:
        read_entries(path, N)
    assert str(path) in str(err.value)
    # and before any work, where the run's settings are checked
    with pytest.raises(UsageError, match=culprit):
        LoopSettings(controller="pfm", control=PFMSettings(pointer_trim=str(path)),
                     plant=DCMotor())


def test_the_chip_is_given_the_trims_entries_within_its_cam(tmp_path):
    path, record = _trim_file(tmp_path)
    profile = load_profile("dynapse1_mm10")
    netlist = EXTENSION.populations(placed_netlist(profile, RelationalConfig()), profile,
                                    "pfm", PFMSettings(pointer_trim=str(path)))
    for name in ("P_pos", "P_neg"):
        given = np.zeros(2 * N - 1, dtype=int)
        for p in netlist.projections:
            if p.post == name and p.synapse == "fast_exc":
                np.add.at(given, p.pre_idx, p.multiplicity)
        assert given.tolist() == record["entries"][name]
    assert netlist.meta["pointers"]["trimmed"]
    report = check(netlist, netlist.placement, profile)
    assert report.ok, report.violations[:3]
    # another trim is another network: its trials are not the graded ones'
    assert (PFMSettings(pointer_trim=str(path)).made_with("pfm")
            != PFMSettings().made_with("pfm"))


def test_a_pointer_trim_fitted_on_another_calibration_is_refused(tmp_path):
    """--pointer-trim FILE follows the calibration it was fitted on (its SHA-256 in the
    file), as the D trim does: on that calibration it is taken, on another (or on the
    chip as it came) refused naming the file and how to fit it again."""
    from types import SimpleNamespace
    from relnet.storage import file_digest
    fitted, other = tmp_path / "fitted.npz", tmp_path / "other.npz"
    fitted.write_bytes(b"the calibration the trim was fitted on")
    other.write_bytes(b"another calibration")
    trim = tmp_path / "trim.json"
    trim.write_text(json.dumps({"calibration_sha256": file_digest(fitted)}))
    settings = lambda calibration: SimpleNamespace(   # noqa: E731
        control=PFMSettings(pointer_trim=str(trim)), calibration_file=lambda: calibration)
    assert EXTENSION.kept(settings(str(fitted)), None) is not None
    for calibration, why in ((str(other), "other than this chip's"),
                             (None, ", and this chip runs as it came")):
        with pytest.raises(UsageError, match=rf"--pointer-trim {trim} was measured on a "
                                             rf"calibration{' ' if why[0] != ',' else ''}"
                                             rf"{why}.*--trim-pointers"):
            EXTENSION.kept(settings(calibration), None)


def test_the_study_draws_only_trials_stored_as_their_spec_asks_now(tmp_path):
    """Every trial the figure needs stored, one of them from another spec (an edited
    protocol): the drawing refuses it as stale, as a rerun would run it again; a
    trimmed transfer is keyed by its trim's contents, so a trim measured again is
    another trial."""
    from relnet.pfm import reproduction as r
    from relnet.study.studies import StudyRun
    from relnet.study.sweep import _finish, spec_digest
    from relnet.study.trials import MissingResults
    spec = StudyRun(tmp_path, tmp_path / "figures", "ideal", chips=1, trials=1)
    folder = tmp_path / r.FOLDER
    folder.mkdir()
    needed = [*r.transfer_trials(spec), *r.loop_trials(spec), *r.pursuit_trials(spec)]
    for key, fn, kwargs in needed:
        _finish(folder, key, {"stored": True}, spec_digest(fn, kwargs))
    key, fn, kwargs = needed[0]
    _finish(folder, key, {"stored": True}, spec_digest(fn, {**kwargs, "window_s": 1.0}))
    with pytest.raises(MissingResults, match=r"1 trial\(s\).*1 of them stored from "
                                             r"another; first transfer_chip1"):
        r.STUDY.draw(spec)
    trim = folder / "pointer_trim_chip1.json"
    trim.write_text("{}")
    before, = r.trimmed_transfer_trials(spec)
    trim.write_text('{"measured": "again"}')
    after, = r.trimmed_transfer_trials(spec)
    assert spec_digest(before[1], before[2]) != spec_digest(after[1], after[2])


def test_the_study_calibrates_in_the_reproductions_store_not_the_users(
        tmp_path, monkeypatch, quick_calibration):
    """Under a reproduction (its results the store), the PFM trials' chip is the one
    its other experiments keep in RESULTS/calibrations: one store, nothing in the
    user's kept calibrations; a second use reads it as kept, and a file written from a
    calibration this process measured says it was copied, not measured."""
    import os
    from relnet.pfm.study import calibrated
    from relnet.study.experiments import calibration_file
    from relnet.network.calibration_record import Calibration
    said = []
    monkeypatch.setattr("relnet.network.kept_calibration.say_on_stderr", said.append)
    user = os.environ["RELNET_CALIBRATION_DIR"]
    before = set(os.listdir(user))
    settings = LoopSettings(profile="dynapse1", chip_seed=5, controller="pfm",
                            control=PFMSettings(), plant=DCMotor())
    got = calibrated(settings, str(tmp_path))
    wanted = Calibration.file(calibration_file(tmp_path, "dynapse1", 5))
    assert got.calibration == str(wanted) and wanted.exists()
    assert set(os.listdir(user)) == before
    assert "calibrating it from its spikes" in said[0] and "on first use in" in said[1]
    again = calibrated(settings, str(tmp_path / "other"))       # measured in this process
    assert again.calibration != got.calibration
    assert said[-1].startswith("chip 5 of dynapse1: copied from the calibration this "
                               "process measured of it, kept in")
    assert not any("calibrating" in line for line in said[2:])
