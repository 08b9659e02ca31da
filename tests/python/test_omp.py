# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""pair aggjkr/omp and fix wall/aggjkr/omp (-sf omp) against the plain
styles, on 1 and 2 ranks: the contact set and the counters exactly, forces
and positions to the round-off of the summation order."""
import os
import subprocess

import numpy as np
import pytest

from conftest import ICE_FILE, ICE_PAIR, LMP, MPIRUN, aggregates_preamble, read_state


DECK = aggregates_preamble() + """
neigh_modify delay 0 every 1 check yes
fix walls all wall/aggjkr zlo 0 zhi $(zhi:%.17g) squeeze exp 2e-7
fix nve all nve
timestep 2e-11
compute jkr all pair aggjkr
# in the thermo output, so that they are current for the print (29Sep2021)
thermo_style custom step c_jkr[1] c_jkr[2] c_jkr[3] c_jkr[4] f_walls[1] f_walls[2] f_walls[14] f_walls[15]
thermo 500
run 0
write_dump all custom start.dump id fx fy fz modify format float %.17g
run {steps}
write_dump all custom end.dump id x y z fx fy fz modify format float %.17g
print "COUNTS $(c_jkr[1]) $(c_jkr[2]) $(c_jkr[3]) $(f_walls[14]) $(f_walls[15])"
print "WALLS $(f_walls[1]:%.17g) $(f_walls[2]:%.17g) $(c_jkr[4]:%.17g)"
"""


def run(workdir, pile10, ranks, threads, steps=1500):
    os.makedirs(workdir, exist_ok=True)
    deck = os.path.join(workdir, "in.deck")
    with open(deck, "w") as f:
        f.write(DECK.format(data=pile10, ice=ICE_FILE, steps=steps))
    cmd = ["stdbuf", "-o0", LMP, "-nocite", "-in", deck, "-log", "log.lammps"]
    if threads:
        cmd += ["-sf", "omp", "-pk", "omp", str(threads)]
    if ranks > 1:
        cmd = [MPIRUN, "-np", str(ranks), "--allow-run-as-root", "--oversubscribe"] + cmd
    res = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True,
                         env=dict(os.environ, OMP_NUM_THREADS="1"))
    assert res.returncode == 0, res.stdout + res.stderr
    out = res.stdout
    counts = [float(w) for w in out.split("COUNTS ")[1].split()[:5]]
    walls = [float(w) for w in out.split("WALLS ")[1].split()[:3]]
    log = open(os.path.join(workdir, "log.lammps")).read()
    return dict(counts=counts, walls=np.array(walls), log=log,
                start=read_state(os.path.join(workdir, "start.dump")),
                end=read_state(os.path.join(workdir, "end.dump")))


@pytest.mark.parametrize("ranks", [1, 2])
def test_threads_match_plain_styles(tmp_path, pile10, ranks):
    plain = run(str(tmp_path / "plain"), pile10, ranks, 0)
    omp = run(str(tmp_path / "omp"), pile10, ranks, 2)
    # the threaded styles were the ones used
    assert "pair aggjkr/omp, perpetual" in omp["log"]
    assert "x 2 OpenMP threads" in omp["log"]
    # the squeeze made and broke contacts, and grains touch the top wall
    assert plain["counts"][2] > 0 and plain["counts"][4] > 0
    # contacts now, formed, broken, at the walls: exactly
    assert omp["counts"] == plain["counts"]
    # forces at the start: the same contact forces summed in another order
    # (per-thread arrays), so equal to the round-off of the terms, whose size
    # is the pull-off force Fc. (The net forces of this pile at rest are
    # 1e-12 Fc and smaller: they are no scale for the round-off.)
    fs, fo = plain["start"][:, 1:4], omp["start"][:, 1:4]
    assert np.abs(fo - fs).max() <= 1e-14 * ICE_PAIR.Fc
    # after 1500 steps: positions to a small multiple of round-off, forces,
    # wall forces and the damping total to 1e-8 of their size
    xs, xo = plain["end"][:, 1:4], omp["end"][:, 1:4]
    assert np.abs(xo - xs).max() <= 1e-13 * 1e-7 * 1e3
    fs, fo = plain["end"][:, 4:7], omp["end"][:, 4:7]
    assert np.abs(fo - fs).max() <= 1e-8 * np.abs(fs).max()
    np.testing.assert_allclose(omp["walls"], plain["walls"], rtol=1e-8)


CORES_DECK = """
units si
atom_style sphere
region b block -1e-6 1e-6 -1e-6 1e-6 -1e-6 1e-6
create_box 1 b
create_atoms 1 single 0 0 0
set type 1 diameter 2e-7 density 1000
comm_modify vel yes
neighbor 2e-8 bin
pair_style aggjkr {keywords}
pair_coeff * * {ice} ice
timestep 1e-11
run 0 post no
"""


def run_cores(tmp_path, threads, keywords="", ranks=1):
    (tmp_path / "in.cores").write_text(CORES_DECK.format(keywords=keywords, ice=ICE_FILE))
    cmd = ["stdbuf", "-o0", LMP, "-nocite", "-log", "none", "-in", "in.cores",
           "-sf", "omp", "-pk", "omp", str(threads)]
    if ranks > 1:
        cmd = [MPIRUN, "-np", str(ranks), "--allow-run-as-root", "--oversubscribe",
               "--bind-to", "none"] + cmd
    res = subprocess.run(cmd, cwd=tmp_path, capture_output=True, text=True)
    return res.returncode, res.stdout + res.stderr


def test_more_threads_than_cores(tmp_path):
    """A rank with more threads than the cores it may run on: a warning,
    and with check_cores yes an error that says what to do."""
    more = len(os.sched_getaffinity(0)) + 1
    rc, out = run_cores(tmp_path, more)
    assert rc == 0, out
    assert f"a rank has {more} OpenMP threads but may run on only" in out
    rc, out = run_cores(tmp_path, more, "check_cores yes")
    assert rc != 0 and "ERROR: Pair aggjkr: a rank has" in out and "--bind-to none" in out
    # as many threads as cores: nothing to say
    rc, out = run_cores(tmp_path, len(os.sched_getaffinity(0)), "check_cores yes")
    assert rc == 0 and "OpenMP threads but" not in out, out


def test_ranks_times_threads_above_the_node(tmp_path):
    """check_cores yes: 2 ranks of as many threads as the node has cores
    ask for twice the node."""
    cores = os.cpu_count()
    rc, out = run_cores(tmp_path, cores, "check_cores yes", ranks=2)
    assert rc != 0
    assert f"2 ranks x {cores} OpenMP threads on node" in out and f"it has {cores}" in out, (rc, out)
    rc, out = run_cores(tmp_path, cores, "check_cores bogus")
    assert rc != 0 and "check_cores" in out


WALL_DECK = aggregates_preamble(pair="zero 2e-7").replace("pair_coeff * * {ice} ice",
                                                          "pair_coeff * *") + """
