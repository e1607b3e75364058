"""Which engine the open-loop studies run on, and that each trial is given it."""
import pytest

from relnet.study import openloop_studies
from relnet.study.openloop_studies import COMPILE_PAYS_S, engine_for, run_ablation
from relnet.study.specs import ABLATION_VARIANTS, Ablation


@pytest.fixture
def compiler(monkeypatch):
    """Set whether this machine's C++ compiler works."""
    def works(yes):
        monkeypatch.setattr(openloop_studies, "compiler_works", lambda: yes)
    return works


def test_auto_compiles_a_programs_trials_from_the_seconds_where_that_pays(compiler):
    compiler(True)
    assert engine_for("auto", COMPILE_PAYS_S) == "standalone"
    assert engine_for("auto", COMPILE_PAYS_S - 1) == "runtime"
    assert engine_for("runtime", 1e6) == "runtime"
    assert engine_for("standalone", 1.0) == "standalone"
    compiler(False)
    assert engine_for("auto", 1e6) == "runtime"


def _ablation_engines(monkeypatch, tmp_path, **kw):
    """``{(profile, variant): engines of its trials}`` of the ablation ``kw`` asks for,
    from the trials handed to the sweep (none run)."""
    handed = []
    monkeypatch.setattr(openloop_studies, "run_trials",
                        lambda trials, *a, **k: handed.extend(trials) or {})
    run_ablation(Ablation(**kw), tmp_path, progress=False)
    engines = {}
    for key, fn, kwargs in handed:
        spec = kwargs["spec"]
        variant = "full" if not spec.without else spec.without[0]
        engines.setdefault((spec.profile, variant), set()).add(spec.engine)
    return engines


def test_auto_compiles_the_published_ablation_not_the_quick_one(compiler, monkeypatch,
                                                                tmp_path):
    """A variant's program serves all three profiles: the published ablation's 7 chips
    of 16 pairs (112 s a program) are compiled, the quick one's 3 chips of 8 pairs
    (24 s) are not, and a given engine is taken as given."""
    compiler(True)
    published = _ablation_engines(monkeypatch, tmp_path, seeds=3, points=16)
    assert len(published) == 3 * len(ABLATION_VARIANTS)
    assert set().union(*published.values()) == {"standalone"}
    quick = _ablation_engines(monkeypatch, tmp_path, seeds=1, points=8)
    assert set().union(*quick.values()) == {"runtime"}
    forced = _ablation_engines(monkeypatch, tmp_path, seeds=1, points=8, engine="standalone")
    assert set().union(*forced.values()) == {"standalone"}
