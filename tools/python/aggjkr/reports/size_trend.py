# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""The model across aggregate sizes: for piles of several r_agg (seeds of
each, and piles of another width), the c2 each pile implies (with the
paper's structure laws and with its own), the force between aggregates in
the pile against the single-aggregate law of its size, and the stage-2
pressure against the paper's own model at 32 r and 64 r; a power-law fit
of c2 against r_agg and the r_agg where it would reach the paper's 1.2.

    python3 -m aggjkr size-trend --runs 12 DIR DIR DIR --runs 16 DIR DIR \\
        --single 12 CSV... --single 16 CSV... --out DIR
"""
import os

import matplotlib.pyplot as plt
import numpy as np
from scipy import stats

from ..analysis.pile_model import FORCE_RATIO_BINS, STAGE2_WINDOW, ForceLaw, run_numbers
from ..analysis.single import mean_sd
from ..io.pile_run import PileRun
from ..physics import model
from . import plots

PAPER_C2 = 1.2                 # the paper's, from its 32 r and 64 r piles
PHI_STR = (0.8, 1.0, 1.2)      # stage-2 pressures compared across sizes
BINS = FORCE_RATIO_BINS        # delta_agg bins (grain radii) of F_agg / law


def log_line(r, value, sd, n=None):
    """ln value = a + b ln r_agg through each size's mean over its n runs,
    weighted by the standard error of that mean (the runs' relative sd /
    sqrt(n)); a size of one run takes the largest relative sd of the sizes
    of several, as the scatter of one run. The covariance of (a, b) is
    widened by chi2 / dof where the points scatter about the line more than
    their errors (the Birge ratio); chi2 and its p-value say whether a
    power law describes them at all. Where no size has several runs the
    fit is unweighted and its errors come from the scatter about the line,
    with no test (chi2 and p nan)."""
    x, y = np.log(np.asarray(r, float)), np.log(np.asarray(value, float))
    n = np.ones_like(x) if n is None else np.asarray(n, float)
    rel = np.asarray(sd, float) / np.asarray(value, float)
    known = np.isfinite(rel) & (rel > 0)
    tested = bool(known.any())
    s = (np.where(known, rel / np.sqrt(n), np.max(rel[known], initial=0.0))
         if tested else np.ones_like(x))
    w = 1.0 / s ** 2
    A = np.vstack([np.ones_like(x), x]).T
    cov = np.linalg.inv(A.T @ (A * w[:, None]))
    a, b = cov @ (A.T @ (w * y))
    dof = len(x) - 2
    chi2 = float(np.sum(w * (y - a - b * x) ** 2))
    if tested:
        p = float(stats.chi2.sf(chi2, dof)) if dof > 0 else float("nan")
        if dof > 0:
            cov = cov * max(1.0, chi2 / dof)
    else:
        cov = cov * (chi2 / dof if dof > 0 else float("nan"))
        chi2 = p = float("nan")
    return dict(a=float(a), b=float(b), cov=cov, b_sd=float(np.sqrt(cov[1, 1])), dof=dof,
                chi2=chi2, p=p, tested=tested, one_run=bool(tested and not known.all()))


def power_fit(r, c2, sd, n=None):
    """c2 = exp(a) r_agg^b (log_line) and the r_agg where c2 = PAPER_C2,
    with its 1-sigma range from the line's covariance. Two sizes: the line
    goes through both and the range comes from their scatter alone."""
    f = log_line(r, c2, sd, n)
    a, b = f["a"], f["b"]
    x12 = (np.log(PAPER_C2) - a) / b
    g = np.array([-1.0 / b, -x12 / b])       # d x12 / d(a, b)
    sx = float(np.sqrt(g @ f.pop("cov") @ g))
    return dict(f, r12=float(np.exp(x12)), r12_lo=float(np.exp(x12 - sx)),
                r12_hi=float(np.exp(x12 + sx)))


def pool_by_size(rows, sizes, value):
    """(r_agg, mean, sd, n) of value(run) over the runs of every pooled set
    of each size (the sets of one size pooled; a set of another box width
    is shown beside them but not pooled: the trend is one width's)."""
    return [(size,) + mean_sd(value(x) for r in rows if r["r"] == size and r["pooled"]
                              for x in r["runs"])
            for size in sizes]


def report(groups, singles, outdir, params=None):
    """groups: {label: (r_agg_r, [dirs]) or (r_agg_r, [dirs], pooled)};
    singles: {r_agg_r: [csv]}. A set with pooled False (piles of another
    width) has its own rows in the tables and the figure, and stays out of
    the trend and the slopes. Writes summary.md and size_trend.png into
    outdir; returns their paths."""
    p = params or model.DEFAULT
    os.makedirs(outdir, exist_ok=True)
    rows = []
    for label, (r_r, dirs, *pooled) in groups.items():
        law = ForceLaw(r_r * p.r, singles.get(r_r, ()), p)
        runs = [run_numbers(PileRun(d, require_all=False), law, PHI_STR, BINS) for d in dirs]
        ms = lambda key: mean_sd(x[key] for x in runs)
        rows.append(dict(label=label, r=r_r, n=len(runs), runs=runs, law=law,
                         pooled=pooled[0] if pooled else True,
                         c2=ms("c2"), c2_own=ms("c2_own"),
                         bins={k: mean_sd(x["bins"][k] for x in runs)
                               for k in BINS},
                         P={s0: mean_sd(x["P"][s0] for x in runs)
                            for s0 in PHI_STR},
                         tau=sorted({x["tau"] for x in runs})))
    pm = lambda m: f"{m[0]:.3g}" + (f" ± {m[1]:.2g}" if np.isfinite(m[1]) else "")
    lines = ["# The model across r_agg", "",
             "Per pile set: mean ± sd over its runs (seeds). c2: stage 2 (phi_str 0.8-1.25) "
             "against P_S2 with the paper's structure laws; c2 own: with each run's own "
             "<Z_str> and <delta_agg>; F_agg / law: median force between aggregates measured "
             "in the pile over the median of the single-aggregate law of that r_agg, per "
             "delta_agg bin. The paper's c2 = 1.2 comes from its 32 r and 64 r piles.", "",
             "| piles | r_agg | runs | tau (s) | c2 | c2 own | F_agg / law, delta_agg "
             + " | ".join(f"{a}-{b} r" for a, b in BINS) + " |",
             "|---|---|---|---|---|---|" + "---|" * len(BINS)]
    for r in rows:
        lines.append(f"| {r['label']} | {r['r']:g} r | {r['n']} | "
                     f"{', '.join(f'{t:.3g}' for t in r['tau'])} | {pm(r['c2'])} | "
                     f"{pm(r['c2_own'])} | " + " | ".join(pm(r["bins"][k]) for k in BINS) + " |")
    lines += ["", "Stage-2 pressure (Pa), mean ± sd over the runs, beside the paper's own model "
              "(c2 = 1.2, the paper's structure and force laws) at 32 r and 64 r:", "",
              "| piles | " + " | ".join(f"P at phi_str {s0}" for s0 in PHI_STR) + " |",
              "|---|" + "---|" * len(PHI_STR)]
    for r in rows:
        lines.append(f"| {r['label']} | " + " | ".join(pm(r["P"][s0]) for s0 in PHI_STR) + " |")
    for big in (32, 64):
        lines.append(f"| paper's model, {big} r | " + " | ".join(
            f"{float(model.P_S2(s0, big * p.r)):.3g}" for s0 in PHI_STR) + " |")
    # does the stage-2 pressure depend on r_agg? The slope of ln P over the
    # sizes against that of the model's P_S2 (paper's laws) at the same sizes
    sizes = sorted({r["r"] for r in rows if r["pooled"]})
    if len(sizes) >= 2:
        lines += ["", "d ln P / d ln r_agg over the sizes (each size's runs pooled, weighted "
                  "as the c2 fit below), against the paper's model P_S2 at the same sizes "
                  "with the same weights (P_S2 is no power law: its slope depends on them); "
                  "p < 0.05: a single line does not describe the measured sizes:", "",
                  "| phi_str | measured slope | chi2 (dof), p | model P_S2 slope |",
                  "|---|---|---|---|"]
        for s0 in PHI_STR[:2]:      # stage 2; at 1.2 the piles enter stage 3
            pooled_P = pool_by_size(rows, sizes, lambda x: x["P"][s0])
            pooled_P = [q for q in pooled_P if np.isfinite(q[1]) and q[1] > 0]
            if len(pooled_P) < 2:
                continue
            f = log_line(*zip(*pooled_P))
            M = [float(model.P_S2(s0, q[0] * p.r)) for q in pooled_P]
            m = log_line([q[0] for q in pooled_P], M,
                         [q[2] / q[1] * Mi for q, Mi in zip(pooled_P, M)],
                         [q[3] for q in pooled_P])
            lines.append(f"| {s0} | {f['b']:.3f} ± {f['b_sd']:.2g} | "
                         + (f"{f['chi2']:.3g} ({f['dof']}), {f['p']:.2g}"
                            if f["tested"] and f["dof"] > 0 else "-") + f" | {m['b']:.2f} |")
    # the trend: one point per r_agg (the sets of one size pooled)
    pooled = pool_by_size(rows, sizes, lambda x: x["c2"])
    lines += [""]
    # a size whose piles have not reached stage 2 has no c2: not a point
    missing = [q[0] for q in pooled if not np.isfinite(q[1])]
    pooled = [q for q in pooled if np.isfinite(q[1])]
    if missing:
        lines += [f"No c2 at {', '.join(f'{m:g} r' for m in missing)} (no rows at phi_str "
                  f"{STAGE2_WINDOW[0]}-{STAGE2_WINDOW[1]}): not in the "
                  "trend.", ""]
    if len(pooled) >= 2:
        f = power_fit([q[0] for q in pooled], [q[1] for q in pooled], [q[2] for q in pooled],
                      [q[3] for q in pooled])
        lines += [f"Power law c2 = exp(a) r_agg^b over {len(pooled)} sizes "
                  f"({', '.join(f'{q[0]:g} r' for q in pooled)}): b = {f['b']:.2f} ± "
                  f"{f['b_sd']:.2f}; c2 would reach {PAPER_C2} at r_agg = {f['r12']:.3g} r "
                  f"(1-sigma {f['r12_lo']:.3g}-{f['r12_hi']:.3g} r)."]
        if f["dof"] > 0:
            slopes = ", ".join(
                f"{np.log(q[1] / p0[1]) / np.log(q[0] / p0[0]):.2f} from {p0[0]:g} to {q[0]:g} r"
                for p0, q in zip(pooled, pooled[1:]))
            if f["tested"]:
                lines += [f"chi2 = {f['chi2']:.3g} for {f['dof']} degree(s) of freedom "
                          f"(p = {f['p']:.2g}), each size's mean c2 weighted by its standard "
                          "error" + ("; a size with one run takes the largest relative sd "
                                     "of the sizes with several" if f["one_run"] else "")
                          + "; the range above is widened by sqrt(chi2 / dof) where that "
                          "exceeds 1."]
            else:
                lines += ["No size has several runs: the fit is unweighted, its range from "
                          "the scatter about the line, and whether a power law holds is not "
                          "tested."]
            lines += [f"Local slopes d ln c2 / d ln r_agg: {slopes}."]
            if f["p"] < 0.05:
                lines += ["A power law does not describe these sizes (p < 0.05): the r_agg "
                          "where it reaches 1.2 is not a prediction."]
        if f["dof"] == 0 and f["tested"]:
            lines += ["With two sizes the line passes through both points: its range holds "
                      "only the seeds' scatter, and whether c2 follows a power law at all is "
                      "not tested. A third size is needed to tell."]
        elif f["dof"] == 0:
            lines += ["With two sizes of one run each the line passes through both points "
                      "and has no range: nothing here is tested."]
    else:
        lines += ["One size only: no trend."]
    with open(os.path.join(outdir, "summary.md"), "w") as fh:
        fh.write("\n".join(lines) + "\n")

    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.2))
    series = {}
    for r in rows:
        ax.errorbar([r["r"]], [r["c2"][0]], yerr=[r["c2"][1] if np.isfinite(r["c2"][1]) else 0],
                    fmt="o", capsize=3, label=f"{r['label']} (paper's laws)")
        ax.errorbar([r["r"]], [r["c2_own"][0]],
                    yerr=[r["c2_own"][1] if np.isfinite(r["c2_own"][1]) else 0], fmt="s",
                    mfc="none", capsize=3, label=f"{r['label']} (own structure)")
        series[r["label"]] = (r["r"], r["c2"][0])
    ax.plot([32, 64], [PAPER_C2, PAPER_C2], "k*", ms=10, label="paper: 1.2 (32 r, 64 r)")
    # the fit toward the paper's sizes only where a power law describes the
    # points (two sizes cannot test it); where chi2 rejects it, the points
    # joined in order, which extrapolate nothing
    if len(pooled) >= 2 and f["tested"] and not f["p"] < 0.05:
        xs = np.linspace(min(sizes) * 0.9, 70, 100)
        ax.plot(xs, np.exp(f["a"]) * xs ** f["b"], "k:", lw=1, label="power-law fit")
    elif len(pooled) >= 2:
        why = f"power law rejected, p = {f['p']:.1g}" if f["tested"] else "no scatter known"
        ax.plot([q[0] for q in pooled], [q[1] for q in pooled], "k:", lw=1,
                label=f"sizes joined ({why})")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("r_agg / r")
    ax.set_ylabel("c2 implied by stage 2")
    ax.legend(fontsize=7)
    s = np.linspace(0.6, 1.3, 50)
    for big, style in ((32, "k-"), (64, "k--")):
        bx.plot(s, model.P_S2(s, big * p.r), style, lw=1, label=f"paper's model, {big} r")
    for r in rows:
        m = [r["P"][s0][0] for s0 in PHI_STR]
        e = [r["P"][s0][1] if np.isfinite(r["P"][s0][1]) else 0 for s0 in PHI_STR]
        bx.errorbar(PHI_STR, m, yerr=e, fmt="o-", capsize=3, label=r["label"])
    bx.set_yscale("log")
    bx.set_xlabel("phi_str")
    bx.set_ylabel("P (Pa)")
    bx.legend(fontsize=7)
    fig.tight_layout()
    png = os.path.join(outdir, "size_trend.png")
    fig.savefig(png, dpi=120)
    plt.close(fig)
    return {"summary": os.path.join(outdir, "summary.md"), "figure": plots.Plotted(png, series)}


