"""RMSE vs trace tau, step and pursuit, mean +- std (paper Fig. tau_mse).

    python figures/rmse_vs_tau.py [--results results] [--out DIR] [--profile P] [--raw]
"""
from make_figure import main

main("rmse_vs_tau")
