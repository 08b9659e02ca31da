# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""A run resumed from a restart file goes on as the run that wrote it: a
fast squeeze of a pile of 8600 grains on 2 ranks writes a restart file at
step 400 of a run of 800; read on 1, 2 or 3 ranks, with -sf omp, and with
friction, the next 400 steps give the same thermo (energies, the walls'
forces and totals, contact counts, the contact stress of compute
agg/contact) to round-off. A run's setup evaluates the forces again; with
the grains' end-of-step velocities instead of the half-step ones the run
used, the damping made the first resumed step differ by 1e-2 in the top
wall's force here (pe by 5e-4), and the run diverged from there.
LAMMPS hands per-atom restart state only to the fix style that wrote it:
a file written without -sf omp and read with it (wall/aggjkr/omp) has no
wall contacts, which the fix says (an error with resume yes)."""
import os

import numpy as np
import pytest

from conftest import BIN, ICE_FILE, roots_force, run_lmp

SETUP = """
fix walls all wall/aggjkr zlo 0 zhi $(zhi:%.17g) squeeze exp 2e-7 tangential {tangential} {resume}
comm_modify vel yes
neighbor 2e-8 bin
neigh_modify delay 0 every 1 check yes
pair_style aggjkr tangential {tangential}
pair_coeff * * {ice} ice
compute chunk all chunk/atom molecule
compute cont all agg/contact chunk 7e-7 forces yes
compute z all agg/coordination
compute jkr all pair aggjkr
variable sigma equal c_cont[4]
thermo_style custom step pe ke f_walls[1] f_walls[2] f_walls[9] f_walls[10] f_walls[12] &
             c_jkr[1] c_jkr[4] c_z[1] v_sigma
