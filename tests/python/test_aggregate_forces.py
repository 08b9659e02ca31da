# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""compute agg/contact forces yes: the force between aggregates in a pile,
summed from the grain contacts across each pair, against what LAMMPS's own
force arrays give independently (the net pair force on an aggregate's
grains is the sum of the forces the other aggregates exert on it: its
internal contacts cancel), on 1 and 2 ranks and through periodic images;
and the rigid-body rotation of compute agg/velocity on motions whose
answer is known."""
import os

import numpy as np
import pytest

from conftest import ICE_FILE, MASS, aggregates_preamble, compute_vector, run_lmp
from test_computes import BOX, RAGG, add_aggregate, array, ring

# the pile of test_computes.test_mpi_matches_serial_on_a_pile, squeezed by
# a third so that grains of neighbouring aggregates press on each other,
# written to a restart file; the measurement then reads that one state on
# 1 or 2 ranks (or shifted across the periodic boundaries) without the
# walls, so that 'run 0' leaves the pair's forces alone in f
SQUEEZE = aggregates_preamble() + """
fix walls all wall/aggjkr zlo 0 zhi $(zhi:%.17g) squeeze exp 2e-7
fix nve all nve
timestep 2e-11
run {steps}
write_restart {restart}
# the same state in a box twice as tall (test_a_rank_without_grains)
unfix walls
change_box all z final $(zlo:%.17g) $(2*zhi-zlo:%.17g) units box
write_restart {restart}.tall
"""
# the start of every deck that reads the fixture's restart files
READ_SQUEEZED = """
units si
read_restart {restart}
fix mol all property/atom mol ghost yes
comm_modify vel yes
neighbor 2e-8 bin
pair_style aggjkr
pair_coeff * * {ice} ice
"""
MEASURE = READ_SQUEEZED + """{shift}
fix nve all nve
compute chunk all chunk/atom molecule
compute com all com/chunk chunk
compute cont all agg/contact chunk {R} forces yes
fix com all ave/time 1 1 1 c_com[*] mode vector file com.txt format " %.17g"
thermo_style custom step c_cont[1] c_cont[4] c_cont[5]
dump agg all local {every} aggforces.dump c_cont[1] c_cont[2] c_cont[3] c_cont[4] c_cont[5] &
     c_cont[6] c_cont[7] c_cont[8] c_cont[9]
dump_modify agg format float %.17g
dump grains all custom {every} grains.dump id mol fx fy fz
dump_modify grains format float %.17g
run {run}
print "VALUES $(c_cont[1]) $(c_cont[4]:%.17g) $(c_cont[5])"
"""
STEPS = 4000     # L_z down by 33%


def last_block(path, item):
    """The rows of a dump's last snapshot after its 'ITEM: <item>' line."""
    lines = open(path).read().splitlines()
    start = max(i for i, l in enumerate(lines) if l.startswith("ITEM: " + item)) + 1
    return np.loadtxt(lines[start:], ndmin=2)


def block_at(path, item, step):
    """The rows of a dump's snapshot at this step, after 'ITEM: <item>'."""
    lines = open(path).read().splitlines()
    t = next(i for i in range(len(lines)) if lines[i].startswith("ITEM: TIMESTEP")
             and int(lines[i + 1]) == step)
    start = next(i for i in range(t, len(lines)) if lines[i].startswith("ITEM: " + item)) + 1
    end = next((i for i in range(start, len(lines)) if lines[i].startswith("ITEM: TIMESTEP")),
               len(lines))
    return np.loadtxt(lines[start:end], ndmin=2)


def local_rows(path):
    return last_block(path, "ENTRIES")


def grain_rows(path):
    a = last_block(path, "ATOMS")
    return a[np.argsort(a[:, 0])]


@pytest.fixture(scope="module")
def squeezed(tmp_path_factory, pile10):
    w = tmp_path_factory.mktemp("squeezed")
    restart = str(w / "squeezed.restart")
    rc, out = run_lmp(SQUEEZE.format(data=pile10, ice=ICE_FILE, steps=STEPS, restart=restart),
                      str(w), 1)
    assert rc == 0, out
    return restart


