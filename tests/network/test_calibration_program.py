"""The calibration's bench compiled (relnet.network.calibration_program): its copies count
the spikes and find the rests the runtime bench does, within their Poisson noise, and a
calibration made on it records its engine and the rests' noise."""
import numpy as np
import pytest
from tqdm import tqdm

from relnet.chip.compiler import compiler_works
from relnet.chip.device import standalone_generation
from relnet.chip.model import load_model
from relnet.chip.profiles import load_profile
from relnet.network import calibration
from relnet.network.calibration_program import netlist_digest
from relnet.network.compiled_bench import CompiledBench
from relnet.network.calibration_record import CalibrationSettings, hidden_projections
from relnet.network.calibration_rest import measure_rests, window_mean
from relnet.network.relational import RelationalConfig
from relnet.network.run_chip import placed_netlist

pytestmark = pytest.mark.skipif(not compiler_works(), reason="no working C++ compiler")

CHIP = 1
#: The rests compared: three targets, 2 s windows (short: the two engines' agreement,
#: not the rests' precision, is tested).
TARGETS = np.array([0.3, 0.5, 0.7])
SHORT = dict(rest_settle_s=1.0, rest_s=2.0)


@pytest.fixture(scope="module")
def chip():
    profile = load_profile("dynapse1_mm10")
    return placed_netlist(profile), profile


def _bench(engine, chip, **settings):
    net, profile = chip
    cfg = CalibrationSettings(engine=engine, **settings)
    return calibration.make_bench(engine, net, profile, CHIP, cfg, 0.1, load_model(None),
                                  tqdm(disable=True))


def _configs(net):
    roles = hidden_projections(net)
    weights = lambda ma, mb: [(r[role], m) for r in roles.values()          # noqa: E731
                              for role, m in (("a", ma), ("b", mb))]
    return [(weights(2, 0), "A"), (weights(0, 3), "B"), (weights(2, 2), "AB"),
            (weights(4, 4), "AB")]


@pytest.mark.slow
def test_the_compiled_bench_counts_the_spikes_the_runtime_bench_counts(chip):
    """The same four configurations on both engines (2 s windows): each population firing
    above 10 Hz at a mean rate within 5 % (its Poisson error is about 1 %), the neurons'
    rates correlated above 0.9 across the chip's hidden neurons, and as many hidden
    neurons firing (within 8 % of 512) on one input alone, where a few spikes decide."""
    net = chip[0]
    compiled, runtime = (_bench(e, chip).count(_configs(net)) for e in ("standalone", "runtime"))
    bench = _bench("runtime", chip)
    hidden = lambda hz: np.concatenate([bench.rates_of(p, hz) for p in ("H", "H2")])  # noqa
    for k, (c, r) in enumerate(zip(compiled, runtime)):
        for pop in ("A", "B", "H", "H2"):
            mc, mr = bench.rates_of(pop, c).mean(), bench.rates_of(pop, r).mean()
            if mr > 10.0:
                assert abs(mc - mr) <= 0.05 * mr, (k, pop, mc, mr)
        if k >= 2:
            assert np.corrcoef(hidden(c), hidden(r))[0, 1] > 0.9, k
        else:
            assert abs(np.sum(hidden(c) > 0) - np.sum(hidden(r) > 0)) <= 0.08 * 512, k


@pytest.mark.slow
def test_the_compiled_copies_rest_where_the_runtime_copies_rest(chip):
    """The chip as it comes (its nominal CAM counts), three targets: the rests of the two
    engines' copies differ by no more than three times their combined standard error
    (each measured over its own window) plus 0.005 for the error's own uncertainty."""
    compiled, runtime = (measure_rests(_bench(e, chip, **SHORT), TARGETS, TARGETS)
                         for e in ("standalone", "runtime"))
    noise = np.sqrt(compiled.noise ** 2 + runtime.noise ** 2)
    assert np.all(np.isfinite(compiled.rests)) and np.all(compiled.noise > 0)
    gap = np.abs(compiled.rests - runtime.rests)
    assert np.all(gap <= 3 * noise + 0.005), (gap.round(4), noise.round(4))


def test_a_rest_window_s_noise_is_the_spread_of_its_parts_means():
    """The standard error of the mean of four parts' means: an alternating series has
    none, a series that steps halfway has the step's; no samples, none."""
    flat = np.tile([0.4, 0.6], 40)
    assert window_mean(flat) == pytest.approx((0.5, 0.0), abs=1e-12)
    step = np.r_[np.full(40, 0.4), np.full(40, 0.6)]
    mean, noise = window_mean(step)
    assert mean == pytest.approx(0.5)
    assert noise == pytest.approx(np.std([0.4, 0.4, 0.6, 0.6], ddof=1) / 2)
    assert np.isnan(window_mean([])[0]) and np.isnan(window_mean([0.5, 0.5])[1])


def test_the_program_is_built_per_network_structure_not_per_chip_or_weights(chip):
    """Another chip, other CAM counts and other settings of the same length run on the
    program already built: no new build begun on the device."""
    net, profile = chip
    first = _bench("standalone", chip)
    built = standalone_generation()
    other = CompiledBench(net, profile, 7, CalibrationSettings(rest_s=9.0, seed=3), 0.1,
                          load_model(None), tqdm(disable=True), first.timing)
    assert other.program is first.program and standalone_generation() == built
    assert other.structure == first.structure
    assert other.structure.netlist_digest == netlist_digest(net)
    smaller = placed_netlist(profile, RelationalConfig(n=8))
    assert netlist_digest(smaller) != netlist_digest(net)


def test_a_compiled_calibration_records_its_engine_and_its_rests_noise(tmp_path, chip):
    """A calibration on the compiled bench (short windows) says so in its JSON and its
    table, with each rest's noise; the file round-trips both."""
    net, profile = chip
    cfg = CalibrationSettings(duration_s=0.3, rest_points=4, rest_settle_s=0.5, rest_s=1.0,
                              engine="standalone")
    made = calibration.calibrate(net, profile, CHIP, cfg, progress=False)
    summary = made.to_json()
    assert summary["engine"] == "standalone" and "compiled bench" in made.table()
    noise = summary["rest"]["noise_before"]
    assert len(noise) == 4 and all(x is None or 0 <= x < 0.05 for x in noise)
    assert summary["rest"]["rest_noise"] is not None and "noise" in made.table()
    made.save(tmp_path / "cal")
    again = calibration.Calibration.load(tmp_path / "cal")
    assert again.engine == "standalone"
    assert again.to_json()["rest"]["noise_after"] == summary["rest"]["noise_after"]
