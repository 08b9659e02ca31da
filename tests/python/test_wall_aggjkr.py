# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""fix wall/aggjkr (doc/model.rst sections 1-3, 6): the JKR law at the walls,
hysteresis, wall motion, energy balance, MPI, bad input."""
import math
import os
import struct
import subprocess

import numpy as np
import pytest

from aggjkr.physics import jkr
from conftest import (BIN, ICE_FILE, ICE_WALL, R_GRAIN, grain_box, new_lammps, read_state,
                      roots_force, run_lmp)

D0, FC = ICE_WALL.delta0, ICE_WALL.Fc


def reference_force(s):
    return roots_force(ICE_WALL, s)


ONE_GRAIN = grain_box("p p f", (0, 1e-6), ((0, 0, 5e-7),)) + """
pair_style aggjkr
pair_coeff * * {ice} ice
fix walls all wall/aggjkr zlo 0 zhi 9e-7 {squeeze}
fix_modify walls energy yes
"""


def wall_vector(lmp, n=15):
    from conftest import fix_vector
    return fix_vector(lmp, "walls", n)


def grain_at(lmp, z):
    lmp.command(f"set atom 1 z {z:.17g}")
    lmp.command("run 0")
    return lmp.numpy.extract_atom("f")[0][2], wall_vector(lmp)


def test_wall_table1_force_and_hysteresis():
    lmp = new_lammps()
    lmp.commands_string(ONE_GRAIN.format(ice=ICE_FILE, squeeze="squeeze none"))
    # apart: nothing; touch the bottom wall and press to 0.5 delta0
    fz, vec = grain_at(lmp, R_GRAIN + 0.3 * D0)
    assert fz == 0.0 and vec[13] == 0
    fz, vec = grain_at(lmp, R_GRAIN - 0.5 * D0)
    assert fz == pytest.approx(reference_force(0.5), rel=1e-10)
    assert vec[0] == pytest.approx(fz, rel=1e-12)          # force on the bottom wall
    assert vec[2] == pytest.approx(fz / 1e-12, rel=1e-12)  # pressure: force / (Lx Ly)
    # equilibrium and the attractive band down to delta_c
    fz, _ = grain_at(lmp, R_GRAIN - D0)
    assert abs(fz) < 1e-10 * FC
    for s in (-0.3, -0.6, -0.82):
        fz, vec = grain_at(lmp, R_GRAIN - s * D0)
        assert fz == pytest.approx(reference_force(s), rel=1e-9), s
        assert vec[13] == 1
    fz, vec = grain_at(lmp, R_GRAIN + 0.83 * D0)
    assert fz == 0.0 and vec[13] == 0
    assert vec[12] == pytest.approx(jkr.energy_ratio(jkr.X_BREAK) * FC * D0, rel=1e-12)
    # not re-formed in the band from outside
    fz, _ = grain_at(lmp, R_GRAIN + 0.3 * D0)
    assert fz == 0.0
    # the top wall pushes down
    fz, vec = grain_at(lmp, 9e-7 - R_GRAIN + 0.5 * D0)
    assert fz == pytest.approx(-reference_force(0.5), rel=1e-10)
    assert vec[1] == pytest.approx(reference_force(0.5), rel=1e-10) and vec[14] == 1
    lmp.close()


def test_wall_contact_survives_restart(tmp_path):
    lmp = new_lammps()
    lmp.commands_string(ONE_GRAIN.format(ice=ICE_FILE, squeeze="squeeze none"))
    grain_at(lmp, R_GRAIN - 0.5 * D0)
    f_band, _ = grain_at(lmp, R_GRAIN + 0.6 * D0)
    rst = str(tmp_path / "wall.restart")
    lmp.command(f"write_restart {rst}")
    lmp.close()
    lmp = new_lammps()
    lmp.commands_string(f"read_restart {rst}\nneighbor 2e-8 bin\n"
                        "fix walls all wall/aggjkr zlo 0 zhi 9e-7 squeeze none\nrun 0")
    assert lmp.numpy.extract_atom("f")[0][2] == pytest.approx(f_band, rel=1e-12)
    assert f_band == pytest.approx(reference_force(-0.6), rel=1e-9)
    lmp.close()


@pytest.mark.parametrize("what,tag,other,message", [
    ("pair", struct.pack("<5i", -3, 0, 0, 1, 1), struct.pack("<5i", -2, 0, 0, 1, 1),
     "pair's settings and coefficients in format 2, this build reads format 3 only"),
    ("pair totals", struct.pack("<d", -1008.0), struct.pack("<d", -6.0),
     "running totals in format 1 (tag -6), this build reads format 2"),
    ("walls", struct.pack("<d", -4.0), struct.pack("<d", -3.0),
     "walls' state in format 3, this build reads format 4 only"),
])
def test_restart_file_of_another_format_is_refused(tmp_path, what, tag, other, message):
    """Each style reads its one restart format: a file whose pair, totals
    or wall state carries another format tag stops the run, naming the
    format and what to do."""
    lmp = new_lammps()
    lmp.commands_string(ONE_GRAIN.format(ice=ICE_FILE, squeeze="squeeze none"))
    grain_at(lmp, R_GRAIN - 0.5 * D0)
    rst = tmp_path / "wall.restart"
    lmp.command(f"write_restart {rst}")
    lmp.close()
    data = rst.read_bytes()
    assert data.count(tag) == 1, what
    (tmp_path / "other.restart").write_bytes(data.replace(tag, other))
    rc, out = run_lmp("read_restart other.restart\nneighbor 2e-8 bin\n"
                      "fix walls all wall/aggjkr zlo 0 zhi 9e-7 squeeze none\nrun 0\n",
                      str(tmp_path))
    assert rc != 0 and message in out, out[-2000:]
    assert "resume the run with the USER-AGGJKR version that wrote the file" in out


def test_grain_settles_at_delta0():
    lmp = new_lammps()
    lmp.commands_string(ONE_GRAIN.format(ice=ICE_FILE, squeeze="squeeze none"))
    lmp.commands_string(f"""
        set atom 1 z {R_GRAIN + 5e-9}
        set atom 1 vz -0.3
        fix nve all nve
        run 60000
        """)
    z = lmp.numpy.extract_atom("x")[0][2]
    fz = lmp.numpy.extract_atom("f")[0][2]
    assert (R_GRAIN - z) / D0 == pytest.approx(1.0, abs=1e-6)
    assert abs(fz) < 1e-6 * FC
    lmp.close()


@pytest.mark.parametrize("squeeze,formula", [
    ("squeeze exp 2e-7", lambda t: 9e-7 * math.exp(-t / 2e-7)),
    ("squeeze velocity 3.0", lambda t: 9e-7 - 3.0 * t),
])
def test_top_wall_follows_formula_across_restart(tmp_path, squeeze, formula):
    lmp = new_lammps()
    lmp.commands_string(ONE_GRAIN.format(ice=ICE_FILE, squeeze=squeeze))
    lmp.commands_string("fix nve all nve\nrun 3000")
    t = 3000 * 1e-11
    vec = wall_vector(lmp)
    assert vec[5] == pytest.approx(formula(t), rel=1e-13, abs=1e-22)
    assert vec[4] == pytest.approx(formula(t), rel=1e-13)      # L_z, bottom at 0
    rst = str(tmp_path / "w.restart")
    lmp.command(f"write_restart {rst}")
    lmp.close()
    lmp = new_lammps()
    lmp.commands_string(f"read_restart {rst}\nneighbor 2e-8 bin\n"
                        f"fix walls all wall/aggjkr zlo 0 zhi 9e-7 {squeeze}\n"
                        "timestep 1e-11\nfix nve all nve\nrun 2000")
    vec = wall_vector(lmp)
    assert vec[5] == pytest.approx(formula(5000 * 1e-11), rel=1e-13)
    speed = 9e-7 * math.exp(-5e-8 / 2e-7) / 2e-7 if "exp" in squeeze else 3.0
    assert vec[6] == pytest.approx(speed, rel=1e-12)
    lmp.close()


COMPRESSION = """
units si
atom_style sphere
boundary p p f
fix mol all property/atom mol ghost yes
read_data {data} fix mol NULL Molecules
change_box all x final -1.5e-6 1.5e-6 y final -1.5e-6 1.5e-6 z final -1.3e-6 1.3e-6
comm_modify vel yes
neighbor 2e-8 bin
neigh_modify delay 0 every 1 check yes
pair_style aggjkr
pair_coeff * * {ice} ice
fix walls all wall/aggjkr zlo -1e-6 zhi 1e-6 squeeze exp 3e-7
fix_modify walls energy yes
fix nve all nve
timestep 1e-11
compute jkr all pair aggjkr
compute pe_pair all pe pair
variable balance equal ke+c_pe_pair+f_walls[11]+c_jkr[4]+c_jkr[5]+f_walls[12]+f_walls[13]-f_walls[9]-f_walls[10]
thermo_style custom step ke c_pe_pair f_walls[1] f_walls[2] f_walls[10] c_jkr[3] v_balance
thermo_modify format float %.16g
thermo 500
"""


@pytest.fixture(scope="module")
def aggregate(tmp_path_factory):
    out = str(tmp_path_factory.mktemp("agg") / "cpe10.data")
    subprocess.run([os.path.join(BIN, "aggjkr-build"), "cpe", "--r-agg", "10", "--seed", "2",
                    "--out", out], check=True, capture_output=True)
    return out


def test_energy_balance_of_compression(aggregate):
    lmp = new_lammps()
    lmp.commands_string(COMPRESSION.format(data=aggregate, ice=ICE_FILE))
    rows = []
    for _ in range(12):
        lmp.command("run 500")
        rows.append([lmp.extract_variable("balance"), lmp.get_thermo("ke"),
                     wall_vector(lmp)[9], wall_vector(lmp)[1]])
    lmp.close()
    rows = np.array(rows)
    work = rows[-1, 2]
    drift = np.abs(rows[:, 0] - rows[0, 0]).max()
    print(f"work by the top wall {work:.4e} J, balance drift {drift:.3e} J "
          f"({drift / work:.2e} of the work)")
    assert rows[-1, 3] > 0.0, "the top wall never pressed the aggregate"
    assert work > 0.0
    assert drift < 2e-3 * work


def test_mpi_matches_serial(tmp_path, aggregate):
    deck = COMPRESSION.format(data=aggregate, ice=ICE_FILE)
    deck += ("run 3000\nprint \"WALLS $(f_walls[1]:%.15e) $(f_walls[2]:%.15e) "
             "$(f_walls[10]:%.15e)\"\n"
             "write_dump all custom final.dump id x y z vx vy vz modify format float %.17g\n")
    res = {}
    for n in (1, 2):
        d = tmp_path / f"n{n}"
        os.makedirs(d)
        rc, out = run_lmp(deck, str(d), n)
        assert rc == 0, out
        walls = [float(w) for w in out.split("WALLS ")[1].split()[:3]]
        res[n] = (walls, read_state(os.path.join(d, "final.dump")))
    assert res[1][0][1] > 0
    np.testing.assert_allclose(res[1][0], res[2][0], rtol=1e-8, atol=1e-14)
    a, b = res[1][1], res[2][1]
    assert np.abs(a[:, 1:4] - b[:, 1:4]).max() < 1e-12 * np.abs(a[:, 1:4]).max()


BAD = grain_box("p p {zb}", (0, 1e-6), ((0, 0, "{z}"),)) + """
pair_style aggjkr
pair_coeff {coeff}
fix walls all wall/aggjkr {args}
fix nve all nve
run {steps}
"""


@pytest.mark.parametrize("zb,z,coeff,args,steps,needle", [
    ("p", 5e-7, "* * {ice} ice", "zlo 0 zhi 9e-7", 0, "non-periodic z boundary"),
    ("f", 5e-7, "* * {ice} ice", "zlo -1e-7 zhi 9e-7", 0, "outside the box"),
    ("f", 5e-7, "* * {ice} ice", "zlo 0 zhi 2e-6", 0, "outside the box"),
    ("f", 5e-7, "* * {ice} ice", "zlo 5e-7 zhi 4e-7", 0, "must lie above"),
    ("f", 9.5e-7, "* * {ice} ice", "zlo 0 zhi 9e-7", 0, "start behind a wall"),
    ("f", 5e-7, "* * {ice} ice", "zlo 0 zhi 9e-7 squeeze velocity 100", 1000,
     "would reach the bottom wall"),
    ("f", 5e-7, "* * {ice} ice", "zlo 0 zhi 9e-7 squeeze exp -1", 0, "must be > 0"),
    ("f", 5e-7, "* * {ice} ice", "zlo 0 zhi 9e-7 squeeze spiral 1", 0, "Unknown squeeze mode"),
    ("f", 5e-7, "* * {ice} ice", "zlo 0 zhi 9e-7 colour red", 0, "Unknown fix wall/aggjkr keyword"),
    ("f", 5e-7, "* * {ice} ice", "zhi 9e-7", 0, "needs zlo and zhi"),
    ("f", 5e-7, "* * {ice} ice", "zlo 0 zhi 9e-7 material 7e9 0.25 0.1 0.7 -8e-10", 0,
     "must be >= 0"),
    # friction needs xi_r_crit > 0: of the wall's own material, or of the grains' type
    ("f", 5e-7, "* * {ice} ice", "zlo 0 zhi 9e-7 tangential wada material 7e9 0.25 0.1 0.7", 0,
     "wada: xi_r_crit = 0 must be > 0"),
    ("f", 5e-7, "1 1 7e9 0.25 0.1 0.7", "zlo 0 zhi 9e-7 tangential wada", 0,
     "atom type 1: xi_r_crit = 0 must be > 0"),
    # a valid material that the grains' size puts outside the law (aggjkr_material.h)
    ("f", 5e-7, "* * {ice} ice", "zlo 0 zhi 9e-7 material 0.25 0.25 0.1 0.7", 0,
     "> reduced radius"),
    ("f", 5e-7, "* * {ice} ice", "zlo 0 zhi 9e-7 material 1e300 0.25 0.1 0.7", 0,
     "out of the contact law's range"),
])
def test_bad_input(zb, z, coeff, args, steps, needle):
    lmp = new_lammps()
    with pytest.raises(Exception) as err:
        lmp.commands_string(BAD.format(zb=zb, z=z, coeff=coeff.format(ice=ICE_FILE), args=args,
                                       steps=steps))
    lmp.close()
    assert needle in str(err.value), str(err.value)


def test_needs_a_material():
    lmp = new_lammps()
    with pytest.raises(Exception) as err:
        lmp.commands_string(BAD.format(zb="f", z=5e-7, coeff="* * {ice} ice".format(ice=ICE_FILE),
                                       args="zlo 0 zhi 9e-7", steps=0)
                            .replace("pair_style aggjkr", "pair_style zero 1e-7")
                            .replace(f"pair_coeff * * {ICE_FILE} ice", "pair_coeff * *"))
    lmp.close()
    assert "takes the grain material from pair_style aggjkr" in str(err.value)
