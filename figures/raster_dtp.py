"""Raster of A, B and C during discrete target pursuit, expected (black) and decoded (purple) error (paper Fig. raster_multi).

    python figures/raster_dtp.py [--results results] [--out DIR] [--profile P] [--raw]
"""
from make_figure import main

main("raster_dtp")
