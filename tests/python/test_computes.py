# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""The aggregate computes (doc/model.rst section 5) on hand-built configurations
with known answers."""
import os
import subprocess

import numpy as np
import pytest

from conftest import (BIN, ICE_FILE, MASS, R_GRAIN, aggregates_preamble, compute_vector,
                      new_lammps, run_lmp)

RAGG = 1.0e-6      # aggregate radius used by the computes here
L = 4.0e-6         # periodic box side in x and y

BOX = """
units si
atom_style sphere
atom_modify map array
boundary p p f
region box block 0 {L} 0 {L} 0 4e-6
create_box 1 box
fix prop all property/atom mol ghost yes
comm_modify vel yes
neighbor 2e-8 bin
timestep 1e-11
pair_style aggjkr
pair_coeff * * {ice} ice
""".format(L=L, ice=ICE_FILE)


def add_aggregate(lmp, tag0, mol, centre, offsets, vel=(0, 0, 0)):
    """Grains at centre + offsets (wrapped into the box with image flags)."""
    for k, off in enumerate(offsets):
        p = np.array(centre) + np.array(off)
        img = np.floor(p[:2] / L).astype(int)
        p[:2] -= img * L
        lmp.command(f"create_atoms 1 single {p[0]:.17g} {p[1]:.17g} {p[2]:.17g} units box")
        t = tag0 + k
        lmp.command(f"set atom {t} mol {mol}")
        lmp.command(f"set atom {t} image {img[0]} {img[1]} 0")
        lmp.command(f"set atom {t} diameter 2e-7")
        lmp.command(f"set atom {t} density 1000")
        lmp.command(f"set atom {t} vx {vel[0]} vy {vel[1]} vz {vel[2]}")
    return tag0 + len(offsets)


# two grains each, symmetric about the centre: the centre of mass is the centre
PAIR_OFFSETS = [(0, -3e-7, 0), (0, 3e-7, 0)]


def array(lmp, cid, rows, cols):
    from lammps import LMP_STYLE_GLOBAL, LMP_TYPE_ARRAY
    a = lmp.numpy.extract_compute(cid, LMP_STYLE_GLOBAL, LMP_TYPE_ARRAY)
    return np.array(a).reshape(rows, cols)


def test_contacts_across_periodic_boundary():
    lmp = new_lammps()
    lmp.commands_string(BOX)
    # aggregate 1 straddles x = 0; aggregate 2 sits across the boundary from
    # it at minimum-image distance 1.8 r_agg along x; aggregate 3 above 1 at
    # 1.9 r_agg, 35 degrees from z; 2 and 3 are apart
    c1 = np.array([0.05e-6, 2e-6, 1.5e-6])
    c2 = c1 + np.array([-1.8e-6, 0, 0])
    th = np.radians(35.0)
    c3 = c1 + 1.9e-6 * np.array([0, np.sin(th), np.cos(th)])
    t = add_aggregate(lmp, 1, 1, c1, PAIR_OFFSETS)
    t = add_aggregate(lmp, t, 2, c2, PAIR_OFFSETS)
    add_aggregate(lmp, t, 3, c3, PAIR_OFFSETS)
    lmp.commands_string(f"""
        compute chunk all chunk/atom molecule
        compute cont all agg/contact chunk {RAGG} bins 3 dmax 0.3e-6
        thermo_style custom step c_cont[1] c_cont[2] c_cont[3]
        run 0
        """)
    v = compute_vector(lmp, "cont")
    assert v[0] == 2
    assert v[1] == pytest.approx(2 * 2 / 3)
    assert v[2] == pytest.approx(0.5 * (0.2e-6 + 0.1e-6), rel=1e-9)
    a = array(lmp, "cont", 3, 6)
    # angle bins 0-30, 30-60, 60-90 deg: the 1-2 contact lies at 90 deg, the
    # 1-3 contact at 35 deg
    np.testing.assert_allclose(a[:, 0], [0, 30, 60])
    np.testing.assert_allclose(a[:, 2], [0, 0.5, 0.5])
    np.testing.assert_allclose(a[:, 3], [1 - np.cos(np.pi / 6), np.cos(np.pi / 6) - 0.5, 0.5],
                               rtol=1e-12)
    # cumulative delta_agg: 0.1 um <= 0.1 um -> 1/2, 0.2 um <= 0.2 -> 1
    np.testing.assert_allclose(a[:, 4], [0.1e-6, 0.2e-6, 0.3e-6])
    np.testing.assert_allclose(a[:, 5], [0.5, 1.0, 1.0])
    lmp.close()


def test_contact_list_as_local_data(tmp_path):
    lmp = new_lammps()
    lmp.commands_string(BOX)
    c1 = np.array([2e-6, 2e-6, 1.5e-6])
    t = add_aggregate(lmp, 1, 1, c1, PAIR_OFFSETS)
    add_aggregate(lmp, t, 2, c1 + [0, 0, 1.95e-6], PAIR_OFFSETS)
    dump = str(tmp_path / "contacts.dump")
    lmp.commands_string(f"""
        compute chunk all chunk/atom molecule
        compute cont all agg/contact chunk {RAGG}
        dump d all local 1 {dump} c_cont[1] c_cont[2] c_cont[3] c_cont[4] c_cont[5]
        run 0
        """)
    lmp.close()
    rows = [l.split() for l in open(dump).read().splitlines()[9:]]
    assert len(rows) == 1
    i, j, d, delta, theta = map(float, rows[0])
    assert (i, j) == (1, 2) and d == pytest.approx(1.95e-6) and theta == pytest.approx(0, abs=1e-6)
    assert delta == pytest.approx(0.05e-6, rel=1e-8)


def ring(n, radius):
    return [(radius * np.cos(2 * np.pi * k / n), radius * np.sin(2 * np.pi * k / n), 0.0)
            for k in range(n)]


def test_rigid_rotation_and_affine_motion():
    lmp = new_lammps()
    lmp.commands_string(BOX)
    # aggregate 1: 6 grains on a ring of radius 0.5 um spinning at omega about z,
    # centre at rest; aggregate 2: 6 grains moving together with v_ref
    omega, rho = 2.0e6, 0.5e-6
    c1 = np.array([1e-6, 1e-6, 1.5e-6])
    t = 1
    for k, off in enumerate(ring(6, rho)):
        vel = (-omega * off[1], omega * off[0], 0.0)
        t = add_aggregate(lmp, t, 1, c1, [off], vel)
    lmp.command("fix walls all wall/aggjkr zlo 0 zhi 4e-6 squeeze exp 1e-4")
    zlo, Lz, vwall = 0.0, 4e-6, 4e-6 / 1e-4
    c2 = np.array([3e-6, 3e-6, 2.5e-6])
    vref = -(c2[2] - zlo) * vwall / Lz
    for off in ring(6, rho):
        t = add_aggregate(lmp, t, 2, c2, [off], (0.0, 0.0, vref))
    lmp.commands_string(f"""
        compute chunk all chunk/atom molecule
        compute vel all agg/velocity chunk walls {RAGG}
        thermo_style custom step c_vel[1] c_vel[2] c_vel[3]
        run 0
        """)
    a = array(lmp, "vel", 2, 3)
    v = compute_vector(lmp, "vel")
    # by the definition: K_rot = 6 * m (omega rho)^2 / 2, I = 2/5 (6 m) r_agg^2
    krot = 6 * 0.5 * MASS * (omega * rho) ** 2
    inertia = 0.4 * 6 * MASS * RAGG ** 2
    vrot = RAGG * np.sqrt(krot / (0.5 * inertia))
    assert a[0, 1] == pytest.approx(vrot, rel=1e-9)
    assert a[0, 0] == pytest.approx(abs(-(c1[2] - zlo) * vwall / Lz), rel=1e-9)  # at rest
    assert a[1, 0] == pytest.approx(0.0, abs=1e-9 * abs(vref))    # moves with v_ref
    assert a[1, 1] == pytest.approx(0.0, abs=1e-9)
    assert v[1] == pytest.approx(np.sqrt(vrot ** 2 / 2), rel=1e-9)
    assert v[2] == pytest.approx(2 * np.pi * RAGG / 1e-4)
    lmp.close()


def test_section_of_a_grain_layer():
    lmp = new_lammps()
    lmp.commands_string(BOX)
    z0 = 1.0e-6
    t = 1
    for ix in range(4):
        for iy in range(4):
            t = add_aggregate(lmp, t, 1, (0.5e-6 + ix * 1e-6, 0.5e-6 + iy * 1e-6, z0), [(0, 0, 0)])
    lmp.commands_string("""
        fix walls all wall/aggjkr zlo 0 zhi 4e-6 squeeze none
        compute sect all agg/section walls 400
        run 0
        """)
    a = array(lmp, "sect", 400, 2)
    z = (np.arange(400) + 0.5) * 1e-8
    np.testing.assert_allclose(a[:, 0], z, rtol=1e-12)
    expected = 16 * np.pi * np.clip(R_GRAIN ** 2 - (z - z0) ** 2, 0, None) / (L * L)
    np.testing.assert_allclose(a[:, 1], expected, rtol=1e-12, atol=1e-15)
    assert a[:, 1].max() > 0.03
    lmp.close()


@pytest.fixture(scope="module")
def cpe16(tmp_path_factory):
    out = str(tmp_path_factory.mktemp("c") / "cpe16.data")
    res = subprocess.run([os.path.join(BIN, "aggjkr-build"), "cpe", "--r-agg", "16", "--seed", "1",
                          "--out", out], check=True, capture_output=True, text=True)
    z = float(res.stdout.split("mean coordination ")[1].split()[0])
    return out, z


def test_coordination_of_fresh_aggregate_is_the_builders(cpe16):
    data, z_builder = cpe16
    lmp = new_lammps()
    lmp.commands_string(f"""
        units si
        atom_style sphere
        fix mol all property/atom mol ghost yes
        read_data {data} fix mol NULL Molecules
        comm_modify vel yes
        neighbor 2e-8 bin
        pair_style aggjkr
        pair_coeff * * {ICE_FILE} ice
        compute z all agg/coordination
        thermo_style custom step c_z[1] c_z[2]
        run 0
        """)
    v = compute_vector(lmp, "z")
    assert v[0] == pytest.approx(z_builder, abs=5e-4)     # builder prints 3 decimals
    assert v[2] == 2048
    lmp.close()


def test_band_contact_counts():
    from conftest import place, two_grains
    lmp = new_lammps()
    two_grains(lmp)
    lmp.commands_string("fix mol all property/atom mol ghost yes\nset atom 1 mol 1\n"
                        "set atom 2 mol 2\ncompute z all agg/coordination")
    place(lmp, 0.5)
    place(lmp, -0.6)            # attractive band: no geometric overlap, still a contact
    lmp.command("run 0")
    v = compute_vector(lmp, "z")
    assert v[0] == 1.0 and v[1] == 0.0         # two aggregates: not inside one
    lmp.close()


def test_mpi_matches_serial_on_a_pile(tmp_path, pile10):
    """A small pile squeezed by 18% in 2000 steps on 1 and 2 ranks. The computes'
    R_AGG is 1.1 r_agg, so that the RBD contacts (centres 2 r_agg apart) are
    contacts by a margin and round-off cannot decide them; some of them are
    made through the periodic images in x and y, and after the squeeze
    grains of different aggregates touch."""
    from aggjkr.io.datafile import DataFile
    d = DataFile(pile10)
    R, L = 1.1e-6, d.lengths
    centres = np.array([d.unwrapped()[d.mol == m].mean(axis=0) for m in np.unique(d.mol)])
    through_image = direct = 0
    for a in range(len(centres)):
        for b in range(a + 1, len(centres)):
            delta = centres[b] - centres[a]
            wrapped = delta.copy()
            wrapped[:2] -= L[:2] * np.round(delta[:2] / L[:2])
            if np.linalg.norm(wrapped) <= 2 * R:
                direct += np.linalg.norm(delta) <= 2 * R
                through_image += np.linalg.norm(delta) > 2 * R
    assert through_image >= 1 and direct >= 1, (direct, through_image)

    deck = aggregates_preamble().format(data=pile10, ice=ICE_FILE) + f"""
