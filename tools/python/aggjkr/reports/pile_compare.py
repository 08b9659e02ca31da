# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""Two runs of examples/pile-compression side by side: the same pile
squeezed the same way with frictionless and with frictional grains
(-var tangential wada; python3 -m aggjkr pile-compare), or the same pile
squeezed at two rates (python3 -m aggjkr pile-rate: the rate bias of a
fast run, measured). Their pressure, <Z_str>, <delta_agg> and V_rot,RMS
against phi_str in one figure, and a table of both at the phi_str of the
pile report.
"""
import matplotlib.pyplot as plt
import numpy as np

from ..analysis.pile import (first_crossing, mean_pressure, rotation_drop, rows_near,
                             squeeze_tau, wall_pressure, wall_speed)
from ..io.pile_run import PileRun
from ..io.readers import FormatError
from ..physics import model
from . import plots
from .text import found

PHI_STR_POINTS = (0.3, 0.45, 0.6, 0.8, 1.0, 1.2)
# the rate table also resolves stage 1, where the rate matters most
RATE_PHI_STR_POINTS = (0.2, 0.3, 0.4, 0.45, 0.5, 0.55, 0.6, 0.7, 0.8, 1.0, 1.2)
# the squeezes must agree this well for the runs to be compared (tau from
# L_z(t), dt from the rows' time and step)
SAME_SQUEEZE = 0.01
# what the two runs of pile-compare are, unless --labels says otherwise
FRICTION_LABELS = ("frictionless", "tangential wada")


def _timestep(run):
    c = run.curve
    return float((c["time"][-1] - c["time"][0]) / (c["step"][-1] - c["step"][0]))


def load(without_dir, with_dir):
    """Both runs, read and checked: the same squeeze (tau and dt), else a
    comparison of friction would also compare rates."""
    runs = (PileRun(without_dir, require_all=False), PileRun(with_dir, require_all=False))
    for what, get in (("tau", squeeze_tau), ("timestep", _timestep)):
        a, b = get(runs[0]), get(runs[1])
        if not abs(a - b) <= SAME_SQUEEZE * abs(a):
            raise FormatError(f"the runs were squeezed differently: {what} {a:.4g} s in "
                              f"{without_dir}, {b:.4g} s in {with_dir}; compare runs of the "
                              "same deck settings but -var tangential")
    return runs


def _window_means(run, phi_str_points, rel=0.05):
    """{phi_str: (P, Z_str, delta_agg, Z, P_dyn)}: means over the rows within
    +-rel of each phi_str (P: the mean of P_top and P_bottom; P_dyn of the
    run's own wall speed), nan if not reached."""
    c = run.curve
    s = c["phi"] / model.DEFAULT.phi_agg
    P = wall_pressure(run)
    P_dyn = model.P_dyn(c["phi"], wall_speed(run))
    out = {}
    for s0 in phi_str_points:
        sel = rows_near(s, s0, rel)
        out[s0] = tuple(float(np.mean(v[sel])) if sel.any() else float("nan")
                        for v in (P, c["Z_str"], c["delta_agg"], c["Z"], P_dyn))
    return out


def _z_str_reaches_4(runs):
    """phi_str where each run's <Z_str> first reaches 4."""
    return [first_crossing(run.curve["phi"] / model.DEFAULT.phi_agg, run.curve["Z_str"], 4.0)
            for run in runs]


def load_rates(fast_dir, slow_dir):
    """The same pile (the same phi and L_z in the first row: one data file)
    squeezed at two taus with one dt, the slow one second."""
    runs = (PileRun(fast_dir, require_all=False), PileRun(slow_dir, require_all=False))
    (a, b), (ca, cb) = runs, (runs[0].curve, runs[1].curve)
    for what in ("phi", "L_z"):
        if not abs(ca[what][0] - cb[what][0]) <= 1e-6 * abs(ca[what][0]):
            raise FormatError(f"not the same pile: {what} {ca[what][0]:.6g} at the start of "
                              f"{fast_dir}, {cb[what][0]:.6g} of {slow_dir}; a rate comparison "
                              "needs one data file (one builder seed) squeezed twice")
    if not abs(_timestep(a) - _timestep(b)) <= SAME_SQUEEZE * _timestep(a):
        raise FormatError(f"the runs have different timesteps ({_timestep(a):.3g} and "
                          f"{_timestep(b):.3g} s): that would be a second difference")
    if not squeeze_tau(b) > (1 + SAME_SQUEEZE) * squeeze_tau(a):
        raise FormatError(f"--slow ({slow_dir}, tau = {squeeze_tau(b):.4g} s) must be squeezed "
                          f"more slowly than --fast ({fast_dir}, tau = {squeeze_tau(a):.4g} s)")
    return runs


def rate_table(runs, r_agg, phi_str_points=RATE_PHI_STR_POINTS):
    """Markdown lines: the fast and the slow squeeze of one pile at each
    phi_str (means over the rows within +-5%), their P_dyn, the slow one's
    pressure over the fast one's (the fast run's rate bias), and the model's
    stage formulas there."""
    p = model.DEFAULT
    fast, slow = runs
    a, b = (_window_means(run, phi_str_points) for run in runs)
    lines = [f"r_agg = {r_agg / p.r:.0f} r, the same pile at tau = {squeeze_tau(fast):.4g} s "
             f"(fast) and {squeeze_tau(slow):.4g} s (slow), dt = {_timestep(fast):.3g} s; means "
             "over the rows within +-5% of each phi_str (P: of P_top and P_bottom)", "",
             "| phi_str | P fast -> slow (Pa) | slow / fast | P_dyn fast, slow (Pa) | P_S1 (Pa) "
             "| P_S2, the paper's law (Pa) | <Z_str> | <delta_agg>/r |",
             "|---|---|---|---|---|---|---|---|"]
    for s0 in phi_str_points:
        (pa, za, da, _, dyn_a), (pb, zb, db, _, dyn_b) = a[s0], b[s0]
        if np.isnan(pa) or np.isnan(pb):
            lines.append(f"| {s0:g} | not reached by both | | | | | | |")
            continue
        s1 = float(model.P_S1(np.array([s0]), r_agg, p)[0])
        s2 = float(model.P_S2(np.array([s0]), r_agg, p)[0])
        ratio = f"{pb / pa:.3g}" if pa > 0 and pb > 0 else "-"
        lines.append(f"| {s0:g} | {pa:.4g} -> {pb:.4g} | {ratio} | "
                     f"{dyn_a:.3g}, {dyn_b:.3g} | "
                     f"{found(s1, '.3g', f'- (S1 ends at phi_str {p.phi_max:g})')} | {s2:.3g} | "
                     f"{za:.3g} -> {zb:.3g} | "
                     f"{da / p.r:.3g} -> {db / p.r:.3g} |")
    z4 = _z_str_reaches_4(runs)
    lines += ["", f"<Z_str> first reaches 4 at phi_str = {found(z4[0])} (fast) -> "
              f"{found(z4[1])} (slow)",
              f"phi reached: {runs[0].curve['phi'][-1]:.4f} and {runs[1].curve['phi'][-1]:.4f}"]
    return lines


def table(runs, r_agg, phi_str_points=PHI_STR_POINTS, labels=FRICTION_LABELS):
    """Markdown lines: the two runs at each phi_str (first -> second), and
    where <Z_str> reaches 4 and V_rot,RMS falls fastest in each."""
    p = model.DEFAULT
    a, b = (_window_means(run, phi_str_points) for run in runs)
    lines = [f"r_agg = {r_agg / p.r:.0f} r, tau = {squeeze_tau(runs[0]):.4g} s and "
             f"{squeeze_tau(runs[1]):.4g} s (from L_z(t)), dt = {_timestep(runs[0]):.3g} s and "
             f"{_timestep(runs[1]):.3g} s; "
             f"{labels[0]} -> {labels[1]}, means over the rows within +-5% of each phi_str "
             "(P: of P_top and P_bottom)", "",
             f"| phi_str | P (Pa) | {labels[1]} / {labels[0]} | model P at phi_str (Pa) | <Z_str> "
             "| <delta_agg>/r | <Z> |",
             "|---|---|---|---|---|---|---|"]
    for s0 in phi_str_points:
        (pa, za, da, Za, _), (pb, zb, db, Zb, _) = a[s0], b[s0]
        if np.isnan(pa) or np.isnan(pb):
            lines.append(f"| {s0:g} | not reached by both | | | | | |")
            continue
        pm = float(model.pressure(np.array([s0 * p.phi_agg]), r_agg, p)[0][0])
        ratio = f"{pb / pa:.3g}" if pa > 0 else "-"
        lines.append(f"| {s0:g} | {pa:.4g} -> {pb:.4g} | {ratio} | {pm:.4g} | "
                     f"{za:.3g} -> {zb:.3g} | {da / p.r:.3g} -> {db / p.r:.3g} | "
                     f"{Za:.4g} -> {Zb:.4g} |")
    s = [run.curve["phi"] / p.phi_agg for run in runs]
    z4 = _z_str_reaches_4(runs)
    drop = [rotation_drop(si, run.curve["V_rot"]) for si, run in zip(s, runs)]
    lines += ["", f"<Z_str> first reaches 4 at phi_str = {found(z4[0])} -> {found(z4[1])}",
              f"V_rot,RMS falls fastest at phi_str = {found(drop[0])} -> {found(drop[1])}",
              f"phi reached: {runs[0].curve['phi'][-1]:.4f} and {runs[1].curve['phi'][-1]:.4f}"]
    return lines


def figure(out, runs, r_agg, labels=FRICTION_LABELS):
    p = model.DEFAULT
    fig, axes = plt.subplots(2, 2, figsize=(9, 6.6))
    ax = axes[0, 0]
    grid = np.linspace(p.phi_min * p.phi_agg * 1.001,
                       max(0.9, max(run.curve["phi"].max() for run in runs)), 800)
    plots.model_curves(ax, grid, r_agg, p)
    positive, rotation = [], []
    for k, (run, label) in enumerate(zip(runs, labels)):
        c = run.curve
        P = mean_pressure(run)
        ax.plot(c["phi"], P, f"C{3 + k}-", lw=1.3, label=f"{label}, mean of both walls, "
                r"$\pm$5% in $\phi$")
        positive.append(P[P > 0])
        s = c["phi"] / p.phi_agg
        axes[0, 1].plot(s, c["Z_str"], f"C{3 + k}-", lw=1, label=label)
        axes[1, 0].plot(s, c["delta_agg"] / p.r, f"C{3 + k}-", lw=1, label=label)
        axes[1, 1].plot(s, c["V_rot"] / c["V_ch"], f"C{3 + k}-", lw=1, label=label)
        rotation.append(c["V_rot"][1:] / c["V_ch"][1:])
    pos = np.concatenate(positive)
    ax.set_yscale("log")
    ax.set_ylim(max(0.3, pos.min() if len(pos) else 1.0) / 3, (pos.max() if len(pos) else 1) * 10)
    ax.set_xlabel(r"filling factor $\phi$")
    ax.set_ylabel("pressure (Pa)")
    ax.legend(fontsize=6, loc="lower right")
    for a_, ylabel in ((axes[0, 1], r"$\langle Z_{\rm str}\rangle$"),
                       (axes[1, 0], r"$\langle\delta_{\rm agg}\rangle / r$"),
                       (axes[1, 1], r"$V_{\rm rot,RMS} / V_{\rm ch}$")):
        a_.set_xlabel(r"$\phi_{\rm str}$")
        a_.set_ylabel(ylabel)
        a_.legend(fontsize=7)
    axes[1, 1].set_yscale("log")
    # the pile at rest in the first row (V_rot near 0) would set the scale
    rot = np.concatenate(rotation)
    rot = rot[rot > 0]
    if len(rot):
        axes[1, 1].set_ylim(np.percentile(rot, 1) / 3, rot.max() * 3)
    fig.suptitle(f"pile of r_agg = {r_agg / p.r:.0f} r aggregates, tau = "
                 f"{squeeze_tau(runs[0]):.3g} s: {labels[0]} and {labels[1]}", fontsize=10)
    return plots.finish(fig, out, dpi=110)


def _pile_compare(a):
    runs = load(a.without, a.with_)
    r_agg = a.r_agg * model.DEFAULT.r
    print("\n".join(table(runs, r_agg, a.phi_str, a.labels)))
    print(f"wrote {figure(a.out, runs, r_agg, a.labels)}")


def _pile_rate(a):
    runs = load_rates(a.fast, a.slow)
    r_agg = a.r_agg * model.DEFAULT.r
    print("\n".join(rate_table(runs, r_agg)))
    labels = tuple(f"tau = {squeeze_tau(run):.3g} s" for run in runs)
    print(f"wrote {figure(a.out, runs, r_agg, labels=labels)}")


def register(sub):
    s = sub.add_parser("pile-compare", help="two pile runs of the same squeeze without and with "
                       "friction (or with two settings of one deck, --labels): pressure, "
                       "<Z_str>, <delta_agg> and V_rot,RMS, and a table")
    s.add_argument("--without", required=True, help="the first run's directory")
    s.add_argument("--with", dest="with_", required=True, help="the second run's directory")
    s.add_argument("--r-agg", type=float, required=True, help="in grain radii")
    s.add_argument("--out", required=True)
    s.add_argument("--labels", nargs=2, default=FRICTION_LABELS, metavar=("FIRST", "SECOND"),
                   help="what the two runs are (default: frictionless, tangential wada)")
    s.add_argument("--phi-str", nargs="+", type=float, default=PHI_STR_POINTS,
                   help="the table's phi_str (default: the pile report's)")
    s.set_defaults(run=_pile_compare)
    s = sub.add_parser("pile-rate", help="one pile squeezed at two taus: pressure, <Z_str>, "
                       "<delta_agg> and V_rot,RMS, and a table of the fast run's rate bias")
    s.add_argument("--fast", required=True)
    s.add_argument("--slow", required=True)
    s.add_argument("--r-agg", type=float, required=True, help="in grain radii")
    s.add_argument("--out", required=True)
    s.set_defaults(run=_pile_rate)