def measure(tmp_path, restart, name, ranks, shift="", run=0):
    """The computes at the end of 'run RUN' (RUN = 0: the restart's state)."""
    w = tmp_path / name
    os.makedirs(w)
    deck = MEASURE.format(restart=restart, ice=ICE_FILE, R=1.1e-6, shift=shift, run=run,
                          every=max(run, 1))
    rc, out = run_lmp(deck, str(w), ranks)
    assert rc == 0, out
    values = [float(x) for x in out.split("VALUES ")[1].split()[:3]]
    # fix ave/time mode vector: a "step rows" line, then "row x y z" rows
    # (one block per step: the last one is the run's last step)
    blocks = []
    for l in open(w / "com.txt"):
        if l.startswith("#"):
            continue
        if len(l.split()) == 2:
            blocks.append([])
        else:
            blocks[-1].append([float(x) for x in l.split()])
    com = np.array(blocks[-1])
    return values, local_rows(str(w / "aggforces.dump")), grain_rows(str(w / "grains.dump")), com


# Steps into a run, not after read_restart: at the end of a step the local
# grains hold their new velocities and ghosts the ones the forces used, so
# a compute that re-evaluated the damping with atom->v would differ here
# between images and rank counts (and from the grains' forces).
IN_RUN = 5


def test_aggregate_forces_match_the_grain_forces_on_ranks_and_images(tmp_path, squeezed):
    (n, stress, outside), rows, grains, com = measure(tmp_path, squeezed, "n1", 1, run=IN_RUN)
    assert n == len(rows) and n >= 4
    # every aggregate pair in grain contact is in the list (the computes'
    # R = 1.1 r_agg), so the identity below is complete
    assert outside == 0
    nagg = int(grains[:, 1].max())
    net = np.zeros((nagg + 1, 3))
    for m in range(1, nagg + 1):
        net[m] = grains[grains[:, 1] == m, 2:5].sum(axis=0)
    from_rows = np.zeros((nagg + 1, 3))
    for r in rows:
        i, j, f = int(r[0]), int(r[1]), r[5:8]
        from_rows[i] += f
        from_rows[j] -= f
    scale = np.abs(net).max()
    assert scale > 0 and np.abs(rows[:, 5:8]).max() > 0.01 * scale
    np.testing.assert_allclose(from_rows[1:], net[1:], rtol=0, atol=1e-9 * scale)
    # F_n is the force's component along the line from J's centre to I's,
    # d_agg long; and a squeezed pile pushes its aggregates apart overall
    centres = com[:, 1:4]          # fix ave/time rows: chunk, x, y, z
    L = 5 * 1e-6
    for r in rows:
        u = centres[int(r[0]) - 1] - centres[int(r[1]) - 1]
        u[:2] -= L * np.round(u[:2] / L)
        assert np.linalg.norm(u) == pytest.approx(r[2], rel=1e-9)
        assert r[8] == pytest.approx(np.dot(r[5:8], u) / r[2], rel=1e-9, abs=1e-12 * scale)
    assert np.sum(rows[:, 8]) > 0 and np.count_nonzero(rows[:, 8]) >= 3
    # the stress sum from the rows: F_z l_z per pair
    branch_z = np.array([centres[int(r[0]) - 1, 2] - centres[int(r[1]) - 1, 2] for r in rows])
    assert stress == pytest.approx(np.sum(rows[:, 7] * branch_z), rel=1e-9)

    # 2 ranks, and the whole pile shifted across the periodic boundaries:
    # the same pairs and forces
    for name, ranks, shift in (("n2", 2, ""),
                               ("shift", 1, "run 0 post no\ndisplace_atoms all move 2.3e-6 1.7e-6 0 units box")):
        (n2, stress2, outside2), rows2, _, _ = measure(tmp_path, squeezed, name, ranks, shift,
                                                       run=IN_RUN)
        assert (n2, outside2) == (n, outside)
        np.testing.assert_array_equal(rows2[:, :2], rows[:, :2])
        np.testing.assert_allclose(rows2[:, 5:9], rows[:, 5:9], rtol=0, atol=1e-9 * scale)
        assert stress2 == pytest.approx(stress, rel=1e-8)


# the squeezed pile in a box twice as tall (written by the fixture), read on
# 2 ranks split in z: the upper rank owns no grain from the start (as
# in.aggregate-forces on a restart file of a squeezed pile), so it has no
# per-grain contact flags
EMPTY_RANK = "processors {procs}\n" + READ_SQUEEZED + """compute chunk all chunk/atom molecule
compute cont all agg/contact chunk {R} forces yes
compute coord all agg/coordination
# thermo invokes both at the run's step (LAMMPS 29Sep2021 refuses a
# compute in a variable between runs otherwise)
thermo_style custom step c_cont[1] c_cont[4] c_coord[1] c_coord[2]
run 0
print "VALUES $(c_cont[1]) $(c_cont[4]:%.17g) $(c_coord[1]:%.17g) $(c_coord[2]:%.17g)"
"""


