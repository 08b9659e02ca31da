# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""The frictional pile with the twisting constant of before 2026-12-17
(k_t = (16/3) G* a^3, wada/) against the same pile with k_t = (16/3) (G/2) a^3
(wada-Gt/), over the phi range the second reached: mean wall pressure,
<Z_str> and V_rot,RMS in phi bins.

    PYTHONPATH=build/python /usr/bin/python3 examples/pile-compression/results-friction/compare_kt.py \
        examples/pile-compression/results-friction/wada/compression.txt \
        examples/pile-compression/results-friction/wada-Gt/compression.txt
"""
import sys

import numpy as np

from aggjkr.io import pile_run

BINS = ((0.10, 0.15), (0.15, 0.17), (0.17, 0.19), (0.19, 0.21), (0.21, 0.23), (0.23, 0.25),
        (0.25, 0.27), (0.27, 0.29))


def main(old_path, new_path):
    old, new = pile_run.read_curve(old_path), pile_run.read_curve(new_path)
    hi = new["phi"][-1]
    print(f"phi of the second run: {new['phi'][0]:.4f} -> {hi:.4f} ({int(new['step'][-1])} steps)")
    print("| phi | P, old k_t (Pa) | P, new k_t (Pa) | new/old | <Z_str> old, new "
          "| V_rot,RMS old, new (m/s) |")
    print("|---|---|---|---|---|---|")
    for lo, up in BINS:
        if up > hi:
            break
        mo = (old["phi"] >= lo) & (old["phi"] < up)
        mn = (new["phi"] >= lo) & (new["phi"] < up)
        po = np.mean(0.5 * (old["P_top"] + old["P_bottom"])[mo])
        pn = np.mean(0.5 * (new["P_top"] + new["P_bottom"])[mn])
        print(f"| {lo:.2f}-{up:.2f} | {po:.4g} | {pn:.4g} | {pn / po:.3f} | "
              f"{np.mean(old['Z_str'][mo]):.2f}, {np.mean(new['Z_str'][mn]):.2f} | "
              f"{np.mean(old['V_rot'][mo]):.3g}, {np.mean(new['V_rot'][mn]):.3g} |")


if __name__ == "__main__":
    main(*sys.argv[1:3])
