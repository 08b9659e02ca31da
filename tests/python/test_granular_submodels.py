# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""The granular sub-models 'aggjkr' (normal) and 'aggjkr' (damping),
doc/gran_sub_mod_aggjkr.rst: pair_style granular and fix wall/gran with
them give pair aggjkr's and fix wall/aggjkr's forces and contacts to
round-off: two grains driven through approach, compression, pull-off at
delta_c and re-touch, a free collision, squeezed piles (monodisperse;
polydisperse with two materials, i.e. mixing) with newton on and off on 1
and 2 ranks, and grains at flat walls. With 'wada' (tangential, rolling,
twisting) pair granular gives pair aggjkr tangential wada's forces and
torques to round-off: each spring of two grains past its limit, two free
grains tumbling, unlike radii, squeezed spinning piles (monodisperse, and
polydisperse of two materials) with newton on and off. Only where LAMMPS
has the sub-model framework (2Aug2023 or newer)."""
import os
import re
import subprocess

import numpy as np
import pytest

from conftest import (BIN, ICE_PAIR, ICE_WALL, LAMMPS_DATE, POTENTIALS, R_GRAIN, ROOT,
                      grain_box, new_lammps, read_state, run_lmp)

pytestmark = pytest.mark.skipif(
    LAMMPS_DATE < 20230802,
    reason=f"LAMMPS {LAMMPS_DATE} has no granular sub-model framework (GRANULAR/gran_sub_mod.h, "
           "2Aug2023 or newer), so no 'aggjkr' sub-models")

ICE = (7e9, 0.25, 0.1, 0.7168)         # E nu gamma C_D, potentials/ice.aggjkr
OTHER = (9e9, 0.3, 0.08, 0.5)          # a second material, for mixing


def granular_words(m, tangential="linear_nohistory 0 0"):
    E, nu, gamma, cd = m
    return f"aggjkr {E} {nu} {gamma} damping aggjkr {cd} tangential {tangential}"


def pair_lines(style, materials=(ICE,)):
    """pair_style and pair_coeff lines: pair aggjkr (frictionless) or pair
    granular with the sub-models, one material per atom type, unlike types
    mixed by the style's own rule."""
    if style == "aggjkr":
        lines = ["pair_style aggjkr"] + [
            f"pair_coeff {t} {t} {' '.join(map(str, m))}" for t, m in enumerate(materials, 1)]
    else:
        lines = ["pair_style granular"] + [
            f"pair_coeff {t} {t} {granular_words(m)}" for t, m in enumerate(materials, 1)]
    return "\n".join(lines) + "\n"


def read_dump_steps(path):
    """{step: rows sorted by id} of a multi-snapshot dump custom file."""
    steps = {}
    with open(path) as f:
        lines = f.read().splitlines()
    k = 0
    while k < len(lines):
        assert lines[k] == "ITEM: TIMESTEP"
        step = int(lines[k + 1])
        n = int(lines[k + 3])
        start = k + 9
        a = np.loadtxt(lines[start:start + n], ndmin=2)
        steps[step] = a[np.argsort(a[:, 0])]
        k = start + n
    return steps


def read_local(path):
    """The last snapshot of a dump local file (index, value)."""
    with open(path) as f:
        lines = f.read().splitlines()
    last = max(i for i, l in enumerate(lines) if l.startswith("ITEM: TIMESTEP"))
    n = int(lines[last + 3])
    return np.loadtxt(lines[last + 9:last + 9 + n], ndmin=2).reshape(n, -1)


def run_deck(deck, workdir, np_ranks=1, args=()):
    os.makedirs(workdir, exist_ok=True)
    rc, out = run_lmp(deck, str(workdir), np_ranks, args)
    assert rc == 0, out[-3000:]
    return out


def test_sub_models_are_registered():
    """Where the framework exists the sub-models must be there (a missing
    registration fails here rather than skipping the comparisons)."""
    lmp = new_lammps()
    lmp.commands_string(f"""
        units si
        atom_style sphere
        region box block -5e-7 5e-7 -5e-7 5e-7 -5e-7 5e-7
        create_box 1 box
        create_atoms 1 single 0 0 0
        create_atoms 1 single 1.98e-7 0 0
        set group all diameter 2e-7
        set group all density 1000
        comm_modify vel yes
        neighbor 2e-8 bin
        {pair_lines("granular")}
        run 0
        """)
    f = lmp.numpy.extract_atom("f")
    assert f[0][0] < 0 < f[1][0]      # 2 nm of overlap (2 delta0): repulsive
    lmp.close()


# ---------------------------------------------------------------- two grains

TWO_GRAINS = grain_box(grains=((0, 0, 0), ("{x2:.17g}", 0, 0)), newton="{newton}") + """
{pair}
group g1 id 1
group g2 id 2
"""


