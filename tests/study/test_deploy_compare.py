"""relnet's one-core DYNAP-SE2 configuration beside Rockpool's (needs rockpool 3.1.0:
``pip install ".[validate]"``; with samna, Rockpool's own config_from_specification)."""
import pytest
from conftest import optional_package

optional_package("rockpool")

from relnet.chip.profiles import load_profile               # noqa: E402
from relnet.study import deploy_compare                      # noqa: E402


@pytest.fixture(scope="module")
def compared():
    return deploy_compare.compare(load_profile("dynapse2"))


def test_every_cam_and_sram_entry_equals_rockpools(compared):
    """The 64 neurons' CAM entries (source, dendrite, mask) and SRAM destinations are
    Rockpool's; Rockpool also routes the core's 192 unused neurons to the FPGA."""
    assert compared["cam"]["equal"] == compared["cam"]["relnet_neurons"] == 64
    assert compared["cam"]["rockpool_only"] == []
    assert compared["cam_entries"] > 500
    assert compared["sram"]["equal"] == 64
    assert compared["sram"]["rockpool_only"] == list(range(64, 256))


def test_every_parameter_that_differs_is_explained(compared):
    rows = {r["bias"]: r for r in compared["parameters"]}
    assert len(rows) == 23
    shared = {b for b, r in rows.items() if r["why"].startswith("one synaptic current")}
    assert shared == set(deploy_compare.ONE_FOR_ALL_TYPES)
    for bias, r in rows.items():
        if r["relnet"] == r["rockpool"] or bias in shared:
            continue
        # relnet's code is the nearest on its linear table; on Rockpool's measured one
        # it is within 10 %, Rockpool's own within 2.5 %
        assert abs(r["relnet_nominal"] - r["wanted"]) <= 0.02 * r["wanted"]
        assert abs(r["relnet_measured"] - r["wanted"]) <= 0.10 * r["wanted"]
        assert abs(r["rockpool_measured"] - r["wanted"]) <= 0.025 * r["wanted"]
