"""Step responses for trace tau = 0.005, 0.75, 5 s (paper Fig. traceTau_fixed).

    python figures/step_tau.py [--results results] [--out DIR] [--profile P] [--raw]
"""
from make_figure import main

main("step_tau")