def two_grain_cycle(workdir, style, newton="on"):
    """Grain 1 held, grain 2 driven along x so that the compression is
    delta(t) = delta0 (0.5 + 1.8 cos(w t)): from 2.3 delta0 out past
    delta_c (-0.825 delta0: the contact breaks) to -1.3 delta0, back in
    through the band where an open pair feels nothing, re-touch at 0, two
    periods of 2000 steps. The forces of every step."""
    d0 = ICE_PAIR.delta0
    deck = TWO_GRAINS.format(newton=newton, x2=2 * R_GRAIN - 2.3 * d0, pair=pair_lines(style))
    deck += f"""
variable w equal 2*PI/2e-8
variable t equal step*dt
variable dx equal {1.8 * d0:.17g}*(1-cos(v_w*v_t))
variable vx equal {1.8 * d0:.17g}*v_w*sin(v_w*v_t)
fix hold g1 move linear 0 0 0
fix drive g2 move variable v_dx NULL NULL v_vx NULL NULL
dump d all custom 1 forces.dump id x vx fx fy fz
dump_modify d format float %.17g
run 4000
"""
    run_deck(deck, workdir)
    return read_dump_steps(os.path.join(workdir, "forces.dump"))


@pytest.mark.parametrize("newton", ["on", "off"])
def test_two_grains_driven_cycle(tmp_path, newton):
    a = two_grain_cycle(tmp_path / "aggjkr", "aggjkr", newton)
    g = two_grain_cycle(tmp_path / "granular", "granular", newton)
    assert sorted(a) == sorted(g)
    fa = np.array([a[s][1, 3] for s in sorted(a)])    # f_x on grain 2
    fg = np.array([g[s][1, 3] for s in sorted(g)])
    xa = np.array([a[s][1, 1] for s in sorted(a)])
    # the same path (positions prescribed)
    assert np.array_equal(xa, np.array([g[s][1, 1] for s in sorted(g)]))
    # the cycle did what it should: compression, the attractive band, a
    # break, steps with no contact, re-touch
    delta = (2 * R_GRAIN - xa) / ICE_PAIR.delta0
    on = fa != 0.0
    assert on[0] and not on.all()
    assert (on & (delta < -0.5)).any()                 # held in the band below the pull-off
    assert (~on & (delta > -0.8) & (delta < 0)).any()  # open in the band on the way in
    assert np.count_nonzero(np.diff(on.astype(int)) == 1) == 2    # two re-touches
    # the same contact state at every step, the same force to round-off
    assert np.array_equal(on, fg != 0.0)
    err = np.abs(fa - fg).max() / ICE_PAIR.Fc
    print(f"two grains, driven, newton {newton}: max |dF| / Fc = {err:.2e}")
    assert err < 1e-12
    # Newton's third law for both, and nothing off the axis
    for s in (a, g):
        for step in (500, 1500, 2500):
            assert s[step][0, 3] == -s[step][1, 3]
            assert s[step][:, 4:6].max() == 0.0 == s[step][:, 4:6].min()


def test_two_grains_free_collision(tmp_path):
    """Free grains (fix nve) collide at 2 m/s, stick, oscillate and damp:
    the same trajectories and forces step by step."""
    res = {}
    for style in ("aggjkr", "granular"):
        deck = TWO_GRAINS.format(newton="on", x2=2 * R_GRAIN + 5e-10, pair=pair_lines(style))
        deck += """
velocity g1 set 1.0 0 0
velocity g2 set -1.0 0 0
fix nve all nve
dump d all custom 5 state.dump id x vx fx
dump_modify d format float %.17g
run 6000
"""
        run_deck(deck, tmp_path / style)
        res[style] = read_dump_steps(os.path.join(tmp_path / style, "state.dump"))
    a, g = res["aggjkr"], res["granular"]
    steps = sorted(a)
    xa = np.array([a[s][1, 1] - a[s][0, 1] for s in steps])
    xg = np.array([g[s][1, 1] - g[s][0, 1] for s in steps])
    fa = np.array([a[s][1, 3] for s in steps])
    fg = np.array([g[s][1, 3] for s in steps])
    assert (xa < 2 * R_GRAIN).any() and xa[-1] < 2 * R_GRAIN + ICE_PAIR.delta0   # stuck
    assert np.array_equal(fa != 0.0, fg != 0.0)
    dx = np.abs(xa - xg).max() / ICE_PAIR.delta0
    df = np.abs(fa - fg).max() / ICE_PAIR.Fc
    print(f"two grains, free: max |d(distance)| / delta0 = {dx:.2e}, max |dF| / Fc = {df:.2e}")
    assert dx < 1e-11 and df < 1e-11


# ---------------------------------------------------------------- piles

# the start of the pile decks: a CPE aggregate of aggjkr-build with a spare
# type (polydisperse or a second material); after_read goes right after
# read_data
def pile_start(after_read=""):
    return ("\nunits si\natom_style sphere\natom_modify map array\nboundary f f f\n"
            "newton {newton}\nfix mol all property/atom mol ghost yes\n"
            "read_data {data} fix mol NULL Molecules extra/atom/types 1\n" + after_read +
            "comm_modify vel yes\ntimestep 1e-11\nneighbor 2e-8 bin\n"
            "neigh_modify delay 0 every 1 check yes\n")


PILE = pile_start() + """
{poly}
change_box all x scale {scale} y scale {scale} z scale {scale} remap
{pair}
velocity all create 3e5 4928 dist gaussian loop geom
fix nve all nve
compute pl all pair/local {flag}
compute vir all pressure NULL virial
{counts}
thermo_style custom step c_vir[1] c_vir[2] c_vir[3] c_vir[4] c_vir[5] c_vir[6] {count_columns}
thermo_modify format float %.17g
thermo {steps}
dump dl all local {steps} contacts.dump index c_pl
dump_modify dl format float %.17g
run {steps}
write_dump all custom final.dump id x y z vx vy vz fx fy fz modify format float %.17g
"""

