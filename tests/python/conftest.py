# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""Shared helpers: LAMMPS instances through the Python module, and runs of
the lmp binary (serial or mpirun -np 2) for comparisons."""
import os
import subprocess

import numpy as np
import pytest

from aggjkr.physics import jkr

ROOT = os.environ.get("AGGJKR_ROOT", os.path.join(os.path.dirname(__file__), "..", ".."))
POTENTIALS = os.path.join(ROOT, "potentials")
ICE_FILE = os.path.join(POTENTIALS, "ice.aggjkr")
LMP = os.environ.get("AGGJKR_LMP", "lmp")
MPIRUN = os.environ.get("AGGJKR_MPIRUN", "mpirun")
BIN = os.environ.get("AGGJKR_BIN", os.path.dirname(LMP))

R_GRAIN = 1e-7
MASS = 1000.0 * 4.0 / 3.0 * np.pi * R_GRAIN ** 3
ICE_PAIR = jkr.Contact.pair(R_GRAIN, 7e9, 0.25, 0.1, 0.7168)
ICE_WALL = jkr.Contact.wall(R_GRAIN, 7e9, 0.25, 0.1, 0.7168)


def roots_force(contact, s):
    """F_E at s = delta/delta0 from numpy's polynomial roots, independent of
    the package's closed form: the largest real root y of 3y^4 - 2y - s, x = y^2."""
    roots = np.roots([3.0, 0.0, 0.0, -2.0, -s])
    y = max(z.real for z in roots if abs(z.imag) < 1e-7)
    x = y * y
    return contact.Fc * (4 * x ** 3 - 4 * x ** 1.5)


def new_lammps(logfile="none"):
    from lammps import lammps
    return lammps(cmdargs=["-nocite", "-log", logfile, "-screen", "none"])


@pytest.fixture
def lmp():
    inst = new_lammps()
    yield inst
    inst.close()


def grain_box(boundary="p p p", z=(-5e-7, 5e-7), grains=((0, 0, 0),), types=1, half=5e-7,
              newton=None):
    """The preamble the tests share: SI units, atom_style sphere, a box of
    2 half in x and y (and z as given), ice grains of r = 0.1 um and 1000
    kg/m^3 at the given centres (x, y, z) of type 1 or (type, x, y, z),
    ghost velocities, timestep 10 ps, skin 20 nm; newton as given (before
    the box, where LAMMPS takes it). Values may be '{name}' placeholders
    for str.format."""
    lines = ["units si", "atom_style sphere", "atom_modify map array", f"boundary {boundary}"]
    lines += [f"newton {newton}"] if newton else []
    lines += [f"region box block {-half} {half} {-half} {half} {z[0]} {z[1]}",
             f"create_box {types} box"]
    for g in grains:
        t, (x, y, zz) = (1, g) if len(g) == 3 else (g[0], g[1:])
        lines.append(f"create_atoms {t} single {x} {y} {zz}")
    lines += ["set group all diameter 2e-7", "set group all density 1000", "comm_modify vel yes",
              "timestep 1e-11", "neighbor 2e-8 bin", "neigh_modify delay 0 every 1 check yes"]
    return "\n" + "\n".join(lines) + "\n"


def aggregates_preamble(boundary="p p f", pair="aggjkr", read_args="", after_read=""):
    """The start every deck shares that reads aggjkr-build's data files: SI
    units, atom_style sphere, molecule IDs kept on ghosts (the agg/*
    computes need them), the data file, ghost velocities, skin 20 nm, and
    pair_style 'pair' with ice. A str.format template: the test's own
    .format fills {data} and {ice} (and any placeholder passed in here);
    after_read goes right after read_data (change_box, newton, ...)."""
    return (f"units si\natom_style sphere\natom_modify map array\nboundary {boundary}\n"
            "fix mol all property/atom mol ghost yes\n"
            f"read_data {{data}} fix mol NULL Molecules{read_args}\n{after_read}"
            f"comm_modify vel yes\nneighbor 2e-8 bin\npair_style {pair}\n"
            "pair_coeff * * {ice} ice\n")


TWO_GRAINS = grain_box(grains=((0, 0, 0), (3e-7, 0, 0)))


