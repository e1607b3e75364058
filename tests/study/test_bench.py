"""The benchmark's standalone build stays in a scratch folder, removed after."""
import os
import tempfile

import pytest

from relnet.study.bench import standalone_bare


@pytest.mark.slow
@pytest.mark.standalone
def test_standalone_bench_builds_outside_the_working_folder_and_cleans_up(tmp_path,
                                                                          monkeypatch):
    work, scratch = tmp_path / "work", tmp_path / "scratch"
    work.mkdir()
    scratch.mkdir()
    monkeypatch.chdir(work)
    monkeypatch.setattr(tempfile, "tempdir", str(scratch))
    result = standalone_bare(0.05)
    assert "error" not in result, result
    assert result["rtf"] > 0 and result["compile_s"] > 0
    assert os.listdir(work) == []           # Brian2 would default to ./output
    assert os.listdir(scratch) == []        # the program's folder is removed after


def test_bench_runs_the_network_at_the_dt_asked(monkeypatch):
    from brian2 import ms

    from relnet.study import bench
    seen = {}
    real = bench._bare_network

    def spy(profile_name=bench.BENCH_PROFILE, dt_ms=bench.DEFAULT_DT_MS):
        built = real(profile_name, dt_ms)
        seen["dt"] = float(built.neurons.clock.dt / ms)
        return built

    monkeypatch.setattr(bench, "_bare_network", spy)
    rtf, objects, runs = bench.rtf_bare(0.02, dt_ms=0.2, repeats=3)
    assert seen["dt"] == 0.2 and rtf > 0 and objects == 5
    assert len(runs) == 3 and rtf == sorted(runs)[1]


def test_the_bench_table_shows_each_measured_figure_and_n_a_for_the_rest():
    from relnet.study.bench import table
    r = {"cpu": "cpu0", "profile": "ideal", "dt_s": 1e-4, "duration_s": 1.0,
         "rtf_bare": 0.3125, "rtf_bare_runs": [0.3, 0.3125, 0.33], "rtf_closed_loop": 0.35,
         "closed_loop_over_bare": 1.12, "rtf_closed_loop_runs": [0.35],
         "rtf_standalone_bare": None, "standalone_compile_s": None,
         "rtf_standalone_closed_loop": None, "cold_start_s": None,
         "parallel_efficiency": 0.875, "brian_objects": 5, "brian_objects_closed_loop": 7}
    text = table(r)
    assert "RTF 0.312 (median; runs 0.300, 0.312, 0.330)" in text
    assert "1.12x bare" in text and "0.875" in text and "compile n/a" in text
    assert "closed loop, cpp_standalone" not in text       # not measured, not shown
    assert "reproduce --quick" not in text
    assert "reproduce --quick, empty caches       12.500 s" in table({**r, "reproduce_quick_s": 12.5})


def test_the_timed_reproduction_runs_in_a_scratch_folder_with_empty_relnet_caches(
        monkeypatch):
    """A refused run comes back as its one-line error, and the caches it was given are
    scratch folders that are gone afterwards."""
    from relnet.study import bench
    seen = {}
    real = bench.subprocess.run

    def spy(command, env, **kw):
        seen.update(calibrations=env["RELNET_CALIBRATION_DIR"],
                    programs=env["RELNET_STANDALONE_DIR"])
        return real(command, env=env, **kw)
    monkeypatch.setattr(bench.subprocess, "run", spy)
    out = bench.reproduce_quick(engine="nope")
    assert "--engine" in out["error"] and "nope" in out["error"]
    assert seen["calibrations"] != os.environ.get("RELNET_CALIBRATION_DIR")
    assert not os.path.exists(os.path.dirname(seen["calibrations"]))
    assert os.path.dirname(seen["programs"]) == os.path.dirname(seen["calibrations"])
