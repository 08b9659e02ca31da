# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""Pile runs of one r_agg (seeds) against the semi-analytic model
(doc/model.rst section 7), with the aggregate force law fitted to single
aggregates of the same r_agg: the comparison table, the stage crossings,
the c2 and c3 the runs imply, and the figures that test the model's
assumptions (the force between aggregates measured in the pile, the
contact stress against the walls' pressure, the energy budget, the rigid
part of the aggregates' rotation). pile-report draws these beside its
figure set."""
import os

import matplotlib.pyplot as plt
import numpy as np

from ..analysis.pile import first_crossing, rows_near, squeeze_tau, wall_pressure, wall_speed
from ..physics import fit, model
from . import plots, single_aggregate

PHI_STR_POINTS = (0.3, 0.45, 0.6, 0.8, 1.0, 1.2)
PHI_STAGE3 = 0.64            # the last row of the table: phi >= this
STAGE2_WINDOW = (0.8, 1.25)  # phi_str rows that imply c2


class ForceLaw:
    """k_agg and F_max at one r_agg, fitted to single-aggregate force.csv
    files (mean and spread over seeds), or the paper's scaling laws."""

    def __init__(self, r_agg, csvs=None, params=None):
        p = params or model.DEFAULT
        self.r_agg = r_agg
        self.runs = [single_aggregate.summarize(c, p) for c in (csvs or [])]
        for r in self.runs:
            if abs(r.r_agg_r * p.r - r_agg) > 1e-3 * r_agg:
                raise ValueError(f"{r.path}: a single aggregate of {r.r_agg_r} r, not "
                                 f"{r_agg / p.r:g} r")
        if self.runs:
            self.k, self.k_sd, _ = single_aggregate.mean_sd(r.k for r in self.runs)
            self.F, self.F_sd, self.nF = single_aggregate.mean_sd(r.F_max for r in self.runs)
            if not np.isfinite(self.F):
                raise ValueError("no single-aggregate run reached its plateau F_max")
            self.source = (f"fitted to {len(self.runs)} single aggregates of "
                           f"{r_agg / p.r:g} r ({single_aggregate.tau_label(self.runs)})")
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


def _totals_on_curve(run, p):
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
        m, sd, n = single_aggregate.mean_sd(meas)
        o, osd, _ = single_aggregate.mean_sd(own)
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


def _g(v, digits=3):
    return "-" if not np.isfinite(v) else f"{v:.{digits}g}"


def _ratio(a, b):
    return "-" if not (np.isfinite(a) and np.isfinite(b) and b > 0) else f"{a / b:.3g}"


def table(rows):
    lines = ["| phi_str | measured P (Pa), mean ± sd (seeds) | P_dyn | P_S1 | P_S2 | "
             "P_S2 (own Z_str, delta_agg) | P_S3 | P/P_S1 | P/P_S2 | P/P_S2 own | P/P_S3 |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        label = f"{r['s0']:g}" if r["s0"] is not None else f"phi >= {PHI_STAGE3}"
        if r["n"] == 0:
            lines.append(f"| {label} | not reached | | | | | | | | | |")
            continue
        if r["s0"] is None:
            label += f" (phi_str {r['phi_str']:.2f})"
        pm = _g(r["P"], 4) + (f" ± {_g(r['P_sd'], 2)}" if np.isfinite(r["P_sd"]) else "")
        own = _g(r["S2_own"]) + (f" ± {_g(r['S2_own_sd'], 2)}"
                                 if np.isfinite(r["S2_own_sd"]) else "")
        lines.append(f"| {label} | {pm} ({r['n']}) | {_g(r['P_dyn'])} | {_g(r['S1'])} | "
                     f"{_g(r['S2'])} | {own} | {_g(r['S3'])} | {_ratio(r['P'], r['S1'])} | "
                     f"{_ratio(r['P'], r['S2'])} | {_ratio(r['P'], r['S2_own'])} | "
                     f"{_ratio(r['P'], r['S3'])} |")
    return lines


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
            out["c2_own"] = float(np.exp(np.mean(np.log(own[ok]))))
    s3, P3 = np.concatenate(s3), np.concatenate(P3)
    if len(s3) >= 2:
        out["c3"] = fit.fit_c3(s3, P3, law.r_agg, p)
    return out


def summary(runs, law):
    """Markdown lines: the force law, the table, crossings, <Z_str> = 4, c2, c3."""
    p = law.params
    taus = ", ".join(f"{squeeze_tau(run):.3g}" for run in runs)
    lines = [f"## The pile against the model ({len(runs)} run(s), r_agg = "
             f"{law.r_agg / p.r:g} r, tau = {taus} s)", "",
             f"Force law of the model: {law.describe()}.", "",
             "Means over the rows within +-5% of each phi_str (the last row: every row at "
             f"phi >= {PHI_STAGE3}), per run, then mean ± sd over the runs; the model over the "
             "same rows. P_dyn: 1/2 rho phi v_wall^2 of the runs.", ""]
    lines += table(comparison(runs, law))
    s12, s23 = model.stage_boundaries(law.r_agg, p)
    lines += ["", ("S1 and S2 do not cross with this force law (S1 diverges at phi_str = "
                   f"{p.phi_max:g} first)" if not np.isfinite(s12) else
                   f"S1 and S2 cross at phi_str = {s12:.3f} (the paper: about 0.45 for "
                   "large aggregates)") + (f"; S3 exceeds S2 from phi_str = {s23:.3f}"
                                           if np.isfinite(s23) else "")]
    z4 = [first_crossing(run.curve["phi"] / p.phi_agg, run.curve["Z_str"], 4.0) for run in runs]
    m, sd, n = single_aggregate.mean_sd(z4)
    if n:
        lines.append(f"<Z_str> first reaches 4 at phi_str = {_g(m)}"
                     + (f" ± {_g(sd, 2)}" if np.isfinite(sd) else "")
                     + f" ({', '.join(_g(z) for z in z4)}; the paper's law (6/0.64) phi_str: "
                     "0.427)")
    else:
        lines.append("<Z_str> first reaches 4: not reached in this run (the paper's law "
                     "(6/0.64) phi_str: 0.427)")
    c = implied_constants(runs, law)
    if "c2" in c:
        lines.append(f"c2 implied by phi_str {STAGE2_WINDOW[0]}-{STAGE2_WINDOW[1]}: "
                     f"{c['c2'].values['c2']:.3g} ± {c['c2'].errors['c2']:.2g} with the paper's "
                     f"<Z_str> and <delta_agg>, {c.get('c2_own', float('nan')):.3g} with the "
                     "runs' own (paper: 1.2)")
    if "c3" in c:
        lines.append(f"c3 implied by phi >= {PHI_STAGE3}: {c['c3'].values['c3']:.3g} ± "
                     f"{c['c3'].errors['c3']:.2g} (paper: 1.1)")
    lines += force_check(runs, law)
    for run in runs:
        lines += breaking_check(run, law)
    return lines


FORCE_BINS_R = (0, 1.5, 3, 6, 10, 15, 25, 40)    # delta_agg bin edges, grain radii


def force_bins(runs, law):
    """The force between aggregates measured in the pile against the
    single-aggregate law, per delta_agg bin (FORCE_BINS_R) over every
    measured state of the runs: (lo, hi, pairs, median F, 25%, 75%, median
    law) for bins of 3 pairs or more. [] without measured forces."""
    p = law.params
    d_all, f_all = [], []
    for run in runs:
        forces, dumps = run.forces()
        if forces is None:
            continue
        for t in dumps.values():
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


def force_check(runs, law):
    """Markdown lines: the force between aggregates measured in the pile
    (median F_agg along the centre line in delta_agg bins, over every
    measured state of every run) against the single-aggregate law; and the
    contact stress against the walls' pressure at each state."""
    p = law.params
    rows = []
    npairs = 0
    for run in runs:
        forces, dumps = run.forces()
        if forces is None:
            continue
        for t in dumps.values():
            npairs += len(t["delta_agg"])
        for k in range(len(forces["step"])):
            rows.append((forces["phi"][k] / p.phi_agg, forces["sigma_zz"][k],
                         0.5 * (forces["P_top"][k] + forces["P_bottom"][k]),
                         forces["contacts"][k], forces["outside_pairs"][k],
                         1.0 - 2.0 * law.r_agg / forces["L_z"][k]))
    bins = force_bins(runs, law)
    if not npairs:
        return []
    lines = ["", "Force between aggregates measured in the pile (compute agg/contact forces "
             f"yes, {npairs} pair-states), against the single-aggregate law:", ""]
    if any(run.forces_normal_only() for run in runs):
        lines += ["Frictional run (tangential wada): F_agg and sigma_zz below hold the normal "
                  "contact forces only; the sliding springs' share is left out of both.", ""]
    lines += ["| delta_agg / r | pairs | F_agg median (uN) | 25-75% (uN) | law (uN) | "
              "median / law |", "|---|---|---|---|---|---|"]
    for a, b, n, med, q1, q3, law_f in bins:
        lines.append(f"| {a / p.r:g}-{b / p.r:g} | {n} | {med * 1e6:.3g} | "
                     f"{q1 * 1e6:.3g} to {q3 * 1e6:.3g} | {law_f * 1e6:.3g} | "
                     f"{_ratio(med, law_f)} |")
    lines += ["", "Contact stress of the aggregate contacts against the walls' pressure "
              "(the restart states). The sum leaves out the aggregates' contacts with the "
              "walls: with a lever of r_agg from an aggregate's centre to the wall they would "
              "add 2 r_agg / L_z of the pressure, so sigma_zz / walls = 1 - 2 r_agg / L_z is "
              "what a quasi-static pile whose load runs through its aggregate contacts gives:",
              "", "| phi_str | sigma_zz (Pa) | walls (Pa) | sigma_zz / walls | 1 - 2 r_agg / L_z | "
              "aggregate contacts | pairs touching beyond 2 r_agg |",
              "|---|---|---|---|---|---|---|"]
    for s0, sig, pw, nc, out, lever in sorted(rows):
        lines.append(f"| {s0:.3f} | {sig:.4g} | {pw:.4g} | {_ratio(sig, pw)} | {lever:.3g} | "
                     f"{nc:.0f} | {out:.0f} |")
    return lines


def breaking_check(run, law):
    """Markdown line: in stage 1 (phi_str 0.2-0.6) the energy lost at contact
    breaks per unit of squeezed volume, -dE_break/dV, against the measured
    pressure and the paper's P_rot."""
    p = law.params
    t, c = run.totals, run.curve
    if t is None or len(t["step"]) < 5:
        return []
    s, V = _totals_on_curve(run, p)
    name = os.path.basename(os.path.normpath(run.directory))
    out = ["", f"Stage 1 as breaking ({name}): energy lost at contact breaks per squeezed "
           "volume, -dE_break/dV (between the phi_str given), against the measured pressure and "
           f"P_rot = {model.P_rot(law.r_agg, p):.3g} Pa (P_mid = "
           f"{model.P_mid(law.r_agg, p):.3g} Pa):", "",
           "| phi_str | -dE_break/dV (Pa) | measured P (Pa) | ratio |", "|---|---|---|---|"]
    P = np.interp(t["step"], c["step"], wall_pressure(run))
    for a, b in ((0.2, 0.3), (0.3, 0.4), (0.4, 0.5), (0.5, 0.6)):
        sel = np.nonzero((s >= a) & (s <= b))[0]
        if len(sel) < 2:
            continue
        k0, k1 = sel[0], sel[-1]
        dEdV = -(t["E_break"][k1] - t["E_break"][k0]) / (V[k1] - V[k0])
        Pm = float(np.mean(P[sel]))
        out.append(f"| {a:g}-{b:g} | {dEdV:.3g} | {Pm:.3g} | {_ratio(dEdV, Pm)} |")
    return out


# ---------------------------------------------------------------- figures

def fig_stages(path, runs, law):
    """The paper's Fig. 17: S1, S2 and S3 drawn separately beside the
    combined model, with the runs' pressures."""
    p = law.params
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for run in runs:
        c = run.curve
        P = wall_pressure(run)
        ok = P > 0
        ax.plot(c["phi"][ok] / p.phi_agg, P[ok], ".", ms=2, alpha=0.5,
                label=f"run, tau = {squeeze_tau(run):.2g} s")
    c = runs[0].curve
    ax.plot(c["phi"] / p.phi_agg, model.P_dyn(c["phi"], wall_speed(runs[0]), p), color="0.6",
            lw=0.8, label="P_dyn of the first run's squeeze")
    s = np.linspace(p.phi_min + 1e-3, 1.4, 800)
    P, _ = model.pressure(s * p.phi_agg, law.r_agg, p)
    ax.plot(s, model.P_S1(s, law.r_agg, p), "--", label="S1")
    ax.plot(s, model.P_S2(s, law.r_agg, p), "--", label="S2")
    ax.plot(s, model.P_S3(s * p.phi_agg, law.r_agg, p), "--", label="S3")
    ax.plot(s, P, "k-", lw=1, label="combined")
    ax.set_yscale("log")
    ax.set_ylim(1, None)
    ax.set_xlabel("phi_str")
    ax.set_ylabel("P (Pa)")
    ax.set_title(f"r_agg = {law.r_agg / p.r:g} r: stages of the model (Fig. 17)")
    ax.legend(fontsize=7)
    return plots.finish(fig, path)


def fig_aggregate_force(path, runs, law):
    """F_agg(delta_agg) of every touching aggregate pair measured in the pile
    (its component along the centre line), coloured by phi_str, with the
    single-aggregate law the model assumes."""
    p = law.params
    fig, ax = plt.subplots(figsize=(6, 4.2))
    d_all, f_all = [], []
    for run in runs:
        forces, dumps = run.forces()
        if forces is None:
            continue
        phi_of = dict(zip(forces["step"].astype(int), forces["phi"]))
        for step, t in dumps.items():
            s = phi_of.get(step, np.nan) / p.phi_agg
            sc = ax.scatter(t["delta_agg"] / p.r, t["F_n"] * 1e6, s=3, c=np.full(len(t["F_n"]), s),
                            vmin=0.2, vmax=1.4, cmap="viridis")
            d_all.append(t["delta_agg"])
            f_all.append(t["F_n"])
    if not d_all:
        return None
    d = np.linspace(0, max(np.concatenate(d_all).max(), 2 * law.F / law.k), 200)
    ax.plot(d / p.r, model.aggregate_force(d, law.r_agg, p) * 1e6, "r-",
            label="single-aggregate law")
    fig.colorbar(sc, ax=ax, label="phi_str")
    ax.set_xlabel("delta_agg / r")
    ax.set_ylabel("F_agg along the centre line (uN)")
    ax.set_title(f"force between aggregates in the pile, r_agg = {law.r_agg / p.r:g} r")
    ax.legend(fontsize=7)
    return plots.finish(fig, path)


def fig_contact_stress(path, runs, law):
    """sigma_zz of the aggregate contacts (Love-Weber) against the walls'
    pressure at the same states."""
    p = law.params
    fig, ax = plt.subplots(figsize=(6, 4.2))
    got = False
    for run in runs:
        forces, _ = run.forces()
        if forces is None:
            continue
        got = True
        s = forces["phi"] / p.phi_agg
        ax.plot(s, 0.5 * (forces["P_top"] + forces["P_bottom"]), "o", ms=4, mfc="none",
                label="walls, (P_top + P_bottom)/2")
        ax.plot(s, forces["sigma_zz"], "x", label="aggregate contacts, sigma_zz")
    if not got:
        return None
    ax.set_yscale("symlog", linthresh=10)
    ax.set_xlabel("phi_str")
    ax.set_ylabel("Pa")
    ax.set_title("contact stress against the walls' pressure")
    ax.legend(fontsize=7)
    return plots.finish(fig, path)


def fig_energy(path, runs, law):
    """The energy budget over phi: the top wall's work against the energy
    lost to damping and contact breaks and the change of the stored contact
    energy (at the measured states), and in stage 1 the break energy per
    squeezed volume against the paper's rotation estimate P_rot."""
    p = law.params
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.2))
    for run in runs[:1]:
        t, c = run.totals, run.curve
        s, V = _totals_on_curve(run, p)
        ax.plot(s, t["W_top"], "k-", label="work of the top wall")
        lost = t["E_damp"] + t["E_damp_wall"] + t["E_break"] + t["E_break_wall"]
        ax.plot(s, t["E_damp"] + t["E_damp_wall"], label="damping (grains + walls)")
        ax.plot(s, t["E_break"] + t["E_break_wall"], label="contact breaks")
        forces, _ = run.forces()
        if forces is not None and len(forces["step"]):
            stored = forces["pair_energy"] + forces["wall_energy"]
            k = np.interp(forces["step"], t["step"], lost)
            ax.plot(forces["phi"] / p.phi_agg, k + stored - stored[0], "s", mfc="none",
                    label="lost + change of stored energy")
        # stage 1: break energy per unit squeezed volume, -dE_break/dV
        with np.errstate(divide="ignore", invalid="ignore"):
            dEdV = -np.gradient(t["E_break"], V)
        ok = (s > 0.2) & (s < 0.7) & np.isfinite(dEdV)
        bx.plot(s[ok], dEdV[ok], ".", ms=2, label="-dE_break/dV")
        bx.plot(s[ok], np.interp(t["step"][ok], c["step"], wall_pressure(run)), "-", lw=0.8,
                label="measured P")
        bx.axhline(model.P_rot(law.r_agg, p), color="r", ls="--",
                   label="P_rot = N_rot W_break / V_agg")
        bx.axhline(model.P_mid(law.r_agg, p), color="g", ls=":", label="P_mid")
    ax.set_xlabel("phi_str")
    ax.set_ylabel("J")
    ax.legend(fontsize=6)
    ax.set_title("energy budget")
    bx.set_yscale("symlog", linthresh=10)
    bx.set_xlabel("phi_str")
    bx.set_ylabel("Pa")
    bx.legend(fontsize=6)
    bx.set_title("stage 1: breaks per squeezed volume")
    return plots.finish(fig, path)


