"""The PID program on the standalone engine against the runtime loop (a file of its own,
so that pytest-xdist runs this compile beside test_standalone.py's, not after them)."""
import json

import numpy as np
import pytest

from relnet.chip.profiles import load_profile
from relnet.control.closed_loop import run_closed_loop
from relnet.control.schedules import Step
from relnet.control.settings import LoopSettings
from relnet.pid.terms import TermsConfig
from test_standalone import BASE, _standalone

pytestmark = [pytest.mark.slow, pytest.mark.standalone]


def test_both_engines_agree_on_a_pid_trial_under_every_disturbance(tmp_path):
    """A PID program (the I and D populations and their readers compiled in), with a
    velocity offset, a load torque and friction: the runtime loop's trajectory within
    the tolerance of the P trials above; with a D readout trim, which both apply alike
    (the D terms they read agree, and differ from the untrimmed one's)."""
    trim = tmp_path / "trim.json"
    size = TermsConfig().e_size
    trim.write_text(json.dumps({"gains": {"L_pos": [0.5, 1.5] * (size // 2),
                                          "L_neg": [1.5, 0.5] * (size // 2)}}))
    pid = {**BASE, "controller": "pid", "disturbance_deg_s": 10.0, "load_torque_n_m": 0.05,
           "friction_n_m": 0.02, "term_trim": str(trim)}
    (run,) = _standalone([dict(pid)], tmp_path / "cache")
    ref = run_closed_loop(Step(0.3, 0.85, onset_s=0.5), LoopSettings.from_json(pid),
                          load_profile(BASE["profile"]), progress=False)
    assert np.max(np.abs(np.asarray(run["position"]) - ref.series["position"])) <= 0.02
    assert np.any(ref.series["i"] != 0) and np.any(ref.series["d"] != 0)
    n = min(len(run["d"]), len(ref.series["d"]))
    gap = np.abs(np.asarray(run["d"][:n]) - ref.series["d"][:n]).mean()
    untrimmed = run_closed_loop(Step(0.3, 0.85, onset_s=0.5),
                                LoopSettings.from_json({**pid, "term_trim": None}),
                                load_profile(BASE["profile"]), progress=False)
    assert gap < 0.5 * np.abs(untrimmed.series["d"][:n] - ref.series["d"][:n]).mean()
    # and in the D term's own units: the engines' D terms agree to 0.02 on average and
    # 0.1 at worst (measured 0.005 and 0.06, where |d| averages 0.37 and reaches 1.1)
    assert gap <= 0.02 and np.abs(ref.series["d"][:n]).mean() > 0.1
    assert np.max(np.abs(np.asarray(run["d"][:n]) - ref.series["d"][:n])) <= 0.1
