"""Step responses for Kp = 50, 100, 150 with the +-5 % band (paper Fig. step).

    python figures/step_kp.py [--results results] [--out DIR] [--profile P] [--raw]
"""
from make_figure import main

main("step_kp")