# polydisperse: radii 0.95-1.05 r by a fixed function of the ID (the same on
# any number of ranks), every other grain of a second material
POLY = """
variable d atom 2e-7*(0.95+0.1*((id*0.6180339887)-floor(id*0.6180339887)))
set group all diameter v_d
set group all density 1000
variable odd atom id%2
group odd variable odd
set group odd type 2
"""


@pytest.fixture(scope="module")
def cpe10(tmp_path_factory):
    out = str(tmp_path_factory.mktemp("cpe") / "cpe10.data")
    subprocess.run([os.path.join(BIN, "aggjkr-build"), "cpe", "--r-agg", "10", "--seed", "5",
                    "--out", out], check=True, capture_output=True)
    return out


def run_pile(workdir, data, style, poly, newton, np_ranks, steps=100):
    materials = (ICE, OTHER) if poly else (ICE, ICE)
    deck = PILE.format(data=data, newton=newton, poly=POLY if poly else "",
                       scale=0.99 if poly else 0.98, pair=pair_lines(style, materials),
                       flag="p5" if style == "aggjkr" else "p13", steps=steps,
                       # pair aggjkr's own counts: contacts now, formed, broken
                       counts="compute jkr all pair aggjkr" if style == "aggjkr" else "",
                       count_columns="c_jkr[1] c_jkr[2] c_jkr[3]" if style == "aggjkr" else "")
    out = run_deck(deck, workdir, np_ranks)
    state = np.loadtxt(open(os.path.join(workdir, "final.dump")).read().splitlines()[9:], ndmin=2)
    state = state[np.argsort(state[:, 0])]
    contacts = int(np.count_nonzero(read_local(os.path.join(workdir, "contacts.dump"))[:, 1]))
    rows = [l.split() for l in out.splitlines() if l.strip().startswith(str(steps) + " ")]
    virial = np.array([float(w) for w in rows[-1][1:7]])
    cutoff = float(re.search(r"master list distance cutoff = (\S+)", out).group(1))
    if style == "aggjkr":
        now, formed, broken = (float(w) for w in rows[-1][7:10])
        # the steps saw contacts form and break (hysteresis in use), and
        # pair/local counts what the pair counts
        assert formed > now and broken > 100, (now, formed, broken)
        assert now == contacts
    return state, contacts, virial, cutoff


@pytest.mark.parametrize("poly", [False, True], ids=["monodisperse", "polydisperse"])
@pytest.mark.parametrize("newton,np_ranks", [("on", 1), ("off", 1), ("on", 2), ("off", 2)])
def test_pile_forces_and_contacts(tmp_path, cpe10, poly, newton, np_ranks):
    a, ca, va, cuta = run_pile(tmp_path / "aggjkr", cpe10, "aggjkr", poly, newton, np_ranks)
    g, cg, vg, cutg = run_pile(tmp_path / "granular", cpe10, "granular", poly, newton, np_ranks)
    # the neighbour cutoff: the largest grains' sum of radii + |delta_c| + skin
    assert cutg == pytest.approx(cuta, rel=1e-7)    # as LAMMPS prints it, 8 digits
    assert np.array_equal(a[:, 0], g[:, 0])
    assert len(a) > 200
    fa, fg = a[:, 7:10], g[:, 7:10]
    scale = np.abs(fa).max()
    df = np.abs(fa - fg).max() / scale
    dx = np.abs(a[:, 1:4] - g[:, 1:4]).max() / R_GRAIN
    dvir = np.abs(va - vg).max() / np.abs(va).max()
    print(f"pile ({'poly' if poly else 'mono'}disperse, newton {newton}, {np_ranks} rank(s)): "
          f"{ca} contacts; max |dF| / max |F| = {df:.2e}, max |dx| / r = {dx:.2e}, "
          f"virial {dvir:.2e}")
    assert ca > len(a)         # squeezed: more contacts than grains
    assert ca == cg
    assert df < 1e-11
    assert dx < 1e-13
    assert dvir < 1e-11


# ---------------------------------------------------------------- walls

WALLS = grain_box("p p f", z=(0, 1e-6), grains=((-3e-7, 0, "{z1:.17g}"), (0, -3e-7, "{z2:.17g}"),
                                              (3e-7, 3e-7, "{z3:.17g}"))) + """
pair_style aggjkr
pair_coeff 1 1 {ice}
group g1 id 1
group g2 id 2
group g3 id 3
{wall}
variable w equal 2*PI/2e-8
variable t equal step*dt
variable dz equal {amp:.17g}*(1-cos(v_w*v_t))
variable vz equal {amp:.17g}*v_w*sin(v_w*v_t)
variable mdz equal -v_dz
variable mvz equal -v_vz
fix drive1 g1 move variable NULL NULL v_dz NULL NULL v_vz
fix drive2 g2 move variable NULL NULL v_mdz NULL NULL v_mvz
velocity g3 set 0 0 -1.5
fix nve g3 nve
dump d all custom 1 forces.dump id z vz fx fy fz
dump_modify d format float %.17g
run 4000
"""


