"""Raster of A, B and C during sinusoidal pursuit (paper Fig. raster_sin).

    python figures/raster_sine.py [--results results] [--out DIR] [--profile P] [--raw]
"""
from make_figure import main

main("raster_sine")
