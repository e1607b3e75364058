"""Open-loop decode error with each counter-measure removed (not in the paper).

    python figures/ablation.py [--results results] [--out figures] [--profile P]
"""
from make_figure import main

main("ablation")
