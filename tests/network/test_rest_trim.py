"""Where the loop rests and the trim that puts it on target (relnet.network.rest_trim,
relnet.network.calibration_rest)."""
import numpy as np
import pytest

from relnet.control.openloop import run_openloop
from relnet.control.settings import OpenLoopSettings
from relnet.errors import UsageError
from relnet.netlist.placement import place
from relnet.network import calibration
from relnet.network.calibration_record import Calibration
from relnet.network.calibration_rest import Rests, _inverse
from relnet.network.kept_calibration import unusable
from relnet.network.prepare import prepare
from relnet.network.relational import RelationalConfig, relational_netlist
from relnet.network.rest_trim import NO_TRIM, RestTrim

N, CHIP = 6, 2
SETTINGS = calibration.CalibrationSettings(duration_s=0.5, rest_points=7, rest_s=1.0)


def test_a_trim_interpolates_keeps_the_end_offsets_and_stays_in_range():
    trim = RestTrim((0.1, 0.5, 0.9), (0.15, 0.5, 0.85), 1.1)
    assert trim.encode(0.3) == pytest.approx(0.325)
    assert trim.encode(0.05) == pytest.approx(0.10)       # the offset at 0.1 kept
    assert trim.encode(0.95) == pytest.approx(0.90)
    assert RestTrim((0.1, 0.9), (0.0, 1.0)).encode(0.0) == 0.0   # clipped, not below 0
    assert trim.worst_shift() == pytest.approx(0.05)
    assert trim.recorded() == {"trim_gain": 1.1, "trim_worst_shift": pytest.approx(0.05)}
    assert NO_TRIM.is_identity and NO_TRIM.encode(0.37) == 0.37 and not trim.is_identity


@pytest.mark.parametrize("targets, encoded, gain", [
    ((0.5, 0.1), (0.5, 0.1), 1.0), ((0.1,), (0.1,), 1.0), ((0.1, 0.9), (0.1, 1.2), 1.0),
    ((0.1, 0.9), (0.1, 0.9), 3.0), ((0.1, 0.9), (0.1, 0.9, 0.5), 1.0)])
def test_a_trim_that_cannot_be_is_refused(targets, encoded, gain):
    with pytest.raises(UsageError):
        RestTrim(targets, encoded, gain)


def test_the_inverse_puts_each_rest_on_its_target_and_a_plateau_at_its_middle():
    targets = np.linspace(0.1, 0.9, 5)
    # the loop rests 0.05 above what A encodes, and sticks at 0.55 for two encodings
    rests = np.array([0.15, 0.35, 0.55, 0.55, 0.95])
    found = _inverse(Rests(targets, targets.copy(), rests, 1.0, np.zeros(len(targets))))
    assert found[0] == pytest.approx(0.05)        # below the first rest: its offset kept
    assert found[1] == pytest.approx(0.25)        # interpolated between 0.15 and 0.35
    assert found[2] == pytest.approx(0.525)       # between 0.35 -> 0.3 and 0.55 -> 0.6
    assert np.all((found >= 0) & (found <= 1))
    silent = Rests(targets, targets.copy(), np.full(5, np.nan), np.nan, np.full(5, np.nan))
    assert np.array_equal(_inverse(silent), targets)


@pytest.fixture(scope="module")
def trimmed_chip(dynapse1):
    net = relational_netlist(RelationalConfig(n=N))
    net.placement = place(net, dynapse1)
    return net, calibration.calibrate(net, dynapse1, CHIP, SETTINGS, progress=False)


def test_the_calibrations_record_keeps_the_raw_setting_where_the_trim_did_not_help(
        trimmed_chip):
    """The record's bookkeeping (on its own measures, the trimmed rest is kept only
    where it was closer, so these hold by construction): whether the trim moves a rest
    away from its target is measured afresh, in tests/network/test_rest_afresh.py."""
    _, cal = trimmed_chip
    rest = cal.rest
    before = np.abs(rest["before"] - rest["targets"])
    after = np.abs(rest["after"] - rest["targets"])
    assert np.all(after <= before + 1e-12)
    kept = np.isclose(rest["encoded"], rest["targets"])
    assert np.array_equal(rest["after"][kept], rest["before"][kept])
    assert cal.rest_trim().gain * rest["slope_before"] == pytest.approx(rest["slope_after"])
    summary = cal.to_json()["rest"]
    assert summary["worst_rest_offset_after"] <= summary["worst_rest_offset_before"]


