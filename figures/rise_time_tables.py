"""Rise time vs Kp and vs tau (paper Tables I and II), Markdown and CSV.

    python figures/rise_time_tables.py [--results results] [--out DIR] [--profile P] [--raw]
"""
from make_figure import main

main("rise_time_tables")
