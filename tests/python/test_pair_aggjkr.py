# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""pair_style aggjkr (doc/model.rst section 2): force law, hysteresis, energy
bookkeeping, restarts, MPI, agreement with LAMMPS's pair granular, bad input."""
import os

import numpy as np
import pytest

from aggjkr.physics import jkr
from conftest import (BIN, ICE_FILE, ICE_PAIR, MASS, R_GRAIN, force_on, jkr_stat, needs_lammps,
                      new_lammps, place, read_state, roots_force, run_lmp, two_grains)

D0, FC = ICE_PAIR.delta0, ICE_PAIR.Fc


def reference_force(s):
    return roots_force(ICE_PAIR, s)


def test_force_along_the_branch(lmp):
    two_grains(lmp)
    assert place(lmp, 0.5) != 0.0      # touch: contact forms
    for s in [3.0, 1.5, 1.0, 0.5, 0.0, -0.2, -0.4, -0.6, -0.8, -0.82]:
        f = place(lmp, s)
        ref = reference_force(s)
        assert abs(f - ref) <= 1e-10 * FC, (s, f, ref)
    # past delta_c: broken, zero force, counted
    assert place(lmp, -0.83) == 0.0
    assert jkr_stat(lmp, 3) == 1.0


def test_no_force_before_touch(lmp):
    two_grains(lmp)
    for s in [-2.0, -0.8, -0.4, -0.01]:
        assert place(lmp, s) == 0.0
        assert jkr_stat(lmp, 1) == 0.0
    assert place(lmp, 0.0) == pytest.approx(-8.0 / 9.0 * FC, rel=1e-9)   # forms at touch


@needs_lammps(20230802, "stock pair granular jkr without tangential history")
def test_stock_granular_lets_go_earlier():
    """Stock JKR ends at the force-controlled pull-off (delta = -0.397 delta0);
    ours keeps the contact to delta_c = -0.825 delta0."""
    eta = 0.7168 / (MASS / 2)
    forces = {}
    for style, coeff in [
        ("aggjkr", f"pair_coeff * * {ICE_FILE} ice"),
        ("granular", f"pair_coeff * * jkr 7e9 {eta} 0.25 0.1 damping viscoelastic "
                     "tangential linear_nohistory 0 0"),
    ]:
        lmp = new_lammps()
        two_grains(lmp, style, coeff)
        place(lmp, 0.5)
        forces[style] = [place(lmp, s) for s in (-0.3, -0.6)]
        lmp.close()
    assert forces["granular"][0] == pytest.approx(forces["aggjkr"][0], rel=1e-10)
    assert forces["granular"][1] == 0.0
    assert forces["aggjkr"][1] == pytest.approx(reference_force(-0.6), rel=1e-10)


def test_quasistatic_pull_off_work(lmp):
    two_grains(lmp)
    place(lmp, 1.0)
    s = np.linspace(1.0, -0.9, 1901)
    f = np.array([place(lmp, si) for si in s])
    inside = f != 0.0
    # contact held down to delta_c, then gone
    assert s[inside].min() == pytest.approx(-0.825, abs=1.5e-3)
    assert np.all(f[s < -0.826] == 0.0)
    # work done against the contact from delta0 to the break (force on 2 is
    # +F along x; pulling = decreasing delta), trapezoid in delta
    work = np.trapz(f[inside], s[inside] * D0)
    assert work / (FC * D0) == pytest.approx(1.2734, rel=0.01)


