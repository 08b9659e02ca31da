# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""pair_style aggjkr tangential wada (doc/model.rst section 8): the sliding,
rolling and twisting springs of Wada et al. (2007) against their analytic
laws, the conservation of momentum and angular momentum, and the same
trajectory on any number of ranks, newton setting, thread count and across
a restart. The expected values are computed here from the material
constants (E, nu, gamma, r, xi_r_crit), not by the package."""
import os
import subprocess

import numpy as np
import pytest

from conftest import (BIN, ICE_FILE, ICE_PAIR, R_GRAIN, aggregates_preamble, force_on, grain_box,
                      new_lammps, read_state, run_lmp)

E, NU, GAMMA, ROLL_CRIT = 7e9, 0.25, 0.1, 8e-10
RSTAR = R_GRAIN / 2
A0, FC, D0 = ICE_PAIR.a0, ICE_PAIR.Fc, ICE_PAIR.delta0
G_STAR = 1.0 / (2 * 2 * (2 - NU) * (1 + NU) / E)   # two bodies of one material
K_SLIDE = 8 * G_STAR * A0
SLIDE_CRIT = (2 - NU) / (16 * np.pi) * A0
K_ROLL = 4 * FC                 # at a = a0
# twisting: a bonded punch on a half-space has (16/3) G a^3 (Johnson 1985,
# section 3.9); two like grains twist in series, each by half the angle
G_SHEAR = E / (2 * (1 + NU))
K_TWIST = 16.0 / 3.0 * (G_SHEAR / 2) * A0 ** 3
TWIST_CRIT = 1 / (16 * np.pi)
DT = 1e-11
# two grains at their equilibrium compression along x
D_EQ = 2 * R_GRAIN - D0


def spun_pair(lmp, moves):
    """Two grains at equilibrium, each driven by fix move (a list of two
    move arguments), with the work the drivers do against the contact
    available as the running sum of the power -(tau . omega) summed over
    both grains."""
    lmp.commands_string(grain_box(grains=((0, 0, 0), (D_EQ, 0, 0))))
    lmp.commands_string(f"""
