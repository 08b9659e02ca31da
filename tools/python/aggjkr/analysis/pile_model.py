# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""Pile runs of one r_agg (seeds) against the semi-analytic model
(doc/model.rst section 7), as numbers: the aggregate force law fitted to
single aggregates of the same r_agg (ForceLaw), the measured pressure
against the model's stages per phi_str (comparison), the c2 and c3 the
runs imply (implied_constants), the force between aggregates measured
in the pile against the law per delta_agg bin (force_bins), and one
pile's numbers set beside other piles' (run_numbers). pile-report,
pile-width and size-trend print and draw them."""
import numpy as np
from scipy.stats import gmean

from ..physics import fit, model
from .pile import rows_near, squeeze_tau, wall_pressure, wall_speed
from .single import mean_sd, summarize, tau_label

PHI_STR_POINTS = (0.3, 0.45, 0.6, 0.8, 1.0, 1.2)
PHI_STAGE3 = 0.64            # the last row of the table: phi >= this
STAGE2_WINDOW = (0.8, 1.25)  # phi_str rows that imply c2
# the delta_agg bins (grain radii, edges of FORCE_BINS_R) where piles' F_agg /
# law are set beside each other: deformed aggregates short of and past the
# plateau of the single-aggregate law
FORCE_RATIO_BINS = ((3, 6), (6, 10))


class ForceLaw:
    """k_agg and F_max at one r_agg, fitted to single-aggregate force.csv
    files (mean and spread over seeds), or the paper's scaling laws."""

    def __init__(self, r_agg, csvs=None, params=None):
        p = params or model.DEFAULT
        self.r_agg = r_agg
        self.runs = [summarize(c, p) for c in (csvs or [])]
        for r in self.runs:
            if abs(r.r_agg_r * p.r - r_agg) > 1e-3 * r_agg:
                raise ValueError(f"{r.path}: a single aggregate of {r.r_agg_r} r, not "
                                 f"{r_agg / p.r:g} r")
        if self.runs:
            self.k, self.k_sd, _ = mean_sd(r.k for r in self.runs)
            self.F, self.F_sd, self.nF = mean_sd(r.F_max for r in self.runs)
            if not np.isfinite(self.F):
                raise ValueError("no single-aggregate run reached its plateau F_max")
            self.source = (f"fitted to {len(self.runs)} single aggregates of "
                           f"{r_agg / p.r:g} r ({tau_label(self.runs)})")
        else:
            self.k, self.F = float(model.k_agg(r_agg, p)), float(model.F_max(r_agg, p))
            self.k_sd = self.F_sd = float("nan")
            self.source = "the paper's laws k = 5 N/m, F_max = 5 uN at 32 r, scaled"
        self.params = model.with_force_law(p, r_agg, self.k, self.F)

    def describe(self):
        pm = lambda v, s, f: f"{v * f:.3g}" + (f" ± {s * f:.2g}" if np.isfinite(s) else "")
        return (f"k_agg = {pm(self.k, self.k_sd, 1)} N/m, F_max = {pm(self.F, self.F_sd, 1e6)} "
                f"uN ({self.source}; paper's law at this r_agg: "
                f"{model.k_agg(self.r_agg):.3g} N/m, {model.F_max(self.r_agg) * 1e6:.3g} uN)")


def totals_on_curve(run, p):
    """totals.txt's steps placed on the compression curve: phi_str and the
    volume between the walls at each."""
    t, c = run.totals, run.curve
    s = np.interp(t["step"], c["step"], c["phi"]) / p.phi_agg
    V = np.interp(t["step"], c["step"], c["L_z"]) * run.box_area()
    return s, V


def _window(run, p, s0):
    s = run.curve["phi"] / p.phi_agg
    if s0 is None:
        return run.curve["phi"] >= PHI_STAGE3
    return rows_near(s, s0)


