# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""What examples/pile-compression writes, read back and checked, and the
numbers of the pile report (python3 -m aggjkr pile-report).

Files of a run directory (all but compression.txt are optional for load(),
pile-report needs them all):

    compression.txt   fix ave/time: step, time, L_z, phi, P_top, P_bottom,
                      <Z_str>, <delta_agg>, V_tra,RMS, V_rot,RMS, V_ch, <Z>, <Z_agg>
    totals.txt        fix ave/time: contact counters, energies, load balance
    angles.txt        fix ave/time mode vector: compute agg/contact's array
    section.txt       fix ave/time mode vector: compute agg/section's array
    contacts.dump     dump local: aggregate I, J, d_agg, delta_agg, angle
    snapshot.STEP.dump[.gz]   dump custom: id mol x y z radius

Columns are taken by position, so the report does not depend on the ID of
the wall fix. A resumed run repeats the header comments of the ave/time
files; a row that appears twice (a job killed after its last restart file,
then resumed from it) is kept once, the later copy.
"""
import glob
import gzip
import os
import re
import warnings

import numpy as np

from ..physics import model
from .readers import FormatError, read_ave_time, read_ave_time_vector

CURVE_COLUMNS = ("step", "time", "L_z", "phi", "P_top", "P_bottom", "Z_str", "delta_agg",
                 "V_tra", "V_rot", "V_ch", "Z", "Z_agg", "V_rot_rigid", "sigma_zz")
# runs of the deck before it wrote the rigid-body rotation and the contact
# stress have the first 13 columns; those two read as nan
CURVE_COLUMNS_OLD = CURVE_COLUMNS[:13]
TOTALS_COLUMNS = ("step", "formed", "broken", "E_damp", "E_break", "W_top", "E_damp_wall",
                  "E_break_wall", "imbalance_after", "imbalance_before")
ANGLE_COLUMNS = ("row", "theta1", "theta2", "fraction", "isotropic", "delta_grid", "cdf")
CONTACT_COLUMNS = ("I", "J", "d_agg", "delta_agg", "angle")
# compute agg/contact ... forces yes: the force on I from J and its part
# along the line between the centres (positive: pushing apart)
FORCE_COLUMNS = CONTACT_COLUMNS + ("Fx", "Fy", "Fz", "F_n")
# forces.txt of examples/pile-compression/in.aggregate-forces
FORCES_TXT_COLUMNS = ("step", "phi", "L_z", "P_top", "P_bottom", "sigma_zz", "contacts",
                      "outside_pairs", "V_rot", "V_rot_rigid", "pair_energy", "wall_energy")


def _positional(path, table, names):
    cols = list(table)
    if len(cols) != len(names):
        raise FormatError(f"{path}: {len(cols)} columns, expected {len(names)} ({', '.join(names)})")
    out = {n: table[c] for n, c in zip(names, cols)}
    step = out["step"]
    # keep the last copy of each step, in step order
    _, last = np.unique(step[::-1], return_index=True)
    keep = np.sort(len(step) - 1 - last)
    if len(keep) != len(step):
        warnings.warn(f"{path}: {len(step) - len(keep)} repeated step(s), the later copy kept")
    order = keep[np.argsort(step[keep], kind="stable")]
    return {n: v[order] for n, v in out.items()}


def _need(path):
    if not os.path.isfile(path):
        raise FormatError(f"{path}: missing (is this a run directory of in.pile-compression?)")
    if os.path.getsize(path) == 0:
        raise FormatError(f"{path}: empty")
    return path


def read_curve(path):
    table = read_ave_time(_need(path))
    if len(table) == len(CURVE_COLUMNS_OLD):
        out = _positional(path, table, CURVE_COLUMNS_OLD)
        for name in CURVE_COLUMNS[len(CURVE_COLUMNS_OLD):]:
            out[name] = np.full(len(out["step"]), np.nan)
        return out
    return _positional(path, table, CURVE_COLUMNS)


def read_totals(path):
    return _positional(path, read_ave_time(_need(path)), TOTALS_COLUMNS)


def _vector_blocks(path, names):
    blocks = read_ave_time_vector(_need(path))
    seen = {}
    for step, table in blocks:
        cols = list(table)
        if names is not None and len(cols) != len(names):
            raise FormatError(f"{path}: block at step {step} has {len(cols)} columns, "
                              f"expected {len(names)}")
        seen[step] = {n: table[c] for n, c in zip(names or cols, cols)}
    return sorted(seen.items())


def read_angles(path):
    return _vector_blocks(path, ANGLE_COLUMNS)


def read_section(path):
    """[(step, {'row', 'z', 'phi_sect'})]: compute agg/section's bins."""
    return _vector_blocks(path, ("row", "z", "phi_sect"))


