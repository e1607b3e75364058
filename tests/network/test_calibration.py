"""Calibration of a mismatched chip from spikes (relnet.network.calibration)."""
import numpy as np
import pytest
from brian2 import second
from brian2 import seed as brian_seed

from relnet.chip.profiles import DEFAULT_PROFILE
from relnet.cli.main import main
from relnet.control.openloop import run_openloop
from relnet.control.settings import OpenLoopSettings
from relnet.errors import UsageError
from relnet.netlist.checker import check
from relnet.netlist.placement import place
from relnet.network import calibration
from relnet.network.builder import build
from relnet.network.calibration_record import Calibration
from relnet.network.kept_calibration import keep_calibration
from relnet.network.relational import RelationalConfig, relational_netlist
from relnet.study.experiments import calibration_file

N = 6                # a small network: 36 hidden neurons per copy
CHIP = 1
# the rest phase short (it is checked in test_rest_trim.py): its repeatability, not its
# precision, is what these tests see of it
SETTINGS = calibration.CalibrationSettings(duration_s=0.5, rest_points=5, rest_settle_s=0.5,
                                           rest_s=0.5)


def placed(profile, n=N):
    net = relational_netlist(RelationalConfig(n=n))
    net.placement = place(net, profile)
    return net


@pytest.fixture(scope="module")
def calibrated_chip(dynapse1):
    net = placed(dynapse1)
    return net, calibration.calibrate(net, dynapse1, CHIP, SETTINGS, progress=False)


def hidden_rates(net, profile, drive, duration_s=2.0, seed=7):
    """Rates of H and H2 (concatenated) with only A->H, B->H connected (as the net's
    multiplicities say) and the generators of ``drive`` at 250 Hz; measured here, apart
    from the calibration's own bookkeeping."""
    built = build(net, profile, seed=CHIP)
    for k, proj in enumerate(net.projections):
        syn, sl = built.projection_synapses[k]
        if syn.source is built.neurons and not (proj.pre in ("A", "B")
                                                and proj.post in ("H", "H2")):
            values = np.asarray(syn.multiplicity_)
            values[sl] = 0
            syn.multiplicity_ = values
    rates = np.zeros(len(built.inputs))
    for x in drive:
        rates[built.input_slices[f"{x}_in"]] = 250.0
    built.inputs.rates_ = rates
    brian_seed(seed)
    built.network.run(duration_s * second)
    counts = np.bincount(np.asarray(built.spikes.i_), minlength=net.neurons) / duration_s
    return np.concatenate([counts[built.neuron_slices[h]] for h in ("H", "H2")])


def test_projection_synapses_point_at_each_projections_pairs(ideal):
    net = placed(ideal, n=4)
    built = build(net, ideal)
    offsets = net.offsets()
    assert len(built.projection_synapses) == len(net.projections)
    for k, proj in enumerate(net.projections):
        syn, sl = built.projection_synapses[k]
        np.testing.assert_array_equal(np.asarray(syn.i[sl]), proj.pre_idx + offsets[proj.pre])
        np.testing.assert_array_equal(np.asarray(syn.j[sl]), proj.post_idx + offsets[proj.post])
        np.testing.assert_array_equal(np.asarray(syn.multiplicity[sl]), proj.multiplicity)


@pytest.mark.slow
def test_calibration_silences_hidden_neurons_that_fire_on_one_input(dynapse1, calibrated_chip):
    net, cal = calibrated_chip
    fixed = cal.apply(net)
    off = np.concatenate([cal.hidden[h]["off"] for h in ("H", "H2")])
    before = {d: hidden_rates(net, dynapse1, d) for d in ("A", "B", "AB")}
    after = {d: hidden_rates(fixed, dynapse1, d) for d in ("A", "B", "AB")}
    # more than a stray spike or two in 2 s (the calibration counted 0.5 s windows and
    # other Poisson draws; a diagonal's last neuron also stays on even if it fails)
    one_input = lambda r: int(np.sum((r["A"] > 2) | (r["B"] > 2)))
    assert one_input(before) >= 10
    assert one_input(after) <= one_input(before) // 4
    # the neurons left on answer both inputs, closer to one rate than before
    on = ~off
    assert np.mean(after["AB"][on] > 0) > 0.9
    assert np.std(after["AB"][on]) < 0.6 * np.std(before["AB"])
    assert np.all(after["AB"][off] == 0)


