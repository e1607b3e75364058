"""Shared fixtures. Brian2 compiles each new model once (Cython cache); the fixtures
keep the number of distinct simulations small so the suite stays quick."""
import importlib
import os

import pytest

from relnet.chip.profiles import load_profile

#: The optional packages this run must have, comma-separated (CI sets it: where the
#: install step named an extra, a package of it missing is a broken install).
REQUIRED_ENV = "RELNET_REQUIRE"


def optional_package(name: str):
    """The module ``name``: the tests that need it are skipped where it is not installed,
    unless :data:`REQUIRED_ENV` names it, where its absence fails them."""
    required = {m.strip() for m in os.environ.get(REQUIRED_ENV, "").split(",") if m.strip()}
    if name in required:
        try:
            return importlib.import_module(name)
        except ImportError as err:
            pytest.fail(f"{name} is required here ({REQUIRED_ENV}) and does not import: "
                        f"{err}", pytrace=False)
    return pytest.importorskip(name)


@pytest.fixture(scope="session")
def dynapse1():
    return load_profile("dynapse1")


@pytest.fixture(scope="session")
def ideal():
    return load_profile("ideal")


@pytest.fixture(autouse=True, scope="session")
def _session_caches(tmp_path_factory):
    """Calibrations made on first use and compiled programs go to folders of the test
    session, not the user's caches. The session's workers
    (pytest-xdist) share them: the kept store's lock lets one measure a chip while the
    other waits and reads it, and a program's build lock lets one compile it while the
    other waits and copies it. (Tests of the kept store and of the program cache
    themselves use their own folders.)"""
    root = tmp_path_factory.getbasetemp()
    if os.environ.get("PYTEST_XDIST_WORKER"):
        root = root.parent          # the session's folder, above each worker's own
    mp = pytest.MonkeyPatch()
    for variable, name in (("RELNET_CALIBRATION_DIR", "kept_calibrations"),
                           ("RELNET_STANDALONE_DIR", "compiled_programs")):
        folder = root / name
        folder.mkdir(exist_ok=True)
        mp.setenv(variable, str(folder))
    yield
    mp.undo()


#: The smallest calibration: 0.1 s windows, at most 2 entries per input, rests of 3
#: targets over 0.2 s, on the runtime bench (for so little, building a compiled bench for
#: each network size the tests use would cost more than it saves).
QUICK_CALIBRATION = dict(duration_s=0.1, settle_s=0.05, max_per_input=2, rest_points=3,
                         rest_settle_s=0.1, rest_s=0.2, engine="runtime")


def use_quick_calibration(mp: pytest.MonkeyPatch) -> None:
    """Make every calibration ``mp`` lives for the smallest (:data:`QUICK_CALIBRATION`),
    with the in-process cache of calibrations emptied and restored, so no other test
    reads one of these."""
    import functools

    from relnet.network import calibration
    mp.setattr(calibration, "CalibrationSettings", functools.partial(
        calibration.CalibrationSettings, **QUICK_CALIBRATION))
    mp.setattr(calibration, "_DONE", {})


@pytest.fixture
def quick_calibration(monkeypatch):
    """The smallest calibration (:func:`use_quick_calibration`), for tests of what is
    done with one rather than of what it chooses."""
    use_quick_calibration(monkeypatch)
