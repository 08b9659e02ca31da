# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""The can against the flat walls: the piston's force of one or more
in.cylinder-compression runs (piston.csv) beside the top wall's force of
examples/single-aggregate at the same r_agg, seed and tau (force.csv), and
the side's outward radial force and the grains touching it; a table of the
mean forces over delta_wall bands.

    PYTHONPATH=build/python /usr/bin/python3 examples/cylinder-compression/compare.py \\
        --r-agg 16 --flat FORCE_CSV --can LABEL=PISTON_CSV [LABEL=PISTON_CSV ...] --out PNG
"""
import argparse

import numpy as np

from aggjkr.io import readers
from aggjkr.reports import plots

BANDS = ((0.4e-6, 0.8e-6), (0.8e-6, 1.1e-6), (1.1e-6, 1.3e-6), (1.3e-6, 1.5e-6))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--r-agg", type=float, required=True, help="aggregate radius in grain radii")
    ap.add_argument("--flat", required=True, help="force.csv of the flat-wall run")
    ap.add_argument("--can", nargs="+", required=True, help="LABEL=piston.csv of each can")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    import matplotlib.pyplot as plt
    flat = readers.read_csv(a.flat, required=("delta_wall", "F_top"))
    cans = [(c.split("=", 1)[0], readers.read_csv(c.split("=", 1)[1], required=(
        "delta_wall", "F_piston", "F_floor", "F_side", "on_side"))) for c in a.can]
    fig, (top, side) = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
    top.plot(flat["delta_wall"] * 1e6, flat["F_top"] * 1e6, lw=0.7, label="flat walls: top")
    print("| delta_wall (um) | flat walls: F_top (uN) | " +
          " | ".join(f"{label}: F_piston, F_side (uN), grains on the side" for label, _ in cans) + " |")
    print("|---|---|" + "---|" * len(cans))
    for lo, hi in BANDS:
        f = (flat["delta_wall"] >= lo) & (flat["delta_wall"] < hi)
        row = [f"{lo * 1e6:.1f}-{hi * 1e6:.1f}", f"{flat['F_top'][f].mean() * 1e6:.3g}"]
        for _, d in cans:
            s = (d["delta_wall"] >= lo) & (d["delta_wall"] < hi)
            row.append(f"{d['F_piston'][s].mean() * 1e6:.3g}, {d['F_side'][s].mean() * 1e6:.3g}, "
                       f"{d['on_side'][s].mean():.0f}")
        print("| " + " | ".join(row) + " |")
    for label, d in cans:
        x = d["delta_wall"] * 1e6
        touch = d["on_side"] > 0
        where = f"{x[np.argmax(touch)]:.3g} um" if touch.any() else "never"
        print(f"{label}: first grain on the side at delta_wall = {where}")
        top.plot(x, d["F_piston"] * 1e6, lw=0.7, label=f"{label}: piston")
        side.plot(x, d["F_side"] * 1e6, lw=0.7, label=f"{label}: side, outward radial force (uN)")
        side.plot(x, d["on_side"] / 10, lw=0.7, ls=":", label=f"{label}: grains on the side / 10")
    top.set_ylabel("force (uN)")
    top.legend(fontsize=7, loc="upper left")
    side.set_xlabel(r"$\delta_{\rm wall}$ (µm)")
    side.legend(fontsize=7, loc="upper left")
    top.set_title(f"one aggregate of {a.r_agg:g} r: flat walls against a can", fontsize=9)
    print(f"wrote {plots.finish(fig, a.out)}")


if __name__ == "__main__":
    main()