pair_style aggjkr tangential wada
pair_coeff * * {ICE_FILE} ice
compute jkr all pair aggjkr
group g1 id 1
group g2 id 2
fix m1 g1 move {moves[0]}
fix m2 g2 move {moves[1]}
compute spin all property/atom tqx tqy tqz omegax omegay omegaz
variable power atom -(c_spin[1]*c_spin[4]+c_spin[2]*c_spin[5]+c_spin[3]*c_spin[6])
compute power all reduce sum v_power
thermo_style custom step c_power c_jkr[6]
""")


def run_chunks(lmp, chunks, steps):
    """Run chunks x steps; per chunk: work done so far (rectangle rule of
    the power at every step), torque and force on grain 1, slip energy."""
    from lammps import LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR, LMP_TYPE_VECTOR
    work, rows = 0.0, []
    for _ in range(chunks):
        lmp.command(f"fix work all ave/time 1 {steps} {steps} c_power")
        lmp.command(f"run {steps} post no")
        work += lmp.numpy.extract_fix("work", LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR) * steps * DT
        lmp.command("unfix work")
        tq = np.array(lmp.numpy.extract_atom("torque")[0])
        slip = lmp.numpy.extract_compute("jkr", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR)[5]
        rows.append((work, tq, force_on(lmp, 1), float(slip)))
    return rows


def test_sliding_spring_and_slip():
    """Both grains turn the same way about z with their centres fixed: the
    contact points slide past each other at r omega, with no rolling or
    twisting. The force is k_s zeta up to zeta_crit, then stays there, and
    each further unit of slip dissipates k_s zeta_crit."""
    lmp = new_lammps()
    period = 1e-5
    spun_pair(lmp, [f"rotate 0 0 0 0 0 1 {period}", f"rotate {D_EQ} 0 0 0 0 1 {period}"])
    steps = 50
    rows = run_chunks(lmp, 40, steps)
    slip_speed = D_EQ * 2 * np.pi / period
    limit = K_SLIDE * SLIDE_CRIT
    for k, (work, tq, f, slip) in enumerate(rows):
        s = slip_speed * (k + 1) * steps * DT
        tangential = np.hypot(f[1], f[2])
        expected = K_SLIDE * min(s, SLIDE_CRIT)
        if abs(s - SLIDE_CRIT) > 2 * slip_speed * DT:
            assert tangential == pytest.approx(expected, rel=1e-9), (k, s / SLIDE_CRIT)
        # torque on grain 1: its lever (r/2 here) times the force
        assert abs(tq[2]) == pytest.approx(0.5 * D_EQ * tangential, rel=1e-12)
    assert rows[-1][2][1] < 0          # the force on grain 1 opposes its contact's motion
    s_end = slip_speed * 40 * steps * DT
    assert s_end > 5 * SLIDE_CRIT
    # energy: the drivers' work, and the slip energy the pair reports
    work_end, slip_end = rows[-1][0], rows[-1][3]
    assert work_end == pytest.approx(limit * (s_end - SLIDE_CRIT / 2), rel=2e-3)
    assert slip_end == pytest.approx(limit * (s_end - SLIDE_CRIT), rel=1e-6)
    # dissipation per unit slip length: the slope between two late chunks
    ds = slip_speed * 10 * steps * DT
    assert (rows[-1][3] - rows[-11][3]) / ds == pytest.approx(limit, rel=1e-9)
    lmp.close()


def test_rolling_energy():
    """The grains turn in opposite senses about z (like gears), so their
    contact points move together: pure rolling. Rolled quasi-statically by
    90 degrees relative to each other, the work is Wada et al.'s E_roll =
    6 pi^2 gamma R* xi_crit less half the elastic part, within 1%; the
    torque saturates at k_r xi_crit = 4 Fc xi_crit."""
    lmp = new_lammps()
    period = 8e-6
    spun_pair(lmp, [f"rotate 0 0 0 0 0 1 {period}", f"rotate {D_EQ} 0 0 0 0 -1 {period}"])
    # relative rotation rate 2 omega; 90 degrees after period / 8
    steps = 100
    chunks = int(round(period / 8 / DT / steps))
    rows = run_chunks(lmp, chunks, steps)
    work, tq, f, slip = rows[-1]
    e_roll = 6 * np.pi ** 2 * GAMMA * RSTAR * ROLL_CRIT
    assert work == pytest.approx(e_roll, rel=1e-2)
    # exactly: M_crit (pi/2 - theta_crit/2), theta_crit = xi_crit / R*
    m_crit = K_ROLL * ROLL_CRIT
    assert work == pytest.approx(m_crit * (np.pi / 2 - ROLL_CRIT / RSTAR / 2), rel=1e-3)
    assert slip == pytest.approx(m_crit * (np.pi / 2 - ROLL_CRIT / RSTAR), rel=1e-3)
    assert tq[2] == pytest.approx(-m_crit, rel=1e-9)      # resists the turn of grain 1
    assert np.abs(f).max() < 1e-6 * FC                    # no sliding force: rolling only
    # below the limit the torque is k_r xi with xi = R* x relative angle
    lmp2 = new_lammps()
    spun_pair(lmp2, [f"rotate 0 0 0 0 0 1 {period}", f"rotate {D_EQ} 0 0 0 0 -1 {period}"])
    early = run_chunks(lmp2, 1, 20)[0]
    angle = 2 * (2 * np.pi / period) * 20 * DT
    assert RSTAR * angle < ROLL_CRIT
    assert early[1][2] == pytest.approx(-K_ROLL * RSTAR * angle, rel=1e-9)
    lmp.close()
    lmp2.close()


def test_twisting_spring_and_limit():
    """Grain 1 turns about the contact normal (x), grain 2 is held: the
    torque is k_t phi, k_t = (16/3) (G/2) a^3 at a = a0, up to phi_crit =
    1/(16 pi), then stays there."""
    lmp = new_lammps()
    period = 2e-6
    spun_pair(lmp, [f"rotate 0 0 0 1 0 0 {period}", "linear 0 0 0"])
    steps = 50
    rows = run_chunks(lmp, 60, steps)
    omega = 2 * np.pi / period
    for k, (work, tq, f, slip) in enumerate(rows):
        phi = omega * (k + 1) * steps * DT
        if abs(phi - TWIST_CRIT) > 2 * omega * DT:
            assert tq[0] == pytest.approx(-K_TWIST * min(phi, TWIST_CRIT), rel=1e-9), k
        assert abs(tq[1]) + abs(tq[2]) < 1e-9 * abs(tq[0])
    assert omega * 60 * steps * DT > 2 * TWIST_CRIT
    lmp.close()


# ---------------------------------------------------------------------------
# an aggregate of grains that translate and rotate

AGGREGATE_DECK = aggregates_preamble(
    boundary="{boundary}", pair="{pair} tangential wada", read_args=" extra/atom/types 0",
    after_read="change_box all x final -2e-6 2e-6 y final -2e-6 2e-6 z final -2e-6 2e-6\n"
               "newton {newton} on\n") + """