def comparison(runs, law, params=None):
    """Rows per phi_str point (and phi >= 0.64, s0 = None): measured P
    (mean, sd over runs, n), P_dyn (mean), P_S1, P_S2, P_S2 of the runs'
    own <Z_str> and <delta_agg> (mean over runs), P_S3; each a mean over
    the rows within +-5% of phi_str."""
    p = law.params if params is None else params
    out = []
    for s0 in PHI_STR_POINTS + (None,):
        meas, own, dyn, s_all, phi_all = [], [], [], [], []
        for run in runs:
            sel = _window(run, p, s0)
            if not sel.any():
                continue
            c = run.curve
            s = c["phi"][sel] / p.phi_agg
            meas.append(float(np.mean(wall_pressure(run)[sel])))
            own.append(float(np.mean(model.P_S2_of_structure(s, c["Z_str"][sel],
                                                             c["delta_agg"][sel], law.r_agg, p))))
            dyn.append(float(np.mean(model.P_dyn(c["phi"][sel], wall_speed(run)[sel], p))))
            s_all.append(s)
            phi_all.append(c["phi"][sel])
        if not meas:
            out.append(dict(s0=s0, n=0))
            continue
        s, phi = np.concatenate(s_all), np.concatenate(phi_all)
        m, sd, n = mean_sd(meas)
        o, osd, _ = mean_sd(own)
        with np.errstate(invalid="ignore"):
            out.append(dict(s0=s0, n=n, P=m, P_sd=sd, P_dyn=float(np.mean(dyn)),
                            S1=float(np.nanmean(model.P_S1(s, law.r_agg, p)))
                            if np.isfinite(model.P_S1(s, law.r_agg, p)).any() else np.nan,
                            S2=float(np.mean(model.P_S2(s, law.r_agg, p))),
                            S2_own=o, S2_own_sd=osd,
                            S3=float(np.nanmean(model.P_S3(phi, law.r_agg, p)))
                            if np.isfinite(model.P_S3(phi, law.r_agg, p)).any() else np.nan,
                            phi_str=float(np.mean(s))))
    return out


def implied_constants(runs, law):
    """c2 from the stage-2 rows (phi_str 0.8-1.25) against P_S2 with the
    paper's structure laws and against the runs' own; c3 from the rows at
    phi >= 0.64; pooled over the runs (fit.fit_c2, fit_c3: geometric means)."""
    p = law.params
    s2, P2, own, s3, P3 = [], [], [], [], []
    for run in runs:
        c = run.curve
        s = c["phi"] / p.phi_agg
        P = wall_pressure(run)
        sel = (s >= STAGE2_WINDOW[0]) & (s <= STAGE2_WINDOW[1]) & (P > 0)
        s2.append(s[sel])
        P2.append(P[sel])
        own.append(P[sel] / model.P_S2_of_structure(s[sel], c["Z_str"][sel], c["delta_agg"][sel],
                                                   law.r_agg, p.with_(c2=1.0)))
        sel3 = (c["phi"] >= PHI_STAGE3) & (P > 0)
        s3.append(c["phi"][sel3])
        P3.append(P[sel3])
    out = {}
    s2, P2, own = np.concatenate(s2), np.concatenate(P2), np.concatenate(own)
    if len(s2) >= 2:
        out["c2"] = fit.fit_c2(s2, P2, law.r_agg, p)
        ok = np.isfinite(own) & (own > 0)
        if ok.sum() >= 2:
            out["c2_own"] = float(gmean(own[ok]))
    s3, P3 = np.concatenate(s3), np.concatenate(P3)
    if len(s3) >= 2:
        out["c3"] = fit.fit_c3(s3, P3, law.r_agg, p)
    return out


FORCE_BINS_R = (0, 1.5, 3, 6, 10, 15, 25, 40)    # delta_agg bin edges, grain radii


