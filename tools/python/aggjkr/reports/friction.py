# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""Single-aggregate runs with and without friction (pair aggjkr
tangential wada) side by side: the section-4 fit of each run, paired by
r_agg and seed, the change friction makes, and the force curves of each
pair in one figure."""
import numpy as np

from ..analysis.single import mean_sd, name_of, summarize, tau_label
from . import plots


def _matched(first, second, params=None):
    """{(r_agg, seed): (SingleAggregateRun of first, of second)} for the keys both lists have."""
    a = {name_of(p): summarize(p, params) for p in first}
    b = {name_of(p): summarize(p, params) for p in second}
    both = sorted(set(a) & set(b))
    if not both:
        raise ValueError("no two runs of the same r_agg and seed "
                         "(names like r16-s1.csv)")
    return {key: (a[key], b[key]) for key in both}


def pairs(frictionless, frictional, params=None):
    """[(r_agg, seed, SingleAggregateRun without, with)] for the (r_agg, seed) both lists have."""
    both = _matched(frictionless, frictional, params)
    for a, b in both.values():
        # the rate moves the curves by several percent: a pair is one tau
        if not np.isclose(a.tau, b.tau, rtol=0.01):
            raise ValueError(f"{a.path} (tau = {a.tau:.3g} s) and {b.path} (tau = {b.tau:.3g} s): "
                             "a pair with and without friction must be squeezed at one tau")
    return [(ra, s, a, b) for (ra, s), (a, b) in both.items()]


def rate_pairs(slow, fast, params=None):
    """[(r_agg, seed, SingleAggregateRun slow, fast)]: the same frictional seed squeezed
    at two rates, the slower first."""
    both = _matched(slow, fast, params)
    for a, b in both.values():
        if not b.tau < 0.99 * a.tau:
            raise ValueError(f"{b.path} (tau = {b.tau:.3g} s) is not squeezed faster than "
                             f"{a.path} (tau = {a.tau:.3g} s): give the slower runs to --slow")
    return [(ra, s, a, b) for (ra, s), (a, b) in both.items()]


def same_tau_pairs(first, second, params=None):
    """[(r_agg, seed, SingleAggregateRun first, second)]: the same seed at
    one tau run twice (two builds, two constants), each fitted over the rows
    both runs have, delta_wall up to the shorter run's last: a run stopped
    early (a job's walltime) compares with a whole one over its own range."""
    both = _matched(first, second, params)
    out = []
    for (ra, s), (a, b) in both.items():
        if not np.isclose(a.tau, b.tau, rtol=0.01):
            raise ValueError(f"{a.path} (tau = {a.tau:.3g} s) and {b.path} (tau = {b.tau:.3g} s): "
                             "runs compared side by side must be squeezed at one tau "
                             "(friction-rate compares two taus)")
        upto = min(a.delta_end, b.delta_end)

        def cut(run):   # only the longer run is fitted again, over the common range
            return run if run.delta_end <= upto else summarize(run.path, params, upto)
        out.append((ra, s, cut(a), cut(b)))
    return out


def _F(run):
    return f"{run.F_max * 1e6:.3g}" if np.isfinite(run.F_max) else "no plateau"


def _ratio(a, b):
    return f"{b / a - 1:+.0%}" if np.isfinite(a) and np.isfinite(b) and a != 0 else "-"


def force_near(run, delta, half_width=0.025e-6):
    """Mean F_top over delta_wall within delta ± half_width (N); nan where
    the run has no row there. The curves after a failure are spiky: a mean
    over a window compares two runs where single rows would not."""
    d = run.curve
    near = np.abs(d["delta_wall"] - delta) <= half_width
    return float(np.mean(d["F_top"][near])) if near.any() else np.nan


def end_force(run, share=0.05):
    """Mean F_top over the last 5% of the run's delta_wall range (N)."""
    d = run.curve
    last = d["delta_wall"] >= d["delta_wall"][-1] * (1 - share)
    return float(np.mean(d["F_top"][last]))


class Failure:
    """The first brittle failure of a frictional curve (first_failure)."""

    def __init__(self, F, delta, F_after, delta_after, Z_before, Z_after, rise):
        self.F, self.delta = F, delta                    # the peak (N, m)
        self.F_after, self.delta_after = F_after, delta_after    # the lowest F_top after it
        self.Z_before, self.Z_after = Z_before, Z_after  # <Z_agg> at the two
        self.rise = rise                                 # slope of the climb to it (N/m)


def first_failure(curve, floor=0.25, drop=0.5):
    """The first brittle failure of a run's curve (its rows as read, as in
    SingleAggregateRun.curve): the first peak of F_top that is at least floor x the run's
    highest F_top and after which F_top falls below drop x the peak; the
    lowest F_top before it climbs back over that; and the slope of the
    climb, a straight line through the points of the last rise between 20%
    and 80% of the peak (a partial yield on the way that dips under 80% of
    the peak, but not under drop x it, lies inside that climb: 32 r seed
    5 at tau = 1e-4 s). With friction the section-4 law does not describe
    the curves (no plateau), and its k_agg moves 3x between 32 r seeds;
    this climb and peak are what the curves share. None where F_top never
    fails so."""
    x, F, Z = curve["delta_wall"], curve["F_top"], curve["Z_agg"]
    peak_so_far = np.maximum.accumulate(F)
    failed = np.flatnonzero((F < drop * peak_so_far) & (peak_so_far >= floor * F.max()))
    if failed.size == 0:
        return None
    n = failed[0]
    k = int(np.argmax(F[:n + 1]))
    back = np.flatnonzero(F[n:] >= drop * F[k])
    stretch = slice(n, n + (back[0] if back.size else len(F) - n))
    m = n + int(np.argmin(F[stretch]))
    # the climb: from the last point under 20% of the peak to the last
    # under 80% (none where the curve starts above 20%: no climb to fit)
    i20 = np.flatnonzero(F[:k + 1] < 0.2 * F[k])
    i80 = np.flatnonzero(F[:k + 1] < 0.8 * F[k])
    climbs = i20.size and i80[-1] > i20[-1]
    rise = np.polyfit(x[i20[-1]:i80[-1] + 1], F[i20[-1]:i80[-1] + 1], 1)[0] if climbs else np.nan
    return Failure(F[k], x[k], F[m], x[m], Z[k], Z[m], rise)


def failure_table(matched):
    """Markdown: the first failure of each frictional run of the pairs
    (first_failure), then mean ± sd per r_agg."""
    lines = ["| r_agg | seed | first failure: F_top (uN) at delta_wall (um) | "
             "then F_top (uN) at (um) | <Z_agg> before -> after | climb, 20-80% (N/m) |",
             "|---|---|---|---|---|---|"]
    found = {(ra, s): first_failure(b.curve) for ra, s, _, b in matched}
    for (ra, s), f in found.items():
        if f is None:
            lines.append(f"| {ra} r | {s} | none | - | - | - |")
            continue
        lines.append(f"| {ra} r | {s} | {f.F * 1e6:.3g} at {f.delta * 1e6:.3f} | "
                     f"{f.F_after * 1e6:.3g} at {f.delta_after * 1e6:.3f} | "
                     f"{f.Z_before:.2f} -> {f.Z_after:.2f} | {f.rise:.3g} |")
    for ra in sorted({key[0] for key in found}):
        g = [f for (r_, _), f in found.items() if r_ == ra and f is not None]
        if not g:
            continue
        lines.append(f"| {ra} r | mean ± sd of {len(g)} | "
                     f"{_mean([f.F for f in g], 1e6)} at {_mean([f.delta for f in g], 1e6)} | "
                     f"{_mean([f.F_after for f in g], 1e6)} | "
                     f"{_mean([f.Z_before for f in g])} -> {_mean([f.Z_after for f in g])} | "
                     f"{_mean([f.rise for f in g])} |")
    return "\n".join(lines)


def _versus(a, b, scale=1.0):
    """'a vs b (+x%)', scaled; '-' for a value that is missing."""
    if not (np.isfinite(a) and np.isfinite(b)):
        return "-"
    return f"{a * scale:.3g} vs {b * scale:.3g} ({_ratio(b, a)})"


def _then(a, b, scale=1.0):
    """'a -> b (+x%)', scaled, the change of b from a; '-' for a value that is missing."""
    if not (np.isfinite(a) and np.isfinite(b)):
        return "-"
    return f"{a * scale:.3g} -> {b * scale:.3g} ({_ratio(a, b)})"


def _peak(failure):
    """'F (uN) at delta (um)' of a first_failure, 'none' where there is none."""
    return "none" if failure is None else f"{failure.F * 1e6:.4g} at {failure.delta * 1e6:.3f}"


def rate_table(matched, at=1.0e-6):
    """Markdown: each frictional seed at the slow tau against the same seed
    at the fast one (rate_pairs): k_agg, the first failure (first_failure),
    F_top near delta_wall = at (force_near) and at the end (end_force)."""
    lines = ["| r_agg | seed | tau fast (s) | k_agg (N/m) | first failure: F_top (uN) at "
             f"delta_wall (um) | F_top at {at * 1e6:g} um | F_top at the end |",
             "|---|---|---|---|---|---|---|"]
    for ra, s, a, b in matched:
        fa, fb = first_failure(a.curve), first_failure(b.curve)
        failure = f"{_peak(fa)} vs {_peak(fb)}" + \
            (f" ({fa.F / fb.F - 1:+.1%})" if fa is not None and fb is not None else "")
        lines.append(f"| {ra} r | {s} | {b.tau:.3g} | {_versus(a.k, b.k)} | {failure} | "
                     f"{_versus(force_near(a, at), force_near(b, at), 1e6)} | "
                     f"{_versus(end_force(a), end_force(b), 1e6)} |")
    return "\n".join(lines)


def same_tau_table(matched, at=1.0e-6):
    """Markdown: each seed's two runs of same_tau_pairs, first -> second
    (change): k_agg, the first failure, the climb to it, F_top near
    delta_wall = at and at the end of the common range, <Z_agg> there."""
    lines = ["| r_agg | seed | delta_wall up to (um) | k_agg (N/m) | first failure: F_top (uN) "
             "at delta_wall (um) | climb, 20-80% (N/m) | "
             f"F_top at {at * 1e6:g} um | F_top at the end | <Z_agg> at the end |",
             "|---|---|---|---|---|---|---|---|---|"]
    for ra, s, a, b in matched:
        fa, fb = first_failure(a.curve), first_failure(b.curve)
        failure = f"{_peak(fa)} -> {_peak(fb)}" + \
            (f" ({fb.F / fa.F - 1:+.1%})" if fa is not None and fb is not None else "")
        climb = _then(fa.rise, fb.rise) if fa is not None and fb is not None else "-"
        lines.append(f"| {ra} r | {s} | {a.delta_end * 1e6:.3g} | {_then(a.k, b.k)} | "
                     f"{failure} | {climb} | "
                     f"{_then(force_near(a, at), force_near(b, at), 1e6)} | "
                     f"{_then(end_force(a), end_force(b), 1e6)} | "
                     f"{_then(a.Z_end, b.Z_end)} |")
    return "\n".join(lines)


def _mean(values, scale=1.0):
    m, sd, n = mean_sd(values)
    if n == 0:
        return "-"
    return f"{m * scale:.3g}" + (f" ± {sd * scale:.2g}" if np.isfinite(sd) else "") + \
        (f" ({n})" if n < len(values) else "")


def table(matched):
    """Markdown: per pair k_agg, F_max, F_top at the end, Y_agg, <Z_agg>,
    without -> with friction; then mean ± sd of each side per r_agg."""
    lines = ["| r_agg | seed | k_agg (N/m) | F_max (uN) | F_top at the end (uN) | Y_agg (MPa) "
             "| <Z_agg> start -> end |", "|---|---|---|---|---|---|---|"]
    ends = {(ra, s): (end_force(a), end_force(b)) for ra, s, a, b in matched}
    for ra, s, a, b in matched:
        ea, eb = ends[(ra, s)]
        lines.append(f"| {ra} r | {s} | {a.k:.3g} -> {b.k:.3g} ({_ratio(a.k, b.k)}) | "
                     f"{_F(a)} -> {_F(b)} | {ea * 1e6:.3g} -> {eb * 1e6:.3g} | "
                     f"{a.Y / 1e6:.3g} -> {b.Y / 1e6:.3g} | "
                     f"{a.Z_start:.2f} -> {a.Z_end:.2f}; {b.Z_start:.2f} -> {b.Z_end:.2f} |")
    for ra in sorted({m[0] for m in matched}):
        g = [m for m in matched if m[0] == ra]
        cells = []
        for attr, scale in (("k", 1.0), ("F_max", 1e6)):
            cells.append(f"{_mean([getattr(a, attr) for _, _, a, _ in g], scale)} -> "
                         f"{_mean([getattr(b, attr) for _, _, _, b in g], scale)}")
        cells.append(f"{_mean([ends[(ra, s)][0] for _, s, _, _ in g], 1e6)} -> "
                     f"{_mean([ends[(ra, s)][1] for _, s, _, _ in g], 1e6)}")
        cells.append(f"{_mean([a.Y for _, _, a, _ in g], 1e-6)} -> "
                     f"{_mean([b.Y for _, _, _, b in g], 1e-6)}")
        cells.append(f"end {_mean([a.Z_end for _, _, a, _ in g])} -> "
                     f"{_mean([b.Z_end for _, _, _, b in g])}")
        lines.append(f"| {ra} r | mean ± sd of {len(g)} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def figure(out, matched, labels=("frictionless", "tangential wada"),
           title="single-aggregate compression with and without friction"):
    """F_top and <Z_agg> against delta_wall: each pair in one colour, its
    first run (labels[0]: frictionless) dashed, its second solid; one
    column per r_agg."""
    import matplotlib.pyplot as plt
    sizes = sorted({m[0] for m in matched})
    fig, axes = plt.subplots(2, len(sizes), figsize=(5.2 * len(sizes), 6.4), squeeze=False,
                             sharex="col")
    for col, ra in enumerate(sizes):
        top, bottom = axes[0][col], axes[1][col]
        for n, (_, s, a, b) in enumerate(m for m in matched if m[0] == ra):
            colour = f"C{n}"
            for run, style, label in ((a, "--", labels[0]), (b, "-", labels[1])):
                d = run.curve
                top.plot(d["delta_wall"] * 1e6, d["F_top"] * 1e6, style, color=colour, lw=1,
                         label=f"seed {s}, {label}")
                bottom.plot(d["delta_wall"] * 1e6, d["Z_agg"], style, color=colour, lw=1)
        top.set_title(f"r_agg = {ra} r, {tau_label([m[2] for m in matched if m[0] == ra])}",
                      fontsize=9)
        top.set_ylabel(r"$F_{\rm top}$ (µN)")
        bottom.set_ylabel(r"$\langle Z_{\rm agg}\rangle$")
        bottom.set_xlabel(r"$\delta_{\rm wall}$ (µm)")
        top.legend(fontsize=6, ncol=2)
    fig.suptitle(title, fontsize=10)
    return plots.finish(fig, out)


# ---------------------------------------------------------------- commands

def _friction(a):
    matched = pairs(a.without, a.with_)
    print(f"{tau_label([m[2] for m in matched])} (from the rows)")
    print(table(matched))
    print(failure_table(matched))
    print(f"wrote {figure(a.out, matched)}")


def _friction_rate(a):
    matched = rate_pairs(a.slow, a.fast)
    print(f"slow: {tau_label([m[2] for m in matched])} (from the rows)")
    print(rate_table(matched))


def _friction_compare(a):
    matched = same_tau_pairs(a.first, a.second)
    print(f"first: {a.labels[0]}; second: {a.labels[1]}; "
          f"{tau_label([m[2] for m in matched])} (from the rows)")
    print(same_tau_table(matched))
    if a.out:
        print(f"wrote {figure(a.out, matched, a.labels, f'{a.labels[0]} and {a.labels[1]}')}")


def register(sub):
    s = sub.add_parser("friction", help="runs without and with friction (tangential wada), "
                       "paired by r_agg and seed: fits, first brittle failure, force curves")
    s.add_argument("--without", nargs="+", required=True)
    s.add_argument("--with", dest="with_", nargs="+", required=True)
    s.add_argument("--out", required=True)
    s.set_defaults(run=_friction)
    s = sub.add_parser("friction-rate", help="frictional runs of the same r_agg and seed at "
                       "two taus: k_agg, first failure and F_top side by side")
    s.add_argument("--slow", nargs="+", required=True)
    s.add_argument("--fast", nargs="+", required=True)
    s.set_defaults(run=_friction_rate)
    s = sub.add_parser("friction-compare", help="the same seeds at one tau run twice "
                       "(another constant or build): k_agg, first failure, climb and F_top "
                       "side by side, over the delta_wall both runs reach")
    s.add_argument("--first", nargs="+", required=True)
    s.add_argument("--second", nargs="+", required=True)
    s.add_argument("--labels", nargs=2, default=("first", "second"), metavar=("FIRST", "SECOND"))
    s.add_argument("--out", default=None, help="the force curves of each pair (PNG)")
    s.set_defaults(run=_friction_compare)
