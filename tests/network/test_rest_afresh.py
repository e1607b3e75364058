"""The rest trim, measured afresh: on the paper's network and three chips, where the
loop rests with the trim and without it, apart from the calibration's own numbers (its
record keeps the raw setting wherever the trim did not help on its own measure, so the
record alone cannot show the trim never hurts)."""
import numpy as np
import pytest
from tqdm import tqdm

from relnet.chip.equations import DEFAULT_DT_MS
from relnet.chip.model import load_model
from relnet.chip.profiles import load_profile
from relnet.network import calibration
from relnet.network.calibration_rest import measure_rests
from relnet.network.chip_settings import ChipSettings
from relnet.network.prepare import resolve_chip
from relnet.network.run_chip import placed_netlist

#: How many times the measurement's noise a trimmed rest may lie further off than the
#: raw one: the noise is the rms difference of two measurements of the raw rests, as
#: the difference of the trimmed and the raw one is; at three times it, a target the
#: trim leaves alone exceeds it by chance at 0.3 % (measured 2026-12-25, seed 99, 4 s
#: windows, on chips 1 / 7 / 13: the rms repeat difference 0.0058 / 0.0056 / 0.0051, so
#: the bound 0.017 / 0.017 / 0.015; the largest excess 0.001 / 0.012 / 0.010; the rms
#: offset trimmed 0.009 / 0.009 / 0.008 against raw 0.033 / 0.020 / 0.016).
NOISES = 3.0


def _afresh(chip_seed):
    """Chip ``chip_seed`` of dynapse1_mm10, calibrated as by default (its kept
    calibration), its rests measured again on a Poisson seed of their own: the
    untrimmed chip twice (the second, for the measurement's noise) and the trimmed one;
    each a :class:`~relnet.network.calibration_rest.Rests`."""
    profile = load_profile("dynapse1_mm10")
    chip = resolve_chip(ChipSettings(profile=profile.name, chip_seed=chip_seed), profile)
    net, seed, cal = placed_netlist(profile), chip.mismatch_seed, chip.calibration
    # 4 s windows: the noise bound is measured here, from two repeats, not assumed
    cfg = calibration.CalibrationSettings(seed=99, rest_s=4.0)
    bench = calibration.make_bench(calibration.bench_engine(cfg.engine),
                                   calibration.applied(cal, net, profile), profile, seed, cfg,
                                   DEFAULT_DT_MS, load_model(None), tqdm(disable=True))
    targets, trim = np.asarray(cal.rest["targets"]), cal.rest_trim()
    raw = measure_rests(bench, targets, targets)
    again = measure_rests(bench, targets, targets)
    trimmed = measure_rests(bench, targets, np.array([trim.encode(a) for a in targets]))
    return raw, again, trimmed


@pytest.mark.slow
@pytest.mark.parametrize("chip_seed", [1, 7, 13])
def test_no_target_rests_further_off_trimmed_than_raw_beyond_the_noise(chip_seed):
    """Chips 1, 7 and 13 of dynapse1_mm10, each target of the calibration's: the trimmed
    chip rests no further from the target than the untrimmed one but for the
    measurement's own noise (:data:`NOISES` times the rms difference of two
    measurements of the untrimmed rests, measured here); and the trim helps where it
    matters, its rms offset below the raw chip's."""
    raw, again, trimmed = _afresh(chip_seed)
    noise = float(np.sqrt(np.mean((raw.rests - again.rests) ** 2)))
    assert 0 < noise < 0.015, noise               # what a 4 s rest window gives
    worse = np.abs(trimmed.offsets()) - np.abs(raw.offsets())
    assert np.all(worse <= NOISES * noise), dict(zip(raw.targets.round(3), worse.round(4)))
    rms = lambda r: float(np.sqrt(np.mean(r.offsets() ** 2)))   # noqa: E731
    assert rms(trimmed) < rms(raw)