def run_walls(workdir, style):
    """Grain 1 driven at the bottom wall (z = 0) through compression, break
    and re-touch, grain 2 likewise at the top wall (z = 9e-7), grain 3 free,
    thrown at the bottom wall at 1.5 m/s."""
    d0 = ICE_WALL.delta0
    E, nu, gamma, cd = ICE
    if style == "aggjkr":
        wall = "fix walls all wall/aggjkr zlo 0 zhi 9e-7 squeeze none"
    elif style == "granular":
        wall = f"fix walls all wall/gran granular {granular_words(ICE)} zplane 0 9e-7"
    else:
        # the two z faces of a block far wider than the box: flat walls
        # found by the region's surface search, which must reach delta_c
        wall = ("region walls block -1e-5 1e-5 -1e-5 1e-5 0 9e-7 side in units box\n"
                f"fix walls all wall/gran/region granular {granular_words(ICE)} region walls")
    deck = WALLS.format(z1=R_GRAIN - 2.3 * d0, z2=9e-7 - R_GRAIN + 2.3 * d0,
                        z3=R_GRAIN + 2e-9, ice=f"{E} {nu} {gamma} {cd}", wall=wall,
                        amp=1.8 * d0)
    run_deck(deck, workdir)
    return read_dump_steps(os.path.join(workdir, "forces.dump"))


@pytest.mark.parametrize("style", ["granular", "region"])
def test_flat_walls(tmp_path, style):
    """fix wall/gran zplane, and fix wall/gran/region on a block's faces,
    against fix wall/aggjkr."""
    a = run_walls(tmp_path / "aggjkr", "aggjkr")
    g = run_walls(tmp_path / style, style)
    steps = sorted(a)
    assert steps == sorted(g)
    fa = np.array([a[s][:, 3:6] for s in steps])    # step, grain, xyz
    fg = np.array([g[s][:, 3:6] for s in steps])
    za = np.array([a[s][:, 1] for s in steps])
    zg = np.array([g[s][:, 1] for s in steps])
    # the driven grains: both contacts broke and formed again; the thrown one stuck
    for k in (0, 1):
        on = fa[:, k, 2] != 0.0
        assert on[0] and np.count_nonzero(np.diff(on.astype(int)) == 1) == 2
    assert fa[-1, 2, 2] != 0.0 and za[-1, 2] < R_GRAIN + ICE_WALL.delta0
    assert np.array_equal(fa != 0.0, fg != 0.0)
    assert np.array_equal(za[:, :2], zg[:, :2])
    df = np.abs(fa - fg).max() / ICE_WALL.Fc
    dz = np.abs(za - zg).max() / ICE_WALL.delta0
    print(f"walls ({style}): max |dF| / Fc = {df:.2e}, free grain max |dz| / delta0 = {dz:.2e}")
    assert df < 1e-11 and dz < 1e-11


# ---------------------------------------------------------------- friction

ROLL_CRIT = 8e-10                      # xi_r_crit of potentials/ice.aggjkr
ICE_WADA = ICE + (ROLL_CRIT,)          # E nu gamma C_D xi_r_crit
OTHER_WADA = OTHER + (5e-10,)


def friction_lines(style, materials=(ICE_WADA,)):
    """pair aggjkr tangential wada, or pair granular with the aggjkr and
    wada sub-models, one material (E nu gamma C_D xi_r_crit) per atom type,
    unlike types mixed by the style's own rule."""
    if style == "aggjkr":
        lines = ["pair_style aggjkr tangential wada"] + [
            f"pair_coeff {t} {t} {' '.join(map(str, m))}" for t, m in enumerate(materials, 1)]
    else:
        lines = ["pair_style granular"] + [
            f"pair_coeff {t} {t} "
            f"{granular_words(m[:4], f'wada rolling wada {m[4]} twisting wada')}"
            for t, m in enumerate(materials, 1)]
    return "\n".join(lines) + "\n"


# the springs of two like ice grains (doc/model.rst section 8)
NU = ICE[1]
K_SLIDE = 8 * ICE[0] / (4 * (2 - NU) * (1 + NU)) * ICE_PAIR.a0
SLIDE_CRIT = (2 - NU) / (16 * np.pi) * ICE_PAIR.a0
TWIST_CRIT = 1 / (16 * np.pi)


def two_grains_friction(workdir, style, motion, steps, radii=(R_GRAIN, R_GRAIN),
                        newton="on"):
    """Two grains 1.5 delta0 into contact along x, given the velocities and
    spins of motion (LAMMPS commands) and no integrator: the geometry stays,
    the springs grow by the same relative motion every step until they
    slip. Forces and torques of every step."""
    x2 = radii[0] + radii[1] - 1.5 * ICE_PAIR.delta0
    deck = TWO_GRAINS.format(newton=newton, x2=x2, pair=friction_lines(style))
    deck += f"""
set group g1 diameter {2 * radii[0]:.17g}
set group g2 diameter {2 * radii[1]:.17g}
{motion}
dump d all custom 1 forces.dump id fx fy fz tqx tqy tqz
dump_modify d format float %.17g
run {steps}
"""
    run_deck(deck, workdir)
    steps = read_dump_steps(os.path.join(workdir, "forces.dump"))
    return np.array([steps[s][:, 1:7] for s in sorted(steps)])    # step, grain, f and torque


