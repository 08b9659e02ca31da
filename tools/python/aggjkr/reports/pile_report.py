# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""The paper's figure set (Arakawa, Furuichi & Nishiura, section 3) from a
run directory of examples/pile-compression, each measured curve beside the
model for that r_agg; the summary table; and the runs (seeds) against the
model (analysis.pile_model's comparison, crossings, implied c2 and c3, and
the figures that test the model's assumptions). python3 -m aggjkr pile-report.

Everything is read and checked before the first figure is drawn, and the
figures are written to a scratch folder that replaces OUTDIR only when all
of them are done, so a bad input leaves no partial figure set.
"""
import os
import shutil
import sys
import tempfile

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import PatchCollection
from matplotlib.patches import Circle

from ..analysis.pile import (first_crossing, mean_pressure, measured_solid_height, nearest,
                             pressure_table, rotation_drop, rows_near, squeeze_tau,
                             thin_pile_warning, wall_pressure, wall_speed, walls_mean)
from ..analysis.pile_model import (PHI_STAGE3, STAGE2_WINDOW, ForceLaw, comparison, covers,
                                   force_bins, implied_constants, totals_on_curve)
from ..analysis.single import mean_sd
from ..io.pile_run import PileRun, read_snapshot
from ..physics import model
from . import plots
from .text import found

# phi of the paper's snapshot figures (Figs. 2, 5: initial, 0.160, 0.292,
# 0.532) and of its phi_sect(z) figure (Fig. 6); phi_str of its delta_agg
# CDF (Fig. 11)
SNAPSHOT_PHI = (0.0, 0.160, 0.292, 0.532)
SECTION_PHI = (0.160, 0.239, 0.357, 0.532)
CDF_PHI_STR = (0.392, 0.478, 0.584)
ANGLE_PHI_STR = (0.3, 0.45, 0.6, 0.9)

FIGURES = ("pressure", "Z_str", "delta_agg", "delta_agg_cdf", "angles", "velocities", "Z",
           "phi_sect", "cross_sections", "snapshots")


def _save(fig, path):
    return plots.finish(fig, path, dpi=110)


def fig_pressure(run, r_agg, p, path):
    c = run.curve
    phi = c["phi"]
    fig, ax = plt.subplots(figsize=(6, 4.2))
    grid = np.linspace(p.phi_min * p.phi_agg * 1.001, max(0.9, phi.max()), 800)
    P = plots.model_curves(ax, grid, r_agg, p)
    ax.plot(phi, c["P_top"], "C3.", ms=2, label=r"$P_{\rm top}$")
    ax.plot(phi, c["P_bottom"], "C1.", ms=2, label=r"$P_{\rm bottom}$")
    ax.plot(phi, mean_pressure(run), "C4-", lw=1.2, label=r"mean of both, $\pm$5% in $\phi$")
    # P_dyn = 1/2 rho phi v_wall^2 with the speed the wall actually had:
    # for an exp squeeze v_wall = L_z / tau and this falls as 1/phi
    pdyn = model.P_dyn(phi, wall_speed(run), p)
    ax.fill_between(phi, 1e-3, pdyn, color="0.85")
    ax.plot(phi, pdyn, color="0.6", lw=0.8, label=r"$P_{\rm dyn}$ of this squeeze")
    ax.set_yscale("log")
    pos = np.concatenate([c["P_top"][c["P_top"] > 0], c["P_bottom"][c["P_bottom"] > 0]])
    ax.set_ylim(max(0.3, pos.min() if len(pos) else 1.0) / 3, max(P[np.isfinite(P)].max(), pos.max() if len(pos) else 1) * 3)
    ax.set_xlim(phi.min() * 0.95, phi.max() * 1.05)
    ax.set_xlabel(r"filling factor $\phi$")
    ax.set_ylabel("pressure (Pa)")
    ax.legend(fontsize=7, loc="upper left")
    ax.set_title(f"r_agg = {r_agg / p.r:.0f} r, tau = {squeeze_tau(run):.3g} s")
    return _save(fig, path)


def fig_Z_str(run, p, path):
    s = run.curve["phi"] / p.phi_agg
    fig, ax = plt.subplots(figsize=(5, 3.6))
    ax.plot(s, run.curve["Z_str"], "C0.", ms=3, label="run")
    g = np.linspace(s.min(), s.max(), 100)
    ax.plot(g, model.Z_str(g, p), "k--", label=r"$(6/0.64)\,\phi_{\rm str}$")
    ax.axhline(4, color="0.6", lw=0.8)
    ax.set_xlabel(r"$\phi_{\rm str}$")
    ax.set_ylabel(r"$\langle Z_{\rm str}\rangle$")
    ax.legend(fontsize=8)
    return _save(fig, path)


def fig_delta_agg(run, r_agg, p, path):
    s = run.curve["phi"] / p.phi_agg
    fig, ax = plt.subplots(figsize=(5, 3.6))
    ax.plot(s, run.curve["delta_agg"] / p.r, "C0.", ms=3, label="run")
    g = np.linspace(max(s.min(), 0.16), s.max(), 200)
    ax.plot(g, model.delta_agg(g, r_agg, p) / p.r, "k--",
            label=r"max$(1.5r, 0.5\cdot 2r_{\rm agg}[1-(\phi_{\rm str}/0.45)^{-1/3}])$")
    ax.set_xlabel(r"$\phi_{\rm str}$")
    ax.set_ylabel(r"$\langle\delta_{\rm agg}\rangle / r_\bullet$")
    ax.legend(fontsize=7)
    return _save(fig, path)


def _contacts_phi_str(run, p):
    steps = [st for st, _ in run.contacts]
    return steps, np.array([run.at_step(st, "phi") / p.phi_agg for st in steps])


def fig_delta_cdf(run, p, path):
    steps, s = _contacts_phi_str(run, p)
    fig, ax = plt.subplots(figsize=(5, 3.6))
    for k in nearest(s, CDF_PHI_STR + (s.max(),)):
        d = np.sort(run.contacts[k][1]["delta_agg"]) / p.r
        if len(d):
            ax.step(d, np.arange(1, len(d) + 1) / len(d), where="post",
                    label=rf"$\phi_{{\rm str}}$ = {s[k]:.3f} ({len(d)} contacts)")
    ax.set_xlabel(r"$\delta_{\rm agg} / r_\bullet$")
    ax.set_ylabel("cumulative fraction")
    ax.legend(fontsize=7)
    return _save(fig, path)


def fig_angles(run, p, path):
    steps = [st for st, _ in run.angles]
    s = np.array([run.at_step(st, "phi") / p.phi_agg for st in steps])
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9, 3.6))
    for k in nearest(s, ANGLE_PHI_STR):
        t = run.angles[k][1]
        mid = 0.5 * (t["theta1"] + t["theta2"])
        a1.plot(mid, t["fraction"], "o-", ms=3, label=rf"$\phi_{{\rm str}}$ = {s[k]:.2f}")
    t = run.angles[0][1]
    a1.plot(0.5 * (t["theta1"] + t["theta2"]), t["isotropic"], "k--",
            label=r"isotropic, $\cos\theta_1-\cos\theta_2$")
    a1.set_xlabel("angle of the contact to z (deg)")
    a1.set_ylabel("fraction of aggregate contacts")
    a1.legend(fontsize=7)
    below = [float(np.sum(t["fraction"][t["theta2"] <= 60.0 + 1e-9])) for _, t in run.angles]
    a2.plot(s, below, "C0.-", ms=4, label="run")
    a2.axhline(0.5, color="k", ls="--", label="isotropic (50%)")
    a2.set_xlabel(r"$\phi_{\rm str}$")
    a2.set_ylabel(r"fraction of contacts within 60$^\circ$ of z")
    a2.legend(fontsize=7)
    return _save(fig, path)


def fig_velocities(run, p, path):
    """The paper's Fig. 13 (and, where the run wrote it, the rigid-body part
    of V_rot). The first row is the pile at rest before the first step: on
    a log axis its zeros would stretch the axis, so it is left out."""
    c = run.curve
    s = c["phi"] / p.phi_agg
    moving = c["step"] > c["step"][0]
    fig, ax = plt.subplots(figsize=(5, 3.6))
    ax.plot(s[moving], c["V_tra"][moving], "C3.", ms=3, label=r"$V_{\rm tra,RMS}$")
    ax.plot(s[moving], c["V_rot"][moving], "C0.", ms=3, label=r"$V_{\rm rot,RMS}$")
    if np.isfinite(c["V_rot_rigid"]).any():
        ax.plot(s[moving], c["V_rot_rigid"][moving], "C2.", ms=2,
                label=r"$V_{\rm rot,RMS}$, rigid-body part")
    ax.plot(s[moving], c["V_ch"][moving], color="0.5", ls=":",
            label=r"$V_{\rm ch} = 2\pi r_{\rm agg}/\tau$")
    ax.set_yscale("log")
    ax.set_xlabel(r"$\phi_{\rm str}$")
    ax.set_ylabel("velocity (m/s)")
    ax.legend(fontsize=8)
    return _save(fig, path)


def fig_Z(run, r_agg, p, path):
    c = run.curve
    fig, ax = plt.subplots(figsize=(5, 3.6))
    ax.plot(c["phi"], c["Z"], "C0.", ms=3, label="run")
    g = np.linspace(c["phi"].min(), c["phi"].max(), 200)
    phi3 = model.phi3(r_agg, p)
    ax.plot(g, model.Z_grain(g, r_agg, p), "k--",
            label=rf"$20(\phi-\phi_3)$, $\phi_3$ = {phi3:.3f}")
    ax.set_ylim(0, max(c["Z"].max(), 1) * 1.15)
    ax.set_xlabel(r"$\phi$")
    ax.set_ylabel(r"$\langle Z\rangle$")
    ax.legend(fontsize=8)
    return _save(fig, path)


def fig_phi_sect(run, path):
    steps = [st for st, _ in run.section]
    phis = np.array([run.at_step(st, "phi") for st in steps])
    fig, ax = plt.subplots(figsize=(5, 3.8))
    for k in nearest(phis, SECTION_PHI):
        t = run.section[k][1]
        Lz = run.at_step(steps[k], "L_z")
        ax.plot(t["phi_sect"], t["z"] / Lz, lw=1, label=rf"$\phi$ = {phis[k]:.3f}")
        ax.axvline(phis[k], color=ax.lines[-1].get_color(), ls=":", lw=0.8)
    ax.set_xlabel(r"$\phi_{\rm sect}(z)$ (dotted: $\phi$)")
    ax.set_ylabel(r"$z / L_z$")
    ax.legend(fontsize=7)
    return _save(fig, path)


def _snapshot_choice(run):
    steps = list(run.snapshots)
    phis = np.array([run.at_step(st, "phi") for st in steps])
    return [(steps[k], phis[k]) for k in nearest(phis, SNAPSHOT_PHI)]


def _colours(mol):
    cmap = plt.get_cmap("tab20")
    return cmap((mol.astype(int) * 7) % 20)


def fig_cross_sections(run, p, path):
    """Grains cut by the plane z = L_z/2 (the paper's Fig. 5): a circle of
    radius sqrt(r^2 - dz^2) for each, coloured by aggregate."""
    chosen = _snapshot_choice(run)
    fig, axes = plt.subplots(1, len(chosen), figsize=(3.2 * len(chosen), 3.4))
    for ax, (step, phi) in zip(np.atleast_1d(axes), chosen):
        _, box, t = read_snapshot(run.snapshots[step])
        zc = run.at_step(step, "L_z") / 2.0
        dz = t["z"] - zc
        cut = np.abs(dz) < t["radius"]
        rad = np.sqrt(t["radius"][cut] ** 2 - dz[cut] ** 2)
        lx, ly = box[0, 1] - box[0, 0], box[1, 1] - box[1, 0]
        xs = (t["x"][cut] - box[0, 0]) % lx
        ys = (t["y"][cut] - box[1, 0]) % ly
        patches = [Circle((x / p.r, y / p.r), rr / p.r) for x, y, rr in zip(xs, ys, rad)]
        ax.add_collection(PatchCollection(patches, facecolors=_colours(t["mol"][cut]),
                                          edgecolors="none"))
        ax.set_xlim(0, lx / p.r)
        ax.set_ylim(0, ly / p.r)
        ax.set_aspect("equal")
        ax.set_title(rf"$\phi$ = {phi:.3f}", fontsize=9)
        ax.set_xlabel(r"$x / r_\bullet$")
    np.atleast_1d(axes)[0].set_ylabel(r"$y / r_\bullet$")
    return _save(fig, path)


def fig_snapshots(run, p, path):
    """3D views of the pile (the paper's Fig. 2), grains coloured by aggregate."""
    chosen = _snapshot_choice(run)
    fig = plt.figure(figsize=(3.4 * len(chosen), 4.2))
    for n, (step, phi) in enumerate(chosen):
        _, box, t = read_snapshot(run.snapshots[step])
        ax = fig.add_subplot(1, len(chosen), n + 1, projection="3d")
        lx, ly = box[0, 1] - box[0, 0], box[1, 1] - box[1, 0]
        x = ((t["x"] - box[0, 0]) % lx) / p.r
        y = ((t["y"] - box[1, 0]) % ly) / p.r
        ax.scatter(x, y, t["z"] / p.r, s=0.6, c=_colours(t["mol"]), depthshade=False,
                   linewidths=0)
        # between the walls, as the paper draws it: the frame shrinks with L_z
        top = run.at_step(step, "L_z") / p.r
        ax.set_xlim(0, lx / p.r)
        ax.set_ylim(0, ly / p.r)
        ax.set_zlim(0, top)
        ax.set_box_aspect((lx / p.r, ly / p.r, top))
        ax.set_title(rf"$\phi$ = {phi:.3f}, $L_z$ = {top:.0f} r", fontsize=9)
        ax.set_xlabel(r"$x / r_\bullet$", fontsize=7)
        ax.set_ylabel(r"$y / r_\bullet$", fontsize=7)
        ax.set_zlabel(r"$z / r_\bullet$", fontsize=7)
        ax.tick_params(labelsize=6)
    return _save(fig, path)


# stage 1's phi_str: where a slow squeeze bears load above P_dyn and S1
# diverges; the pressure there is small against its scatter, so each mean
# carries the standard error of STAGE1_BLOCKS contiguous blocks of its rows
# (rows a few hundred steps apart are correlated; blocks of ten or more are
# nearly independent)
STAGE1_PHI_STR = (0.3, 0.4, 0.45, 0.5, 0.55, 0.6)
STAGE1_BLOCKS = 6
STAGE1_WINDOW = 0.05        # the rows within +-5% of each phi_str


def stage1_table(run, r_agg, p, phi_str_points=STAGE1_PHI_STR, blocks=STAGE1_BLOCKS):
    """[(phi_str, P, standard error, P_dyn, P_S1)]: the mean wall pressure of
    the rows within +-5% of each phi_str, the standard error of the means of
    `blocks` contiguous blocks of those rows, the run's own P_dyn there and
    the paper's P_S1; nan where the rows do not span the whole window (a
    job still going, or a continuation that starts inside it: a mean over
    part of the window would be biased)."""
    c = run.curve
    s = c["phi"] / p.phi_agg
    P = wall_pressure(run)
    P_dyn = model.P_dyn(c["phi"], wall_speed(run), p)
    out = []
    for s0 in phi_str_points:
        sel = rows_near(s, s0, STAGE1_WINDOW)
        s1 = float(model.P_S1(np.array([s0]), r_agg, p)[0])
        if sel.sum() < blocks or not covers(s, (1 - STAGE1_WINDOW) * s0,
                                            (1 + STAGE1_WINDOW) * s0):
            out.append((s0, np.nan, np.nan, np.nan, s1))
            continue
        means = np.array([b.mean() for b in np.array_split(P[sel], blocks)])
        out.append((s0, float(P[sel].mean()), float(means.std(ddof=1) / np.sqrt(blocks)),
                    float(P_dyn[sel].mean()), s1))
    return out


def _pa(x):
    """A pressure in Pa: whole pascals below 1e5, else three digits."""
    return f"{x:.0f}" if abs(x) < 1e5 else f"{x:.3g}"


def stage1_lines(run, r_agg, p):
    lines = ["", f"Stage 1: mean P ± the standard error of {STAGE1_BLOCKS} blocks of the rows "
             "within +-5% of each phi_str; where P is under two standard errors, "
             "P / P_S1 is given as a bound ((P + 2 se) / P_S1)", "",
             "| phi_str | P (Pa) | P_dyn (Pa) | P_S1 (Pa) | P / P_S1 |", "|---|---|---|---|---|"]
    s = run.curve["phi"] / p.phi_agg
    for s0, P, se, dyn, s1 in stage1_table(run, r_agg, p):
        if np.isnan(P):
            why = ("not reached in this run" if s.max() < (1 + STAGE1_WINDOW) * s0
                   else "not covered: the rows start inside the window"
                   if s.min() > (1 - STAGE1_WINDOW) * s0
                   else f"fewer rows than {STAGE1_BLOCKS} blocks")
            lines.append(f"| {s0:g} | {why} | | {_pa(s1)} | |")
            continue
        ratio = f"< {(P + 2 * se) / s1:.2g}" if P < 2 * se else f"{P / s1:.2g}"
        lines.append(f"| {s0:g} | {_pa(P)} ± {_pa(se)} | {_pa(dyn)} | {_pa(s1)} | {ratio} |")
    return lines


def summary(run, r_agg, p):
    """The numbers of the report as markdown lines."""
    c = run.curve
    s = c["phi"] / p.phi_agg
    lines = [f"{os.path.basename(os.path.normpath(run.directory))}: "
             f"r_agg = {r_agg / p.r:.0f} r, tau = {squeeze_tau(run):.4g} s (from L_z(t)), "
             f"phi {c['phi'][0]:.4f} -> {c['phi'][-1]:.4f}, {int(c['step'][-1])} steps, "
             f"t = {c['time'][-1]:.4g} s, solid height at phi_str = 1: "
             f"{measured_solid_height(run, p.phi_agg) / r_agg:.3f} r_agg", ""]
    thin = thin_pile_warning(run, r_agg, p.phi_agg)
    if thin:
        lines += [f"**{thin}**", ""]
    lines += [
             "Pressures: means over the rows within +-5% of each phi_str; the model "
             "averaged over the same rows.", "",
             "| phi_str | P_top (Pa) | P_bottom (Pa) | model P (Pa) | stage | measured/model |",
             "|---|---|---|---|---|---|"]
    for s0, pt, pb, pm, st, ratio in pressure_table(run, r_agg, params=p):
        if np.isnan(pt):
            lines.append(f"| {s0:g} | not reached | | | | |")
        else:
            lines.append(f"| {s0:g} | {pt:.4g} | {pb:.4g} | {pm:.4g} | {st} | {ratio:.3g} |")
    z4 = first_crossing(s, c["Z_str"], 4.0)
    lines += ["", f"<Z_str> first reaches 4 at phi_str = {found(z4)} "
              f"(the paper's law (6/0.64) phi_str gives 0.427)",
              f"V_rot,RMS falls fastest at phi_str = {found(rotation_drop(s, c['V_rot']))} "
              "(paper: 0.55 at 32 r, 0.48 at 64 r)"]
    pdyn = model.P_dyn(c["phi"], wall_speed(run), p)
    P = mean_pressure(run)
    above = s >= 0.3
    over = above & (pdyn > 0.1 * P)
    # rows where the running mean is not positive count as P_dyn above it
    ratio = pdyn[above] / np.where(P[above] > 0, P[above], np.nan)
    worst = float(np.nanmax(ratio)) if np.isfinite(ratio).any() else float("nan")
    if not above.any():
        lines.append("P_dyn / measured P above phi_str = 0.3: not reached in this run")
    else:
        lines.append("P_dyn / measured P (running mean) above phi_str = 0.3: at most "
                     f"{found(worst, '.3g', 'nothing (no row with P > 0)')} where P > 0 "
                     f"({int(np.sum(P[above] <= 0))} rows with P <= 0); "
                     + ("below 10% throughout" if not over.any() else
                        f"above 10% at {over.sum()} of {above.sum()} rows (largest phi_str "
                        f"{s[over].max():.3f})"))
    lines += stage1_lines(run, r_agg, p)
    # (a run on one rank has no imbalance to report: fix balance gives 0)
    if (run.totals is not None and len(run.totals["imbalance_before"])
            and np.max(run.totals["imbalance_before"]) > 0):
        lines.append("load balance: max/mean grains per rank before re-partitioning "
                     f"at most {np.max(run.totals['imbalance_before']):.3f}")
    return lines


# ------------------------------------------------- the runs against the model
# (analysis.pile_model's numbers as tables, and the figures that test the
# model's assumptions: the force between aggregates measured in the pile,
# the contact stress against the walls' pressure, the energy budget, the
# rigid part of the aggregates' rotation)

def _g(v, digits=3):
    return "-" if not np.isfinite(v) else f"{v:.{digits}g}"


def _ratio(a, b):
    return "-" if not (np.isfinite(a) and np.isfinite(b) and b > 0) else f"{a / b:.3g}"


def model_table(rows):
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


def model_summary(runs, law):
    """Markdown lines: the force law, the table, crossings, <Z_str> = 4, c2, c3."""
    p = law.params
    taus = ", ".join(f"{squeeze_tau(run):.3g}" for run in runs)
    lines = [f"## The pile against the model ({len(runs)} run(s), r_agg = "
             f"{law.r_agg / p.r:g} r, tau = {taus} s)", "",
             f"Force law of the model: {law.describe()}.", "",
             "Means over the rows within +-5% of each phi_str (the last row: every row at "
             f"phi >= {PHI_STAGE3}), per run, then mean ± sd over the runs; the model over the "
             "same rows. P_dyn: 1/2 rho phi v_wall^2 of the runs.", ""]
    lines += model_table(comparison(runs, law))
    s12, s23 = model.stage_boundaries(law.r_agg, p)
    lines += ["", ("S1 and S2 do not cross with this force law (S1 diverges at phi_str = "
                   f"{p.phi_max:g} first)" if not np.isfinite(s12) else
                   f"S1 and S2 cross at phi_str = {s12:.3f} (the paper: about 0.45 for "
                   "large aggregates)") + (f"; S3 exceeds S2 from phi_str = {s23:.3f}"
                                           if np.isfinite(s23) else "")]
    z4 = [first_crossing(run.curve["phi"] / p.phi_agg, run.curve["Z_str"], 4.0) for run in runs]
    m, sd, n = mean_sd(z4)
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
        walls = walls_mean(forces)
        for k in range(len(forces["step"])):
            rows.append((forces["phi"][k] / p.phi_agg, forces["sigma_zz"][k],
                         walls[k],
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
    s, V = totals_on_curve(run, p)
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
        ax.plot(s, walls_mean(forces), "o", ms=4, mfc="none",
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
        s, V = totals_on_curve(run, p)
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


MODEL_FIGURES = {"model_stages": fig_stages, "aggregate_force": fig_aggregate_force,
                 "contact_stress": fig_contact_stress, "energy": fig_energy,
                 "rotation": fig_rotation}



def report(directory, r_agg_r, outdir, params=None, seeds=(), single=()):
    """Write every figure and summary.md into outdir; return {name: path}
    (plots.Plotted: each figure's curves in .series). seeds: further run
    directories of the same r_agg (other seeds), averaged with this one in
    the comparison with the model; single: single-aggregate force.csv files
    of this r_agg, whose fitted k_agg and F_max the model's stage 2 uses (the
    paper's scaled laws without them)."""
    p = params or model.DEFAULT
    r_agg = r_agg_r * p.r
    run = PileRun(directory)
    others = [PileRun(d, require_all=False) for d in seeds]
    law = ForceLaw(r_agg, single, p)
    thin = thin_pile_warning(run, r_agg, p.phi_agg)
    if thin:
        print(f"pile-report: {directory}: {thin}", file=sys.stderr)
    for st in run.snapshots.values():   # every snapshot read before drawing
        read_snapshot(st)
    parent = os.path.dirname(os.path.abspath(outdir)) or "."
    os.makedirs(parent, exist_ok=True)
    scratch = tempfile.mkdtemp(prefix=".pile-report-", dir=parent)
    try:
        f = lambda name: os.path.join(scratch, name + ".png")
        drawn = {
            "pressure": fig_pressure(run, r_agg, p, f("pressure")),
            "Z_str": fig_Z_str(run, p, f("Z_str")),
            "delta_agg": fig_delta_agg(run, r_agg, p, f("delta_agg")),
            "delta_agg_cdf": fig_delta_cdf(run, p, f("delta_agg_cdf")),
            "angles": fig_angles(run, p, f("angles")),
            "velocities": fig_velocities(run, p, f("velocities")),
            "Z": fig_Z(run, r_agg, p, f("Z")),
            "phi_sect": fig_phi_sect(run, f("phi_sect")),
            "cross_sections": fig_cross_sections(run, p, f("cross_sections")),
            "snapshots": fig_snapshots(run, p, f("snapshots")),
        }
        # the model's tests: drawn where the runs have what they need
        for name, draw in MODEL_FIGURES.items():
            got = draw(f(name), [run] + others, law)
            if got is not None:
                drawn[name] = got
        lines = summary(run, r_agg, p) + [""] + model_summary([run] + others, law)
        with open(os.path.join(scratch, "summary.md"), "w") as fh:
            fh.write("\n".join(lines) + "\n")
        os.makedirs(outdir, exist_ok=True)
        written = {}
        for name in sorted(os.listdir(scratch)):
            dest = os.path.join(outdir, name)
            shutil.move(os.path.join(scratch, name), dest)
            key = os.path.splitext(name)[0]
            shown = drawn.get(key)
            written[key] = (plots.Plotted(dest, shown.series, shown.titles) if shown is not None
                            else plots.Plotted(dest))
        return written
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


def _pile_report(a):
    for path in report(a.dir, a.r_agg, a.out, seeds=a.seeds, single=a.single).values():
        print(f"wrote {path}")


def register(sub):
    s = sub.add_parser("pile-report", help="the paper's figure set and a summary table from a "
                       "run of examples/pile-compression; the runs against the model")
    s.add_argument("dir")
    s.add_argument("--r-agg", type=float, required=True, help="in grain radii")
    s.add_argument("--out", required=True)
    s.add_argument("--seeds", nargs="+", default=(), help="runs of other seeds, same r_agg")
    s.add_argument("--single", nargs="+", default=(),
                   help="single-aggregate force.csv files of this r_agg (the model's force law)")
    s.set_defaults(run=_pile_report)
