# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""The semi-analytic compression model of Arakawa, Furuichi & Nishiura
(sections 4-5), vectorised over phi (or phi_str) and r_agg.

Every constant is a named, overridable parameter (a Params instance or
keyword arguments), so the model can be refitted. SI units throughout;
r_agg is in metres, phi is the filling factor of the pile, phi_str = phi /
phi_agg that of the aggregate packing.
"""
from dataclasses import dataclass, replace

import numpy as np

from . import jkr


@dataclass(frozen=True)
class Params:
    r: float = jkr.ICE["radius"]       # grain radius (m)
    E: float = jkr.ICE["E"]            # grain Young's modulus (Pa)
    nu: float = jkr.ICE["nu"]          # grain Poisson ratio
    gamma: float = jkr.ICE["gamma"]    # grain surface energy (J/m^2)
    rho: float = jkr.ICE["density"]    # grain density (kg/m^3)
    phi_agg: float = 0.5           # packing fraction of the aggregates
    # single aggregate (section 4)
    k32: float = 5.0               # N/m at r_agg = 32 r, k_agg ∝ r_agg
    F32: float = 5.0e-6            # N at r_agg = 32 r, F_max ∝ r_agg^2
    delta_off_r: float = 1.5       # delta_offset in grain radii
    # stage 1
    P_mid32: float = 240.0         # Pa at r_agg = 32 r, P_mid ∝ r_agg^(-3/2)
    n: float = 1.0                 # polytropic index
    phi_min: float = 0.15          # RBD packing
    phi_max: float = 0.64          # random close packing
    # stage 2
    c2: float = 1.2
    Z_str_slope: float = 6.0 / 0.64
    alpha_agg: float = 0.5
    phi_str_comp: float = 0.45
    # stage 3
    c3: float = 1.1
    Z_slope: float = 20.0
    phi3_0: float = 0.3
    phi3_1: float = 0.02
    alpha: float = 0.5
    phi_jam: float = 0.64

    def with_(self, **kw):
        return replace(self, **kw)


DEFAULT = Params()


def _p(params, kw):
    p = params or DEFAULT
    return p.with_(**kw) if kw else p


def _scale(r_agg, p):
    return np.asarray(r_agg, dtype=float) / (32.0 * p.r)


# ---------------------------------------------------------------- section 4

def k_agg(r_agg, params=None, **kw):
    p = _p(params, kw)
    return p.k32 * _scale(r_agg, p)


def F_max(r_agg, params=None, **kw):
    p = _p(params, kw)
    return p.F32 * _scale(r_agg, p) ** 2


def delta_crit(r_agg, params=None, **kw):
    p = _p(params, kw)
    return F_max(r_agg, p) / k_agg(r_agg, p) + p.delta_off_r * p.r


def aggregate_force(delta, r_agg, params=None, k=None, Fmax=None, delta_off=None, **kw):
    """Force of a compressed aggregate: 0 below delta_off, k (delta - delta_off)
    up to F_max, then F_max (plastic sphere with an offset)."""
    p = _p(params, kw)
    k = k_agg(r_agg, p) if k is None else k
    Fmax = F_max(r_agg, p) if Fmax is None else Fmax
    d_off = p.delta_off_r * p.r if delta_off is None else delta_off
    delta = np.asarray(delta, dtype=float)
    return np.clip(k * (delta - d_off), 0.0, Fmax)


def yield_stress(k, r_agg):
    """Y_agg = 2 k_agg / (pi r_agg) (a plastic sphere pressed by a wall)."""
    return 2.0 * np.asarray(k) / (np.pi * np.asarray(r_agg))


# ---------------------------------------------------------------- stage 1

def P_mid(r_agg, params=None, **kw):
    p = _p(params, kw)
    return p.P_mid32 * _scale(r_agg, p) ** -1.5


def P_S1(phi_str, r_agg, params=None, **kw):
    p = _p(params, kw)
    s = np.asarray(phi_str, dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        x = (s - p.phi_min) / (p.phi_max - s)
        out = P_mid(r_agg, p) * np.where(x > 0, x, np.nan) ** (1.0 + 1.0 / p.n)
    return np.where((s > p.phi_min) & (s < p.phi_max), out, np.nan)


def P_rot(r_agg, params=None, **kw):
    """Order-of-magnitude P_mid: N_rot W_break / volume, N_rot = 2.4 (r_agg/r)^1.5."""
    p = _p(params, kw)
    r_agg = np.asarray(r_agg, dtype=float)
    c = jkr.Contact.pair(p.r, p.E, p.nu, p.gamma)
    n_rot = 2.4 * (r_agg / p.r) ** 1.5
    return n_rot * c.break_work / (4.0 / 3.0 * np.pi * r_agg ** 3)


# ---------------------------------------------------------------- stage 2

def Z_str(phi_str, params=None, **kw):
    p = _p(params, kw)
    return p.Z_str_slope * np.asarray(phi_str, dtype=float)


def delta_agg(phi_str, r_agg, params=None, **kw):
    p = _p(params, kw)
    s = np.asarray(phi_str, dtype=float)
    comp = p.alpha_agg * 2.0 * np.asarray(r_agg) * (1.0 - (s / p.phi_str_comp) ** (-1.0 / 3.0))
    return np.maximum(p.delta_off_r * p.r, comp)


def P_S2(phi_str, r_agg, params=None, **kw):
    """Stage 2 with the paper's structure laws <Z_str>(phi_str), <delta_agg>(phi_str)."""
    p = _p(params, kw)
    s = np.asarray(phi_str, dtype=float)
    return P_S2_of_structure(s, Z_str(s, p), delta_agg(s, r_agg, p), r_agg, p)


