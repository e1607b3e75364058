"""The ablation of the counter-measures on calibrated chips (not in the paper).

    python figures/ablation_calibrated.py [--results results] [--out figures]
"""
from make_figure import main

main("ablation_calibrated")
