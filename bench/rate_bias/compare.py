# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""Compare the compression curve of a run at one squeeze rate (the pile
deck's compression.txt) with its continuation at another (in.rate_bias's
rate.txt) over the phi range both cover: mean wall pressure, <Z_str>,
<delta_agg>, <Z> in phi bins, and over the whole overlap. The
continuation's first --skip-steps steps (default 20000) are left out of
both: its new wall fix starts without the grains' wall contacts, and the
wall pressures swing by up to 10x over the first 10-20 rows. With
--stage1 R_AGG (grain radii) it also gives the continuation's stage-1
table as pile-report does (P at each phi_str with the standard error of
six blocks of its rows, P_dyn, P_S1): a slow segment that resolves stage 1.

    PYTHONPATH=build/python /usr/bin/python3 bench/rate_bias/compare.py RUN/compression.txt rate.txt [BINS] [--skip-steps N] [--stage1 R_AGG]
"""
import argparse
from types import SimpleNamespace

import numpy as np

from aggjkr.io import pile_run
from aggjkr.io.readers import read_ave_time
from aggjkr.physics import model
from aggjkr.reports.pile_report import stage1_lines


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("curve")
    ap.add_argument("rate")
    ap.add_argument("bins", nargs="?", type=int, default=4)
    ap.add_argument("--skip-steps", type=int, default=20000)
    ap.add_argument("--stage1", type=float, metavar="R_AGG",
                    help="also the continuation's stage-1 table, r_agg in grain radii")
    opt = ap.parse_args()
    base = pile_run.read_curve(opt.curve)
    t = read_ave_time(opt.rate)
    cols = list(t)
    other = {"step": t[cols[0]], "phi": t[cols[3]], "P": 0.5 * (t[cols[4]] + t[cols[5]]),
             "Z_str": t[cols[6]], "delta_agg": t[cols[7]], "Z": t[cols[8]]}
    ref = {"phi": base["phi"], "P": 0.5 * (base["P_top"] + base["P_bottom"]),
           "Z_str": base["Z_str"], "delta_agg": base["delta_agg"], "Z": base["Z"]}
    kept = other["step"] >= other["step"][0] + max(opt.skip_steps, 1)
    if not kept.any():
        raise SystemExit(f"{opt.rate}: no rows past the first {opt.skip_steps} steps")
    if opt.stage1 is not None:
        # rate.txt's first columns are compression.txt's: time, L_z, phi, P_top, P_bottom
        run = SimpleNamespace(curve={n: t[cols[k]][kept] for k, n in
                                     enumerate(("step", "time", "L_z", "phi", "P_top",
                                                "P_bottom"))})
        p = model.DEFAULT
        print("\n".join(stage1_lines(run, opt.stage1 * p.r, p)).lstrip("\n") + "\n")
    other = {k: v[kept] for k, v in other.items()}
    lo, hi = other["phi"][0], other["phi"][-1]
    edges = np.linspace(lo, hi, opt.bins + 1)
    print(f"phi {lo:.4f} to {hi:.4f} (the second run's first {opt.skip_steps} steps left out): "
          f"{np.sum((ref['phi'] >= lo) & (ref['phi'] <= hi))} rows of the first run, "
          f"{len(other['phi'])} of the second")
    print("| phi | P first (Pa) | P second (Pa) | second/first | <Z_str> first, second "
          "| <delta_agg>/r first, second | <Z> first, second |")
    print("|---|---|---|---|---|---|---|")
    for a, b in zip(list(edges[:-1]) + [lo], list(edges[1:]) + [hi]):
        r = (ref["phi"] >= a) & (ref["phi"] <= b)
        o = (other["phi"] >= a) & (other["phi"] <= b)
        if not r.any() or not o.any():
            continue
        m = lambda d, s, k: float(np.mean(d[k][s]))
        label = f"{a:.3f}-{b:.3f}" + (" (all)" if (a, b) == (lo, hi) else "")
        print(f"| {label} | {m(ref, r, 'P'):.4g} | {m(other, o, 'P'):.4g} | "
              f"{m(other, o, 'P') / m(ref, r, 'P'):.3f} | {m(ref, r, 'Z_str'):.2f}, "
              f"{m(other, o, 'Z_str'):.2f} | {m(ref, r, 'delta_agg') / 1e-7:.2f}, "
              f"{m(other, o, 'delta_agg') / 1e-7:.2f} | {m(ref, r, 'Z'):.3f}, {m(other, o, 'Z'):.3f} |")


if __name__ == "__main__":
    main()