def _size_trend(a):
    groups = {}
    for spec in a.runs:
        r_r, dirs = float(spec[0]), spec[1:]
        label = f"{r_r:g} r" if f"{r_r:g} r" not in groups else f"{r_r:g} r ({len(groups)})"
        groups[label] = (r_r, dirs)
    for spec in a.wide or ():
        r_r, dirs = float(spec[0]), spec[1:]
        area = PileRun(dirs[0], require_all=False).box_area()
        groups[f"{r_r:g} r, box {np.sqrt(area) / (r_r * model.DEFAULT.r):.3g} r_agg"] = (
            r_r, dirs, False)
    singles = {float(spec[0]): spec[1:] for spec in a.single or ()}
    for path in report(groups, singles, a.out).values():
        print(f"wrote {path}")


def register(sub):
    s = sub.add_parser("size-trend", help="c2 and the in-pile force law against r_agg, and "
                       "the stage-2 pressure against the paper's model at 32 r and 64 r")
    s.add_argument("--runs", nargs="+", action="append", required=True,
                   metavar=("R_AGG", "DIR"), help="r_agg (grain radii), then its pile runs")
    s.add_argument("--wide", nargs="+", action="append", metavar=("R_AGG", "DIR"),
                   help="piles of another box width: shown as their own set, not pooled "
                   "into the trend")
    s.add_argument("--single", nargs="+", action="append", metavar=("R_AGG", "CSV"),
                   help="r_agg, then single-aggregate force.csv files (its force law)")
    s.add_argument("--out", required=True)
    s.set_defaults(run=_size_trend)
