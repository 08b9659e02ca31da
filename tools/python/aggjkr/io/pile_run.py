# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""What examples/pile-compression writes, read back and checked (the
numbers measured on it are aggjkr.analysis.pile).

Files of a run directory (all but compression.txt are optional for
PileRun(directory, require_all=False); PileRun(directory), as pile-report
reads its run, needs them all and a snapshot; each may be NAME.gz instead):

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
import os
import re
import warnings

import numpy as np

from .readers import FormatError, open_text, read_ave_time, read_ave_time_vector, rows

CURVE_COLUMNS = ("step", "time", "L_z", "phi", "P_top", "P_bottom", "Z_str", "delta_agg",
                 "V_tra", "V_rot", "V_ch", "Z", "Z_agg", "V_rot_rigid", "sigma_zz")
# a compression.txt without the rigid-body rotation and the contact stress
# (as in examples/pile-compression/results/) has the first 13 columns;
# those two read as nan
CURVE_COLUMNS_SHORT = CURVE_COLUMNS[:13]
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


def _gz(path):
    """path, or path.gz where only that is there (the readers take either)."""
    return path + ".gz" if not os.path.exists(path) and os.path.exists(path + ".gz") else path


def _need(path):
    path = _gz(path)
    if not os.path.isfile(path):
        raise FormatError(f"{path}: missing (is this a run directory of in.pile-compression?)")
    if os.path.getsize(path) == 0:
        raise FormatError(f"{path}: empty")
    return path


def read_curve(path):
    table = read_ave_time(_need(path))
    if len(table) == len(CURVE_COLUMNS_SHORT):
        out = _positional(path, table, CURVE_COLUMNS_SHORT)
        for name in CURVE_COLUMNS[len(CURVE_COLUMNS_SHORT):]:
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


def read_dump(path):
    """All blocks of a LAMMPS text dump (custom or local, optionally .gz):
    [(step, box (3x2 array), {column: array})]."""
    with open_text(_need(path)) as f:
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
            a = rows(path, body, first_line=k + 10) if n else np.empty((0, len(cols)))
        except FormatError as e:
            raise FormatError(f"{e} (step {step}; truncated?)") from None
        if a.shape != (n, len(cols)):
            raise FormatError(f"{path}: step {step}: rows without {len(cols)} values (truncated?)")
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
    path = _gz(os.path.join(directory, "forces.txt"))
    if not os.path.exists(path):
        return None, {}
    with open_text(path) as f:
        a = rows(path, f)
    if not len(a) or a.shape[1] != len(FORCES_TXT_COLUMNS):
        raise FormatError(f"{path}: rows do not match the columns {FORCES_TXT_COLUMNS}")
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
    path = _gz(os.path.join(directory, "forces.txt"))
    if not os.path.exists(path):
        return False
    with open_text(path) as f:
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
            if require_all or os.path.exists(_gz(j(name))):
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
        elif os.path.exists(_gz(os.path.join(self.directory, "contacts.dump"))):
            path = _gz(os.path.join(self.directory, "contacts.dump"))
        else:
            raise FormatError(f"{self.directory}: no snapshot.STEP.dump or contacts.dump for "
                              "the box size")
        box = read_dump(path)[0][1]
        return float((box[0, 1] - box[0, 0]) * (box[1, 1] - box[1, 0]))