def P_S2_of_structure(phi_str, Z, delta, r_agg, params=None, **kw):
    """Stage 2 at a given mean aggregate coordination Z and overlap delta
    (a pile's own, measured): c2 Z F_agg(delta) / (4 pi r_agg^2)
    (2 r_agg - delta) / (2 r_agg) phi_str."""
    p = _p(params, kw)
    s = np.asarray(phi_str, dtype=float)
    r_agg = np.asarray(r_agg, dtype=float)
    d = np.asarray(delta, dtype=float)
    F = aggregate_force(d, r_agg, p)
    return (p.c2 * np.asarray(Z, dtype=float) * F / (4.0 * np.pi * r_agg ** 2)
            * (2.0 * r_agg - d) / (2.0 * r_agg) * s)


def with_force_law(params, r_agg, k, Fmax):
    """Params whose section-4 law gives k_agg = k and F_max = Fmax at r_agg
    (e.g. fitted to single aggregates of that size), keeping the scalings
    k ∝ r_agg and F_max ∝ r_agg^2 elsewhere."""
    p = params or DEFAULT
    scale = float(r_agg) / (32.0 * p.r)
    return p.with_(k32=float(k) / scale, F32=float(Fmax) / scale ** 2)


# ---------------------------------------------------------------- stage 3

def phi3(r_agg, params=None, **kw):
    p = _p(params, kw)
    return p.phi3_0 - p.phi3_1 / _scale(r_agg, p)


def Z_grain(phi, r_agg, params=None, **kw):
    p = _p(params, kw)
    return p.Z_slope * (np.asarray(phi, dtype=float) - phi3(r_agg, p))


def delta_grain(phi, params=None, **kw):
    p = _p(params, kw)
    c = jkr.Contact.pair(p.r, p.E, p.nu, p.gamma)
    phi = np.asarray(phi, dtype=float)
    return c.delta0 + p.alpha * (2 * p.r - c.delta0) * (1.0 - (phi / p.phi_jam) ** (-1.0 / 3.0))


def P_S3(phi, r_agg, params=None, **kw):
    """Defined for phi >= phi_jam (grains pressed beyond equilibrium)."""
    p = _p(params, kw)
    phi = np.asarray(phi, dtype=float)
    c = jkr.Contact.pair(p.r, p.E, p.nu, p.gamma)
    d = delta_grain(phi, p)
    F = c.force(np.maximum(d, c.delta_c))
    out = (p.c3 * Z_grain(phi, r_agg, p) * F / (4.0 * np.pi * p.r ** 2)
           * (2 * p.r - d) / (2 * p.r) * phi)
    return np.where(phi >= p.phi_jam, out, np.nan)


# ---------------------------------------------------------------- combined

