# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""python3 -m aggjkr COMMAND ...

  fit-single CSV --r-agg N          fit the section-4 law to a single-aggregate run
  plot-single CSV --r-agg N --out PNG   force-displacement plot with the fit
  model --r-agg N [--phi-min A --phi-max B --n K]   the model on a phi grid as CSV
  plot-model --r-agg N --out PNG [--tau T | --v-wall V] [--n-agg N --box B]
                                    the compression-curve model, shaded below the
                                    dynamic pressure of an exp squeeze (tau) or of
                                    a constant-speed one (v_wall)
  pile-report DIR --r-agg N --out OUTDIR [--seeds DIR ...] [--single CSV ...]
                                    the paper's figure set and a summary table
                                    from a run of examples/pile-compression; the
                                    runs (seeds) against the model, its force
                                    law fitted to the single aggregates given
  pile-compare --without DIR --with DIR --r-agg N --out PNG
                                    two pile runs of the same squeeze without and
                                    with friction: pressure, <Z_str>, <delta_agg>
                                    and V_rot,RMS in one figure, and a table
  section4 CSV... --out PNG         fits of single-aggregate runs named rR-sS
                                    (e.g. r32-s1.csv): a table per run and per
                                    r_agg, and the r_agg scaling figure
  friction --without CSV... --with CSV... --out PNG
                                    runs without and with friction (tangential
                                    wada), paired by r_agg and seed: the fits side
                                    by side, the frictional runs' first brittle
                                    failure, and the force curves in one figure
  friction-rate --slow CSV... --fast CSV...
                                    frictional runs of the same r_agg and seed at
                                    two taus: k_agg, first failure and F_top side
                                    by side