# the bottom wall 1 nm into the lowest grain, the top one at the top grain
fix walls all wall/aggjkr zlo $(bound(all,zmin)-1e-7+1e-9:%.17g) zhi $(zhi:%.17g) &
    squeeze exp 2e-7 material 7e9 0.25 0.1 0.7168
fix nve all nve
timestep 2e-11
info fixes out log
run 0
write_dump all custom start.dump id fx fy fz modify format float %.17g
run 300
write_dump all custom end.dump id x y z vx vy vz fx fy fz modify format float %.17g
print "CONTACTS $(f_walls[14]) $(f_walls[15])"
"""


def test_threaded_wall_gives_each_grain_the_same_force(tmp_path, pile10):
    """fix wall/aggjkr/omp splits the grains over threads, and each grain's
    wall force is computed by one thread alone: so a run under the walls
    only (pair zero) gives bit-identical per-grain forces and trajectories;
    only the wall's sums (its vector) are added in another order."""
    states = {}
    for name, threads in (("plain", 0), ("omp", 2)):
        d = tmp_path / name
        d.mkdir()
        (d / "in.deck").write_text(WALL_DECK.format(data=pile10))
        cmd = ["stdbuf", "-o0", LMP, "-nocite", "-in", "in.deck", "-log", "log.lammps"]
        if threads:
            cmd += ["-sf", "omp", "-pk", "omp", str(threads)]
        res = subprocess.run(cmd, cwd=d, capture_output=True, text=True,
                             env=dict(os.environ, OMP_NUM_THREADS="1"))
        assert res.returncode == 0, res.stdout + res.stderr
        contacts = [float(w) for w in res.stdout.split("CONTACTS ")[1].split()[:2]]
        states[name] = (contacts, read_state(str(d / "start.dump")), read_state(str(d / "end.dump")),
                        (d / "log.lammps").read_text())
    assert "style = wall/aggjkr/omp" in states["omp"][3]
    # grains touch both walls, and the threaded wall found the same contacts
    assert min(states["plain"][0]) > 0 and states["omp"][0] == states["plain"][0]
    assert np.array_equal(states["omp"][1], states["plain"][1])
    assert np.array_equal(states["omp"][2], states["plain"][2])
