# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""The measures of single-aggregate runs (examples/single-aggregate's
force.csv): the section-4 fit of one run with its rows, and the mean and
spread over runs; for the section-4, friction, pile and size-trend reports."""
import os
import re
from dataclasses import dataclass, field

import numpy as np

from ..io import readers
from ..physics import fit, model

# run names carry r_agg in grain radii and the seed: r32-s1.csv, out-r32-s1-t1e-4/force.csv
RUN_NAME = re.compile(r"r(\d+)-s(\d+)")


@dataclass
class SingleAggregateRun:
    path: str
    r_agg_r: int          # aggregate radius in grain radii
    seed: int
    k: float              # N/m, with its 1-sigma fit error
    k_err: float
    F_max: float          # N; nan where the run shows no plateau
    F_max_err: float
    Y: float              # Pa
    Z_start: float
    Z_end: float
    delta_end: float      # m, the last delta_wall of the run
    top_bottom: float     # sum(F_top - F_bottom) / sum(F_top) beyond delta_off
    tau: float = float("nan")   # s, of the exp squeeze, from the rows (L_z = 2 r_agg - delta_wall)
    # the rows as read ({column: array}), for analyses beyond the fit
    curve: dict = field(default=None, repr=False, compare=False)


def name_of(path):
    """(r_agg in grain radii, seed) from a run's file or folder name."""
    m = RUN_NAME.search(os.path.basename(path)) or RUN_NAME.search(path)
    if not m:
        raise ValueError(f"{path}: the name does not say r_agg and seed (like r32-s1.csv)")
    return int(m.group(1)), int(m.group(2))


def summarize(path, params=None, upto=None):
    """The section-4 fit and the measures of one run's force.csv; with upto
    (m), of its rows with delta_wall <= upto only, so that a run cut short
    compares with a whole one over the same range."""
    p = params or model.DEFAULT
    r_agg_r, seed = name_of(path)
    d = readers.read_csv(path, required=("time", "delta_wall", "F_top", "F_bottom", "Z_agg"))
    if upto is not None:
        keep = d["delta_wall"] <= upto
        d = {column: values[keep] for column, values in d.items()}
    R = r_agg_r * p.r
    res = fit.fit_aggregate_force(d["delta_wall"], d["F_top"], R, params=p)
    beyond = d["delta_wall"] > p.delta_off_r * p.r
    top = np.sum(d["F_top"][beyond])
    return SingleAggregateRun(path, r_agg_r, seed, res.values["k_agg"], res.errors["k_agg"],
               res.values["F_max"], res.errors["F_max"], res.values["Y_agg"],
               float(d["Z_agg"][0]), float(d["Z_agg"][-1]), float(d["delta_wall"][-1]),
               float(np.sum(d["F_top"][beyond] - d["F_bottom"][beyond]) / top)
               if top != 0 else float("nan"),
               model.exp_squeeze_tau(d["time"], 2 * R - d["delta_wall"]), d)


def tau_label(runs):
    """The runs' tau for a title: 'tau = 1e-04 s', or each distinct value."""
    taus = sorted({float(f"{r.tau:.2g}") for r in runs if np.isfinite(r.tau)})
    if not taus:
        return "tau unknown"

    def short(t):   # 1e-4, 2e-5, 1.5e-4
        mantissa, exponent = f"{t:.1e}".split("e")
        return f"{mantissa.rstrip('0').rstrip('.')}e{int(exponent)}"
    return "tau = " + ", ".join(short(t) for t in taus) + " s"


def mean_sd(values):
    v = np.asarray([x for x in values if np.isfinite(x)], dtype=float)
    if v.size == 0:
        return float("nan"), float("nan"), 0
    return float(v.mean()), float(v.std(ddof=1)) if v.size > 1 else float("nan"), int(v.size)