CSV is what examples/single-aggregate writes (delta_wall, F_top, F_bottom,
Z_agg); --r-agg is in grain radii (0.1 um).
"""
import argparse
import sys

import numpy as np

from . import fit, friction, model, plots, readers, section4


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m aggjkr", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    for name in ("fit-single", "plot-single"):
        s = sub.add_parser(name)
        s.add_argument("csv")
        s.add_argument("--r-agg", type=float, required=True)
        if name == "plot-single":
            s.add_argument("--out", required=True)
    s = sub.add_parser("model")
    s.add_argument("--r-agg", type=float, required=True)
    s.add_argument("--phi-min", type=float, default=0.08)
    s.add_argument("--phi-max", type=float, default=0.9)
    s.add_argument("--n", type=int, default=200)
    s = sub.add_parser("plot-model")
    s.add_argument("--r-agg", type=float, required=True)
    s.add_argument("--out", required=True)
    g = s.add_mutually_exclusive_group()
    g.add_argument("--v-wall", type=float, default=None, help="constant wall speed (m/s)")
    g.add_argument("--tau", type=float, default=None, help="exp squeeze time scale (s)")
    s.add_argument("--n-agg", type=int, default=200, help="aggregates in the pile (for --tau)")
    s.add_argument("--box", type=float, default=12.0, help="box side in r_agg (for --tau)")
    s = sub.add_parser("section4")
    s.add_argument("csv", nargs="+")
    s.add_argument("--out", required=True)
    s = sub.add_parser("friction")
    s.add_argument("--without", nargs="+", required=True)
    s.add_argument("--with", dest="with_", nargs="+", required=True)
    s.add_argument("--out", required=True)
    s = sub.add_parser("friction-rate")
    s.add_argument("--slow", nargs="+", required=True)
    s.add_argument("--fast", nargs="+", required=True)
    s = sub.add_parser("pile-report")
    s.add_argument("dir")
    s.add_argument("--r-agg", type=float, required=True)
    s.add_argument("--out", required=True)
    s.add_argument("--seeds", nargs="+", default=(), help="runs of other seeds, same r_agg")
    s.add_argument("--single", nargs="+", default=(),
                   help="single-aggregate force.csv files of this r_agg (the model's force law)")
    s = sub.add_parser("pile-compare")
    s.add_argument("--without", required=True)
    s.add_argument("--with", dest="with_", required=True)
    s.add_argument("--r-agg", type=float, required=True)
    s.add_argument("--out", required=True)
    a = ap.parse_args(argv)
    r = model.DEFAULT.r
    r_agg = a.r_agg * r if hasattr(a, "r_agg") else None
    try:
        if a.cmd in ("fit-single", "plot-single"):
            d = readers.read_csv(a.csv, required=("delta_wall", "F_top"))
            res = fit.fit_aggregate_force(d["delta_wall"], d["F_top"], r_agg)
            fmax = (f"F_max = {res.values['F_max']:.4g} ± {res.errors['F_max']:.2g} N"
                    if np.isfinite(res.values["F_max"]) else "F_max not reached in the run")
            print(f"k_agg = {res.values['k_agg']:.4g} ± {res.errors['k_agg']:.2g} N/m, {fmax}, "
                  f"Y_agg = {res.values['Y_agg']:.4g} ± {res.errors['Y_agg']:.2g} Pa "
                  f"(r_agg = {a.r_agg:g} r; paper: k = {model.k_agg(r_agg):.3g} N/m, "
                  f"F_max = {model.F_max(r_agg):.3g} N, Y = 1.0e6 Pa)")
            if a.cmd == "plot-single":
                plots.force_displacement(a.out, d["delta_wall"], d["F_top"], d.get("F_bottom"),
                                         d.get("Z_agg"), res, r_agg,
                                         title=f"single aggregate, r_agg = {a.r_agg:g} r")
                print(f"wrote {a.out}")
        elif a.cmd == "model":
            phi = np.linspace(a.phi_min, a.phi_max, a.n)
            P, stage = model.pressure(phi, r_agg)
            s = phi / model.DEFAULT.phi_agg
            print("phi,phi_str,P,stage,P_S1,P_S2,P_S3")
            for row in zip(phi, s, P, stage, model.P_S1(s, r_agg), model.P_S2(s, r_agg),
                           model.P_S3(phi, r_agg)):
                print(",".join(f"{v:.6g}" for v in row))
        elif a.cmd == "plot-model":
            if a.tau is not None:
                h = model.solid_height(a.n_agg, r_agg, a.box * r_agg)
                plots.compression_curve(a.out, r_agg, tau=a.tau, solid_height=h)
            else:
                plots.compression_curve(a.out, r_agg, v_wall=a.v_wall)
            print(f"wrote {a.out}")
        elif a.cmd == "pile-report":
            from . import pile_report
            written = pile_report.report(a.dir, a.r_agg, a.out, seeds=a.seeds, single=a.single)
            for path in written.values():
                print(f"wrote {path}")
        elif a.cmd == "pile-compare":
            from . import pile_compare
            runs = pile_compare.load(a.without, a.with_)
            print("\n".join(pile_compare.table(runs, r_agg)))
            print(f"wrote {pile_compare.figure(a.out, runs, r_agg)}")
        elif a.cmd == "section4":
            runs = [section4.summarize(path) for path in a.csv]
            print(f"{section4.tau_label(runs)} (from the rows)")
            print(section4.table(runs))
            print(f"wrote {section4.scaling_figure(a.out, runs)}")
        elif a.cmd == "friction":
            matched = friction.pairs(a.without, a.with_)
            print(f"{section4.tau_label([m[2] for m in matched])} (from the rows)")
            print(friction.table(matched))
            print(friction.failure_table(matched))
            print(f"wrote {friction.figure(a.out, matched)}")
        elif a.cmd == "friction-rate":
            matched = friction.rate_pairs(a.slow, a.fast)
            print(f"slow: {section4.tau_label([m[2] for m in matched])} (from the rows)")
            print(friction.rate_table(matched))
    except (readers.FormatError, ValueError, OSError) as e:
        print(f"aggjkr: error: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
