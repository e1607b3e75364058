"""Target and encoder in sinusoidal pursuit (paper Fig. curve_sin).

    python figures/sine_trajectories.py [--results results] [--out DIR] [--profile P] [--raw]
"""
from make_figure import main

main("sine_trajectories")