def fig_rotation(path, runs, law):
    """V_rot,RMS of the paper (all motion about the centre of mass) and its
    rigid-body part (angular momentum over the inertia tensor)."""
    p = law.params
    fig, ax = plt.subplots(figsize=(6, 4.2))
    got = False
    for run in runs[:1]:
        c = run.curve
        ok = c["step"] > c["step"][0]      # the resting first row
        ax.plot(c["phi"][ok] / p.phi_agg, c["V_rot"][ok], "-", lw=0.8, label="V_rot,RMS (paper)")
        forces, _ = run.forces()
        if forces is not None:
            got = True
            ax.plot(forces["phi"] / p.phi_agg, forces["V_rot"], "o", mfc="none",
                    label="V_rot,RMS at the restart states")
            ax.plot(forces["phi"] / p.phi_agg, forces["V_rot_rigid"], "x",
                    label="rigid-body part")
    if not got:
        return None
    ax.set_yscale("log")
    ax.set_xlabel("phi_str")
    ax.set_ylabel("m/s")
    ax.set_title("rotation: all motion about the centre, and rigid-body")
    ax.legend(fontsize=7)
    return plots.finish(fig, path)


FIGURES = {"model_stages": fig_stages, "aggregate_force": fig_aggregate_force,
           "contact_stress": fig_contact_stress, "energy": fig_energy, "rotation": fig_rotation}
