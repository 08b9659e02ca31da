# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""The paper's section-4 set from the force.csv files of
examples/single-aggregate: the fit of each run, means and spreads per
r_agg, and the scaling figure (k_agg ~ r_agg, F_max ~ r_agg^2, Y_agg
independent of r_agg) against the paper's laws."""
import os

import numpy as np

from ..analysis.single import mean_sd, summarize, tau_label
from ..io import readers
from ..physics import fit, model
from . import plots

# the squeeze time scale of the paper's section-4 runs (s)
PAPER_TAU = 1e-4


def _pm(mean, sd, scale=1.0):
    if not np.isfinite(mean):
        return "-"
    return f"{mean * scale:.3g}" + (f" ± {sd * scale:.2g}" if np.isfinite(sd) else "")


def table(runs, params=None):
    """Markdown: one row per run, then mean ± sd per r_agg against the paper."""
    p = params or model.DEFAULT
    lines = ["| r_agg | seed | k_agg (N/m) | F_max (uN) | Y_agg (MPa) | <Z_agg> start -> end "
             "| (F_top - F_bottom) / F_top |", "|---|---|---|---|---|---|---|"]
    for r in sorted(runs, key=lambda r: (r.r_agg_r, r.seed)):
        F = (f"{r.F_max * 1e6:.3g} ± {r.F_max_err * 1e6:.2g}" if np.isfinite(r.F_max)
             else f"not reached by {r.delta_end * 1e6:.2g} um")
        lines.append(f"| {r.r_agg_r} r | {r.seed} | {r.k:.3g} ± {r.k_err:.2g} | {F} | "
                     f"{r.Y / 1e6:.3g} | {r.Z_start:.2f} -> {r.Z_end:.2f} | "
                     f"{100 * r.top_bottom:+.1f}% |")
    for ra in sorted({r.r_agg_r for r in runs}):
        group = [r for r in runs if r.r_agg_r == ra]
        R = ra * p.r
        k, ks, n = mean_sd(r.k for r in group)
        F, Fs, nF = mean_sd(r.F_max for r in group)
        Y, Ys, _ = mean_sd(r.Y for r in group)
        lines.append(f"| {ra} r | mean ± sd of {n} | {_pm(k, ks)} | "
                     f"{_pm(F, Fs, 1e6)} ({nF} with a plateau) | {_pm(Y, Ys, 1e-6)} | | |")
        lines.append(f"| {ra} r | paper's law | {model.k_agg(R, p):.3g} | "
                     f"{model.F_max(R, p) * 1e6:.3g} | 1.0 | | |")
    return "\n".join(lines)