@pytest.mark.slow
def test_calibrated_netlist_fits_the_chip_and_keeps_every_c_input(dynapse1, calibrated_chip):
    net, cal = calibrated_chip
    fixed = cal.apply(net)
    assert check(fixed, fixed.placement, dynapse1).ok
    fed = np.zeros(2 * N - 1)
    for proj in fixed.projections:
        if proj.post == "C" and proj.pre in ("H", "H2"):
            np.add.at(fed, proj.post_idx, proj.multiplicity > 0)
    assert np.all(fed > 0)
    # the weights were trimmed, not all left nominal: into H and into its twins H'
    m_a = np.concatenate([cal.hidden[h]["m_a"] for h in ("H", "H2")])
    assert len(np.unique(m_a)) >= 3
    twin = next(p for p in fixed.projections if p.pre == "H" and p.post == "Hp")
    np.testing.assert_array_equal(twin.multiplicity, cal.inputs["Hp"]["m_in"][twin.post_idx])
    assert len(np.unique(twin.multiplicity)) >= 3


@pytest.mark.slow
def test_calibration_is_repeatable_and_round_trips(tmp_path, dynapse1, calibrated_chip):
    net, cal = calibrated_chip
    again = calibration.calibrate(net, dynapse1, CHIP, SETTINGS, progress=False)
    for h in ("H", "H2"):
        for key in ("m_a", "m_b", "off"):
            np.testing.assert_array_equal(again.hidden[h][key], cal.hidden[h][key])
        np.testing.assert_array_equal(again.inputs[h + "p"]["m_in"], cal.inputs[h + "p"]["m_in"])
    cal.save(tmp_path / "chip1")
    loaded = Calibration.load(tmp_path / "chip1")
    assert loaded.to_json() == cal.to_json()
    assert (tmp_path / "chip1.json").exists()
    with pytest.raises(UsageError, match="relational_n8"):
        cal.apply(relational_netlist(RelationalConfig(n=8)))


@pytest.mark.slow
def test_openloop_with_calibrate_records_it_and_is_seeded(dynapse1, quick_calibration):
    settings = OpenLoopSettings(profile="dynapse1", n=N, hold_s=0.3, calibration="fresh", seed=3, chip_seed=CHIP)
    points = [(0.8, 0.2), (0.2, 0.6)]
    first = run_openloop(points, settings, dynapse1, progress=False)
    second = run_openloop(points, settings, dynapse1, progress=False)   # reuses it
    assert first.settings["calibration"] == "fresh"
    assert first.points == second.points


@pytest.mark.slow
def test_a_kept_calibration_file_is_read_back_not_measured_again(tmp_path, dynapse1,
                                                                 monkeypatch,
                                                                 quick_calibration):
    kept = tmp_path / "calibrations" / "chip1"
    points = [(0.8, 0.2), (0.2, 0.6)]
    settings = OpenLoopSettings(profile="dynapse1", n=N, hold_s=0.3, calibration=str(kept), seed=3,
                                chip_seed=CHIP)
    keep_calibration(settings, kept, dynapse1)           # measured into the file
    measured = run_openloop(points, settings, dynapse1, progress=False)
    assert (tmp_path / "calibrations" / "chip1.npz").exists()

    def no_measuring(*args, **kwargs):
        raise AssertionError("the calibration was measured again")
    monkeypatch.setattr(calibration, "calibrate", no_measuring)
    monkeypatch.setattr(calibration, "_DONE", {})
    for keep in (True, False):               # kept and reused, or only read
        if keep:
            keep_calibration(settings, kept, dynapse1)
        read = run_openloop(points, settings, dynapse1, progress=False)
        assert read.points == measured.points
        assert read.settings["calibration"] == str(kept)
    other_chip = OpenLoopSettings(profile="dynapse1", n=N, hold_s=0.3, calibration=str(kept), chip_seed=CHIP + 1)
    with pytest.raises(UsageError, match="mismatch seed is 1, this run's is 2"):
        run_openloop(points, other_chip, dynapse1, progress=False)
    no_file = OpenLoopSettings(profile="dynapse1", n=N, hold_s=0.3, calibration=str(tmp_path / "none"))
    with pytest.raises(UsageError, match="no such calibration"):
        run_openloop(points, no_file, dynapse1, progress=False)