def relative_difference(a, g):
    """max |a - g| / max |a| for the forces (columns 0-2) and the torques
    (3-5) of the arrays (step, grain, column)."""
    return (np.abs(a[..., :3] - g[..., :3]).max() / np.abs(a[..., :3]).max(),
            np.abs(a[..., 3:] - g[..., 3:]).max() / np.abs(a[..., 3:]).max())


def saturates(series, limit=None):
    """The step from which the magnitude of series is held at its limit
    (the value of the last step, or limit) to the end, having grown to it
    over at least 20 steps: the spring slipped. None if it did not."""
    mag = np.abs(series)
    end = mag[-1] if limit is None else limit
    at_limit = np.isclose(mag, end, rtol=1e-9, atol=0.0)
    first = len(mag) - np.argmin(at_limit[::-1]) if not at_limit.all() else 0
    return first if 20 <= first < 2 * len(mag) // 3 and mag[1] < 0.1 * end else None


@pytest.mark.parametrize("newton", ["on", "off"])
@pytest.mark.parametrize("case", ["sliding", "rolling", "twisting"])
def test_two_grains_wada_springs(tmp_path, case, newton):
    """Each spring driven past its critical displacement: grain 2 sliding
    at 1 m/s along y (zeta_crit after 44 steps), opposite spins about z
    (rolling: xi_r_crit after 267 steps), opposite spins about the normal x
    (twisting: phi_crit after 199 steps). Pair granular with
    aggjkr + wada sub-models gives pair aggjkr tangential wada's forces and
    torques on both grains at every step."""
    motion = {"sliding": "velocity g2 set 0 1.0 0",
              "rolling": "set group g1 omega 0 0 3e6\nset group g2 omega 0 0 -3e6",
              "twisting": "set group g1 omega 5e6 0 0\nset group g2 omega -5e6 0 0"}[case]
    a = two_grains_friction(tmp_path / "aggjkr", "aggjkr", motion, 600, newton=newton)
    g = two_grains_friction(tmp_path / "granular", "granular", motion, 600, newton=newton)
    assert a.shape == g.shape
    # the spring slipped: held at its limit over the last steps
    if case == "sliding":
        slip = saturates(a[:, 1, 1], K_SLIDE * SLIDE_CRIT)
        assert np.abs(a[:, 1, 3:]).max() > 0.0          # the sliding force's torque
    elif case == "rolling":
        slip = saturates(a[:, 0, 5])                     # k_r xi_r_crit about z
        # pure rolling: no sliding force (but round-off in the contact point)
        assert np.abs(a[:, :, 1:3]).max() < 1e-12 * K_SLIDE * SLIDE_CRIT
    else:
        slip = saturates(a[:, 0, 3])                     # k_t phi_crit about x
        assert np.abs(a[:, :, 4:]).max() == 0.0          # only along the normal
    assert slip is not None
    df, dt = relative_difference(a, g)
    print(f"two grains, {case}, newton {newton}: slips from step {slip}; "
          f"max |dF| / max |F| = {df:.2e}, max |dT| / max |T| = {dt:.2e}")
    assert df < 1e-12 and dt < 1e-12


def test_two_grains_wada_free(tmp_path):
    """Two free grains in contact (fix nve/sphere) given velocities and spins
    in all directions: the contact slides, rolls, twists and turns as the
    pair tumbles. The same trajectories, forces and torques over 3000
    steps."""
    res = {}
    for style in ("aggjkr", "granular"):
        deck = TWO_GRAINS.format(newton="on", x2=2 * R_GRAIN - ICE_PAIR.delta0,
                                 pair=friction_lines(style))
        deck += """
velocity g1 set 0.05 0.3 -0.2
velocity g2 set -0.05 -0.1 0.25
set group g1 omega 2e6 -1e6 3e6
set group g2 omega -1e6 2.5e6 -2e6
fix nve all nve/sphere
dump d all custom 10 state.dump id x y z omegax omegay omegaz fx fy fz tqx tqy tqz
dump_modify d format float %.17g
run 3000
"""
        run_deck(deck, tmp_path / style)
        steps = read_dump_steps(os.path.join(tmp_path / style, "state.dump"))
        res[style] = np.array([steps[s][:, 1:] for s in sorted(steps)])
    a, g = res["aggjkr"], res["granular"]
    # still in contact at the end, and the springs moved the spins
    assert np.abs(a[-1, :, 6:9]).max() > 0.0
    df, dt = relative_difference(a[..., 6:], g[..., 6:])
    dx = np.abs(a[..., :3] - g[..., :3]).max() / R_GRAIN
    dw = np.abs(a[..., 3:6] - g[..., 3:6]).max() / np.abs(a[..., 3:6]).max()
    print(f"two grains, free: max |dF| / max |F| = {df:.2e}, max |dT| / max |T| = {dt:.2e}, "
          f"max |dx| / r = {dx:.2e}, max |d omega| / max |omega| = {dw:.2e}")
    assert df < 1e-10 and dt < 1e-10 and dx < 1e-13 and dw < 1e-10


