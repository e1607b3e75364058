"""Open-loop decode error with each counter-measure removed (not in the paper).

    python figures/ablation.py [--results results] [--out DIR] [--profile P] [--raw]
"""
from make_figure import main

main("ablation")