def oscillating_pair(lmp, damping, s0, steps, dt=1e-11):
    two_grains(lmp, coeff=f"pair_coeff 1 1 7e9 0.25 0.1 {damping}")
    place(lmp, 0.5)
    lmp.command(f"set atom 2 x {2 * R_GRAIN - s0 * D0:.17g}")
    lmp.commands_string(f"""
        timestep {dt}
        fix nve all nve
        variable etot equal ke+pe+c_jkr[4]+c_jkr[5]
        thermo_style custom step pe ke c_jkr[1] c_jkr[4] c_jkr[5] v_etot
        thermo_modify norm no
        """)
    e = []
    for _ in range(steps // 100):
        lmp.command("run 100")
        e.append((lmp.get_thermo("ke"), lmp.get_thermo("pe"), jkr_stat(lmp, 4),
                  lmp.extract_variable("etot")))
    return np.array(e)


def test_energy_conserved_without_damping(lmp):
    e = oscillating_pair(lmp, 0.0, 1.5, 20000)
    swing = e[:, 0].max()                       # kinetic energy of the oscillation
    drift = np.abs(e[:, 3] - e[0, 3]).max()
    print(f"energy drift without damping, dt = 1e-11 s: {drift / swing:.2e} of the swing")
    assert swing > 0.1 * FC * D0
    assert drift < 1e-3 * swing


def test_damping_energy_is_what_the_pair_reports(lmp):
    e = oscillating_pair(lmp, 0.7168, 1.5, 20000)
    dissipated = e[-1, 2]
    # damping ratio about 0.4: after 20000 steps (160 periods) the pair rests
    # at delta0, so damping took all the energy between U(1.5 delta0) and
    # U(delta0), from the numpy JKR energy (independent of the C++ code)
    released = (jkr.energy_ratio(jkr.contact_radius_ratio(1.5)) - jkr.energy_ratio(1.0)) * FC * D0
    assert e[-1, 0] < 1e-6 * released                 # at rest
    assert dissipated == pytest.approx(released, rel=1e-3)
    # kinetic + pair energy + dissipated stays constant
    assert np.abs(e[:, 3] - e[0, 3]).max() < 2e-3 * dissipated


def test_break_energy_accounted(lmp):
    two_grains(lmp, coeff="pair_coeff 1 1 7e9 0.25 0.1 0.0")
    place(lmp, 1.0)
    lmp.commands_string("""
        velocity all set 0 0 0
        set atom 2 vx 5.0
        set atom 1 vx -5.0
        timestep 1e-11
        fix nve all nve
        variable etot equal ke+pe+c_jkr[4]+c_jkr[5]
        thermo_style custom step pe ke c_jkr[3] c_jkr[5] v_etot
        run 0
        """)
    e0 = lmp.extract_variable("etot")
    lmp.command("run 3000")
    assert jkr_stat(lmp, 3) == 1.0
    lost = jkr_stat(lmp, 5)
    assert lost == pytest.approx(jkr.energy_ratio(jkr.X_BREAK) * FC * D0, rel=1e-12)
    assert lmp.extract_variable("etot") == pytest.approx(e0, rel=2e-3)


def test_band_contact_survives_rebuild_and_restart(tmp_path):
    lmp = new_lammps()
    two_grains(lmp)
    place(lmp, 0.5)
    f = place(lmp, -0.6)
    assert f == pytest.approx(reference_force(-0.6), rel=1e-10)
    lmp.command("run 0")          # another neighbor build
    assert force_on(lmp, 2)[0] == pytest.approx(f, rel=1e-12)
    rst = str(tmp_path / "band.restart")
    lmp.command(f"write_restart {rst}")
    lmp.close()
    lmp = new_lammps()
    lmp.command(f"read_restart {rst}")
    lmp.commands_string("neighbor 2e-8 bin\ncompute jkr all pair aggjkr\n"
                        "thermo_style custom step c_jkr[1] c_jkr[2]\nrun 0")
    assert force_on(lmp, 2)[0] == pytest.approx(f, rel=1e-12)
    assert jkr_stat(lmp, 1) == 1.0
    assert jkr_stat(lmp, 2) == 1.0    # formed-count carried in the restart
    lmp.close()


AGGREGATE_DECK = """
units si
atom_style sphere
boundary p p p
fix mol all property/atom mol ghost yes
read_data {data} fix mol NULL Molecules extra/atom/types 0
change_box all x final -2e-6 2e-6 y final -2e-6 2e-6 z final -2e-6 2e-6
comm_modify vel yes
newton {newton} on
neighbor 2e-8 bin
neigh_modify delay 0 every 1 check yes
pair_style aggjkr
{coeff}
displace_atoms all random 3e-10 3e-10 3e-10 {seed} units box
velocity all create 1e5 4928 dist gaussian
timestep 1e-11
fix nve all nve
compute jkr all pair aggjkr
thermo_style custom step pe ke c_jkr[1] c_jkr[2] c_jkr[3]
thermo_modify format float %.16g
thermo 100
"""


@pytest.fixture(scope="module")
def aggregate(tmp_path_factory):
    import subprocess
    d = tmp_path_factory.mktemp("agg")
    out = str(d / "cpe10.data")
    subprocess.run([os.path.join(BIN, "aggjkr-build"), "cpe", "--r-agg", "10", "--seed", "3",
                    "--out", out], check=True, capture_output=True)
    return out


def run_aggregate(tmp_path, data, steps, np_ranks=1, newton="on", restart_at=None,
                  damping=True, split_at=None):
    coeff = f"pair_coeff * * {ICE_FILE} ice" if damping else "pair_coeff 1 1 7e9 0.25 0.1 0"
    deck = AGGREGATE_DECK.format(data=data, coeff=coeff, newton=newton, seed=77)
    if split_at is not None:
        deck += f"run {split_at}\nrun {steps - split_at}\n"
    elif restart_at is None:
        deck += f"run {steps}\n"
    else:
        deck += (f"run {restart_at}\nwrite_restart half.restart\nclear\n"
                 "read_restart half.restart\nneighbor 2e-8 bin\n"
                 "neigh_modify delay 0 every 1 check yes\ntimestep 1e-11\nfix nve all nve\n"
                 "compute jkr all pair aggjkr\n"
                 f"run {steps - restart_at}\n")
    deck += "write_dump all custom final.dump id x y z vx vy vz modify format float %.17g\n"
    os.makedirs(tmp_path, exist_ok=True)
    rc, out = run_lmp(deck, str(tmp_path), np_ranks)
    assert rc == 0, out
    return read_state(os.path.join(tmp_path, "final.dump"))


def assert_same_state(a, b, rtol=1e-9):
    assert np.array_equal(a[:, 0], b[:, 0])
    scale_x = np.abs(a[:, 1:4]).max()
    scale_v = np.abs(a[:, 4:7]).max()
    dx = np.abs(a[:, 1:4] - b[:, 1:4]).max() / scale_x
    dv = np.abs(a[:, 4:7] - b[:, 4:7]).max() / scale_v
    print(f"max relative difference: positions {dx:.2e}, velocities {dv:.2e}")
    assert dx < rtol and dv < rtol * 1e3


def test_restart_continues_exactly(tmp_path, aggregate):
    # no damping: forces depend on positions only, so 2N straight = N + restart + N
    straight = run_aggregate(tmp_path / "straight", aggregate, 400, damping=False)
    split = run_aggregate(tmp_path / "split", aggregate, 400, restart_at=200, damping=False)
    assert_same_state(straight, split, 1e-12)


def test_restart_with_damping_equals_continued_run(tmp_path, aggregate):
    # with damping, every LAMMPS run's setup re-evaluates velocity-dependent
    # forces at full-step velocities; a restart must reproduce 'run N; run N'
    two_runs = run_aggregate(tmp_path / "two", aggregate, 400, split_at=200)
    restarted = run_aggregate(tmp_path / "rst", aggregate, 400, restart_at=200)
    assert_same_state(two_runs, restarted, 1e-12)


def test_mpi_equals_serial_and_newton(tmp_path, aggregate):
    serial = run_aggregate(tmp_path / "serial", aggregate, 300)
    mpi = run_aggregate(tmp_path / "mpi", aggregate, 300, np_ranks=2)
    newton_off = run_aggregate(tmp_path / "noff", aggregate, 300, newton="off")
    mpi_off = run_aggregate(tmp_path / "mpioff", aggregate, 300, np_ranks=2, newton="off")
    assert_same_state(serial, mpi)
    assert_same_state(serial, newton_off)
    assert_same_state(serial, mpi_off)


def test_counts_match_across_ranks(tmp_path, aggregate):
    deck = AGGREGATE_DECK.format(data=aggregate, coeff=f"pair_coeff * * {ICE_FILE} ice",
                                 newton="off", seed=77)
    deck += "run 200\nprint \"COUNTS $(c_jkr[1]) $(c_jkr[2]) $(c_jkr[3]) $(pe:%.12e)\"\n"
    res = []
    for n in (1, 2):
        d = tmp_path / f"n{n}"
        os.makedirs(d)
        rc, out = run_lmp(deck, str(d), n)
        assert rc == 0, out
        line = [l for l in out.splitlines() if l.startswith("COUNTS")][0]
        res.append([float(w) for w in line.split()[1:]])
    assert res[0][:3] == res[1][:3]
    assert res[0][3] == pytest.approx(res[1][3], rel=1e-10)


@needs_lammps(20230802, "stock pair granular jkr without tangential history")
def test_agrees_with_stock_granular_on_aggregate(tmp_path, aggregate):
    """Per-grain forces of a compressed, then slightly expanded aggregate with
    random velocities (damping on): ours = pair granular jkr + viscoelastic
    while every contact stays above the stock pull-off point."""
    eta = 0.7168 / (MASS / 2)
    forces = {}
    for style, coeff in [
        ("aggjkr", f"pair_coeff * * {ICE_FILE} ice"),
        ("granular", f"pair_coeff * * jkr 7e9 {eta} 0.25 0.1 damping viscoelastic "
                     "tangential linear_nohistory 0 0"),
    ]:
        lmp = new_lammps()
        lmp.commands_string(f"""
            units si
            atom_style sphere
            boundary p p p
            fix mol all property/atom mol ghost yes
            read_data {aggregate} fix mol NULL Molecules
            change_box all x final -2e-6 2e-6 y final -2e-6 2e-6 z final -2e-6 2e-6
            comm_modify vel yes
            neighbor 2e-8 bin
            pair_style {style}
            {coeff}
            displace_atoms all random 4e-10 4e-10 4e-10 91 units box
            run 0
            change_box all x scale 1.002 y scale 1.002 z scale 1.002 remap
            velocity all create 1e6 77 dist gaussian
            run 0
            """)
        tags = lmp.numpy.extract_atom("id")
        f = np.array(lmp.numpy.extract_atom("f"))[np.argsort(tags)]
        x = np.array(lmp.numpy.extract_atom("x"))[np.argsort(tags)]
        forces[style] = f
        lmp.close()
    from scipy.spatial import cKDTree
    pairs = cKDTree(x).query_pairs(2 * R_GRAIN + 0.39 * D0, output_type="ndarray")
    delta = 2 * R_GRAIN - np.linalg.norm(x[pairs[:, 0]] - x[pairs[:, 1]], axis=1)
    assert (delta < 0).sum() >= 30, "the test needs contacts in the attractive band"
    assert delta.min() > -0.397 * D0
    a, b = forces["aggjkr"], forces["granular"]
    scale = np.abs(a).max()
    assert np.abs(a).max() > 0.1 * FC
    assert np.abs(a - b).max() <= 1e-10 * scale, np.abs(a - b).max() / scale


SIZED = "comm_modify vel yes\nset group all diameter 2e-7\nset group all density 1000"

BAD_SETUP = """
units si
atom_style {style}
region box block -5e-7 5e-7 -5e-7 5e-7 -5e-7 5e-7
create_box 1 box
create_atoms 1 single 0 0 0
create_atoms 1 single 1.99e-7 0 0
{extra}
neighbor 2e-8 bin
pair_style aggjkr
pair_coeff {coeff}
run 0
"""


@pytest.mark.parametrize("style,extra,coeff,needle", [
    ("atomic", "mass 1 4e-18\ncomm_modify vel yes", "* * {ice} ice", "atom_style sphere"),
    ("sphere", "", "* * {ice} ice", "comm_modify vel yes"),
    ("sphere", "comm_modify vel yes", "1 1 -7e9 0.25 0.1 0.7", "Young's modulus"),
    ("sphere", "comm_modify vel yes", "1 1 0 0.25 0.1 0.7", "Young's modulus"),
    ("sphere", "comm_modify vel yes", "1 1 7e9 0.51 0.1 0.7", "Poisson ratio"),
    ("sphere", "comm_modify vel yes", "1 1 7e9 -1.0 0.1 0.7", "Poisson ratio"),
    ("sphere", "comm_modify vel yes", "1 1 7e9 0.25 -0.1 0.7", "surface energy"),
    ("sphere", "comm_modify vel yes", "1 1 7e9 0.25 0.1 -0.7", "damping coefficient"),
    ("sphere", "comm_modify vel yes", "* * {ice} granite", "Material 'granite'"),
    # atom_style sphere's default diameter, 1 m in SI, in a box of 1 um:
    # refused before LAMMPS's communication tries ~1e6 periodic images
    ("sphere", "comm_modify vel yes\nset group all diameter 1.0", "1 1 7e9 0.25 0.1 0.7",
     "diameters up to 1, not less than the periodic"),
    # valid materials, but not for grains of 0.1 um: E = 0.25 Pa gives a0 of
    # 38 um (a cutoff that hung LAMMPS's binning), E = 1e300 or gamma = 1e-300
    # a delta0 below 1e-200 m (NaN at the first step)
    ("sphere", SIZED, "1 1 0.25 0.25 0.1 0.7", "> reduced radius"),
    ("sphere", SIZED, "1 1 7e9 0.25 1e3 0.7", "> reduced radius"),
    ("sphere", SIZED, "1 1 1e300 0.25 0.1 0.7", "out of the contact law's range"),
    ("sphere", SIZED, "1 1 7e9 0.25 1e-300 0.7", "out of the contact law's range"),
])
def test_bad_input(style, extra, coeff, needle):
    lmp = new_lammps()
    with pytest.raises(Exception) as err:
        lmp.commands_string(BAD_SETUP.format(style=style, extra=extra,
                                             coeff=coeff.format(ice=ICE_FILE)))
    lmp.close()
    assert needle in str(err.value), str(err.value)


def test_large_timestep_warns(tmp_path):
    log = str(tmp_path / "log.lammps")
    lmp = new_lammps(log)
    two_grains(lmp)
    lmp.command("timestep 1e-9")
    lmp.command("run 0")
    lmp.close()
    text = open(log).read()
    assert "fewer than 50 steps" in text
    # the suggested value: contact period / 50 for the lightest pair
    period = 2 * np.pi * np.sqrt((MASS / 2) / (1.2 * FC / D0))
    assert f"{period / 50:.3g}" in text


@pytest.mark.parametrize("steps_per_period, warns", [(49.0, True), (51.0, False)])
def test_timestep_warning_is_one_rule(tmp_path, steps_per_period, warns):
    """The warning fires above period/50 and recommends period/50: one rule."""
    period = 2 * np.pi * np.sqrt((MASS / 2) / (1.2 * FC / D0))
    log = str(tmp_path / "log.lammps")
    lmp = new_lammps(log)
    two_grains(lmp)
    lmp.command(f"timestep {period / steps_per_period:.10g}")
    lmp.command("run 0")
    lmp.close()
    assert ("fewer than 50 steps" in open(log).read()) == warns


def test_single_for_pair_local(lmp):
    two_grains(lmp)
    place(lmp, 0.5)
    place(lmp, -0.6)
    lmp.commands_string("""
        compute pl all pair/local dist force p1 p2 p3 p4 p5
        thermo_style custom step c_jkr[1]
        dump d all local 1 /dev/null c_pl[*]
        run 0
        """)
    arr = lmp.numpy.extract_compute("pl", 2, 2)
    row = np.atleast_2d(arr)[0]
    assert row[2] == pytest.approx(-0.6 * D0, rel=1e-12)                 # delta
    assert row[4] == pytest.approx(reference_force(-0.6), rel=1e-10)       # F_E
    assert row[6] == 1.0                                                  # in contact
