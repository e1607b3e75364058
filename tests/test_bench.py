"""The benchmark's standalone build stays in a scratch folder."""
import os

from relnet.bench import standalone_bare


def test_standalone_bench_builds_outside_the_working_folder(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = standalone_bare(0.05)
    assert "error" not in result, result
    assert result["rtf"] > 0 and result["compile_s"] > 0
    assert os.listdir(tmp_path) == []       # Brian2 would default to ./output