neigh_modify delay 0 every 1 check yes
velocity all create 1e5 4928 dist gaussian
variable spinx atom 4e8*sin(1.7*id)
variable spiny atom 4e8*cos(2.3*id)
variable spinz atom 4e8*sin(0.9*id+1)
set group all omega v_spinx v_spiny v_spinz
timestep 1e-11
fix nve all nve/sphere
compute jkr all pair aggjkr
thermo_style custom step pe ke c_jkr[1] c_jkr[2] c_jkr[3] c_jkr[6]
thermo_modify format float %.16g
thermo 100
"""
DUMP = ("write_dump all custom final.dump id x y z vx vy vz omegax omegay omegaz "
        "modify format float %.17g\n")


@pytest.fixture(scope="module")
def aggregate(tmp_path_factory):
    d = tmp_path_factory.mktemp("aggfr")
    out = str(d / "cpe10.data")
    subprocess.run([os.path.join(BIN, "aggjkr-build"), "cpe", "--r-agg", "10", "--seed", "3",
                    "--out", out], check=True, capture_output=True)
    return out


def run_aggregate(workdir, data, steps, np_ranks=1, newton="on", pair="aggjkr", args=(),
                  restart_at=None, boundary="p p p"):
    deck = AGGREGATE_DECK.format(data=data, newton=newton, pair=pair, ice=ICE_FILE,
                                 boundary=boundary)
    if restart_at is None:
        deck += f"run {steps}\n"
    else:
        deck += (f"run {restart_at}\nwrite_restart half.restart\nclear\n"
                 f"read_restart half.restart\npair_style {pair} tangential wada\n"
                 f"pair_coeff * * {ICE_FILE} ice\nneighbor 2e-8 bin\n"
                 "neigh_modify delay 0 every 1 check yes\ntimestep 1e-11\n"
                 "fix nve all nve/sphere\ncompute jkr all pair aggjkr\n"
                 f"run {steps - restart_at}\n")
    deck += DUMP
    os.makedirs(workdir, exist_ok=True)
    rc, out = run_lmp(deck, str(workdir), np_ranks, args)
    assert rc == 0, out
    return read_state(os.path.join(workdir, "final.dump")), out


def assert_same_state(a, b, rtol):
    assert np.array_equal(a[:, 0], b[:, 0])
    for cols, name in ((slice(1, 4), "positions"), (slice(4, 7), "velocities"),
                       (slice(7, 10), "angular velocities")):
        scale = np.abs(a[:, cols]).max()
        diff = np.abs(a[:, cols] - b[:, cols]).max() / scale
        print(f"{name}: max relative difference {diff:.2e}")
        # velocities are differences of nearly equal positions: looser
        assert diff < (rtol if name == "positions" else rtol * 1e3), name


def test_aggregate_conserves_momentum_and_angular_momentum(tmp_path, aggregate):
    """Contact forces and torques are internal: the total momentum and the
    angular momentum sum of m x cross v + I omega stay as they were, to
    round-off, on a ~500-grain aggregate in an open box."""
    deck = AGGREGATE_DECK.format(data=aggregate, newton="on", pair="aggjkr", ice=ICE_FILE,
                                 boundary="f f f")
    deck += ("run 0\n" + DUMP.replace("final.dump", "start.dump") +
             "run 2000\n" + DUMP)
    rc, out = run_lmp(deck, str(tmp_path))
    assert rc == 0, out
    assert "Lost atoms" not in out
    mass = 1000.0 * 4.0 / 3.0 * np.pi * R_GRAIN ** 3
    inertia = 0.4 * mass * R_GRAIN ** 2
    totals = []
    for name in ("start.dump", "final.dump"):
        s = read_state(os.path.join(tmp_path, name))
        x, v, w = s[:, 1:4], s[:, 4:7], s[:, 7:10]
        totals.append((mass * v.sum(axis=0),
                       (mass * np.cross(x, v) + inertia * w).sum(axis=0),
                       mass * np.abs(v).sum(), inertia * np.abs(w).sum() +
                       mass * np.abs(np.cross(x, v)).sum()))
    (p0, l0, p_scale, l_scale), (p1, l1, _, _) = totals
    # and the contacts did act: sliding, rolling and twisting slipped
    slips = [float(l.split()[-1]) for l in out.splitlines()
             if l.strip() and l.split()[0] == "2000"]
    assert slips and slips[-1] > 0
    assert np.abs(p1 - p0).max() < 1e-12 * p_scale, (p1 - p0) / p_scale
    assert np.abs(l1 - l0).max() < 1e-12 * l_scale, (l1 - l0) / l_scale


def test_same_trajectory_on_ranks_newton_threads_and_restart(tmp_path, aggregate):
    """The same 300 steps serially, on 2 ranks, with newton off, with the
    /omp style on 2 threads, and with a restart in the middle."""
    serial, _ = run_aggregate(tmp_path / "serial", aggregate, 300)
    for name, kw in [("mpi", dict(np_ranks=2)), ("newton_off", dict(newton="off")),
                     ("mpi_newton_off", dict(np_ranks=2, newton="off"))]:
        other, _ = run_aggregate(tmp_path / name, aggregate, 300, **kw)
        print(name)
        assert_same_state(serial, other, 1e-9)
    # the springs are history: a restart must carry them on exactly; the
    # run's setup re-evaluates the damping at full-step velocities (pair
    # aggjkr's restart tests), so compare with the same two runs unbroken
    deck = AGGREGATE_DECK.format(data=aggregate, newton="on", pair="aggjkr", ice=ICE_FILE,
                                 boundary="p p p") + "run 150\nrun 150\n" + DUMP
    rc, out = run_lmp(deck, str(tmp_path))
    assert rc == 0, out
    two_runs = read_state(os.path.join(tmp_path, "final.dump"))
    restarted, _ = run_aggregate(tmp_path / "restart", aggregate, 300, restart_at=150)
    assert_same_state(two_runs, restarted, 1e-12)


def test_threads_match_plain_style(tmp_path, aggregate):
    """pair aggjkr/omp (-sf omp) on 2 threads against the plain style."""
    plain, _ = run_aggregate(tmp_path / "plain", aggregate, 300)
    threaded, out = run_aggregate(tmp_path / "omp", aggregate, 300,
                                  args=("-sf", "omp", "-pk", "omp", "2"))
    assert "x 2 OpenMP threads" in out
    assert_same_state(plain, threaded, 1e-9)


def test_frictionless_mode_has_no_torques(lmp):
    """The default keeps the torque-free model: grains in contact get no
    torque and do not need rotation."""
    lmp.commands_string(grain_box(grains=((0, 0, 0), (D_EQ, 0, 0))))
    lmp.commands_string(f"pair_style aggjkr\npair_coeff * * {ICE_FILE} ice\n"
                        "set atom 2 omega 1e8 0 3e8\nvelocity all set 0 1 0 sum yes\nrun 0")
    assert np.abs(lmp.numpy.extract_atom("torque")).max() == 0.0


BAD = """
units si
atom_style {style}
region box block -5e-7 5e-7 -5e-7 5e-7 -5e-7 5e-7
create_box 1 box
create_atoms 1 single 0 0 0
create_atoms 1 single 1.99e-7 0 0
{extra}
comm_modify vel yes
neighbor 2e-8 bin
pair_style aggjkr {settings}
pair_coeff {coeff}
run 0
"""


# grains of 0.1 um (atom_style sphere's default diameter is 1 m in SI units)
SIZED = "set group all diameter 2e-7\nset group all density 1000"


@pytest.mark.parametrize("style,extra,settings,coeff,needle", [
    # atom_style atomic has neither radius nor omega: the radius check comes first
    ("atomic", "mass 1 4e-18", "tangential wada", "* * {ice} ice", "atom_style sphere"),
    ("sphere", SIZED, "tangential wada", "1 1 7e9 0.25 0.1 0.7", "xi_r_crit"),
    # 0 is 'none given', which tangential wada cannot use
    ("sphere", SIZED, "tangential wada", "1 1 7e9 0.25 0.1 0.7 0", "xi_r_crit = 0 must be > 0"),
    ("sphere", SIZED, "tangential wada", "1 1 7e9 0.25 0.1 0.7 -8e-10", "must be >= 0"),
    # finite, but past the grains' size (the geometric mean of 1e300 overflows)
    ("sphere", SIZED, "tangential wada", "1 1 7e9 0.25 0.1 0.7 1e-6", "> reduced radius"),
    ("sphere", SIZED, "tangential wada", "1 1 7e9 0.25 0.1 0.7 1e300", "> reduced radius"),
    ("sphere", SIZED, "tangential wada", "1 1 7e9 0.6 0.1 0.7 8e-10", "Poisson ratio"),
    ("sphere", SIZED, "tangential coulomb", "* * {ice} ice", "unknown tangential model"),
    ("sphere", SIZED, "tangential", "* * {ice} ice", "tangential needs a model"),
    ("sphere", SIZED, "tangential wada", "* * {noroll} ice", "xi_r_crit"),
])
def test_bad_input(tmp_path, style, extra, settings, coeff, needle):
    noroll = tmp_path / "noroll.aggjkr"
    noroll.write_text("# UNITS: si\nice 7.0e9 0.25 0.1 0.7168\n")
    lmp = new_lammps()
    with pytest.raises(Exception) as err:
        lmp.commands_string(BAD.format(style=style, extra=extra, settings=settings,
                                       coeff=coeff.format(ice=ICE_FILE, noroll=noroll)))
    lmp.close()
    assert needle in str(err.value), str(err.value)


def test_rotation_not_integrated_warns(tmp_path):
    grains = "set group all diameter 2e-7\nset group all density 1000\ntimestep 1e-11\n"
    deck = BAD.format(style="sphere", extra=grains + "fix nve all nve", settings="tangential wada",
                      coeff=f"* * {ICE_FILE} ice")
    rc, out = run_lmp(deck, str(tmp_path))
    assert rc == 0, out
    assert "use fix nve/sphere" in out
    deck = deck.replace("fix nve all nve", "fix nve all nve/sphere")
    rc, out = run_lmp(deck, str(tmp_path))
    assert rc == 0 and "use fix nve/sphere" not in out, out


def test_model_cannot_change_at_a_restart(tmp_path, aggregate):
    deck = AGGREGATE_DECK.format(data=aggregate, newton="on", pair="aggjkr", ice=ICE_FILE,
                                 boundary="p p p")
    deck += ("run 10\nwrite_restart fr.restart\nclear\nread_restart fr.restart\n"
             f"pair_style aggjkr\npair_coeff * * {ICE_FILE} ice\nfix nve all nve/sphere\n"
             "run 10\n")
    rc, out = run_lmp(deck, str(tmp_path))
    assert rc != 0
    assert "cannot change model at a restart" in out, out


# ---------------------------------------------------------------------------
# fix wall/aggjkr with the same springs: a flat wall of the grain's
# material, R* = r, the lever from the grain's centre to the wall r - delta

WALL = ICE_PAIR.wall(R_GRAIN, E, NU, GAMMA, 0.7168)
G_WALL = G_STAR                       # the wall is of the grain's material
K_SLIDE_WALL = 8 * G_WALL * WALL.a0
SLIDE_CRIT_WALL = (2 - NU) / (16 * np.pi) * WALL.a0
K_TWIST_WALL = 16.0 / 3.0 * (G_SHEAR / 2) * WALL.a0 ** 3   # grain and wall in series


def grain_on_wall(lmp, move, tangential=""):
    """One grain at its equilibrium compression on the bottom wall, driven by fix move."""
    z = R_GRAIN - WALL.delta0
    lmp.commands_string(grain_box("p p f", (0, 1e-6), ((0, 0, z),)))
    lmp.commands_string(f"""
