# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""The numbers of the pile report (python3 -m aggjkr pile-report) and of the
pile comparisons, measured on a pile run that aggjkr.io.pile_run read (its
.curve: compression.txt by column name): the walls' pressure and its running
mean, the pressure against the model, where <Z_str> crosses a level, where
V_rot,RMS falls fastest, and the squeeze itself (tau, the wall's speed, the
pile's height at phi_str = 1)."""
import numpy as np

from ..physics import model


def squeeze_tau(run):
    """tau of an exp squeeze from L_z(t) (a straight line in log L_z)."""
    return model.exp_squeeze_tau(run.curve["time"], run.curve["L_z"])


def wall_speed(run):
    """Top-wall speed -dL_z/dt from the rows themselves (any squeeze)."""
    return -np.gradient(run.curve["L_z"], run.curve["time"])


def measured_solid_height(run, phi_agg):
    """Height of the pile at phi_str = 1, L_z phi / phi_agg (metres): the
    same at every row of a pile between walls (a check of the file); what
    model.solid_height predicts from the pile's make-up."""
    return float(np.median(run.curve["L_z"] * run.curve["phi"] / phi_agg))


# The paper's pile (200 aggregates, L_x = 12 r_agg) is 5.82 r_agg high at
# phi_str = 1, about three aggregates deep. Below 5 r_agg (2.5 diameters) a
# pile is one or two interleaved layers in stage 2, where the mean-field
# P_S2 (contacts all round each aggregate) does not apply.
THIN_PILE_HEIGHT = 5.0


def thin_pile_warning(run, r_agg, phi_agg):
    """A warning line when the pile is thinner than the paper's aspect, else None."""
    h = measured_solid_height(run, phi_agg) / r_agg
    if h >= THIN_PILE_HEIGHT:
        return None
    return (f"warning: this pile is {h:.2f} r_agg high at phi_str = 1 ({h / 2:.2f} aggregate "
            f"diameters; the paper's 200 aggregates in 12 r_agg: 5.82 r_agg). Below "
            f"{THIN_PILE_HEIGHT:g} r_agg stage 2 is one or two layers of aggregates on the walls, "
            "where the mean-field P_S2 does not apply; build piles with aggjkr-build pile "
            "--n-agg paper (N_agg = 200/144 box^2)")


def nearest(values, targets):
    """Index of the entry of values nearest to each target (unique, ordered)."""
    values = np.asarray(values)
    idx = [int(np.argmin(np.abs(values - t))) for t in targets]
    return sorted(set(idx))


def running_mean(phi, values, rel=0.05):
    """Mean of values over the rows whose phi lies within +-rel (relative)
    of each row's: the wall pressures of a small pile swing by more than
    their mean from one output to the next (few grain-wall contacts)."""
    phi, values = np.asarray(phi, dtype=float), np.asarray(values, dtype=float)
    order = np.argsort(phi)
    ps, vs = phi[order], values[order]
    csum = np.concatenate([[0.0], np.cumsum(vs)])
    lo = np.searchsorted(ps, ps * (1 - rel), side="left")
    hi = np.searchsorted(ps, ps * (1 + rel), side="right")
    out = np.empty_like(vs)
    out[order] = (csum[hi] - csum[lo]) / (hi - lo)
    return out


def walls_mean(table):
    """Row by row, the mean of a table's P_top and P_bottom columns (the
    compression curve, or forces.txt's measured states)."""
    return 0.5 * (table["P_top"] + table["P_bottom"])


def wall_pressure(run):
    """Row by row, the mean of the two walls' pressures, P_top and P_bottom:
    the pressure every report averages."""
    return walls_mean(run.curve)


def mean_pressure(run):
    """Running mean (+-5% in phi) of the mean of P_top and P_bottom."""
    return running_mean(run.curve["phi"], wall_pressure(run))


def rows_near(phi_str, s0, rel=0.05):
    """The rows whose phi_str lies within +-rel (relative) of s0: the
    window the reports average over at each phi_str."""
    return np.abs(np.asarray(phi_str) - s0) <= rel * s0


def pressure_table(run, r_agg, phi_str_points=(0.3, 0.45, 0.6, 0.8, 1.0, 1.2), params=None,
                   rel=0.05):
    """Rows (phi_str, P_top, P_bottom, P_model, stage, ratio): means over the
    rows within +-rel of each phi_str, the model averaged over those same rows
    (it is steep: near phi_str = 0.64 its value at the centre would differ
    from its mean), ratio = mean of P_top and P_bottom over the model's."""
    p = params or model.DEFAULT
    phi = run.curve["phi"]
    s = phi / p.phi_agg
    rows = []
    for s0 in phi_str_points:
        sel = rows_near(s, s0, rel)
        if not sel.any():
            rows.append((s0, np.nan, np.nan, np.nan, 0, np.nan))
            continue
        pt = float(np.mean(run.curve["P_top"][sel]))
        pb = float(np.mean(run.curve["P_bottom"][sel]))
        P, stage = model.pressure(phi[sel], r_agg, p)
        pm = float(np.mean(P))
        stage0 = int(model.pressure(np.array([s0 * p.phi_agg]), r_agg, p)[1][0])
        rows.append((s0, pt, pb, pm, stage0, 0.5 * (pt + pb) / pm if pm > 0 else np.nan))
    return rows


def first_crossing(x, y, level):
    """First x where y (in x order) reaches level, interpolated; nan if never."""
    x, y = np.asarray(x), np.asarray(y)
    above = np.nonzero(y >= level)[0]
    if not len(above):
        return float("nan")
    k = above[0]
    if k == 0:
        return float(x[0])
    return float(x[k - 1] + (level - y[k - 1]) * (x[k] - x[k - 1]) / (y[k] - y[k - 1]))


def rotation_drop(phi_str, V_rot, window=0.05, start=0.3):
    """phi_str where V_rot,RMS falls fastest: the most negative slope of
    log V_rot against phi_str after a running mean over +-window, looked for
    above phi_str = start (below it the pile is still settling in); nan if
    that is the last phi_str the rows resolve."""
    s, v = np.asarray(phi_str), np.asarray(V_rot)
    ok = (v > 0) & np.isfinite(v)
    s, lv = s[ok], np.log(v[ok])
    grid = np.linspace(max(start, s.min() + window), s.max() - window, 400)
    if len(grid) < 3 or grid[0] >= grid[-1]:
        return float("nan")
    # the mean over the rows within +-window, not scipy.ndimage.uniform_filter1d:
    # the rows are not evenly spaced in phi_str (an exp squeeze spaces them up
    # to 8x wider at its end), and a filter over a fixed count of rows, or over
    # the rows interpolated onto an even grid, moves the drop found on the
    # committed runs (results-aspect/r16-s2: 0.398 to 0.335)
    smooth = np.array([lv[np.abs(s - g) <= window].mean() for g in grid])
    slope = np.gradient(smooth, grid)
    k = int(np.argmin(slope))
    # steepest at the end of the rows: the fall goes on past a run that
    # stopped in it, so where it is steepest is not known
    if k == len(grid) - 1:
        return float("nan")
    return float(grid[k])