fix walls all wall/aggjkr zlo 0 zhi $(zhi:%.17g) squeeze exp 2e-7
fix nve all nve
timestep 2e-11
compute chunk all chunk/atom molecule
compute z all agg/coordination
compute vel all agg/velocity chunk walls {R}
compute sect all agg/section walls 20
compute cont all agg/contact chunk {R}
# in the thermo output, so that they are current for the print (29Sep2021)
thermo_style custom step c_cont[1] c_cont[3] c_z[1] c_z[2] c_vel[1] c_vel[2] c_sect[10][2]
thermo 1000
run 2000
print "VALUES $(c_cont[1]) $(c_cont[3]:%.15e) $(c_z[1]:%.15e) $(c_z[2]:%.15e) $(c_vel[1]:%.15e) $(c_vel[2]:%.15e) $(c_sect[10][2]:%.15e)"
"""
    vals = []
    for n in (1, 2):
        w = tmp_path / f"n{n}"
        os.makedirs(w)
        rc, out = run_lmp(deck, str(w), n)
        assert rc == 0, out
        vals.append([float(x) for x in out.split("VALUES ")[1].split()[:7]])
    assert vals[0][0] == direct + through_image          # the contacts found above
    assert vals[0][2] > vals[0][3]                        # grain contacts between aggregates
    assert vals[1][0] == vals[0][0]
    np.testing.assert_allclose(vals[0][1:], vals[1][1:], rtol=1e-9)


@pytest.mark.parametrize("cmds,needle", [
    ("compute z all agg/coordination", "needs molecule IDs"),
    ("fix prop all property/atom mol\ncompute c all agg/contact nochunk 1e-6\nrun 0",
     "chunk compute ID 'nochunk' does not exist"),
    ("fix prop all property/atom mol\ncompute chunk all chunk/atom molecule\n"
     "compute c all agg/contact chunk -1e-6", "must be > 0"),
    ("fix prop all property/atom mol\ncompute chunk all chunk/atom molecule\n"
     "compute v all agg/velocity chunk nowall 1e-6\nrun 0", "fix ID 'nowall' does not exist"),
    ("compute s all agg/section nowall 10\nrun 0", "fix ID 'nowall' does not exist"),
])
def test_bad_input(cmds, needle):
    lmp = new_lammps()
    lmp.commands_string(BOX.replace("fix prop all property/atom mol ghost yes\n", ""))
    lmp.command("create_atoms 1 single 1e-6 1e-6 1e-6 units box")
    lmp.command("set atom 1 diameter 2e-7")
    with pytest.raises(Exception) as err:
        lmp.commands_string(cmds)
    lmp.close()
    assert needle in str(err.value), str(err.value)


def test_fresh_values_after_a_change_at_the_same_step():
    """Two 'run 0' at one timestep with the aggregates moved in between:
    the computes must report the new configuration, not the first one."""
    lmp = new_lammps()
    lmp.commands_string(BOX)
    c1 = np.array([2e-6, 2e-6, 1.5e-6])
    t = add_aggregate(lmp, 1, 1, c1, PAIR_OFFSETS)
    add_aggregate(lmp, t, 2, c1 + [0, 0, 1.9e-6], PAIR_OFFSETS)
    lmp.commands_string(f"""
        fix walls all wall/aggjkr zlo 0 zhi 4e-6
        compute chunk all chunk/atom molecule
        compute cont all agg/contact chunk {RAGG}
        compute vel all agg/velocity chunk walls {RAGG}
        thermo_style custom step c_cont[1] c_vel[1]
        run 0
        """)
    assert compute_vector(lmp, "cont")[0] == 1
    assert compute_vector(lmp, "vel")[0] == 0.0
    lmp.commands_string("""
        group two molecule 2
        displace_atoms two move 0 0 0.3e-6 units box
        velocity two set 0.5 0 0
        run 0
        """)
    assert compute_vector(lmp, "cont")[0] == 0
    assert compute_vector(lmp, "vel")[0] == pytest.approx(0.5 / np.sqrt(2), rel=1e-12)
    lmp.close()
