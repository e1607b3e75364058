"""Run by tests/control/test_standalone.py in a fresh interpreter (Brian2 picks its device once
per process): closed-loop trials on the standalone engine, their measures and
trajectories as JSON on the last line of stdout."""
import json
import sys

from relnet.chip.profiles import load_profile
from relnet.control.closed_loop import run_closed_loop
from relnet.control.schedules import Step
from relnet.control.settings import LoopSettings


def main(spec):
    out = []
    for run in spec["runs"]:
        settings = LoopSettings.from_json({"engine": run.pop("engine", "standalone"), **run})
        result = run_closed_loop(Step(0.3, 0.85, onset_s=0.5), settings,
                                 load_profile(settings.profile), progress=False)
        out.append({"measures": result.measures, "position": result.series["position"].tolist(),
                    "c": [x if x == x else None for x in result.series["c"].tolist()],
                    # the D term, where the controller has one
                    "d": result.series["d"].tolist() if "d" in result.series else None,
                    "run_wall_s": result.run_wall_s})
    return out


if __name__ == "__main__":
    print(json.dumps(main(json.loads(sys.argv[1]))))
