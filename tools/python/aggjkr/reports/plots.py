# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""PNG plots (matplotlib, Agg backend) with labelled axes and units."""
import matplotlib.pyplot as plt
import numpy as np

from ..physics import jkr, model


class Plotted(str):
    """The path of a written figure; .series maps the label of each curve
    drawn (lines and markers) to its (x, y) data, and .titles lists the
    figure's and the panels' titles, so that tests and users can check what
    a figure shows. Each figure's own: a copy of what is given."""

    def __new__(cls, path, series=None, titles=None):
        self = super().__new__(cls, path)
        self.series = dict(series or {})
        self.titles = list(titles or [])
        return self


def finish(fig, out, dpi=120):
    """Lay out, write and close a figure; return it as a Plotted path."""
    series = {}
    for n, ax in enumerate(fig.get_axes()):
        for line in ax.get_lines():
            label = line.get_label()
            if label.startswith("_"):
                continue
            key = label if label not in series else f"{label} [{n}]"
            series[key] = (np.asarray(line.get_xdata(), dtype=float),
                           np.asarray(line.get_ydata(), dtype=float))
    suptitle = getattr(fig, "_suptitle", None)
    titles = ([suptitle.get_text()] if suptitle is not None else []) + \
        [ax.get_title() for ax in fig.get_axes() if ax.get_title()]
    fig.tight_layout()
    fig.savefig(out, dpi=dpi)
    plt.close(fig)
    return Plotted(out, series, titles)


def _nonempty(name, *arrays):
    for a in arrays:
        a = np.asarray(a, dtype=float)
        if a.size == 0 or not np.isfinite(a).any():
            raise ValueError(f"{name}: no data to plot")


def force_displacement(out, delta_wall, F_top, F_bottom=None, Z_agg=None, fit=None,
                       r_agg=None, params=None, title=None):
    """F_top (and F_bottom) against delta_wall with the fitted section-4 law;
    a second panel with <Z_agg> if given."""
    _nonempty("force_displacement", delta_wall, F_top)
    p = params or model.DEFAULT
    n = 2 if Z_agg is not None else 1
    fig, axes = plt.subplots(n, 1, figsize=(6, 3.2 * n), sharex=True, squeeze=False)
    ax = axes[0, 0]
    d_um = np.asarray(delta_wall) * 1e6
    ax.plot(d_um, np.asarray(F_top) * 1e6, lw=1, label="top wall")
    if F_bottom is not None:
        ax.plot(d_um, np.asarray(F_bottom) * 1e6, lw=1, label="bottom wall")
    if fit is not None and r_agg is not None:
        d = np.linspace(0, np.max(delta_wall), 400)
        Fmax = fit.values["F_max"]
        F = model.aggregate_force(d, r_agg, p, k=fit.values["k_agg"],
                                  Fmax=Fmax if np.isfinite(Fmax) else np.inf)
        label = f"fit: k = {fit.values['k_agg']:.3g} N/m, " + (
            f"F_max = {Fmax * 1e6:.3g} µN" if np.isfinite(Fmax) else "F_max not reached")
        ax.plot(d * 1e6, F * 1e6, "k--", label=label)
    ax.set_ylabel("force on wall (µN)")
    ax.legend(fontsize=8)
    if title:
        ax.set_title(title)
    if Z_agg is not None:
        axes[1, 0].plot(d_um, Z_agg, lw=1)
        axes[1, 0].set_ylabel(r"$\langle Z_{\rm agg}\rangle$")
    axes[-1, 0].set_xlabel(r"$\delta_{\rm wall}$ (µm)")
    return finish(fig, out)


def model_curves(ax, phi, r_agg, params=None):
    """The three stage formulas and the combined model against phi on ax;
    returns the combined model's P."""
    p = params or model.DEFAULT
    s = np.asarray(phi) / p.phi_agg
    ax.plot(phi, model.P_S1(s, r_agg, p), "C0:", label="stage 1")
    ax.plot(phi, model.P_S2(s, r_agg, p), "C2:", label="stage 2")
    ax.plot(phi, model.P_S3(phi, r_agg, p), "C7:", label="stage 3")
    P, _ = model.pressure(phi, r_agg, p)
    ax.plot(phi, P, "k-", lw=1.5, label="semi-analytic model")
    return P