def force_bins(runs, law, phi_str_window=None):
    """The force between aggregates measured in the pile against the
    single-aggregate law, per delta_agg bin (FORCE_BINS_R) over every
    measured state of the runs (or those whose phi_str lies in
    phi_str_window, (lo, hi): piles whose restart states fall at other
    phi_str are then compared over the same stage, not over another mix of
    stages): (lo, hi, pairs, median F, 25%, 75%, median law) for bins of 3
    pairs or more. [] without measured forces."""
    p = law.params
    d_all, f_all = [], []
    for run in runs:
        forces, dumps = run.forces()
        if forces is None:
            continue
        s_at = dict(zip(forces["step"].astype(int), forces["phi"] / p.phi_agg))
        for step, t in dumps.items():
            if phi_str_window is not None and not (
                    step in s_at and phi_str_window[0] <= s_at[step] <= phi_str_window[1]):
                continue
            d_all.append(t["delta_agg"])
            f_all.append(t["F_n"])
    if not d_all:
        return []
    d, f = np.concatenate(d_all), np.concatenate(f_all)
    edges = np.array(FORCE_BINS_R) * p.r
    out = []
    for a, b in zip(edges[:-1], edges[1:]):
        sel = (d >= a) & (d < b)
        if sel.sum() < 3:
            continue
        q1, q3 = np.percentile(f[sel], [25, 75])
        out.append((a, b, int(sel.sum()), float(np.median(f[sel])), float(q1), float(q3),
                    float(np.median(model.aggregate_force(d[sel], law.r_agg, p)))))
    return out


def bin_ratios(found, bins, r):
    """{(lo, hi): (pairs, median F_agg / median law)} of force_bins' rows for
    the bins given in grain radii (r: the grain radius), matched by value;
    (0, nan) for a bin with too few pairs or no law there."""
    out = {}
    for lo, hi in bins:
        match = [(n, med / lf) for a, b, n, med, q1, q3, lf in found
                 if np.isclose(a / r, lo) and np.isclose(b / r, hi) and lf > 0]
        out[(lo, hi)] = match[0] if match else (0, np.nan)
    return out


def covers(phi_str, lo, hi):
    """True where the rows span the whole window [lo, hi] of phi_str: a mean
    over part of a window (a run stopped inside it, or a continuation that
    starts inside it) is biased, and is not given."""
    return bool(len(phi_str)) and phi_str.min() <= lo and phi_str.max() >= hi


def run_numbers(run, law, phi_str_points=PHI_STR_POINTS, bins=FORCE_RATIO_BINS,
                force_window=None):
    """One pile's numbers that size-trend and pile-width set beside other
    piles': c2 and c2_own (implied_constants; nan unless the run spans all
    of STAGE2_WINDOW), F_agg / law per delta_agg bin (bins: (lo, hi) pairs
    of FORCE_BINS_R edges, grain radii; over the measured states in
    force_window of phi_str, or all), and at each phi_str point the walls'
    P, <Z_str> and <delta_agg> (grain radii), means over the rows within
    +-5% (nan unless the run spans the whole window); tau."""
    p = law.params
    s = run.curve["phi"] / p.phi_agg
    c = implied_constants([run], law) if covers(s, *STAGE2_WINDOW) else {}
    ratio = {k: v[1] for k, v in
             bin_ratios(force_bins([run], law, force_window), bins, p.r).items()}
    P = wall_pressure(run)
    at = {}
    for s0 in phi_str_points:
        sel = rows_near(s, s0)
        at[s0] = (dict(P=float(np.mean(P[sel])), Z_str=float(np.mean(run.curve["Z_str"][sel])),
                       delta_agg=float(np.mean(run.curve["delta_agg"][sel])) / p.r)
                  if covers(s, 0.95 * s0, 1.05 * s0)
                  else dict(P=np.nan, Z_str=np.nan, delta_agg=np.nan))
    return dict(c2=c["c2"].values["c2"] if "c2" in c else np.nan,
                c2_own=c.get("c2_own", np.nan),
                bins=ratio,
                P={s0: at[s0]["P"] for s0 in phi_str_points},
                Z_str={s0: at[s0]["Z_str"] for s0 in phi_str_points},
                delta_agg={s0: at[s0]["delta_agg"] for s0 in phi_str_points},
                tau=squeeze_tau(run))
