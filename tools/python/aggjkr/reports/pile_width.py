# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""A pile of another width beside seeds of the reference width, at the same
r_agg and squeeze: does the box's width change what the piles measure
beyond the seeds' scatter? Per quantity (the walls' P, <Z_str>,
<delta_agg> and sigma_zz / walls at each phi_str, F_agg / law per delta_agg
bin, c2 and c2 own), the pile's value, the seeds' mean and sd, and whether
the value lies inside the seeds' 95% prediction interval: the range where
one more pile of the seeds' width would fall, mean +- t(0.975, n-1) sd
sqrt(1 + 1/n) for n seeds. A pile of 4x the area averages over 4x the
aggregates, so its own scatter is smaller than one seed's: the interval is
the generous one for it.

    python3 -m aggjkr pile-width DIR --seeds DIR DIR DIR --r-agg 12 \\
        --single CSV... --out OUTDIR
"""
import os

import matplotlib.pyplot as plt
import numpy as np
from scipy import stats

from ..analysis.pile import mean_pressure, squeeze_tau, walls_mean
from ..analysis.pile_model import (FORCE_RATIO_BINS, PHI_STR_POINTS, STAGE2_WINDOW, ForceLaw,
                                   bin_ratios, force_bins, run_numbers)
from ..analysis.single import mean_sd
from ..io.pile_run import PileRun
from ..io.readers import FormatError
from ..physics import model
from . import plots

# the squeezes' tau must agree this well, else the comparison is also one of rates
SAME_TAU = 0.01
# below this phi_str the walls' pressure is near zero against its swings
# (stage 1 at tau = 1e-5 s is P_dyn), so sigma_zz / walls is noise there
SIGMA_FROM = 0.6


def box_width(run, r_agg):
    """The box's side in r_agg (square boxes: sqrt of L_x L_y); nan where the
    run directory holds neither snapshots nor contacts.dump (the width only
    labels the report)."""
    try:
        return float(np.sqrt(run.box_area())) / r_agg
    except FormatError:
        return float("nan")


def sigma_ratio(run, law, phi_str_points):
    """sigma_zz of the aggregate contacts over the walls' pressure at each
    phi_str point, interpolated linearly between the measured states
    (aggregate-forces.sh, one per restart file); nan outside them or
    without measured forces."""
    forces, _ = run.forces()
    if forces is None or len(forces["step"]) < 2:
        return {s0: np.nan for s0 in phi_str_points}
    s = forces["phi"] / law.params.phi_agg
    walls = walls_mean(forces)
    ratio = np.where(walls > 0, forces["sigma_zz"] / np.where(walls > 0, walls, 1.0), np.nan)
    order = np.argsort(s)
    return {s0: float(np.interp(s0, s[order], ratio[order], left=np.nan, right=np.nan))
            if s0 >= SIGMA_FROM else np.nan for s0 in phi_str_points}


def states_table(run, law, from_phi_str=STAGE2_WINDOW[0]):
    """[(phi_str, {bin: (pairs, F_agg / law)})] per measured state from
    from_phi_str on: the force ratio state by state, so that piles whose
    restart states fall at other phi_str are compared where they match."""
    forces, _ = run.forces()
    if forces is None:
        return []
    out = []
    for s in sorted(forces["phi"] / law.params.phi_agg):
        if s < from_phi_str:
            continue
        found = force_bins([run], law, (s * (1 - 1e-9), s * (1 + 1e-9)))
        out.append((float(s), bin_ratios(found, FORCE_RATIO_BINS, law.params.r)))
    return out


def prediction_interval(values):
    """(mean, sd, n, half-width) of the 95% prediction interval for one more
    value drawn as these were: t(0.975, n-1) sd sqrt(1 + 1/n); the
    half-width is nan with fewer than two values."""
    m, sd, n = mean_sd(values)
    half = (float(stats.t.ppf(0.975, n - 1) * sd * np.sqrt(1 + 1 / n))
            if n >= 2 and np.isfinite(sd) else float("nan"))
    return m, sd, n, half


def quantities(numbers, sigma):
    """[(name, value)] of one pile: what the table compares, in its order."""
    q = []
    for s0 in PHI_STR_POINTS:
        q += [(f"P (Pa) at phi_str {s0}", numbers["P"][s0]),
              (f"<Z_str> at phi_str {s0}", numbers["Z_str"][s0]),
              (f"<delta_agg> / r at phi_str {s0}", numbers["delta_agg"][s0])]
        if s0 >= SIGMA_FROM:
            q += [(f"sigma_zz / walls at phi_str {s0}", sigma[s0])]
    q += [(f"F_agg / law at delta_agg {a}-{b} r, states at phi_str {STAGE2_WINDOW[0]:g}-"
           f"{STAGE2_WINDOW[1]:g}", numbers["bins"][(a, b)]) for a, b in FORCE_RATIO_BINS]
    q += [("c2", numbers["c2"]), ("c2 own", numbers["c2_own"])]
    return q


def compare(pile, seeds):
    """Rows (name, value, mean, sd, n, z, half, inside) of the pile's
    quantities against the seeds': z = (value - mean) / sd, half the
    prediction interval's half-width; inside: True or False where the value
    lies in or out of the seeds' prediction interval, None where it cannot
    be said (the pile's value or the seeds' missing, fewer than two seeds,
    or seeds that agree to round-off, sd <= 1e-12 |mean|, which leave no
    interval)."""
    rows = []
    for k, (name, value) in enumerate(pile):
        m, sd, n, half = prediction_interval(s[k][1] for s in seeds)
        known = (np.isfinite(value) and np.isfinite(half) and sd > 1e-12 * abs(m))
        rows.append((name, value, m, sd, n, (value - m) / sd if known else np.nan,
                     half, bool(abs(value - m) <= half) if known else None))
    return rows


def report(pile_dir, seed_dirs, r_agg_r, singles, outdir, params=None):
    """Writes summary.md and width.png into outdir; returns their paths."""
    p = params or model.DEFAULT
    os.makedirs(outdir, exist_ok=True)
    law = ForceLaw(r_agg_r * p.r, singles, p)
    dirs = (pile_dir,) + tuple(seed_dirs)
    runs = [PileRun(d, require_all=False) for d in dirs]
    tau0 = squeeze_tau(runs[0])
    for d, r in zip(dirs[1:], runs[1:]):
        if not abs(squeeze_tau(r) - tau0) <= SAME_TAU * tau0:
            raise FormatError(f"{d} is squeezed with tau = {squeeze_tau(r):.4g} s and {pile_dir} "
                              f"with {tau0:.4g} s: a width comparison needs one squeeze")
    # F_agg / law over the states in stage 2 only: the piles' restart states
    # fall at other phi_str (another RBD phi), and a median over all of them
    # weighs stage 3, where confined pairs carry far more, by how many
    # states each pile has there
    numbers = [run_numbers(r, law, force_window=STAGE2_WINDOW) for r in runs]
    sigmas = [sigma_ratio(r, law, PHI_STR_POINTS) for r in runs]
    q = [quantities(n, s) for n, s in zip(numbers, sigmas)]
    rows = compare(q[0], q[1:])
    widths = [box_width(r, law.r_agg) for r in runs]
    g = lambda v: f"{v:.4g}" if np.isfinite(v) else "-"
    verdict = {True: "inside", False: "**outside**", None: "-"}
    w = lambda x: f"{x:.3g}" if np.isfinite(x) else "?"
    seed_widths = sorted({round(x, 3) for x in widths[1:] if np.isfinite(x)})
    lines = [f"# A pile {w(widths[0])} r_agg wide beside {len(seed_dirs)} of "
             f"{', '.join(w(x) for x in seed_widths) or '?'} r_agg, r_agg = "
             f"{r_agg_r:g} r", "",
             f"tau = {tau0:.3g} s. Force law: {law.describe()}.", "",
             "Each quantity of the pile beside the seeds' mean and sd; z = (pile - mean) / sd. "
             "The seeds' 95% prediction interval, mean +- t(0.975, n-1) sd sqrt(1 + 1/n), is "
             "where one more seed would fall (with three seeds, +-4.97 sd): 'inside' or "
             "'outside' says where the pile lies. P, <Z_str> and <delta_agg>: means over the "
             "rows within +-5% of phi_str (only where a run spans the whole window); "
             f"sigma_zz / walls (from phi_str {SIGMA_FROM:g}, where the walls bear load): "
             "interpolated between the restart states whose forces were measured (100,000 "
             "steps apart: a ratio that changes fast between them is blurred); F_agg / law: "
             "the median over the pairs of the measured states in stage 2 only; c2: stage 2 "
             "(phi_str 0.8-1.25) against P_S2 with the paper's structure laws, c2 own with each "
             "pile's own <Z_str> and <delta_agg>.", "",
             "| quantity | pile | seeds, mean ± sd (n) | z | seeds' 95% prediction interval |",
             "|---|---|---|---|---|"]
    for name, value, m, sd, n, z, half, inside in rows:
        where = (f"{g(m - half)} to {g(m + half)}: {verdict[inside]}" if inside is not None
                 else "-")
        lines.append(f"| {name} | {g(value)} | {g(m)} ± {g(sd)} ({n}) | "
                     f"{f'{z:+.2f}' if np.isfinite(z) else '-'} | {where} |")
    out = [r[0] for r in rows if r[-1] is False]
    missing = [r[0] for r in rows if not np.isfinite(r[1])]
    untested = [r[0] for r in rows if np.isfinite(r[1]) and r[-1] is None]
    lines += [""]
    name, value, m, sd, n, z, half, inside = next(r for r in rows if r[0] == "c2")
    if inside is None:
        why = ("the pile has no c2 (its rows do not span phi_str 0.8-1.25)"
               if not np.isfinite(value) else
               f"{n} seed(s) with a c2: an interval needs two or more that differ")
        lines += [f"c2: not comparable ({why})."]
    else:
        lines += [f"c2: {g(value)} against {g(m)} ± {g(sd)} over {n} seeds, z = {z:+.2f}: the "
                  "width changes c2 " + ("beyond" if inside is False else "within")
                  + " the seeds' scatter."]
    lines += [f"Outside the seeds' interval: {', '.join(out) if out else 'none'} (of "
              f"{sum(r[-1] is not None for r in rows)} quantities compared; at 95% about one "
              "in twenty lies outside by chance, and the quantities are correlated)."]
    if missing:
        lines += [f"Not reached or not measured by the pile: {', '.join(missing)}."]
    if untested:
        lines += [f"No interval from the seeds (fewer than two values, or none that differ): "
                  f"{', '.join(untested)}."]
    lines += ["", "F_agg / law state by state (pairs in the bin, median / law) from phi_str "
              f"{STAGE2_WINDOW[0]:g}: the piles' restart states fall at other phi_str, so the "
              "pooled rows above mix the stages differently; compare at matching phi_str:", "",
              "| pile | phi_str | " + " | ".join(f"delta_agg {a}-{b} r" for a, b in FORCE_RATIO_BINS)
              + " |", "|---|---|" + "---|" * len(FORCE_RATIO_BINS)]
    for d, run in zip(dirs, runs):
        for s, by_bin in states_table(run, law):
            lines.append(f"| {os.path.basename(os.path.normpath(d))} | {s:.3f} | " + " | ".join(
                f"{by_bin[k][0]}, {g(by_bin[k][1])}" for k in FORCE_RATIO_BINS) + " |")
    with open(os.path.join(outdir, "summary.md"), "w") as fh:
        fh.write("\n".join(lines) + "\n")

    fig, axes = plt.subplots(2, 2, figsize=(10, 7))
    labels = [f"{w(widths[0])} r_agg box"] + [
        f"{w(x)} r_agg box, {os.path.basename(os.path.normpath(d))}"
        for x, d in zip(widths[1:], seed_dirs)]
    for k, (run, label) in enumerate(zip(runs, labels)):
        style = dict(color="k", lw=1.8) if k == 0 else dict(lw=0.8, alpha=0.8)
        s = run.curve["phi"] / p.phi_agg
        P = mean_pressure(run)
        ok = P > 0
        axes[0, 0].plot(s[ok], P[ok], label=label, **style)
        axes[0, 1].plot(s, run.curve["Z_str"], label=label, **style)
        axes[1, 0].plot(s, run.curve["delta_agg"] / p.r, label=label, **style)
        forces, _ = run.forces()
        if forces is not None:
            walls = walls_mean(forces)
            ok = walls > 0
            axes[1, 1].plot(forces["phi"][ok] / p.phi_agg, forces["sigma_zz"][ok] / walls[ok],
                            "o-", ms=3, label=label, **style)
    sm = np.linspace(0.25, 1.3, 100)
    axes[0, 0].plot(sm, np.nan_to_num(model.pressure(sm * p.phi_agg, law.r_agg, law.params)[0],
                                      nan=0.0), "k:", lw=1, label="model at this r_agg")
    axes[0, 0].set_yscale("log")
    axes[0, 0].set_ylabel("P, running mean (Pa)")
    axes[0, 1].set_ylabel("<Z_str>")
    axes[1, 0].set_ylabel("<delta_agg> / r")
    axes[1, 1].set_ylabel("sigma_zz / walls")
    for ax in axes.flat:
        ax.set_xlabel("phi_str")
    axes[0, 0].legend(fontsize=7)
    return {"summary": os.path.join(outdir, "summary.md"),
            "figure": plots.finish(fig, os.path.join(outdir, "width.png"))}


def _pile_width(a):
    for path in report(a.dir, a.seeds, a.r_agg, a.single, a.out).values():
        print(f"wrote {path}")


def register(sub):
    s = sub.add_parser("pile-width", help="a pile of another width beside seeds of the "
                       "reference width: is the difference beyond the seeds' scatter?")
    s.add_argument("dir", help="the pile of the other width")
    s.add_argument("--seeds", nargs="+", required=True, help="piles of the reference width")
    s.add_argument("--r-agg", type=float, required=True, help="in grain radii")
    s.add_argument("--single", nargs="+", default=(),
                   help="single-aggregate force.csv files of this r_agg (its force law)")
    s.add_argument("--out", required=True)
    s.set_defaults(run=_pile_width)