def two_grains(lmp, pair="aggjkr", coeff=None):
    lmp.commands_string(TWO_GRAINS)
    lmp.command(f"pair_style {pair}")
    lmp.command(coeff or f"pair_coeff * * {ICE_FILE} ice")
    if pair == "aggjkr":
        lmp.command("compute jkr all pair aggjkr")
        lmp.command("thermo_style custom step pe ke c_jkr[1] c_jkr[2] c_jkr[3] c_jkr[4] c_jkr[5]")


def place(lmp, s, contact=ICE_PAIR):
    """Put grain 2 at compression s delta0 along x and evaluate forces."""
    lmp.command(f"set atom 2 x {2 * R_GRAIN - s * contact.delta0:.17g}")
    lmp.command("run 0")
    return force_on(lmp, 2)[0]


def jkr_stat(lmp, k, compute="jkr"):
    """Entry k (1-based, as c_jkr[k]) of the pair's global vector."""
    from lammps import LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR
    return float(lmp.numpy.extract_compute(compute, LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR)[k - 1])


def fix_vector(lmp, fix_id, n):
    """Global vector of a fix (0-based entries 0..n-1)."""
    from lammps import LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR
    return np.array([lmp.extract_fix(fix_id, LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, k)
                     for k in range(n)])


def compute_vector(lmp, compute_id):
    """Global vector of a compute."""
    from lammps import LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR
    return np.array(lmp.numpy.extract_compute(compute_id, LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR))


def force_on(lmp, tag):
    tags = lmp.numpy.extract_atom("id")
    f = lmp.numpy.extract_atom("f")
    return np.array(f[list(tags).index(tag)])


def run_lmp(deck_text, workdir, np_ranks=1, args=(), timeout=900):
    """Run the lmp binary on a deck; return (returncode, screen text).
    A run past timeout seconds (a deadlock: ranks waiting on each other)
    returns 124 and what it printed, so a hang fails its test instead of
    the whole CI job."""
    deck = os.path.join(workdir, "in.deck")
    with open(deck, "w") as f:
        f.write(deck_text)
    cmd = ["stdbuf", "-o0", LMP, "-nocite", "-in", deck, "-log", "log.lammps", *args]
    if np_ranks > 1:
        cmd = [MPIRUN, "-np", str(np_ranks), "--allow-run-as-root", "--oversubscribe"] + cmd
    env = dict(os.environ, OMP_NUM_THREADS="1")
    try:
        res = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, env=env,
                             timeout=timeout)
    except subprocess.TimeoutExpired as e:
        text = (e.stdout or b"") + (e.stderr or b"")
        text = text.decode(errors="replace") if isinstance(text, bytes) else text
        return 124, text + f"\n[run_lmp: killed after {timeout} s]"
    return res.returncode, res.stdout + res.stderr


def read_state(path):
    """Rows of a write_dump custom file (id first), sorted by id."""
    with open(path) as f:
        lines = f.read().splitlines()
    start = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS")) + 1
    a = np.loadtxt(lines[start:], ndmin=2)
    return a[np.argsort(a[:, 0])]


# the LAMMPS version under test, as YYYYMMDD; some features are newer than
# the oldest supported version (29Sep2021)
LAMMPS_DATE = int(os.environ.get("AGGJKR_LAMMPS_DATE", "20250204"))


def needs_lammps(date, what):
    """Skip a test on LAMMPS versions older than date (YYYYMMDD)."""
    return pytest.mark.skipif(LAMMPS_DATE < date, reason=f"{what} needs LAMMPS {date} or newer")


@pytest.fixture(scope="module")
def pile10(tmp_path_factory):
    """A small hierarchical pile: 8 aggregates of r_agg = 10 r (4000 grains)
    in a box of 5 r_agg, RBD-packed, its top aggregate touching the top of
    the box."""
    out = str(tmp_path_factory.mktemp("pile") / "pile10.data")
    subprocess.run([os.path.join(BIN, "aggjkr-build"), "pile", "--n-agg", "8", "--r-agg", "10",
                    "--box", "5", "--seed", "2", "--out", out], check=True, capture_output=True)
    return out