pair_style aggjkr tangential wada
pair_coeff * * {ICE_FILE} ice
fix walls all wall/aggjkr zlo 0 zhi 9e-7 squeeze none {tangential}
fix m all move {move.format(z=z)}
thermo_style custom step f_walls[16]
""")


def test_wall_sliding_spring_and_limit():
    lmp = new_lammps()
    speed = 0.2                       # m/s along x: 2e-12 m per step
    grain_on_wall(lmp, f"linear {speed} 0 0")
    for k in range(1, 41):
        lmp.command("run 50 post no")
        f = force_on(lmp, 1)
        u = speed * k * 50 * DT
        if abs(u - SLIDE_CRIT_WALL) > 2 * speed * DT:
            assert -f[0] == pytest.approx(K_SLIDE_WALL * min(u, SLIDE_CRIT_WALL), rel=1e-9), k
        assert abs(f[1]) < 1e-12 * abs(f[0])
        # the force acts at the contact point, d = r - delta0 below the
        # centre: torque (0, 0, -d) x (fx, 0, 0) = (0, -d fx, 0)
        tq = np.array(lmp.numpy.extract_atom("torque")[0])
        assert tq[1] == pytest.approx(-(R_GRAIN - WALL.delta0) * f[0], rel=1e-12)
    assert speed * 40 * 50 * DT > 3 * SLIDE_CRIT_WALL
    from conftest import fix_vector
    slip = fix_vector(lmp, "walls", 16)[15]
    limit = K_SLIDE_WALL * SLIDE_CRIT_WALL
    assert slip == pytest.approx(limit * (speed * 40 * 50 * DT - SLIDE_CRIT_WALL), rel=1e-6)
    lmp.close()


def test_wall_twisting_spring_and_limit():
    lmp = new_lammps()
    period = 2e-6
    grain_on_wall(lmp, "rotate 0 0 {z} 0 0 1 " + str(period))
    omega = 2 * np.pi / period
    for k in range(1, 61):
        lmp.command("run 50 post no")
        phi = omega * k * 50 * DT
        tq = np.array(lmp.numpy.extract_atom("torque")[0])
        if abs(phi - TWIST_CRIT) > 2 * omega * DT:
            assert tq[2] == pytest.approx(-K_TWIST_WALL * min(phi, TWIST_CRIT), rel=1e-9), k
    assert omega * 60 * 50 * DT > 2 * TWIST_CRIT
    lmp.close()


def test_wall_follows_the_pair_and_can_be_frictionless():
    # the walls take the pair's tangential model unless told otherwise
    for tangential, expect_force in (("", True), ("tangential none", False)):
        lmp = new_lammps()
        grain_on_wall(lmp, "linear 0.05 0 0", tangential)
        lmp.command("run 100 post no")
        assert (abs(force_on(lmp, 1)[0]) > 0) == expect_force, tangential
        lmp.close()


SQUEEZE_DECK = aggregates_preamble(
    pair="aggjkr tangential wada",
    after_read="change_box all x final -2e-6 2e-6 y final -2e-6 2e-6 z final -9.43e-7 9.43e-7\n"
               "newton {newton} on\n") + """