def test_two_grains_wada_unlike_radii(tmp_path):
    """Grains of 0.9 r and 1.1 r sliding: the same forces and torques. The
    framework (GranularModel::calculate_forces) applies the tangential force
    at r_i - delta/2 from grain i's centre and r_j - delta/2 from j's; pair
    aggjkr at r r_i / (r_i + r_j) and r r_j / (r_i + r_j). The arms differ by
    (r_i - r_j) delta / (2 (r_i + r_j)), opposite on the two grains, which
    rolling wada's couple takes back (without it the torques here differ
    by 7e-4 of the largest)."""
    radii = (0.9 * R_GRAIN, 1.1 * R_GRAIN)
    motion = "velocity g2 set 0 1.0 0"
    a = two_grains_friction(tmp_path / "aggjkr", "aggjkr", motion, 100, radii)
    g = two_grains_friction(tmp_path / "granular", "granular", motion, 100, radii)
    assert saturates(a[:, 1, 1]) is not None
    df, dt = relative_difference(a, g)
    # the torques of the sliding force itself differ by more than round-off
    # between the two arms: arm gap / arm
    delta = 1.5 * ICE_PAIR.delta0
    arm_gap = abs(radii[0] - radii[1]) * delta / (2 * (radii[0] + radii[1]))
    print(f"two grains of 0.9 r and 1.1 r, sliding: max |dF| / max |F| = {df:.2e}, "
          f"max |dT| / max |T| = {dt:.2e} (the arms differ by {arm_gap / radii[0]:.1e} of r_1)")
    assert df < 1e-12 and dt < 1e-12


FRICTION_PILE = pile_start("{materials}\n") + """
change_box all x scale {scale} y scale {scale} z scale {scale} remap
{pair}
velocity all create 3e5 4928 dist gaussian loop geom
# spins by a fixed function of the ID: rolling and twisting from the start
variable wx atom 2e6*sin(1.3*id)
variable wy atom 2e6*cos(0.7*id)
variable wz atom 2e6*sin(2.9*id+1)
set group all omega v_wx v_wy v_wz
fix nve all nve/sphere
{stats}
run {steps}
write_dump all custom final.dump id x y z omegax omegay omegaz fx fy fz tqx tqy tqz modify format float %.17g
"""


@pytest.mark.parametrize("poly", [False, True], ids=["monodisperse", "polydisperse"])
@pytest.mark.parametrize("newton", ["on", "off"])
def test_pile_wada(tmp_path, cpe10, newton, poly):
    """A squeezed aggregate of a few hundred grains with spins and thermal
    velocities, 200 steps (contacts slide, roll, twist, form and break):
    per-grain forces, torques, positions and spins. Polydisperse: radii
    0.95-1.05 r, every other grain of a second material with another
    xi_r_crit (the mixing of E*, G*, G_t, nu and xi_r_crit, and the arms of
    the sliding force of unlike grains)."""
    materials = (ICE_WADA, OTHER_WADA) if poly else (ICE_WADA, ICE_WADA)
    retype = POLY if poly else ""
    res = {}
    for style in ("aggjkr", "granular"):
        # pair aggjkr's counts: contacts now, formed, broken; slip energy
        stats = ("compute jkr all pair aggjkr\n"
                 "thermo_style custom step c_jkr[1] c_jkr[2] c_jkr[3] c_jkr[6]\n"
                 "thermo 200" if style == "aggjkr" else "")
        deck = FRICTION_PILE.format(data=cpe10, newton=newton, materials=retype,
                                    scale=0.99 if poly else 0.98,
                                    pair=friction_lines(style, materials), stats=stats,
                                    steps=200)
        out = run_deck(deck, tmp_path / style)
        if style == "aggjkr":
            row = [l.split() for l in out.splitlines() if l.strip().startswith("200 ")][-1]
            now, formed, broken, slip = (float(w) for w in row[1:5])
            # contacts formed and broke, and springs slipped
            assert formed > now > 250 and broken > 0 and slip > 0.0, (now, formed, broken, slip)
        res[style] = read_state(os.path.join(tmp_path / style, "final.dump"))
    a, g = res["aggjkr"], res["granular"]
    assert np.array_equal(a[:, 0], g[:, 0]) and len(a) > 200
    df, dt = relative_difference(a[:, 7:], g[:, 7:])
    dx = np.abs(a[:, 1:4] - g[:, 1:4]).max() / R_GRAIN
    dw = np.abs(a[:, 4:7] - g[:, 4:7]).max() / np.abs(a[:, 4:7]).max()
    print(f"pile with friction, {'poly' if poly else 'mono'}disperse, newton {newton}, "
          f"{len(a)} grains, "
          f"{now:.0f} contacts "
          f"({formed:.0f} formed, {broken:.0f} broken): max |dF| / max |F| = {df:.2e}, "
          f"max |dT| / max |T| = {dt:.2e}, max |dx| / r = {dx:.2e}, "
          f"max |d omega| / max |omega| = {dw:.2e}")
    assert np.abs(a[:, 10:13]).max() > 0.0
    assert df < 1e-11 and dt < 1e-11 and dx < 1e-13 and dw < 1e-11


