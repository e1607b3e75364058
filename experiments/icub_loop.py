"""The paper's experiments on the iCub's own model beside the rotor (docs/icub.md).

The iCub's official model (icub-models) in MuJoCo as the plant, its neck yaw turned by
the robot's own velocity servo: the step (10 s), DTP and the sine at Kp 50, 100 and 150
(trace tau 0.75 s) on each calibrated chip and seed, each driving the rotor and the iCub
on the same chip and seed, both on the runtime engine. Trials are kept in OUT/icub and a
rerun resumes; the table goes to FIGURES/icub_loop.md, the figure to
FIGURES/icub_loop.png and the trials it was made from to FIGURES/icub_loop.sources.json
(FIGURES is OUT/figures unless --figures says). Needs pip install 'relnet[icub]'.

    python experiments/icub_loop.py [--chips 3] [--trials 3] [--profile dynapse1_mm10]
"""
from __future__ import annotations

from relnet.plants.icub_study import STUDY

from _common import add_figures_option, parse, run, study_spec


#: the published figures and tables (in figures/) this script's results make
FIGURES = ('icub_loop',)


def main() -> None:
    args = parse(__doc__, trials=3, chips=3, engine=False, extra=add_figures_option)
    made = STUDY.run(study_spec(args), made_by="experiments/icub_loop.py")
    print(made[0].read_text(), end="")


if __name__ == "__main__":
    run(main)