def scaling_figure(out, runs, params=None):
    """k_agg, F_max and Y_agg against r_agg, log-log: each run, the mean
    and sd per r_agg, and the paper's laws."""
    import matplotlib.pyplot as plt
    from matplotlib.ticker import FormatStrFormatter, NullFormatter
    p = params or model.DEFAULT
    if not runs:
        raise ValueError("scaling_figure: no runs")
    sizes = sorted({r.r_agg_r for r in runs})
    grid = np.geomspace(min(sizes) / 1.3, max(sizes) * 1.3, 50)
    panels = (("k", r"$k_{\rm agg}$ (N/m)", 1.0, lambda R: model.k_agg(R, p),
               r"paper: 5 N/m $\times\ r_{\rm agg}/32r$"),
              ("F_max", r"$F_{\rm max}$ (µN)", 1e6, lambda R: model.F_max(R, p),
               r"paper: 5 µN $\times\ (r_{\rm agg}/32r)^2$"),
              ("Y", r"$Y_{\rm agg}$ (MPa)", 1e-6, lambda R: np.full_like(R, 1e6),
               "paper: 1.0 MPa"))
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.6))
    for ax, (attr, ylabel, unit, law, law_label) in zip(axes, panels):
        x = np.array([r.r_agg_r for r in runs], dtype=float)
        y = np.array([getattr(r, attr) for r in runs]) * unit
        ok = np.isfinite(y)
        ax.plot(x[ok], y[ok], "o", ms=4, alpha=0.5, label=f"runs ({attr})")
        means = [mean_sd(getattr(r, attr) for r in runs if r.r_agg_r == s) for s in sizes]
        ms = np.array([m[0] for m in means]) * unit
        sd = np.nan_to_num(np.array([m[1] for m in means]) * unit)
        ax.errorbar(sizes, ms, yerr=sd, fmt="s", color="k", capsize=3)
        ax.plot(sizes, ms, "s", color="k", label=f"mean ({attr})")
        ax.plot(grid, law(grid * p.r) * unit, "k--", lw=1, label=law_label)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xticks(sizes)
        ax.set_xticklabels([str(s) for s in sizes])
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.yaxis.set_major_formatter(FormatStrFormatter("%g"))
        ax.yaxis.set_minor_formatter(FormatStrFormatter("%g"))
        ax.set_xlabel(r"$r_{\rm agg}$ (grain radii)")
        ax.set_ylabel(ylabel)
        ax.legend(fontsize=7)
    fig.suptitle(f"single-aggregate compression (section 4), {tau_label(runs)}", fontsize=10)
    return plots.finish(fig, out)


# the paper's figure of each r_agg's force curves: Fig. 19 (16 r, five
# runs), Fig. 16a (32 r, five runs), Fig. 15 and 16b (64 r; one run here)
PAPER_FIGURE = {16: "Fig. 19", 32: "Fig. 16a", 64: "Figs. 15, 16b"}


def force_curves_figure(out, runs, params=None):
    """The force-displacement curves of every run of one r_agg with the
    section-4 law (k_agg and F_max the means of the runs' fits, and the
    paper's law scaled to this r_agg), and <Z_agg> against delta_wall
    below: the paper's Figs. 15, 16 and 19."""
    import matplotlib.pyplot as plt
    p = params or model.DEFAULT
    sizes = {r.r_agg_r for r in runs}
    if len(sizes) != 1:
        raise ValueError(f"force_curves_figure: runs of one r_agg, got {sorted(sizes)}")
    ra = sizes.pop()
    R = ra * p.r
    fig, (af, az) = plt.subplots(2, 1, figsize=(6, 6.2), sharex=True)
    for r in sorted(runs, key=lambda r: r.seed):
        d = r.curve["delta_wall"] * 1e6
        af.plot(d, r.curve["F_top"] * 1e6, lw=0.8, label=f"seed {r.seed}")
        az.plot(d, r.curve["Z_agg"], lw=0.8, label=f"seed {r.seed}")
    grid = np.linspace(0.0, max(r.delta_end for r in runs), 400)
    k, _, n = mean_sd(r.k for r in runs)
    F, _, nF = mean_sd(r.F_max for r in runs)
    af.plot(grid * 1e6, model.aggregate_force(grid, R, p, k=k, Fmax=F if nF else np.inf) * 1e6,
            "k--", lw=1.2, label=f"law, mean fit of {n}: k = {k:.3g} N/m, " +
            (f"F_max = {F * 1e6:.3g} µN ({nF} with a plateau)" if nF else "no plateau"))
    af.plot(grid * 1e6, model.aggregate_force(grid, R, p) * 1e6, color="0.5", ls=":",
            label=f"paper's law at {ra} r: k = {model.k_agg(R, p):.3g} N/m, "
                  f"F_max = {model.F_max(R, p) * 1e6:.3g} µN")
    af.set_ylabel(r"$F_{\rm top}$ (µN)")
    af.legend(fontsize=6, loc="upper left")   # empty there: F rises with delta
    az.set_ylabel(r"$\langle Z_{\rm agg}\rangle$")
    az.set_xlabel(r"$\delta_{\rm wall}$ (µm)")
    where = PAPER_FIGURE.get(ra, "no figure of the paper")
    af.set_title(f"single aggregates, r_agg = {ra} r ({where}), {tau_label(runs)}", fontsize=9)
    return plots.finish(fig, out)