def test_a_rank_without_grains(tmp_path, squeezed):
    """Both computes' collective checks on a rank that owns nothing: the
    same numbers as on one rank, not a deadlock."""
    values = {}
    for name, ranks, procs in (("n1", 1, "1 1 1"), ("n2", 2, "1 1 2")):
        w = tmp_path / name
        os.makedirs(w)
        deck = EMPTY_RANK.format(procs=procs, restart=squeezed + ".tall", ice=ICE_FILE,
                                 R=1.1e-6)
        rc, out = run_lmp(deck, str(w), ranks, timeout=300)
        assert rc == 0, out
        values[name] = [float(x) for x in out.split("VALUES ")[1].split()[:4]]
    assert values["n1"][0] >= 4
    np.testing.assert_allclose(values["n2"], values["n1"], rtol=1e-9)


def test_friction_left_out_is_said_once(tmp_path, pile10):
    """With tangential wada, compute agg/contact forces yes warns that the
    sliding springs are not in its sums: once, not at every run of a deck
    (the pile deck's three runs printed it three times)."""
    deck = aggregates_preamble(pair="aggjkr tangential wada") + f"""
compute chunk all chunk/atom molecule
compute cont all agg/contact chunk {RAGG} forces yes
thermo_style custom step c_cont[1]
run 0
run 0
run 0
"""
    rc, out = run_lmp(deck.format(data=pile10, ice=ICE_FILE), str(tmp_path), 1)
    assert rc == 0, out
    assert out.count("the sliding springs of 'tangential wada' are left out") == 1, out


@pytest.mark.parametrize("compute", [f"agg/contact chunk {RAGG} forces yes", "agg/coordination"])
def test_computes_need_ghost_molecule_ids(compute):
    """A fix property/atom with 'ghost yes' that does not hold mol does not
    make the molecule IDs of ghosts valid (a check for any fix with 'ghost
    yes' would accept it); the check compares the communicated IDs."""
    from conftest import new_lammps
    lmp = new_lammps()
    lmp.commands_string(BOX.replace("fix prop all property/atom mol ghost yes",
                                    "fix prop all property/atom mol\n"
                                    "fix other all property/atom d_extra ghost yes"))
    c1 = np.array([0.05e-6, 2e-6, 1.5e-6])
    t = add_aggregate(lmp, 1, 1, c1, [(0, 0, 0)])
    # grain 2 of another aggregate touches grain 1 through the periodic boundary
    add_aggregate(lmp, t, 2, c1 + [-1.99e-7, 0, 0], [(0, 0, 0)])
    lmp.commands_string(f"compute chunk all chunk/atom molecule\n"
                        f"compute cont all {compute}\n"
                        "thermo_style custom step c_cont[1]")
    with pytest.raises(Exception) as err:
        lmp.command("run 0")
    lmp.close()
    assert "molecule IDs of ghost atoms" in str(err.value), str(err.value)


def test_rigid_body_rotation():
    """Both aggregates are asymmetric (grains at random offsets, no
    principal axis along x, y or z) and spin about a general axis.
    Aggregate 1 spins rigidly: V_rot and the rigid-body part both give its
    kinetic energy about the centre. Aggregate 2 also vibrates, with a
    velocity field of zero momentum and zero angular momentum about its
    centre: V_rot holds the vibration, the rigid part only the spin."""
    from conftest import new_lammps
    rng = np.random.default_rng(7)
    lmp = new_lammps()
    lmp.commands_string(BOX)
    off1 = rng.uniform(-0.5e-6, 0.5e-6, (9, 3))
    off2 = rng.uniform(-0.5e-6, 0.5e-6, (9, 3))
    w1 = np.array([1.1e6, -0.7e6, 1.9e6])
    w2 = np.array([-0.4e6, 1.3e6, 0.8e6])
    # centres of mass at c1, c2: the offsets about their mean
    off1 -= off1.mean(axis=0)
    off2 -= off2.mean(axis=0)
    # the vibration of aggregate 2: random, less its mean and its rigid part
    u = rng.normal(0.0, 0.6, (9, 3))
    u -= u.mean(axis=0)
    inertia = sum(np.dot(o, o) * np.eye(3) - np.outer(o, o) for o in off2)
    w_u = np.linalg.solve(inertia, sum(np.cross(o, du) for o, du in zip(off2, u)))
    u -= np.cross(w_u, off2)
    assert np.abs(sum(np.cross(o, du) for o, du in zip(off2, u))).max() < 1e-20
    v1 = np.cross(w1, off1)
    v2 = np.cross(w2, off2) + u
    c1 = np.array([1e-6, 1e-6, 1.5e-6])
    c2 = np.array([3e-6, 3e-6, 2.5e-6])
    t = 1
    for off, v in zip(off1, v1):
        t = add_aggregate(lmp, t, 1, c1, [off], tuple(v))
    for off, v in zip(off2, v2):
        t = add_aggregate(lmp, t, 2, c2, [off], tuple(v))
    lmp.commands_string(f"""
        fix walls all wall/aggjkr zlo 0 zhi 4e-6
        compute chunk all chunk/atom molecule
        compute vel all agg/velocity chunk walls {RAGG}
        thermo_style custom step c_vel[2] c_vel[4]
        run 0
        """)
    a = array(lmp, "vel", 2, 3)
    v = compute_vector(lmp, "vel")
    lmp.close()
    # V = r_agg sqrt(K / (I_agg / 2)), I_agg = (2/5) N m r_agg^2
    i_agg = 0.4 * 9 * MASS * RAGG ** 2
    speed = lambda K: RAGG * np.sqrt(K / (0.5 * i_agg))
    K1 = 0.5 * MASS * np.sum(v1 ** 2)
    K2 = 0.5 * MASS * np.sum(v2 ** 2)
    K2_spin = 0.5 * MASS * np.sum(np.cross(w2, off2) ** 2)
    assert K2 > 1.5 * K2_spin            # the vibration is a large part
    assert a[0, 1] == pytest.approx(speed(K1), rel=1e-9)
    assert a[0, 2] == pytest.approx(speed(K1), rel=1e-9)
    assert a[1, 1] == pytest.approx(speed(K2), rel=1e-9)
    assert a[1, 2] == pytest.approx(speed(K2_spin), rel=1e-9)
    assert v[3] == pytest.approx(np.sqrt((a[0, 2] ** 2 + a[1, 2] ** 2) / 2), rel=1e-12)