neigh_modify delay 0 every 1 check yes
# the outermost grains (centres at +-8.442e-7) touch both walls at the start
fix walls all wall/aggjkr zlo -9.43e-7 zhi 9.43e-7 squeeze exp 1e-6
velocity all create 1e5 4928 dist gaussian
timestep 1e-11
fix nve all nve/sphere
compute jkr all pair aggjkr
thermo_style custom step f_walls[1] f_walls[2] c_jkr[1] c_jkr[6] f_walls[16]
thermo_modify format float %.16g
thermo 200
"""


def run_squeeze(workdir, data, np_ranks=1, newton="on", restart_at=None, steps=1200, args=()):
    deck = SQUEEZE_DECK.format(data=data, ice=ICE_FILE, newton=newton)
    if restart_at is None:
        deck += f"run {restart_at or steps // 2}\nrun {steps - steps // 2}\n"
    else:
        deck += (f"run {restart_at}\nwrite_restart sq.restart\nclear\nread_restart sq.restart\n"
                 f"pair_style aggjkr tangential wada\npair_coeff * * {ICE_FILE} ice\n"
                 "neighbor 2e-8 bin\nneigh_modify delay 0 every 1 check yes\n"
                 "fix walls all wall/aggjkr zlo -9.43e-7 zhi 9.43e-7 squeeze exp 1e-6 "
                 "resume yes\ntimestep 1e-11\nfix nve all nve/sphere\n"
                 "compute jkr all pair aggjkr\n"
                 "thermo_style custom step f_walls[1] f_walls[2] c_jkr[1] c_jkr[6] f_walls[16]\n"
                 "thermo_modify format float %.16g\n"
                 f"run {steps - restart_at}\n")
    deck += DUMP
    os.makedirs(workdir, exist_ok=True)
    rc, out = run_lmp(deck, str(workdir), np_ranks, args)
    assert rc == 0, out
    last = [l.split() for l in out.splitlines() if l.strip().startswith(str(steps) + " ")][-1]
    return read_state(os.path.join(workdir, "final.dump")), [float(w) for w in last[1:]]


def test_squeezed_aggregate_with_wall_friction_on_ranks_and_restart(tmp_path, aggregate):
    """A frictional aggregate squeezed between frictional walls: the walls
    hold it by friction (slip at the walls is counted), and the run is the
    same on 2 ranks, with newton off, on 2 threads (pair aggjkr/omp and fix
    wall/aggjkr/omp), and across a restart."""
    serial, values = run_squeeze(tmp_path / "serial", aggregate)
    assert values[0] > 0 and values[1] > 0 and values[4] > 0   # both walls press; walls slipped
    for name, kw in [("mpi", dict(np_ranks=2)), ("newton_off", dict(newton="off")),
                     ("omp", dict(args=("-sf", "omp", "-pk", "omp", "2")))]:
        other, other_values = run_squeeze(tmp_path / name, aggregate, **kw)
        print(name)
        assert_same_state(serial, other, 1e-9)
        assert other_values[4] == pytest.approx(values[4], rel=1e-9)
    restarted, rvalues = run_squeeze(tmp_path / "restart", aggregate, restart_at=600)
    assert_same_state(serial, restarted, 1e-12)
    assert rvalues[4] == pytest.approx(values[4], rel=1e-12)


def test_energy_balance_with_friction(tmp_path, aggregate):
    """Squeezed with friction in grains and walls, the energy put in (the
    walls' work, and what the rolling and twisting springs gain as contacts
    grow: k_r and k_t depend on a) equals kinetic (translation and
    rotation) plus potential energy (JKR and springs) plus what damping,
    breaks and slip dissipated, to the same 5e-4 of the wall work as the
    frictionless balance (test_wall_aggjkr.py). Without the stiffening
    term this squeeze misses by 0.13% of the work (measured), dt 1e-11 and
    5e-12 alike: it is the model's, not the integrator's."""
    deck = SQUEEZE_DECK.format(data=aggregate, ice=ICE_FILE, newton="on")
    deck = deck.replace("velocity all create 1e5 4928 dist gaussian\n", "")
    deck += """fix_modify walls energy yes
compute rot all erotate/sphere
variable lost equal c_jkr[4]+c_jkr[5]+c_jkr[6]+f_walls[12]+f_walls[13]+f_walls[16]
variable work equal f_walls[9]+f_walls[10]+c_jkr[7]+f_walls[17]
thermo_style custom step ke c_rot pe v_lost v_work c_jkr[6] f_walls[16]
thermo_modify format float %.16g
thermo 500
run 4000
"""
    rc, out = run_lmp(deck, str(tmp_path))
    assert rc == 0, out
    rows = []
    for line in out.splitlines():
        words = line.split()
        try:
            if len(words) == 8 and words[0].isdigit():
                rows.append([float(w) for w in words])
        except ValueError:
            continue
    e0 = sum(rows[0][1:5]) - rows[0][5]
    work = rows[-1][5]
    assert work > 0 and rows[-1][6] > 0 and rows[-1][7] > 0   # both kinds of slip happened
    for r in rows:
        balance = sum(r[1:5]) - r[5] - e0
        assert abs(balance) < 5e-4 * work, (r[0], balance / work)