def compression_curve(out, r_agg, phi=None, P_top=None, P_bottom=None, v_wall=None,
                      tau=None, solid_height=None, params=None, title=None):
    """P against phi: data (if given), the three stage formulas and the combined
    model; log pressure axis; the region below the dynamic pressure
    1/2 rho phi v_wall^2 shaded, for a constant speed v_wall (rising with
    phi) or for an exp squeeze of time scale tau (v_wall = L_z/tau, falling
    as 1/phi; needs the pile's solid_height = L_z phi)."""
    p = params or model.DEFAULT
    fig, ax = plt.subplots(figsize=(6, 4))
    grid = np.linspace(p.phi_min * p.phi_agg * 1.001, 0.9, 800)
    model_curves(ax, grid, r_agg, p)
    if phi is not None:
        _nonempty("compression_curve", phi, P_top)
        ax.plot(phi, P_top, "C3.", ms=2, label=r"$P_{\rm top}$")
        if P_bottom is not None:
            ax.plot(phi, P_bottom, "C1.", ms=2, label=r"$P_{\rm bottom}$")
    if v_wall is not None and tau is not None:
        raise ValueError("compression_curve: give v_wall (constant speed) or tau (exp), not both")
    pdyn, label = None, None
    if v_wall is not None:
        pdyn, label = model.P_dyn(grid, v_wall, p), f"dynamic pressure, v_wall = {v_wall:g} m/s"
    if tau is not None:
        if solid_height is None:
            raise ValueError("compression_curve: an exp squeeze needs solid_height = L_z phi")
        pdyn = model.P_dyn_exp(grid, tau, solid_height, p)
        label = f"dynamic pressure, exp squeeze tau = {tau:g} s"
    if pdyn is not None:
        ax.fill_between(grid, 1e-3, pdyn, color="0.85")
        ax.plot(grid, pdyn, color="0.6", lw=0.8, label=label)
    ax.set_yscale("log")
    ax.set_ylim(1.0, 1e9)
    ax.set_xlabel(r"filling factor $\phi$")
    ax.set_ylabel("pressure (Pa)")
    ax.legend(fontsize=8)
    ax.set_title(title or f"r_agg = {r_agg / p.r:.0f} r")
    return finish(fig, out)


def jkr_law(out):
    """The paper's Fig. 3: a/a0 and F_E/F_c against delta/delta0. A contact
    forms at delta = 0, where a jumps from 0 to (2/3)^(2/3) a0, and follows
    the solid branch until it breaks at delta_c = -(9/16)^(1/3) delta0,
    where a falls to 0 from 6^(-2/3) a0; apart (dashed) a = F = 0. Between
    delta_c and 0 the state depends on the history: the hysteresis loop."""
    x = np.linspace(jkr.X_BREAK, 1.6, 400)
    s = jkr.delta_ratio(x)
    x_touch = jkr.contact_radius_ratio(0.0)
    s_break = -jkr.BREAK_RATIO
    fig, (aa, af) = plt.subplots(1, 2, figsize=(9, 3.6))
    for ax, y, y_touch, y_break, ylabel in (
            (aa, x, x_touch, jkr.X_BREAK, r"$a / a_0$"),
            (af, jkr.force_ratio(x), jkr.force_ratio(x_touch), jkr.force_ratio(jkr.X_BREAK),
             r"$F_{\rm E} / F_{\rm c}$")):
        ax.plot(s, y, "C3-", lw=1.5, label="in contact")
        ax.plot([s.min() - 0.5, 0.0], [0.0, 0.0], color="0.5", ls="--", label="apart")
        ax.plot([0.0, 0.0], [0.0, float(y_touch)], color="0.5", ls=":", lw=0.8,
                label="contact forms (approach)")
        ax.plot([s_break, s_break], [float(y_break), 0.0], color="C3", ls=":", lw=0.8,
                label=r"contact breaks, $\delta_c = -(9/16)^{1/3}\delta_0$")
        ax.axvline(0.0, color="0.8", lw=0.5)
        ax.set_xlabel(r"$\delta / \delta_0$")
        ax.set_ylabel(ylabel)
        ax.set_xlim(s.min() - 0.5, s.max())
    aa.legend(fontsize=7, loc="upper left")
    aa.set_title("(a) contact radius", fontsize=9)
    af.set_title("(b) elastic force", fontsize=9)
    return finish(fig, out)