def crossings(phi_str, a, b):
    """phi_str where a - b changes sign (linear interpolation), ascending."""
    phi_str = np.asarray(phi_str, dtype=float)
    d = np.asarray(a) - np.asarray(b)
    ok = np.isfinite(d)
    out = []
    for k in range(len(d) - 1):
        if ok[k] and ok[k + 1] and (d[k] == 0 or d[k] * d[k + 1] < 0):
            t = d[k] / (d[k] - d[k + 1]) if d[k] != d[k + 1] else 0.0
            out.append(phi_str[k] + t * (phi_str[k + 1] - phi_str[k]))
    return np.array(out)


def stage_boundaries(r_agg, params=None, grid=None, **kw):
    """(phi_str at S1 -> S2, phi_str at S2 -> S3). S1 -> S2 is the first
    crossing of the S1 and S2 curves (nan if they do not cross); S3 takes
    over where it first exceeds S2."""
    p = _p(params, kw)
    s = np.linspace(p.phi_min + 1e-4, 2.0, 40000) if grid is None else np.asarray(grid)
    c12 = crossings(s, P_S1(s, r_agg, p), P_S2(s, r_agg, p))
    s12 = c12[0] if len(c12) else np.nan
    p3 = P_S3(s * p.phi_agg, r_agg, p)
    p2 = P_S2(s, r_agg, p)
    above = np.nonzero(np.isfinite(p3) & (p3 >= p2))[0]
    s23 = s[above[0]] if len(above) else np.nan
    return s12, s23


def pressure(phi, r_agg, params=None, **kw):
    """The combined compression curve P(phi) and the stage (1, 2, 3) of each point."""
    p = _p(params, kw)
    phi = np.asarray(phi, dtype=float)
    s = phi / p.phi_agg
    s12, s23 = stage_boundaries(r_agg, p)
    P1, P2, P3 = P_S1(s, r_agg, p), P_S2(s, r_agg, p), P_S3(phi, r_agg, p)
    if np.isnan(s12):
        # small aggregates (16 r and below): S2 never catches up with S1
        # before S1 diverges at phi_max, so by the same rule as above (S1
        # until S2 reaches it) stage 1 lasts up to phi_max. (P_S2 is zero
        # below the phi_str where <delta_agg> leaves delta_off, so taking
        # the lower curve would give P = 0 there.)
        stage = np.where(np.isfinite(P1), 1, 2)
    else:
        stage = np.where(s < s12, 1, 2)
    if np.isfinite(s23):
        stage = np.where(s >= s23, 3, stage)
    P = np.where(stage == 1, P1, np.where(stage == 2, P2, P3))
    return P, stage


# ---------------------------------------------------------------- dynamics

def P_dyn(phi, v_wall, params=None, **kw):
    """Dynamic pressure 1/2 rho phi v_wall^2."""
    p = _p(params, kw)
    return 0.5 * p.rho * np.asarray(phi) * np.asarray(v_wall) ** 2


def v_wall_exp(L_z, tau):
    return np.asarray(L_z) / tau


def exp_squeeze_tau(time, L_z):
    """tau of an exp squeeze L_z = L_0 exp(-t/tau), from the rows of a run:
    minus the inverse slope of log L_z against t. nan where the rows span
    no time (nothing to fit)."""
    t, L = np.asarray(time, dtype=float), np.asarray(L_z, dtype=float)
    if t.size < 2 or np.ptp(t) == 0:
        return float("nan")
    return float(-1.0 / np.polyfit(t, np.log(L), 1)[0])


def solid_height(n_agg, r_agg, box_side, params=None, **kw):
    """L_z phi: the height of the grains' volume spread over the box floor,
    constant during a squeeze, so that L_z = h / phi."""
    p = _p(params, kw)
    return n_agg * p.phi_agg * (4.0 / 3.0) * np.pi * r_agg ** 3 / box_side ** 2


def P_dyn_exp(phi, tau, solid_height, params=None, **kw):
    """P_dyn of an exp squeeze: v_wall = L_z / tau = h / (phi tau), so
    1/2 rho phi v^2 = rho h^2 / (2 phi tau^2) falls as 1/phi."""
    phi = np.asarray(phi, dtype=float)
    return P_dyn(phi, v_wall_exp(solid_height / phi, tau), params, **kw)


def V_ch(r_agg, tau):
    """Characteristic velocity 2 pi r_agg / tau_comp."""
    return 2.0 * np.pi * np.asarray(r_agg) / tau
