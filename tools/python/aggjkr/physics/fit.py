# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""Fits of the model to runs; each returns values with 1-sigma uncertainties."""
from dataclasses import dataclass

import numpy as np
from scipy.optimize import curve_fit

from . import model


@dataclass
class Fit:
    values: dict
    errors: dict

    def __str__(self):
        return ", ".join(f"{k} = {v:.4g} ± {self.errors[k]:.2g}" for k, v in self.values.items())


def _check(x, y, n_min):
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    if x.shape != y.shape or x.ndim != 1:
        raise ValueError(f"x and y must be 1-d arrays of one length, got {x.shape} and {y.shape}")
    ok = np.isfinite(x) & np.isfinite(y)
    if ok.sum() < n_min:
        raise ValueError(f"need at least {n_min} finite points, got {ok.sum()}")
    return x[ok], y[ok]


def plateau_reached(x, y, k, d_crit, d_off):
    """Whether the data show the plateau the fit put at d_crit: at least 5
    points beyond it, over at least a fifth of the linear branch's length,
    and there the force rising at under a quarter of the slope k, or falling
    (a curve that ended on its linear branch, or spiked, keeps rising; one
    past its yield point levels off or softens)."""
    beyond = x > d_crit
    if beyond.sum() < 5 or x.max() - d_crit < 0.2 * (d_crit - d_off):
        return False
    slope = np.polyfit(x[beyond], y[beyond], 1)[0]
    return slope < 0.25 * k


def fit_aggregate_force(delta_wall, force, r_agg, delta_off=None, params=None):
    """k_agg, F_max (delta_off fixed, 1.5 r by default) of the section-4 law,
    plus Y_agg = 2 k / (pi r_agg)."""
    p = params or model.DEFAULT
    d_off = p.delta_off_r * p.r if delta_off is None else delta_off
    x, y = _check(delta_wall, force, 4)
    top = np.percentile(y, 90)
    lin = (x > d_off) & (y < 0.5 * top)
    k0 = np.polyfit(x[lin] - d_off, y[lin], 1)[0] if lin.sum() > 2 else top / (x.max() - d_off)
    f = lambda d, k, Fmax: model.aggregate_force(d, r_agg, p, k=k, Fmax=Fmax, delta_off=d_off)
    # spiky curves (small aggregates) make the kinked least-squares problem
    # multi-modal: start from the best of a grid of (k, F_max)
    k0 = max(k0, 1e-12)
    starts = [(k0 * a, top * b) for a in (0.25, 0.5, 1, 2, 4) for b in (0.5, 0.75, 1.0)]
    sse = [np.sum((f(x, *s0) - y) ** 2) for s0 in starts]
    with np.errstate(all="ignore"):
        import warnings
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            (k, Fmax), cov = curve_fit(f, x, y, p0=starts[int(np.argmin(sse))])
    ek, eF = np.sqrt(np.abs(np.diag(cov)))
    plateau = plateau_reached(x, y, k, Fmax / k + d_off, d_off)
    if not plateau:
        # the run ended on the linear branch: F_max is only a lower bound; refit k alone
        g = lambda d, k: model.aggregate_force(d, r_agg, p, k=k, Fmax=np.inf, delta_off=d_off)
        (k,), cov = curve_fit(g, x, y, p0=[k])
        ek, Fmax, eF = np.sqrt(cov[0, 0]), np.nan, np.nan
    Y = model.yield_stress(k, r_agg)
    return Fit({"k_agg": k, "F_max": Fmax, "Y_agg": Y},
               {"k_agg": ek, "F_max": eF, "Y_agg": Y * ek / k})