thermo_modify format float %.17g norm no
thermo 50
fix nve all {nve}
"""
FIRST = """units si
atom_style sphere
boundary p p f
atom_modify map array
fix mol all property/atom mol ghost yes
read_data {data} fix mol NULL Molecules
""" + SETUP + """timestep 2e-11
restart 400 {restart}.*
run 800
"""
RESUME = """units si
read_restart {restart}.400
fix mol all property/atom mol ghost yes
""" + SETUP + """run 400
"""


def thermo(log):
    """The last thermo block of a log."""
    lines = open(log).read().splitlines()
    start = max(i for i, l in enumerate(lines) if l.split()[:1] == ["Step"]) + 1
    rows = []
    for l in lines[start:]:
        if l.startswith("Loop"):
            break
        rows.append([float(x) for x in l.split()])
    return np.array(rows)


@pytest.fixture(scope="module")
def pile7(tmp_path_factory):
    import subprocess
    d = tmp_path_factory.mktemp("pile7")
    path = str(d / "pile7.data")
    subprocess.run([os.path.join(BIN, "aggjkr-build"), "pile", "--n-agg", "paper", "--box", "6",
                    "--r-agg", "7", "--seed", "1", "--out", path], check=True,
                   capture_output=True)
    return path


OMP = ("-sf", "omp", "-pk", "omp", "2")


@pytest.mark.parametrize("tangential,written", [("none", "plain"), ("wada", "plain"),
                                                ("none", "omp")])
def test_resume_on_other_rank_counts_continues_the_run(tmp_path, pile7, tangential, written):
    nve = "nve/sphere" if tangential == "wada" else "nve"
    fill = dict(ice=ICE_FILE, data=pile7, tangential=tangential, nve=nve,
                restart=str(tmp_path / "pile.restart"))
    first_args = OMP if written == "omp" else ()
    rc, out = run_lmp(FIRST.format(resume="", **fill), str(tmp_path), 2, first_args)
    assert rc == 0, out
    whole = thermo(str(tmp_path / "log.lammps"))[-9:]
    assert whole[0, 0] == 400 and whole[-1, 0] == 800
    # the squeeze is under way: the top wall pushes and contacts change
    assert abs(whole[:, 4]).max() > 0 and whole[-1, 9] != whole[0, 9]
    cases = [(1, ()), (3, ())] if written == "plain" else [(1, OMP), (3, OMP)]
    if tangential == "wada":
        cases = cases[:1]
    scale = np.abs(whole).max(axis=0) + 1e-300
    for ranks, args in cases:
        w = tmp_path / f"resume-{ranks}{'-omp' if args else ''}"
        os.makedirs(w)
        rc, out = run_lmp(RESUME.format(resume="resume yes", **fill), str(w), ranks, args)
        assert rc == 0, out
        again = thermo(str(w / "log.lammps"))
        assert again.shape == whole.shape
        np.testing.assert_array_equal(again[:, 0], whole[:, 0])
        diff = (np.abs(again - whole) / scale).max(axis=0)
        assert diff.max() < 1e-10, (ranks, args, diff)


def test_resume_under_the_other_wall_style_says_so(tmp_path, pile7):
    fill = dict(ice=ICE_FILE, data=pile7, tangential="none", nve="nve",
                restart=str(tmp_path / "pile.restart"))
    rc, out = run_lmp(FIRST.format(resume="", **fill).replace("run 800", "run 400"),
                      str(tmp_path), 1)
    assert rc == 0, out
    w = tmp_path / "omp"
    os.makedirs(w)
    rc, out = run_lmp(RESUME.format(resume="resume yes", **fill).replace("run 400", "run 0"),
                      str(w), 1, OMP)
    errors = [l for l in out.splitlines() if l.startswith("ERROR")]
    # LAMMPS 29Sep2021 matches the suffix for global state too: the fix then
    # has no state at all, and says so
    assert rc != 0 and errors and "-sf omp" in errors[-1], out[-2000:]


# two grains meeting across the y boundary of a box that fix deform shears
# with remap v: a ghost's velocity there carries the box's shear velocity
SHEARED = """units si
atom_style sphere
atom_modify map array
boundary p p p
region box prism -5e-7 5e-7 -5e-7 5e-7 -5e-7 5e-7 0 0 0
create_box 1 box
create_atoms 1 single -0.4e-7 -4.1e-7 0
create_atoms 1 single 0.4e-7 4.1e-7 0
set group all diameter 2e-7
set group all density 917
set atom 1 vy -2
set atom 2 vy 2
timestep 2e-11
"""
SHEAR_SETUP = """comm_modify vel yes
neighbor 2e-8 bin
pair_style aggjkr
pair_coeff * * {ice} ice
fix nve all nve
fix shear all deform 1 xy erate 1e7 remap v
dump grains all custom 1 grains.dump id x y z vx vy vz fx fy fz
dump_modify grains format float %.17g
"""


def test_resume_in_a_sheared_box_uses_the_ghosts_shear_velocity(tmp_path):
    """The resumed run's setup force is the JKR force (numpy's roots) plus
    the damping C_D a d(delta)/dt at the half-step velocities of the step
    that wrote the file, with grain 2's image below grain 1 moving at the
    box's shear velocity, 10 m/s in x, beside its own (remap v); the
    contact's normal has an x part, so that shift is a third of the
    approach rate. The continuation hands the ghost the kept velocity as a
    change from its own, which carries the shift; as a value it lost it.
    (Fix deform changes the box after each step's forces, so a setup sees
    the box one step on from the one the forces before it saw: for any pair
    style a resumed run is not the uninterrupted one here. And the resumed
    run must take steps: fix deform's rates are zero for 'run 0'.)"""
    from test_aggregate_forces import block_at
    from conftest import ICE_PAIR, R_GRAIN
    for d in ("first", "resumed"):
        os.makedirs(tmp_path / d)
    first = SHEARED + SHEAR_SETUP + "run 3\nwrite_restart sheared.restart\n"
    resumed = "units si\nread_restart ../first/sheared.restart\n" + SHEAR_SETUP + "run 3\n"
    rc, out = run_lmp(first.format(ice=ICE_FILE), str(tmp_path / "first"), 1)
    assert rc == 0, out
    rc, out = run_lmp(resumed.format(ice=ICE_FILE), str(tmp_path / "resumed"), 1)
    assert rc == 0, out
    end = block_at(str(tmp_path / "first" / "grains.dump"), "ATOMS", 3)
    end = end[np.argsort(end[:, 0])]
    x, v, f = end[:, 1:4], end[:, 4:7], end[:, 7:10]
    mass = 917 * 4 / 3 * np.pi * R_GRAIN ** 3
    v_half = v - 0.5 * 2e-11 * f / mass         # nve's second half-kick undone
    ly, erate = 1e-6, 1e7
    tilt = 3 * 2e-11 * erate * ly               # the box after 3 steps
    image = x[1] - np.array([tilt, ly, 0.0])    # grain 2 one period below
    v_image = v_half[1] - np.array([erate * ly, 0.0, 0.0])
    d = image - x[0]
    n = d / np.linalg.norm(d)
    delta = 2 * R_GRAIN - np.linalg.norm(d)
    rate = -np.dot(v_image - v_half[0], n)
    assert abs(n[0]) > 0.3 and 0 < delta and abs(erate * ly * n[0]) > 0.3 * abs(rate)
    F = roots_force(ICE_PAIR, delta / ICE_PAIR.delta0) + \
        ICE_PAIR.damping * ICE_PAIR.contact_radius(delta) * rate
    setup = block_at(str(tmp_path / "resumed" / "grains.dump"), "ATOMS", 3)
    setup = setup[np.argsort(setup[:, 0])]
    np.testing.assert_allclose(setup[0, 7:10], -F * n, rtol=1e-9, atol=1e-9 * abs(F))
