"""The fully spiking loop beside the paper's P loop (docs/pfm.md).

Beyond the paper, as its discussion proposes: pointer neurons on the chip read C and
their spikes drive a DC motor by pulses, with no decoder on the host. On each
calibrated chip: the pointers' open-loop transfer (their rate difference against
a - b) and its latency after a step; then the step, P at Kp 50, 100 and 150 and PFM at
the pulse widths matched to them in rise time, on the same chips and seeds, with the
latency from C's switch to what drives the head, and the chip's events and power;
then DTP and sine, P at Kp 100 beside PFM at its matched width, on the same seeds.
Trials are kept in OUT/pfm and a rerun resumes; the tables go to FIGURES/pfm_loop.md,
the figure to FIGURES/pfm_loop.png and the trials it was made from to
FIGURES/pfm_loop.sources.json (FIGURES is OUT/figures unless --figures says).

With --trim-pointers, each chip's pointer entries are also fitted to its C
(relnet.pfm.pointer_trim) and the transfer measured with them.

    python experiments/pfm_loop.py [--chips 3] [--trials 3] [--profile dynapse1_mm10]
        [--trim-pointers]
"""
from __future__ import annotations
from argparse import ArgumentParser
from relnet.pfm.reproduction import STUDY

from _common import add_figures_option, parse, run, study_spec


#: the published figures and tables (in figures/) this script's results make
FIGURES = ('pfm_loop',)


def _options(parser: ArgumentParser) -> None:
    add_figures_option(parser)
    parser.add_argument("--trim-pointers", action="store_true", help="also fit each "
                        "chip's pointer entries (kept as OUT/pfm/pointer_trim_chipN.json, "
                        "for --pointer-trim) and measure the transfer with them; the "
                        "loops keep the graded entries")


def main() -> None:
    args = parse(__doc__, trials=3, chips=3, engine=False, extra=_options)
    made = STUDY.run(study_spec(args), made_by="experiments/pfm_loop.py",
                     trim=args.trim_pointers)
    print(made[0].read_text(), end="")


if __name__ == "__main__":
    run(main)