def test_aggregate_forces_sh_needs_the_runs_restart_files(tmp_path):
    """aggregate-forces.sh on a directory without pile.restart.STEP files
    stops with an error that says what it measures on, instead of writing
    nothing and exiting 0."""
    import subprocess
    from conftest import ROOT
    script = os.path.join(ROOT, "examples", "pile-compression", "aggregate-forces.sh")
    res = subprocess.run([script, str(tmp_path), "12", "1e-5"], capture_output=True, text=True)
    assert res.returncode == 1
    assert "no pile.restart.STEP" in res.stderr and "run.sh" in res.stderr
    assert not (tmp_path / "forces.txt").exists()


@pytest.mark.parametrize("tangential", ["none", "wada"])
def test_forces_of_a_frictional_run_say_they_are_normal_only(tmp_path, pile10, tangential):
    """in.aggregate-forces on a frictional run marks forces.txt (compute
    agg/contact sums the normal contact forces only), and the pile report
    reads the mark; a frictionless run's file carries none."""
    from aggjkr.io import pile_run
    from conftest import POTENTIALS, ROOT
    from test_pile_deck import run_deck
    rc, out = run_deck(tmp_path, np_ranks=1, data=pile10, steps=300, tangential=tangential,
                       dt=2e-11)
    assert rc == 0, out
    deck = os.path.join(ROOT, "examples", "pile-compression", "in.aggregate-forces")
    args = ("-var", "restart", "pile.restart.300", "-var", "ragg", "10", "-var", "tau", "1e-6",
            "-var", "tangential", tangential, "-var", "potentials", POTENTIALS)
    rc, out = run_lmp(open(deck).read(), str(tmp_path), 1, args=args)
    assert rc == 0, out
    table, _ = pile_run.read_forces(str(tmp_path))
    assert len(table["step"]) == 1
    assert pile_run.forces_normal_only(str(tmp_path)) == (tangential == "wada")


# two one-grain aggregates that approach at +-2 m/s: inside the box, across
# its periodic boundary, and on 2 ranks (one grain each)
APPROACH = """
units si
atom_style sphere
atom_modify map array
boundary p p p
{procs}
region box block -5e-7 5e-7 -5e-7 5e-7 -5e-7 5e-7
create_box 1 box
fix mol all property/atom mol ghost yes
create_atoms 1 single {x1} 0 0
create_atoms 1 single {x2} 0 0
set atom 1 mol 1
set atom 2 mol 2
set group all diameter 2e-7
set group all density 917
set atom 1 vx {v1}
set atom 2 vx {v2}
comm_modify vel yes
neighbor 2e-8 bin
pair_style aggjkr
pair_coeff * * {ice} ice
fix nve all nve
timestep 2e-11
compute chunk all chunk/atom molecule
compute cont all agg/contact chunk 1e-7 forces yes
{pair_local}
thermo_style custom step c_cont[1]
dump agg all local 3 agg.dump c_cont[1] c_cont[2] c_cont[6] c_cont[7] c_cont[8]
dump_modify agg format float %.17g
dump grains all custom 3 grains.dump id fx fy fz
dump_modify grains format float %.17g
run 6
"""
PAIR_LOCAL = """compute pl all pair/local dist force
dump pl all local 3 pl.dump c_pl[1] c_pl[2]
dump_modify pl format float %.17g"""