def _open(path):
    return gzip.open(path, "rt") if path.endswith(".gz") else open(path)


def read_dump(path):
    """All blocks of a LAMMPS text dump (custom or local, optionally .gz):
    [(step, box (3x2 array), {column: array})]."""
    with _open(_need(path)) as f:
        lines = f.read().splitlines()
    out, k = [], 0
    while k < len(lines):
        if lines[k] != "ITEM: TIMESTEP":
            raise FormatError(f"{path}:{k + 1}: expected 'ITEM: TIMESTEP'")
        try:
            step = int(lines[k + 1])
            n = int(lines[k + 3])
            box = np.array([[float(v) for v in lines[k + 5 + d].split()[:2]] for d in range(3)])
            cols = lines[k + 8].split()[2:]
        except (IndexError, ValueError):
            raise FormatError(f"{path}: truncated or malformed header at line {k + 1}")
        body = lines[k + 9:k + 9 + n]
        if len(body) != n:
            raise FormatError(f"{path}: step {step} has {len(body)} of {n} rows (truncated)")
        try:
            parsed = [[float(v) for v in l.split()] for l in body]
        except ValueError:
            raise FormatError(f"{path}: step {step}: a row that is not numbers (truncated?)")
        if any(len(r) != len(cols) for r in parsed):
            raise FormatError(f"{path}: step {step}: a row without {len(cols)} values (truncated?)")
        a = np.array(parsed).reshape(n, len(cols))
        out.append((step, box, {c: a[:, j] for j, c in enumerate(cols)}))
        k += 9 + n
    if not out:
        raise FormatError(f"{path}: no dump blocks")
    return out


def read_contacts(path):
    """[(step, {'I','J','d_agg','delta_agg','angle'[, 'Fx','Fy','Fz','F_n']})],
    one entry per step: compute agg/contact's local rows (with forces yes
    the four force columns too)."""
    seen = {}
    for step, _, table in read_dump(path):
        cols = list(table)
        names = {len(CONTACT_COLUMNS): CONTACT_COLUMNS, len(FORCE_COLUMNS): FORCE_COLUMNS}
        if len(cols) not in names:
            raise FormatError(f"{path}: {len(cols)} columns, expected {CONTACT_COLUMNS} "
                              f"or {FORCE_COLUMNS}")
        seen[step] = {n: table[c] for n, c in zip(names[len(cols)], cols)}
    return sorted(seen.items())


def read_forces(directory):
    """The aggregate-force measurements of a run directory, if any
    (aggregate-forces.sh): (forces.txt as {column: array} in step order,
    {step: contact rows with forces}); (None, {}) where there are none."""
    path = os.path.join(directory, "forces.txt")
    if not os.path.exists(path):
        return None, {}
    rows = [[float(x) for x in l.split()] for l in open(path) if l.strip() and l[0] != "#"]
    if not rows or any(len(r) != len(FORCES_TXT_COLUMNS) for r in rows):
        raise FormatError(f"{path}: rows do not match the columns {FORCES_TXT_COLUMNS}")
    a = np.array(rows)
    a = a[np.argsort(a[:, 0], kind="stable")]
    table = {n: a[:, k] for k, n in enumerate(FORCES_TXT_COLUMNS)}
    dumps = {}
    for p in glob.glob(os.path.join(directory, "aggforces.*.dump*")):
        m = re.match(r"aggforces\.(\d+)\.dump(\.gz)?$", os.path.basename(p))
        if m:
            for step, t in read_contacts(p):
                if "F_n" not in t:
                    raise FormatError(f"{p}: no force columns (compute agg/contact ... forces yes)")
                dumps[step] = t
    return table, dict(sorted(dumps.items()))


# the header line in.aggregate-forces adds to forces.txt for a frictional run
NORMAL_FORCES_ONLY = "# tangential wada:"


def forces_normal_only(directory):
    """True when forces.txt comes from a frictional run: its sigma_zz and
    aggregate forces hold the normal contact forces only."""
    path = os.path.join(directory, "forces.txt")
    if not os.path.exists(path):
        return False
    with open(path) as f:
        return any(l.startswith(NORMAL_FORCES_ONLY) for l in f)


