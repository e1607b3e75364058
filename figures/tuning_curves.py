"""The Gaussian input tuning curves of Eq. 1.

    python figures/tuning_curves.py [--results results] [--out DIR] [--profile P] [--raw]
"""
from make_figure import main

main("tuning_curves")
