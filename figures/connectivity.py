"""The wiring of the relational network drawn from its netlist (paper Fig. net).

    python figures/connectivity.py [--results results] [--out figures] [--profile P]
"""
from make_figure import main

main("connectivity")