def snapshot_files(directory):
    """{step: path} of snapshot.STEP.dump or snapshot.STEP.dump.gz."""
    out = {}
    for p in glob.glob(os.path.join(directory, "snapshot.*.dump*")):
        m = re.match(r"snapshot\.(\d+)\.dump(\.gz)?$", os.path.basename(p))
        if m:
            out[int(m.group(1))] = p
    return dict(sorted(out.items()))


def read_snapshot(path):
    step, box, t = read_dump(path)[-1]
    for c in ("mol", "x", "y", "z", "radius"):
        if c not in t:
            raise FormatError(f"{path}: no column '{c}' (dump custom ... id mol x y z radius)")
    return step, box, t


class PileRun:
    """A run directory of in.pile-compression, every file read and checked."""

    def __init__(self, directory, require_all=True):
        self.directory = directory
        j = lambda name: os.path.join(directory, name)
        self.curve = read_curve(j("compression.txt"))
        if len(self.curve["step"]) < 3:
            raise FormatError(f"{j('compression.txt')}: {len(self.curve['step'])} rows, too few "
                              "for a compression curve")
        optional = {"totals": (read_totals, "totals.txt"), "angles": (read_angles, "angles.txt"),
                    "section": (read_section, "section.txt"),
                    "contacts": (read_contacts, "contacts.dump")}
        for attr, (reader, name) in optional.items():
            if require_all or os.path.exists(j(name)):
                setattr(self, attr, reader(j(name)))
            else:
                setattr(self, attr, None)
        self.snapshots = snapshot_files(directory)
        if require_all and not self.snapshots:
            raise FormatError(f"{directory}: no snapshot.STEP.dump files")

    def at_step(self, step, key):
        """Value of a compression.txt column at a step (nearest row)."""
        k = int(np.argmin(np.abs(self.curve["step"] - step)))
        return self.curve[key][k]

    def v_wall(self):
        """Top-wall speed -dL_z/dt from the rows themselves (any squeeze)."""
        return -np.gradient(self.curve["L_z"], self.curve["time"])

    def solid_height(self, phi_agg):
        """Height of the pile at phi_str = 1, L_z phi / phi_agg (metres): the
        same at every row of a pile between walls (a check of the file)."""
        return float(np.median(self.curve["L_z"] * self.curve["phi"] / phi_agg))

    def forces(self):
        """The aggregate-force measurements (read_forces), read once."""
        if not hasattr(self, "_forces"):
            self._forces = read_forces(self.directory)
        return self._forces

    def forces_normal_only(self):
        """forces_normal_only() of this run's directory."""
        return forces_normal_only(self.directory)

    def box_area(self):
        """L_x L_y from the box of the first snapshot, or of the contact list
        (a run directory may leave the snapshots out)."""
        if self.snapshots:
            path = next(iter(self.snapshots.values()))
        elif os.path.exists(os.path.join(self.directory, "contacts.dump")):
            path = os.path.join(self.directory, "contacts.dump")
        else:
            raise FormatError(f"{self.directory}: no snapshot.STEP.dump or contacts.dump for "
                              "the box size")
        box = read_dump(path)[0][1]
        return float((box[0, 1] - box[0, 0]) * (box[1, 1] - box[1, 0]))

    def tau(self):
        """tau of an exp squeeze from L_z(t) (a straight line in log L_z)."""
        return model.exp_squeeze_tau(self.curve["time"], self.curve["L_z"])


# The paper's pile (200 aggregates, L_x = 12 r_agg) is 5.82 r_agg high at
# phi_str = 1, about three aggregates deep. Below 5 r_agg (2.5 diameters) a
# pile is one or two interleaved layers in stage 2, where the mean-field
# P_S2 (contacts all round each aggregate) does not apply.
THIN_PILE_HEIGHT = 5.0


def thin_pile_warning(run, r_agg, phi_agg):
    """A warning line when the pile is thinner than the paper's aspect, else None."""
    h = run.solid_height(phi_agg) / r_agg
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


def wall_pressure(run):
    """Row by row, the mean of the two walls' pressures, P_top and P_bottom:
    the pressure every report averages."""
    c = run.curve
    return 0.5 * (c["P_top"] + c["P_bottom"])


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
    smooth = np.array([lv[np.abs(s - g) <= window].mean() for g in grid])
    slope = np.gradient(smooth, grid)
    k = int(np.argmin(slope))
    # steepest at the end of the rows: the fall goes on past a run that
    # stopped in it, so where it is steepest is not known
    if k == len(grid) - 1:
        return float("nan")
    return float(grid[k])