def fit_plateau_first(delta_wall, force, r_agg, params=None, resamples=200, seed=1):
    """The section-4 law fitted in two steps, for curves that ring: F_max is
    the mean force beyond 1.25 delta_crit of the paper's law at this r_agg
    (its yield point, with a margin), then k_agg is fitted with that F_max
    fixed. At tau = 1e-5 s a 16 r aggregate's force rings by its own size
    before the plateau, and the joint fit of fit_aggregate_force() moves
    between k = 2.6 and 4.6 N/m over round-off (1 or 2 ranks): its optimum
    hops between kinks. This one moves by 1.5% there (doc/results/
    single-aggregate.md). The 1-sigma errors come from a block bootstrap of
    the residuals (blocks as long as their correlation, fixed seed), which
    counts the ringing as the noise it is; curve_fit's would treat each row
    as independent. Where the data have fewer than 10 rows beyond the
    window's start, or rise there at over a quarter of k, or whose fitted
    yield point F_max / k + delta_off lies past the window's start, there
    is no plateau there: None."""
    p = params or model.DEFAULT
    d_off = p.delta_off_r * p.r
    x, y = _check(delta_wall, force, 4)
    start = 1.25 * model.delta_crit(r_agg, p)

    def two_steps(yy):
        Fmax = yy[x >= start].mean()
        g = lambda d, k: model.aggregate_force(d, r_agg, p, k=k, Fmax=Fmax, delta_off=d_off)
        (k,), _ = curve_fit(g, x, yy, p0=[model.k_agg(r_agg, p)])
        return k, Fmax, g

    plateau = x >= start
    if plateau.sum() < 10:
        return None
    k, Fmax, g = two_steps(y)
    # a plateau that starts past the window's start (a softer aggregate
    # than the paper's law) would mix rising rows into F_max
    if np.polyfit(x[plateau], y[plateau], 1)[0] > 0.25 * k or Fmax / k + d_off > start:
        return None
    residual = y - g(x, k)
    centred = residual - residual.mean()
    acf = np.correlate(centred, centred, "full")[len(centred) - 1:]
    block = max(int(np.argmax(acf < np.exp(-1) * acf[0])), 1) if acf[0] > 0 else 1
    rng = np.random.default_rng(seed)
    n = len(y)
    draws = []
    for _ in range(resamples):
        starts = rng.integers(0, n - block + 1, -(-n // block))
        resampled = np.concatenate([residual[s:s + block] for s in starts])[:n]
        draws.append(two_steps(g(x, k) + resampled)[:2])
    ek, eF = np.std(draws, axis=0, ddof=1)
    Y = model.yield_stress(k, r_agg)
    return Fit({"k_agg": k, "F_max": Fmax, "Y_agg": Y},
               {"k_agg": ek, "F_max": eF, "Y_agg": Y * ek / k})


def fit_stage1(phi_str, P, r_agg, params=None):
    """P_mid and n of stage 1, fitted in log pressure."""
    p = params or model.DEFAULT
    x, y = _check(phi_str, P, 3)
    ok = (x > p.phi_min) & (x < p.phi_max) & (y > 0)
    x, y = x[ok], y[ok]
    g = lambda s, lnPmid, n: lnPmid + (1 + 1 / n) * np.log((s - p.phi_min) / (p.phi_max - s))
    (lnPmid, n), cov = curve_fit(g, x, np.log(y), p0=[np.log(np.median(y)), 1.0])
    e = np.sqrt(np.diag(cov))
    Pm = np.exp(lnPmid)
    return Fit({"P_mid": Pm, "n": n}, {"P_mid": Pm * e[0], "n": e[1]})


def _scale_factor(P, M, name):
    ok = np.isfinite(M) & (M > 0) & (P > 0)
    if ok.sum() < 2:
        raise ValueError(f"need at least 2 points where the {name} formula is positive")
    # not scipy.stats.gmean: the error needs these logs anyway, and gmean(P / M) differs by 1-2 ulp
    r = np.log(P[ok]) - np.log(M[ok])
    return np.exp(r.mean()), np.exp(r.mean()) * r.std(ddof=1) / np.sqrt(ok.sum())


def fit_c2(phi_str, P, r_agg, params=None):
    """Correction factor c2 of stage 2 (geometric mean of P / P_S2 with c2 = 1)."""
    p = (params or model.DEFAULT).with_(c2=1.0)
    x, y = _check(phi_str, P, 2)
    c, e = _scale_factor(y, model.P_S2(x, r_agg, p), "stage-2")
    return Fit({"c2": c}, {"c2": e})


def fit_c3(phi, P, r_agg, params=None):
    """Correction factor c3 of stage 3."""
    p = (params or model.DEFAULT).with_(c3=1.0)
    x, y = _check(phi, P, 2)
    c, e = _scale_factor(y, model.P_S3(x, r_agg, p), "stage-3")
    return Fit({"c3": c}, {"c3": e})