def test_pair_local_leaves_the_springs(tmp_path, cpe10):
    """compute pair/local on pair granular evaluates each contact again
    (PairGranular::single): it reports the springs (fs, |fs|, fr, |fr|,
    the twisting torque) and must not move them: the same pile with and
    without it, dumped every step, ends bit for bit the same."""
    res = {}
    for name, extra in (("plain", ""),
                        ("local", "compute pl all pair/local p4 p8 p9\n"
                                  "dump dl all local 1 local.dump index c_pl[1] c_pl[2] c_pl[3]\n"
                                  "dump_modify dl format float %.17g")):
        deck = FRICTION_PILE.format(data=cpe10, newton="on", materials="", scale=0.98,
                                    pair=friction_lines("granular", (ICE_WADA, ICE_WADA)),
                                    stats=extra, steps=100)
        run_deck(deck, tmp_path / name)
        res[name] = read_state(os.path.join(tmp_path / name, "final.dump"))
    assert np.array_equal(res["plain"], res["local"])
    local = read_local(os.path.join(tmp_path / "local", "local.dump"))
    slide, roll, twist = local[:, 1], local[:, 2], np.abs(local[:, 3])
    assert len(local) > 500
    # the sliding force within its limit, and some contacts at it
    assert slide.max() <= K_SLIDE * SLIDE_CRIT * (1 + 1e-12)
    assert np.isclose(slide, K_SLIDE * SLIDE_CRIT, rtol=1e-9).any()
    assert roll.max() > 0.0 and twist.max() > 0.0


def test_pile_wada_restart(tmp_path, cpe10):
    """The springs survive a restart: 100 steps, write_restart, 100 more,
    against read_restart (pair_style granular and pair_coeff given again:
    pair granular of 4Feb2025 keeps no cutoff in restart files) and the
    same 100 steps. Pairs come back in the order of a fresh neighbor list,
    partners handed their negated springs where the order swapped."""
    pair = friction_lines("granular", (ICE_WADA, ICE_WADA))
    deck = FRICTION_PILE.format(data=cpe10, newton="on", materials="", scale=0.98, pair=pair,
                                stats="", steps=100)
    deck = deck.replace("write_dump all custom final.dump",
                        "write_restart pile.restart\nrun 100\nwrite_dump all custom final.dump")
    run_deck(deck, tmp_path / "through")
    resumed = f"""
units si
atom_style sphere
atom_modify map array
boundary f f f
fix mol all property/atom mol ghost yes
read_restart {tmp_path / "through" / "pile.restart"}
comm_modify vel yes
timestep 1e-11
neighbor 2e-8 bin
neigh_modify delay 0 every 1 check yes
{pair}
fix nve all nve/sphere
run 100
write_dump all custom final.dump id x y z omegax omegay omegaz fx fy fz tqx tqy tqz modify format float %.17g
"""
    run_deck(resumed, tmp_path / "resumed")
    # the control: the same resumed run with the restart's contact history
    # dropped (a pair style without history in between deletes it)
    dropped = resumed.replace(
        "fix nve all nve/sphere\n",
        "pair_style zero 3e-7 nocoeff\npair_coeff * *\nrun 0 post no\n"
        f"{pair}fix nve all nve/sphere\n", 1)
    run_deck(dropped, tmp_path / "dropped")
    a = read_state(os.path.join(tmp_path / "through", "final.dump"))
    g = read_state(os.path.join(tmp_path / "resumed", "final.dump"))
    d = read_state(os.path.join(tmp_path / "dropped", "final.dump"))
    df, dt = relative_difference(a[:, 7:], g[:, 7:])
    cf, ct = relative_difference(a[:, 7:], d[:, 7:])
    print(f"pile with friction across a restart: max |dF| / max |F| = {df:.2e}, "
          f"max |dT| / max |T| = {dt:.2e} (history dropped: {cf:.2e}, {ct:.2e})")
    assert np.abs(a[:, 10:13]).max() > 0.0
    assert df < 1e-11 and dt < 1e-11
    assert ct > 1e-3


# ---------------------------------------------------------------- bad input

BAD = grain_box() + """
pair_style granular
pair_coeff * * {coeff}
"""


@pytest.mark.parametrize("coeff,needle", [
    ("aggjkr -7e9 0.25 0.1 damping aggjkr 0.7 tangential linear_nohistory 0 0",
     "Young's modulus E = -7e+09"),
    ("aggjkr 7e9 0.6 0.1 damping aggjkr 0.7 tangential linear_nohistory 0 0",
     "Poisson ratio nu = 0.6"),
    ("aggjkr 7e9 -1 0.1 damping aggjkr 0.7 tangential linear_nohistory 0 0",
     "Poisson ratio nu = -1"),
    ("aggjkr 7e9 0.25 0 damping aggjkr 0.7 tangential linear_nohistory 0 0",
     "surface energy gamma = 0"),
    ("aggjkr 7e9 0.25 0.1 damping aggjkr -0.7 tangential linear_nohistory 0 0",
     "damping coefficient C_D = -0.7"),
    ("aggjkr 7e9 0.25 0.1 tangential linear_nohistory 0 0", "needs 'damping aggjkr C_D'"),
    ("aggjkr 7e9 0.25 0.1 damping velocity tangential linear_nohistory 0 0",
     "needs 'damping aggjkr C_D'"),
    ("hertz/material 7e9 0.5 0.25 damping aggjkr 0.7 tangential linear_nohistory 0 0",
     "needs the normal model aggjkr"),
    # valid materials outside the law's range for 0.1 um grains (as pair
    # aggjkr refuses them): NaN from the first step, a cutoff of 1 cm
    ("aggjkr 1e300 0.25 0.1 damping aggjkr 0.7 tangential linear_nohistory 0 0\nrun 0",
     "delta0 = "),
    ("aggjkr 0.25 0.25 0.1 damping aggjkr 0.7 tangential linear_nohistory 0 0\nrun 0",
     "contact radius a0 = "),
])
def test_bad_coefficients(coeff, needle):
    lmp = new_lammps()
    with pytest.raises(Exception) as err:
        lmp.commands_string(BAD.format(coeff=coeff))
    assert needle in str(err.value), str(err.value)
    assert "aggjkr" in str(err.value)
    lmp.close()