@pytest.mark.parametrize("pair_local", [False, True])
@pytest.mark.parametrize("where", ["inside", "across_boundary", "two_ranks"])
def test_in_run_contact_force_is_what_the_pair_applied(tmp_path, where, pair_local):
    """At a dump step inside a run (step 3 of 6: not the run's last, whose
    velocities are always kept) the local grains already hold their new
    velocities, the ghosts the ones the pair used: compute agg/contact
    forces yes (the steps it announces) and compute pair/local (single(),
    whose steps are not announced: kept at every step) must report the
    force the pair applied, which is grain 1's force here."""
    x, v, procs, ranks = 0.99e-7, 2.0, "", 1
    if where == "across_boundary":     # grain 1 meets grain 2's periodic image
        x, v = 4.01e-7, -2.0
    if where == "two_ranks":
        procs, ranks = "processors 2 1 1", 2
    deck = APPROACH.format(procs=procs, x1=-x, x2=x, v1=v, v2=-v, ice=ICE_FILE,
                           pair_local=PAIR_LOCAL if pair_local else "")
    rc, out = run_lmp(deck, str(tmp_path), ranks)
    assert rc == 0, out
    grains = block_at(str(tmp_path / "grains.dump"), "ATOMS", 3)
    f1 = grains[np.argsort(grains[:, 0])][0, 1:4]
    assert abs(f1[0]) > 1e-8 and abs(f1[1]) < 1e-20
    agg = block_at(str(tmp_path / "agg.dump"), "ENTRIES", 3)
    assert agg.shape[0] == 1 and tuple(agg[0, :2]) == (1, 2)
    np.testing.assert_allclose(agg[0, 2:5], f1, rtol=1e-12, atol=1e-12 * abs(f1[0]))
    # compute pair/local: the distance, and the force's magnitude (positive:
    # repulsive, here the grains are pushed apart)
    if not pair_local:
        return
    pl = block_at(str(tmp_path / "pl.dump"), "ENTRIES", 3)
    assert pl.shape[0] == 1 and pl[0, 0] == pytest.approx(2e-7, rel=0.02)
    assert pl[0, 1] == pytest.approx(abs(f1[0]), rel=1e-12)


def test_in_run_contact_force_under_fix_deform_remap_v(tmp_path):
    """The same check in a box sheared at xy erate 1e7 /s with remap v: a
    ghost that crosses the y boundary carries the box's shear velocity
    (10 m/s in x here), and the contact's normal has an x part, so a kept
    ghost velocity without that shift would change the damping force."""
    deck = (APPROACH.replace("region box block -5e-7 5e-7 -5e-7 5e-7 -5e-7 5e-7",
                             "region box prism -5e-7 5e-7 -5e-7 5e-7 -5e-7 5e-7 0 0 0")
            .replace("create_atoms 1 single {x1} 0 0", "create_atoms 1 single -0.4e-7 -4.1e-7 0")
            .replace("create_atoms 1 single {x2} 0 0", "create_atoms 1 single 0.4e-7 4.1e-7 0")
            .replace("set atom 1 vx {v1}", "set atom 1 vy -2")
            .replace("set atom 2 vx {v2}", "set atom 2 vy 2")
            .replace("fix nve all nve", "fix nve all nve\nfix shear all deform 1 xy erate 1e7 remap v"))
    rc, out = run_lmp(deck.format(procs="", ice=ICE_FILE, pair_local=""), str(tmp_path), 1)
    assert rc == 0, out
    grains = block_at(str(tmp_path / "grains.dump"), "ATOMS", 3)
    f1 = grains[np.argsort(grains[:, 0])][0, 1:4]
    # the normal runs from grain 1 to grain 2's image below it: (0.8, 1.8)/|.|
    assert abs(f1[0]) > 1e-9 and abs(f1[1]) > 1e-9
    agg = block_at(str(tmp_path / "agg.dump"), "ENTRIES", 3)
    assert agg.shape[0] == 1 and tuple(agg[0, :2]) == (1, 2)
    np.testing.assert_allclose(agg[0, 2:5], f1, rtol=1e-12, atol=1e-12 * np.abs(f1).max())
