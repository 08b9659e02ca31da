# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""python3 -m aggjkr COMMAND ... (or the 'aggjkr' command of a pip install).

The report modules in COMMANDS register their own subcommands; 'python3 -m
aggjkr COMMAND -h' gives one command's options. CSV is what examples/single-aggregate
writes (delta_wall, F_top, F_bottom, Z_agg); --r-agg is in grain radii (0.1 um).
"""
import argparse
import sys

from .io.readers import FormatError
from .reports import (friction, model_report, pile_compare, pile_report, pile_width,
                      single_aggregate, size_trend)

COMMANDS = (model_report, single_aggregate, friction, pile_report, pile_compare, pile_width,
            size_trend)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m aggjkr", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True, metavar="COMMAND")
    for module in COMMANDS:
        module.register(sub)
    a = ap.parse_args(argv)
    # the commands write files: no display is needed, and none is opened
    import matplotlib
    matplotlib.use("Agg")
    try:
        a.run(a)
    except (FormatError, ValueError, OSError) as e:
        print(f"aggjkr: error: {e}", file=sys.stderr)
        return 1
    return 0
