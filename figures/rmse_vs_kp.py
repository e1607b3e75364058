"""RMSE vs Kp, step and pursuit, mean +- std (paper Fig. Kp_mse).

    python figures/rmse_vs_kp.py [--results results] [--out DIR] [--profile P] [--raw]
"""
from make_figure import main

main("rmse_vs_kp")