def test_a_rest_trim_round_trips_and_a_file_without_one_is_measured_again(
        tmp_path, dynapse1, trimmed_chip):
    """The trim is read back as written; a file of format 1 (no trim) is used by name
    without one and, kept, is measured again, as is one measured with other settings
    than a calibration on first use has now; a format this relnet does not know, or a
    rest trim whose arrays differ in length, is refused naming the file."""
    net, cal = trimmed_chip
    cal.save(tmp_path / "c")
    back = Calibration.load(tmp_path / "c")
    assert back.format == 2 and back.rest_trim() == cal.rest_trim()
    old = Calibration(**{**cal.__dict__, "rest": {}, "format": 1})
    old.save(tmp_path / "old")
    assert Calibration.load(tmp_path / "old").rest_trim() is NO_TRIM
    why = unusable(tmp_path / "old", dynapse1, CHIP, net.name, cal.model_digest)
    assert why and "format 1" in why
    # kept, it serves a calibration on first use made with the same settings, not another
    assert "duration_s = 0.5, a calibration now uses 2.0" in unusable(
        tmp_path / "c", dynapse1, CHIP, net.name, cal.model_digest)
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(calibration, "CalibrationSettings", lambda: SETTINGS)
        assert unusable(tmp_path / "c", dynapse1, CHIP, net.name, cal.model_digest) is None
    newer = Calibration(**{**cal.__dict__, "format": 3})
    newer.save(tmp_path / "newer")
    with pytest.raises(UsageError, match="newer.npz.*format 3"):
        Calibration.load(tmp_path / "newer")
    with np.load(tmp_path / "c.npz") as stored:
        arrays = {key: stored[key] for key in stored.files}
    arrays["rest.after"] = arrays["rest.after"][:2]
    np.savez(tmp_path / "short.npz", **arrays)
    with pytest.raises(UsageError, match="short.npz.*differ in shape"):
        Calibration.load(tmp_path / "short")


def test_the_open_loop_encodes_the_target_itself_trim_or_not(ideal):
    """The rest trim puts a closed loop's rest on target; the open loop, which does not
    rest, encodes each pair as given: a trim that would encode 0.5 as 0.6 leaves its
    decoded c spike for spike as it was, and its record says it was not applied."""
    settings = OpenLoopSettings(profile="ideal", n=8, hold_s=1.0, seed=4)
    pairs = [(0.4, 0.0), (0.5, 0.5)]
    built = prepare(settings, ideal)
    plain = run_openloop(pairs, settings, ideal, progress=False, built=built)
    built = prepare(settings, ideal)
    built.trim = RestTrim((0.0, 1.0), (0.2, 1.0))
    trimmed = run_openloop(pairs, settings, ideal, progress=False, built=built)
    assert trimmed.trim["trim_worst_shift"] == pytest.approx(0.2)
    assert trimmed.points == plain.points
    assert trimmed.to_json()["trim_applied"] is False
    assert "not applied" in trimmed.table("ideal")


def test_the_copies_joint_follows_as_the_loop_at_kp_100_does():
    """FOLLOW_HZ, the calibration's joint, is the closed loop's at Kp 100 (Kp x the
    command's scale per unit of c over the head's range, from their declarations),
    within the rounding its comment says: 2.0 against 2.05 /s."""
    from relnet.control.settings import LoopSettings
    from relnet.control.yaw import YawParameters
    from relnet.network.calibration_rest import FOLLOW_HZ
    head = YawParameters()
    loop_hz = 100.0 * LoopSettings().scale_deg_s / (2 * head.limit_deg)
    assert FOLLOW_HZ == pytest.approx(loop_hz, rel=0.05)
