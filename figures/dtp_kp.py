"""Discrete target pursuit for Kp = 50, 100, 150 (paper Fig. K_p_fixed).

    python figures/dtp_kp.py [--results results] [--out DIR] [--profile P] [--raw]
"""
from make_figure import main

main("dtp_kp")
