# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""Readers for what the decks write: LAMMPS log thermo blocks, fix print CSV
files, fix ave/time files. Each takes the file gzip-compressed as well (a
name ending in .gz), as examples/*/results commit the large ones."""
import gzip
import warnings

import numpy as np


class FormatError(ValueError):
    """A file that is not what the reader expects."""


def open_text(path):
    """The file as text, gunzipped on the fly where its name ends in .gz."""
    return gzip.open(path, "rt") if str(path).endswith(".gz") else open(path)


def read_log(path):
    """All thermo blocks of a LAMMPS log: a list of dicts column -> array.
    Not lammps.formats.LogFile: it needs lammps, reads no .gz, loses a killed run's block."""
    with open_text(path) as f:
        lines = f.read().splitlines()
    blocks, i = [], 0
    while i < len(lines):
        words = lines[i].split()
        if words and words[0] == "Step":
            cols, rows = words, []
            i += 1
            while i < len(lines) and not lines[i].startswith("Loop time"):
                w = lines[i].split()
                if len(w) == len(cols):
                    try:
                        rows.append([float(x) for x in w])
                    except ValueError:
                        pass      # warnings interleaved with thermo output
                # LAMMPS's own lines inside a run: warnings, fix halt's
                # message before the row of its step, indented notes
                elif w and not lines[i].startswith(("WARNING", "Fix halt", "  ")):
                    break
                i += 1
            if not rows:
                raise FormatError(f"{path}: thermo block with columns {cols} has no rows")
            a = np.array(rows)
            blocks.append({c: a[:, k] for k, c in enumerate(cols)})
        i += 1
    if not blocks:
        raise FormatError(f"{path}: no thermo block (no line starting with 'Step')")
    return blocks


def rows(path, lines, first_line=1, delimiter=None):
    """np.loadtxt of the lines (comment and blank lines skipped) as a 2-d
    array; no rows give shape (0, 0), a row of another width or a word that
    is not a number a FormatError naming the file's line (lines[0] is line
    first_line of the file)."""
    lines = list(lines)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)    # "input contained no data"
        try:
            a = np.loadtxt(lines, comments="#", ndmin=2, delimiter=delimiter)
        except ValueError as e:
            raise FormatError(_first_bad_line(path, lines, first_line, delimiter)
                              or f"{path}: {str(e).split(';')[0]}") from None
    return a if a.size else np.empty((0, 0))


def _first_bad_line(path, lines, first_line, delimiter):
    """Where np.loadtxt failed, as 'path:LINE: why' (numpy's own message
    counts data rows, from 0 or 1 by the kind of error): each line judged
    by np.loadtxt itself, so that it refuses what numpy refuses; None if no
    line is found at fault."""
    width = None
    for k, line in enumerate(lines):
        where = f"{path}:{first_line + k}"
        try:
            a = np.loadtxt([line], comments="#", ndmin=2, delimiter=delimiter)
        except ValueError as e:
            return f"{where}: {str(e).split(';')[0].split(' at row ')[0]}"
        if not a.size:
            continue            # a comment or blank line
        if width is None:
            width = a.shape[1]
        elif a.shape[1] != width:
            return f"{where}: {a.shape[1]} values where the rows before have {width}"
    return None


def read_csv(path, required=()):
    """A comma-separated file with a header line (fix print ... title): dict of arrays."""
    with open_text(path) as f:
        header = f.readline().strip()
        if not header or "," not in header:
            raise FormatError(f"{path}: no comma-separated header line")
        cols = header.lstrip("#").strip().split(",")
        a = rows(path, f, first_line=2, delimiter=",")
    if not len(a):
        raise FormatError(f"{path}: no data rows")
    if a.shape[1] != len(cols):
        raise FormatError(f"{path}: {a.shape[1]} columns, header has {len(cols)}")
    out = {c: a[:, k] for k, c in enumerate(cols)}
    missing = [c for c in required if c not in out]
    if missing:
        raise FormatError(f"{path}: missing columns {missing} (has {cols})")
    return out


def read_ave_time(path):
    """A fix ave/time file of global scalars/vectors (mode scalar): dict of arrays."""
    with open_text(path) as f:
        lines = f.read().splitlines()
    comments = [l for l in lines if l.startswith("#")]
    if len(comments) < 2:
        raise FormatError(f"{path}: not a fix ave/time file")
    cols = comments[-1].lstrip("#").split()
    a = rows(path, lines)
    if not len(a) or a.shape[1] != len(cols):
        raise FormatError(f"{path}: rows do not match the columns {cols}")
    return {c: a[:, k] for k, c in enumerate(cols)}


def read_ave_time_vector(path):
    """A fix ave/time file in mode vector (e.g. c_cont[*], c_sect[*]): a list of
    (timestep, dict column -> array over rows), one entry per output.
    Hand-written: each block's 'timestep rows' line is narrower than its
    rows, which one np.loadtxt cannot split."""
    with open_text(path) as f:
        lines = f.read().splitlines()
    comments = [l for l in lines if l.startswith("#")]
    if len(comments) < 3 or "Number-of-rows" not in comments[1]:
        raise FormatError(f"{path}: not a fix ave/time file in mode vector")
    cols = comments[2].lstrip("#").split()
    data = [l for l in lines if l.strip() and not l.startswith("#")]
    out, k = [], 0
    while k < len(data):
        head = data[k].split()
        if len(head) != 2:
            raise FormatError(f"{path}: expected 'timestep rows', got '{data[k]}'")
        step, nrows = int(head[0]), int(head[1])
        block = [[float(x) for x in l.split()] for l in data[k + 1:k + 1 + nrows]]
        if len(block) != nrows or any(len(r) != len(cols) for r in block):
            raise FormatError(f"{path}: block at step {step} does not match {cols}")
        a = np.array(block)
        out.append((step, {c: a[:, j] for j, c in enumerate(cols)}))
        k += 1 + nrows
    if not out:
        raise FormatError(f"{path}: no data blocks")
    return out