GOOD = "aggjkr 7e9 0.25 0.1 damping aggjkr 0.7"
FREE = "tangential linear_nohistory 0 0"


@pytest.mark.parametrize("coeff,needle", [
    (f"{GOOD} tangential wada\nrun 0", "needs 'rolling wada xi_r_crit' and 'twisting wada'"),
    (f"{GOOD} tangential wada rolling wada 8e-10\nrun 0",
     "needs 'rolling wada xi_r_crit' and 'twisting wada'"),
    (f"{GOOD} tangential wada twisting wada\nrun 0",
     "needs 'rolling wada xi_r_crit' and 'twisting wada'"),
    (f"{GOOD} tangential wada rolling wada 0 twisting wada", "xi_r_crit = 0 must be > 0"),
    (f"{GOOD} tangential wada rolling wada -8e-10 twisting wada",
     "critical rolling displacement xi_r_crit = -8e-10"),
    (f"{GOOD} {FREE} rolling wada 8e-10\nrun 0", "rolling model wada needs 'tangential wada'"),
    (f"{GOOD} {FREE} twisting wada\nrun 0", "twisting model wada needs 'tangential wada'"),
    ("hertz/material 7e9 0.5 0.25 damping mass_velocity tangential wada rolling wada 8e-10 "
     "twisting wada\nrun 0", "tangential model wada needs the normal model aggjkr"),
    # xi_r_crit beyond R* = 5e-8 m of two 0.1 um grains, refused as pair aggjkr does
    (f"{GOOD} tangential wada rolling wada 1e-7 twisting wada\nrun 0",
     "xi_r_crit = 1e-07 > reduced radius R* = 5e-08"),
    (f"{GOOD} {FREE}\nfix w all wall/gran granular {GOOD} tangential wada rolling wada 8e-10 "
     "twisting wada zplane -4e-7 4e-7\nrun 0", "is for pair granular only"),
])
def test_bad_wada(coeff, needle):
    lmp = new_lammps()
    with pytest.raises(Exception) as err:
        lmp.commands_string(BAD.format(coeff=coeff))
    assert needle in str(err.value), str(err.value)
    lmp.close()


def test_xi_r_crit_past_small_grains_is_refused(tmp_path):
    """pair granular asks the normal model about the largest grains of a
    type only (pulloff_distance in init_one): two 0.04 um grains of the
    same type, R* = 1e-8 m, are checked at their contact. xi_r_crit = 3e-8
    m passes the 0.1 um grain's R* with them (3.3e-8) but not theirs, as
    pair aggjkr refuses it."""
    deck = BAD.format(coeff=f"{GOOD} tangential wada rolling wada 3e-8 twisting wada")
    deck = deck.replace("create_atoms 1 single 0 0 0\n",
                        "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 2.5e-7 0 0\n"
                        "create_atoms 1 single 2.5e-7 3.9e-8 0\n")
    deck = deck.replace("set group all diameter 2e-7\n",
                        "set group all diameter 2e-7\nset atom 2*3 diameter 4e-8\n")
    rc, out = run_lmp(deck + "fix nve all nve/sphere\nrun 10\n", str(tmp_path))
    assert rc != 0
    assert "xi_r_crit = 3e-08 > reduced radius R* = 1e-08" in out, out[-2000:]
    assert "for the contact of grains of radii 2e-08 and 2e-08" in out


@pytest.mark.parametrize("gap", [0, 8])
def test_cylinder_example_squeezes_against_its_walls(tmp_path, gap):
    """examples/cylinder-compression, short: a 10 r aggregate squeezed by
    3 r at tau = 1e-6 s. The piston and the floor hold grains at the end;
    the side holds grains in a can of the aggregate's radius (gap 0) and
    none in one 8 r wider, which the aggregate never reaches."""
    data = tmp_path / "cpe10.data"
    subprocess.run([os.path.join(BIN, "aggjkr-build"), "cpe", "--r-agg", "10", "--seed", "1",
                    "--out", str(data)], check=True, capture_output=True)
    deck = os.path.join(ROOT, "examples", "cylinder-compression", "in.cylinder-compression")
    args = ["-var", "data", str(data), "-var", "ragg", "10", "-var", "tau", "1e-6", "-var", "gap",
            str(gap), "-var", "dmax", "3", "-var", "every", "500", "-var", "potentials",
            POTENTIALS]
    run_deck(f"include {deck}\n", tmp_path, args=args)
    rows = np.loadtxt(tmp_path / "piston.csv", delimiter=",", skiprows=1)
    delta, on_piston, on_floor, on_side = rows[:, 1], rows[:, 5], rows[:, 6], rows[:, 7]
    assert delta[-1] == pytest.approx(3 * R_GRAIN, rel=0.02)
    assert on_piston[-1] > 0 and on_floor[-1] > 0
    if gap == 0:
        assert on_side[-1] > 0 and np.abs(rows[:, 4]).max() > 0
    else:
        assert not on_side.any() and not rows[:, 4].any()