def test_cli_refuses_bad_calibration_input(capsys, tmp_path):
    assert main(["run", "openloop", "--a", "0.5", "--b", "0.5", "--calibration",
                 str(tmp_path / "missing")]) == 2
    assert "missing.npz: no such calibration" in capsys.readouterr().err
    (tmp_path / "junk.npz").write_text("not numpy")
    assert main(["run", "openloop", "--a", "0.5", "--b", "0.5", "--calibration",
                 str(tmp_path / "junk.npz")]) == 2
    assert "junk.npz: not a calibration file" in capsys.readouterr().err
    # the compiled loop reads a calibration file: a missing one fails before compiling
    assert main(["run", "dtp", "--calibration", str(tmp_path / "x"), "--engine",
                 "standalone"]) == 2
    assert "x.npz: no such calibration" in capsys.readouterr().err
    assert main(["calibrate", "--duration", "0"]) == 2
    assert "--duration" in capsys.readouterr().err
    assert main(["run", "step", "--calibrate", "--engine", "standalone"]) == 2
    assert "--engine runtime" in capsys.readouterr().err


def test_calibrated_trials_sit_beside_the_others():
    from relnet.control.settings import LoopSettings
    from relnet.study.experiments import protocol
    from relnet.study.specs import Protocol
    plain = protocol(Protocol("step", trials=1, calibrate=False))
    calibrated = protocol(Protocol("step", trials=1))   # a mismatched chip: calibrated
    assert [t.key + "_calibrated" for t in plain] == [t.key for t in calibrated]
    assert all(LoopSettings.from_json(t.settings).calibration == "fresh" for t in calibrated)
    assert all(LoopSettings.from_json(t.settings).calibration == "raw" for t in plain)
    # a chip without mismatch has nothing to calibrate: its keys say nothing of it
    ideal = protocol(Protocol("step", trials=1, profile="ideal"))
    assert not any(t.key.endswith("_calibrated") or t.settings["calibration"] != "raw"
                   for t in ideal)
    # under an output directory each chip's trials share one calibration file
    kept = protocol(Protocol("step", trials=2, chips=2, calibrate=True), out_dir="out")
    files = {}
    for t in kept:
        files.setdefault(t.settings["chip_seed"], set()).add(t.settings["calibration"])
    assert files[1] == {str(calibration_file("out", DEFAULT_PROFILE, 1))}
    assert files[2] == {str(calibration_file("out", DEFAULT_PROFILE, 2))}
    assert str(calibration_file("out", DEFAULT_PROFILE, 1)).startswith(
        f"out/calibrations/{DEFAULT_PROFILE}-")
    assert protocol(Protocol("step", trials=1, calibrate=True, dt_ms=0.05), out_dir="out")[
        0].settings["calibration"] == str(calibration_file("out", DEFAULT_PROFILE, 1, 0.05))
    assert str(calibration_file("out", DEFAULT_PROFILE, 1, 0.05)).endswith("_dt0.05")
    assert all(LoopSettings.from_json(t.settings).calibration_file() for t in kept)


@pytest.mark.slow
def test_calibrated_chip_holds_the_step_in_the_5_percent_band():
    """dynapse1_mm10 chip 1, the chip of the README's tables: uncalibrated, its network's
    zero of a - b lies 0.1 above the target and the head rests there; calibrated, the
    Kp 100 step 0.3 -> 0.85 comes into the +-5 % band and stays (from the trajectory).
    The calibration is the kept one (measured on first use in the test session, which
    the README's example and the other runs of this chip then read)."""
    from relnet.chip.profiles import load_profile
    from relnet.control.closed_loop import run_closed_loop
    from relnet.control.schedules import Step
    from relnet.control.settings import LoopSettings
    chip = load_profile("dynapse1_mm10")
    end, band = 0.85, 0.05 * 0.85
    tails = {}
    for calibrate in (False, True):
        settings = LoopSettings(kp=100, tau_s=0.75, duration_s=16.0, profile=chip.name,
                                seed=1001, chip_seed=1,
                                calibration="auto" if calibrate else "raw")
        result = run_closed_loop(Step(0.3, end, onset_s=1.0), settings, chip, progress=False)
        t, position = result.series["t"], result.series["position"]
        tails[calibrate] = np.abs(position[t >= 11.0] - end)
    assert np.mean(tails[False]) > band            # the bias the calibration removes
    assert np.max(tails[True]) <= band


@pytest.mark.slow
def test_output_into_a_reader_that_has_gone_is_not_an_error():
    """``relnet calibrate | head -1``: once head has gone, the table's lines have
    nowhere to go; that is no traceback and no failure."""
    import subprocess
    import sys
    command = ("import sys; from relnet.cli.main import main; "
               "sys.exit(main(['calibrate', '--n', '4', '--duration', '0.2', '--quiet']))")
    proc = subprocess.Popen([sys.executable, "-c", command], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE)
    proc.stdout.close()                       # the reader is gone before any output
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=300) == 0, err[-2000:]
    assert "Traceback" not in err and "Broken pipe" not in err