# ---------------------------------------------------------------- commands

def _fit_single(a):
    p = model.DEFAULT
    r_agg = a.r_agg * p.r
    d = readers.read_csv(a.csv, required=("delta_wall", "F_top"))
    res = fit.fit_plateau_first(d["delta_wall"], d["F_top"], r_agg)
    if res is not None:
        how = (f"F_max the mean beyond delta_wall = {1.25 * model.delta_crit(r_agg) * 1e6:.3g} um, "
               "k with it fixed; errors from a block bootstrap")
    else:
        res = fit.fit_aggregate_force(d["delta_wall"], d["F_top"], r_agg)
        how = "no plateau: k alone, F_max not reached" if np.isnan(res.values["F_max"]) else \
            "joint fit of k and F_max"
    fmax = (f"F_max = {res.values['F_max']:.4g} ± {res.errors['F_max']:.2g} N"
            if np.isfinite(res.values["F_max"]) else "F_max not reached in the run")
    tau = (model.exp_squeeze_tau(d["time"], 2 * r_agg - d["delta_wall"]) if "time" in d
           else float("nan"))
    print(f"k_agg = {res.values['k_agg']:.4g} ± {res.errors['k_agg']:.2g} N/m, {fmax}, "
          f"Y_agg = {res.values['Y_agg']:.4g} ± {res.errors['Y_agg']:.2g} Pa "
          f"(r_agg = {a.r_agg:g} r, tau = {tau:.1e} s from the rows; {how})")
    print(f"the paper at its tau = {PAPER_TAU:.1e} s: k = {model.k_agg(r_agg):.3g} N/m, "
          f"F_max = {model.F_max(r_agg):.3g} N, Y = 1.0e6 Pa")
    if a.cmd == "plot-single":
        plots.force_displacement(a.out, d["delta_wall"], d["F_top"], d.get("F_bottom"),
                                 d.get("Z_agg"), res, r_agg,
                                 title=f"single aggregate, r_agg = {a.r_agg:g} r, "
                                       f"tau = {tau:.1e} s")
        print(f"wrote {a.out}")


def _section4(a):
    runs = [summarize(path) for path in a.csv]
    print(f"{tau_label(runs)} (from the rows)")
    print(table(runs))
    print(f"wrote {scaling_figure(a.out, runs)}")
    if a.curves:
        os.makedirs(a.curves, exist_ok=True)
        for ra in sorted({r.r_agg_r for r in runs}):
            out = os.path.join(a.curves, f"force_curves_r{ra}.png")
            print(f"wrote {force_curves_figure(out, [r for r in runs if r.r_agg_r == ra])}")


def register(sub):
    for name, what in (("fit-single", "fit the section-4 law to a single-aggregate run"),
                       ("plot-single", "force-displacement plot with the fit")):
        s = sub.add_parser(name, help=what)
        s.add_argument("csv")
        s.add_argument("--r-agg", type=float, required=True, help="in grain radii")
        if name == "plot-single":
            s.add_argument("--out", required=True)
        s.set_defaults(run=_fit_single)
    s = sub.add_parser("section4", help="fits of single-aggregate runs named rR-sS (r32-s1.csv): "
                       "a table per run and per r_agg, the r_agg scaling figure")
    s.add_argument("csv", nargs="+")
    s.add_argument("--out", required=True, help="the scaling figure (PNG)")
    s.add_argument("--curves", default=None, metavar="DIR",
                   help="also every run's force curve with the law, one figure per r_agg "
                        "(the paper's Figs. 15, 16, 19): DIR/force_curves_rR.png")
    s.set_defaults(run=_section4)
