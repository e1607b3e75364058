"""Shared fixtures. Brian2 compiles each new model once (Cython cache); the fixtures
keep the number of distinct simulations small so the suite stays quick."""
import pytest

from relnet.chip.profiles import load_profile


@pytest.fixture(scope="session")
def dynapse1():
    return load_profile("dynapse1")


@pytest.fixture(scope="session")
def ideal():
    return load_profile("ideal")


@pytest.fixture(autouse=True, scope="session")
def _kept_calibrations(tmp_path_factory):
    """Calibrations made on first use go to a folder of the test session, not the
    user's cache."""
    mp = pytest.MonkeyPatch()
    mp.setenv("RELNET_CALIBRATION_DIR", str(tmp_path_factory.mktemp("kept_calibrations")))
    yield
    mp.undo()
