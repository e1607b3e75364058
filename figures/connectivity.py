"""The wiring of the relational network drawn from its netlist (paper Fig. net).

    python figures/connectivity.py [--results results] [--out DIR] [--profile P] [--raw]
"""
from make_figure import main

main("connectivity")
