# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""LAMMPS workflows around the package's styles: each works, or stops with
an error that names the cause. Forces are checked against the numpy JKR
law with numpy's polynomial roots (independent of the C++ closed form)."""
import os
import tempfile

import numpy as np
import pytest

from aggjkr.physics import jkr
from conftest import (ICE_FILE, ICE_PAIR, LAMMPS_DATE, R_GRAIN, TWO_GRAINS, compute_vector,
                      fix_vector, force_on, grain_box, jkr_stat, needs_lammps, new_lammps,
                      roots_force, run_lmp)

D0, FC = ICE_PAIR.delta0, ICE_PAIR.Fc


def raises(commands, needle):
    """The commands stop with a LAMMPS error whose full text (from the log:
    the Python exception holds only its first 100 characters) has needle."""
    with tempfile.TemporaryDirectory() as d:
        log = os.path.join(d, "log.lammps")
        lmp = new_lammps(log)
        with pytest.raises(Exception):
            lmp.commands_string(commands)
        lmp.close()
        text = open(log).read()
    errors = [l for l in text.splitlines() if l.startswith("ERROR")]
    assert errors and needle in errors[-1], errors
    return errors[-1]


# ---------------------------------------------------------------- bad material and grains

def test_zero_surface_energy_is_refused():
    raises(TWO_GRAINS + "pair_style aggjkr\npair_coeff * * 7e9 0.25 0.0 0.0\n",
           "gamma = 0 must be a finite number > 0")


def test_zero_surface_energy_of_wall_material_is_refused():
    raises(TWO_GRAINS.replace("boundary p p p", "boundary p p f") +
           "pair_style aggjkr\npair_coeff * * {}\n".format(f"{ICE_FILE} ice") +
           "fix w all wall/aggjkr zlo -5e-7 zhi 5e-7 material 7e9 0.25 0 0.7\n",
           "fix wall/aggjkr material: surface energy gamma = 0 must be a finite number > 0")


def test_grain_of_radius_zero_is_refused():
    raises(TWO_GRAINS + f"set atom 2 diameter 0\npair_style aggjkr\npair_coeff * * {ICE_FILE} ice\n"
           "run 0\n", "atom 2 has radius 0")


def test_malformed_material_file_is_a_lammps_error(tmp_path):
    bad = tmp_path / "bad.aggjkr"
    bad.write_text("# UNITS: si\nice 7e9 0.25 zero 0.7168\n")
    msg = raises(TWO_GRAINS + f"pair_style aggjkr\npair_coeff * * {bad} ice\n",
                 "cannot read material file")
    assert "name E nu gamma C_D" in msg and "'zero' is not a number" in msg


# ---------------------------------------------------------------- time

WALL_DECK = TWO_GRAINS.replace("boundary p p p", "boundary p p f") + f"""
pair_style aggjkr
pair_coeff * * {ICE_FILE} ice
set atom 2 x 1.99e-7
fix walls all wall/aggjkr zlo -5e-7 zhi 1.005e-7 squeeze exp 1e-6
fix nve all nve
"""


def test_reset_timestep_changes_nothing():
    """The top wall moves with the time the grains were integrated: a run
    of 2000 steps, reset_timestep 0 (which also zeroes LAMMPS's own clock)
    and 1000 more steps ends where 3000 straight steps do: wall position,
    wall work, damping and break totals of the wall and the pair."""
    def totals(commands):
        lmp = new_lammps()
        lmp.commands_string(WALL_DECK + "compute jkr all pair aggjkr\n"
                            "thermo_style custom step c_jkr[4]\n" + commands)
        v = np.r_[fix_vector(lmp, "walls", 13), jkr_stat(lmp, 4)]
        lmp.close()
        return v
    straight = totals("run 3000\n")
    reset = totals("run 2000\nreset_timestep 0\nrun 1000\n")
    expect = -5e-7 + (1.005e-7 + 5e-7) * np.exp(-3000 * 1e-11 / 1e-6)
    assert straight[5] == pytest.approx(expect, rel=1e-12)
    assert straight[9] != 0 and straight[11] > 0 and straight[13] > 0
    np.testing.assert_allclose(reset, straight, rtol=1e-9, atol=0)


def test_timestep_change_keeps_the_squeeze():
    lmp = new_lammps()
    lmp.commands_string(WALL_DECK + "run 1000\ntimestep 2e-11\nrun 500\n")
    top = fix_vector(lmp, "walls", 13)[5]
    lmp.close()
    t = 1000 * 1e-11 + 500 * 2e-11
    assert top == pytest.approx(-5e-7 + 6.005e-7 * np.exp(-t / 1e-6), rel=1e-12)


def test_respa_is_refused():
    raises(WALL_DECK + "run_style respa 2 2\nrun 1\n", "run_style respa")


# ---------------------------------------------------------------- grains that change or arrive

@needs_lammps(20220000, "fix adapt diameter (atom_style sphere 1)")
def test_fix_adapt_diameter_uses_the_new_radius():
    """Cached per-type constants would keep the old radius: after fix adapt
    shrinks both grains to 0.9 r the force is the JKR force of R* = 0.45 r."""
    lmp = new_lammps()
    lmp.commands_string(TWO_GRAINS.replace("atom_style sphere", "atom_style sphere 1") + f"""
pair_style aggjkr
pair_coeff * * {ICE_FILE} ice
compute jkr all pair aggjkr
variable d equal 1.8e-7
fix shrink all adapt 1 atom diameter v_d reset no
run 1
""")
    small = jkr.Contact.pair(0.9 * R_GRAIN, 7e9, 0.25, 0.1, 0.7168)
    s = 0.5
    lmp.command(f"set atom 2 x {1.8e-7 - s * small.delta0:.17g}")
    lmp.command("set atom 2 vx 0 vy 0 vz 0")
    lmp.command("run 0")
    f = force_on(lmp, 2)[0]
    lmp.close()
    assert f == pytest.approx(roots_force(small, s), rel=1e-9)


@needs_lammps(20220000, "fix adapt diameter (atom_style sphere 1)")
def test_fix_adapt_growing_past_the_cutoff_is_refused():
    raises(TWO_GRAINS.replace("atom_style sphere", "atom_style sphere 1") + f"""
pair_style aggjkr
pair_coeff * * {ICE_FILE} ice
variable d equal 2.2e-7
fix grow all adapt 1 atom diameter v_d reset no
run 2
""", "grew larger than any grain of its type")


# a grain of 1 nm (R* = 0.25 nm on another) is past the law's range for ice,
# a0 > R* below R* = 9 pi gamma / E* = 0.76 nm (tests/unit: RangeOfGrainSizes);
# a wall has R* = r = 0.5 nm. The run starts with 0.1 um grains, inside it.
TINY_RANGE = "contact radius a0"
WALL_ONLY = (f"pair_style zero 3e-7\npair_coeff * *\n"
             "fix walls all wall/aggjkr zlo -5e-7 zhi 4e-7 squeeze none material 7e9 0.25 0.1 0.7168\n")


@needs_lammps(20220000, "fix adapt diameter (atom_style sphere 1)")
@pytest.mark.parametrize("where", ["pair", "wall"])
def test_fix_adapt_shrinking_past_the_law_range_is_refused(where):
    """The run starts inside the law's range; fix adapt shrinks the grains
    to 1 nm at step 2 (not at its setup, which the setup's checks see):
    the pair (and a wall, under pair zero) stop there."""
    styles = (f"pair_style aggjkr\npair_coeff * * {ICE_FILE} ice\n" if where == "pair"
              else WALL_ONLY)
    text = raises(TWO_GRAINS.replace("atom_style sphere", "atom_style sphere 1")
                  .replace("boundary p p p", "boundary p p f") + styles + """
fix nve all nve
variable d equal ternary(step<2,2e-7,1e-9)
fix shrink all adapt 1 atom diameter v_d reset no
run 4
""", TINY_RANGE)
    assert ("Pair aggjkr" if where == "pair" else "at a wall") in text
    assert "at step 2" in text and "which fix adapt resized" in text


@pytest.mark.parametrize("where", ["pair", "wall"])
def test_deposited_grain_past_the_law_range_is_refused(tmp_path, where):
    """Type 2 has a 0.1 um grain when the run starts, so the range checked
    at init is that of 0.1 um grains; fix deposit then adds a 1 nm grain of
    type 2: the pair (and a wall, under pair zero) stop at its insertion."""
    mol = tmp_path / "tiny.mol"
    mol.write_text("one grain\n\n1 atoms\n\nCoords\n\n1 0 0 0\n\nTypes\n\n1 2\n\n"
                   "Diameters\n\n1 1e-9\n\nMasses\n\n1 5.2e-25\n")
    styles = (f"pair_style aggjkr\npair_coeff * * {ICE_FILE} ice ice\n" if where == "pair"
              else WALL_ONLY)
    text = raises(grain_box("p p f", types=2, grains=((2, 0, 0, -2e-7),)) + styles + f"""
molecule tiny {mol}
region slot block 2e-7 3e-7 2e-7 3e-7 1e-7 2e-7
fix drop all deposit 1 0 5 12345 region slot mol tiny near 1e-9 units box
fix nve all nve
run 10
""", TINY_RANGE)
    assert ("Pair aggjkr" if where == "pair" else "at a wall") in text
    assert "or fix deposit inserted" in text


def test_deposited_grains_of_a_new_type_touch(tmp_path):
    """Type 2 has no grains when the run starts; fix deposit drops one (a
    molecule file with its diameter) onto a type-1 grain: the cutoff covers
    it and the contact forms."""
    mol = tmp_path / "grain.mol"
    mol.write_text("one grain\n\n1 atoms\n\nCoords\n\n1 0 0 0\n\nTypes\n\n1 2\n\n"
                   "Diameters\n\n1 2e-7\n\nMasses\n\n1 4.18879e-18\n")
    lmp = new_lammps()
    lmp.commands_string(grain_box("p p f", types=2, grains=((0, 0, -2e-7),)) + f"""
pair_style aggjkr
pair_coeff * * {ICE_FILE} ice ice
compute jkr all pair aggjkr
molecule grain {mol}
region slot block -1e-9 1e-9 -1e-9 1e-9 1e-9 2e-9
fix drop all deposit 1 0 1 12345 region slot mol grain vz -1 -1 near 1e-9 units box
group base type 1
fix hold base setforce 0 0 0
fix nve all nve
timestep 1e-11
run 2000
""")
    formed = jkr_stat(lmp, 2)
    natoms = lmp.get_natoms()
    lmp.close()
    assert natoms == 2
    assert formed >= 1


# ---------------------------------------------------------------- styles combined

def test_hybrid_with_null_types_and_a_wall_on_one_of_them():
    """Type 1 is aggjkr, type 2 another style: pair_coeff * * FILE takes NULL,
    and the wall needs the material of its own group's types only."""
    lmp = new_lammps()
    lmp.commands_string(grain_box("p p f", types=2, grains=(
        (1, 0, 0, 0), (1, 1.99e-7, 0, 0), (2, 0, 3e-7, 0))) + f"""
pair_style hybrid aggjkr zero 1e-7
pair_coeff * * aggjkr {ICE_FILE} ice NULL
pair_coeff 1 2 zero
pair_coeff 2 2 zero
group grains type 1
fix walls grains wall/aggjkr zlo -5e-7 zhi 5e-7
run 0
""")
    f = force_on(lmp, 2)[0]
    s = (2e-7 - 1.99e-7) / D0
    assert f == pytest.approx(roots_force(ICE_PAIR, s), rel=1e-9)
    # pulled into the attractive band: the contact holds (its state lives in
    # the aggjkr sub-style's history), at the JKR force there
    lmp.command(f"set atom 2 x {2 * R_GRAIN + 0.6 * D0:.17g}")
    lmp.command("run 0")
    f = force_on(lmp, 2)[0]
    lmp.close()
    assert f == pytest.approx(roots_force(ICE_PAIR, -0.6), rel=1e-9) and f < 0


def test_two_aggjkr_instances_in_hybrid_keep_their_own_contacts():
    lmp = new_lammps()
    lmp.commands_string(grain_box(z=(-1e-6, 1e-6), half=1e-6, types=2, grains=(
        (1, 0, 0, 0), (1, 1.99e-7, 0, 0), (2, 0, 5e-7, 0), (2, 1.995e-7, 5e-7, 0))) + f"""
pair_style hybrid aggjkr aggjkr
pair_coeff * * aggjkr 1 {ICE_FILE} ice NULL
pair_coeff * * aggjkr 2 {ICE_FILE} NULL ice
pair_coeff 1 2 none
run 0
""")
    f2, f4 = force_on(lmp, 2)[0], force_on(lmp, 4)[0]
    assert f2 == pytest.approx(roots_force(ICE_PAIR, 1e-9 / D0), rel=1e-9)
    assert f4 == pytest.approx(roots_force(ICE_PAIR, 0.5e-9 / D0), rel=1e-9)
    # both pairs pulled into the attractive band: each instance kept its own
    # pair's contact, so both pull at the JKR force of the band
    lmp.command(f"set atom 2 x {2 * R_GRAIN + 0.3 * D0:.17g}")
    lmp.command(f"set atom 4 x {2 * R_GRAIN + 0.7 * D0:.17g}")
    lmp.command("run 0")
    f2, f4 = force_on(lmp, 2)[0], force_on(lmp, 4)[0]
    lmp.close()
    assert f2 == pytest.approx(roots_force(ICE_PAIR, -0.3), rel=1e-9)
    assert f4 == pytest.approx(roots_force(ICE_PAIR, -0.7), rel=1e-9)


@needs_lammps(20230802, "special bits kept by fix NEIGH_HISTORY (29Sep2021 clears them)")
def test_special_bonds_zero_excludes_bonded_grains():
    """A bonded pair with special_bonds lj 0 (coul 1 keeps it in the
    neighbor list) has no contact force, as in pair granular."""
    base = f"""
units si
atom_style hybrid sphere bond
boundary p p p
region box block -5e-7 5e-7 -5e-7 5e-7 -5e-7 5e-7
create_box 1 box bond/types 1 extra/bond/per/atom 1 extra/special/per/atom 2
create_atoms 1 single 0 0 0
create_atoms 1 single 1.99e-7 0 0
set type 1 diameter 2e-7
set type 1 density 1000
comm_modify vel yes
neighbor 2e-8 bin
bond_style zero
bond_coeff 1
pair_style aggjkr
pair_coeff * * {ICE_FILE} ice
"""
    forces = {}
    for lj in (0.0, 1.0):
        lmp = new_lammps()
        lmp.commands_string(base + f"special_bonds lj {lj} 1.0 1.0 coul 1.0 1.0 1.0\n"
                            "create_bonds single/bond 1 1 2\nrun 0\n")
        forces[lj] = force_on(lmp, 2)[0]
        lmp.close()
    assert forces[0.0] == 0.0
    assert forces[1.0] == pytest.approx(roots_force(ICE_PAIR, 1e-9 / D0), rel=1e-9)


@pytest.mark.skipif(LAMMPS_DATE >= 20230802, reason="only older LAMMPS refuses")
def test_special_bonds_zero_is_refused_on_old_lammps():
    raises(grain_box(grains=()).replace("atom_style sphere", "atom_style hybrid sphere bond")
           .replace("create_box 1 box", "create_box 1 box bond/types 1 extra/bond/per/atom 1 "
                    "extra/special/per/atom 2")
           .replace("set group all", "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 1.99e-7 0 0"
                    "\nset group all", 1) + f"""
bond_style zero
bond_coeff 1
pair_style aggjkr
pair_coeff * * {ICE_FILE} ice
special_bonds lj 0.0 1.0 1.0 coul 1.0 1.0 1.0
create_bonds single/bond 1 1 2
run 0
""", "cannot exclude bonded pairs")


# ---------------------------------------------------------------- the aggregate computes

AGG_BOX = f"""
units si
atom_style sphere
atom_modify map array
boundary p p f
region box prism 0 4e-6 0 4e-6 0 4e-6 2e-6 0 0
create_box 1 box
fix prop all property/atom mol ghost yes
comm_modify vel yes
neighbor 2e-8 bin
pair_style aggjkr
pair_coeff * * {ICE_FILE} ice
"""


def test_contacts_across_a_tilted_periodic_boundary():
    """Two one-grain aggregates whose nearest images meet across the y
    boundary of a box tilted by xy = L/2: the image of B at y - L sits at
    x - xy. An orthogonal minimum image would put them 2 um apart in x."""
    lmp = new_lammps()
    lmp.commands_string(AGG_BOX + """
create_atoms 1 single 1.0e-6 0.1e-6 2e-6 units box
create_atoms 1 single 3.0e-6 3.8e-6 2e-6 units box
set atom 1 mol 1
set atom 2 mol 2
set group all diameter 2e-7
set group all density 1000
compute chunk all chunk/atom molecule
compute cont all agg/contact chunk 1e-6
thermo_style custom step c_cont[1] c_cont[3]
run 0
""")
    v = compute_vector(lmp, "cont")
    lmp.close()
    # B's image: (3.0 - 2.0, 3.8 - 4.0) um = (1.0, -0.2): 0.3 um from A
    assert v[0] == 1
    assert v[2] == pytest.approx(2e-6 - 0.3e-6, rel=1e-9)


def test_coordination_needs_ghost_molecule_ids():
    raises(AGG_BOX.replace("mol ghost yes", "mol") + """
create_atoms 1 single 1e-6 1e-6 2e-6 units box
set group all diameter 2e-7
set group all density 1000
compute z all agg/coordination
thermo_style custom step c_z[1]
run 0
""", "ghost yes")


THREE_IN_CONTACT = grain_box(grains=((0, 0, 0), (1.99e-7, 0, 0), (0, 1.99e-7, 0))) + f"""
pair_style aggjkr
pair_coeff * * {ICE_FILE} ice
compute jkr all pair aggjkr
thermo_style custom step c_jkr[1]
run 0
"""


def test_delete_atoms_with_compressed_ids_is_refused():
    """Contact states are kept by partner ID: delete_atoms with its default
    'compress yes' renumbers IDs (grains 2 and 3 become 1 and 2) and would
    hand grain 3's contact to another pair; the next run stops. Without
    the map array too (the old warning needed one)."""
    for preamble in (THREE_IN_CONTACT,
                     THREE_IN_CONTACT.replace("atom_modify map array\n", "")):
        raises(preamble + "group first id 1\ndelete_atoms group first compress yes\nrun 0\n",
               "have other IDs than at the last run")


def test_delete_atoms_without_compressing_keeps_every_contact_state():
    """compress no: two pairs in contact (1-2, 3-4); grain 1 deleted, then
    3-4 pulled apart into the attractive band, where only a pair that was
    in contact pulls: it still pulls with the JKR force there, its state
    neither lost nor handed to another pair."""
    lmp = new_lammps()
    lmp.commands_string(grain_box(grains=((0, 0, 0), (1.99e-7, 0, 0), (0, 4e-7, 0),
                                          (1.99e-7, 4e-7, 0))) + f"""
pair_style aggjkr
pair_coeff * * {ICE_FILE} ice
run 0
group first id 1
delete_atoms group first compress no
set atom 4 x {2 * R_GRAIN + 0.5 * D0:.17g}
run 0
""")
    f4 = force_on(lmp, 4)[0]
    lmp.close()
    assert f4 == pytest.approx(roots_force(ICE_PAIR, -0.5), rel=1e-9)
    assert f4 < 0


def test_fix_adapt_of_pair_parameters_is_refused():
    """init_one re-mixes the coefficients from the materials, so an adapted
    value would be undone: the pair offers none to fix adapt, which stops."""
    raises(TWO_GRAINS + f"""
pair_style aggjkr
pair_coeff * * {ICE_FILE} ice
variable g equal 0.05
fix soft all adapt 1 pair aggjkr gamma * * v_g
run 1
""", "not supported")


@pytest.mark.parametrize("add", ["create_atoms", "deposit"])
def test_grains_added_after_a_delete_keep_no_stale_id(tmp_path, add):
    """delete_atoms ... compress no (the remedy the ID check names), then a
    grain added in the freed slot by create_atoms or fix deposit: it is a
    new atom, not one whose ID changed, and the next run goes on; the
    grains still in contact keep their state (grains 3-4 pulled into the
    attractive band still pull)."""
    mol = tmp_path / "grain.mol"
    mol.write_text("one grain\n\n1 atoms\n\nCoords\n\n1 0 0 0\n\nTypes\n\n1 1\n\n"
                   "Diameters\n\n1 2e-7\n\nMasses\n\n1 4.18879e-18\n")
    adding = {
        "create_atoms": "create_atoms 1 single 0 -3e-7 0\nset atom 5 diameter 2e-7 density 1000\n",
        "deposit": ("molecule grain {mol}\nregion slot block -1e-9 1e-9 -3.01e-7 -2.99e-7 "
                    "-1e-9 1e-9\nfix drop all deposit 1 0 1 12345 region slot mol grain "
                    "near 1e-9 units box\n").format(mol=mol),
    }[add]
    lmp = new_lammps()
    lmp.commands_string(grain_box(grains=((0, 0, 0), (1.99e-7, 0, 0), (0, 4e-7, 0),
                                          (1.99e-7, 4e-7, 0))) + f"""
pair_style aggjkr
pair_coeff * * {ICE_FILE} ice
fix nve all nve
run 0
group first id 1
delete_atoms group first compress no
{adding}
run 1
set atom 4 x {2 * R_GRAIN + 0.5 * D0:.17g} vx 0 vy 0 vz 0
set atom 3 x 0 y 4e-7 z 0 vx 0 vy 0 vz 0
run 0
""")
    natoms = lmp.get_natoms()
    f4 = force_on(lmp, 4)[0]
    lmp.close()
    assert natoms == 4
    assert f4 == pytest.approx(roots_force(ICE_PAIR, -0.5), rel=1e-6) and f4 < 0


def untyped_grain_at_wall(tmp_path, suffix):
    """A type-2 grain (no aggjkr material: NULL under hybrid) deposited just
    above the bottom wall during a run: the run stops with a LAMMPS error;
    with -sf omp the wall's check is in its threaded loop, where an error
    would abort the process."""
    mol = tmp_path / "grain.mol"
    mol.write_text("one grain\n\n1 atoms\n\nCoords\n\n1 0 0 0\n\nTypes\n\n1 2\n\n"
                   "Diameters\n\n1 2e-7\n\nMasses\n\n1 4.18879e-18\n")
    deck = grain_box("p p f", types=2, grains=((1, 0, 0, 0),)) + f"""
pair_style hybrid aggjkr zero 1e-7
pair_coeff * * aggjkr {ICE_FILE} ice NULL
pair_coeff 1 2 zero
pair_coeff 2 2 zero
fix walls all wall/aggjkr zlo -5e-7 zhi 5e-7
molecule grain {mol}
region slot block 2.5e-7 2.6e-7 -1e-9 1e-9 -3.995e-7 -3.994e-7
fix drop all deposit 1 0 1 12345 region slot mol grain vz -1 -1 near 1e-9 units box
fix nve all nve
run 2000
"""
    args = ("-sf", "omp", "-pk", "omp", "2") if suffix else ()
    return run_lmp(deck, str(tmp_path), 1, args=args)


def test_grain_without_material_at_the_wall_is_an_error_not_an_abort(tmp_path):
    """(the plain style: test_workflows.test_wall_stops_a_grain_without_material)"""
    rc, out = untyped_grain_at_wall(tmp_path, "omp")
    assert rc not in (-6, 134), "the process aborted:\n" + out[-2000:]
    errors = [l for l in out.splitlines() if l.startswith("ERROR")]
    assert rc != 0 and errors, out[-2000:]
    assert "of atom type 2 reached a wall" in errors[-1]


@pytest.mark.parametrize("aggjkr_type", [1, 2])
def test_timestep_is_checked_under_hybrid_on_any_type(aggjkr_type):
    """dt = 1e-9 s gives about one step per contact period; the warning
    comes whichever type the aggjkr sub-style has (the check ran only at
    the pair (ntypes, ntypes))."""
    names = "ice NULL" if aggjkr_type == 1 else "NULL ice"
    other = 3 - aggjkr_type
    with tempfile.TemporaryDirectory() as d:
        log = os.path.join(d, "log.lammps")
        lmp = new_lammps(log)
        lmp.commands_string(grain_box(types=2, grains=(
            (aggjkr_type, 0, 0, 0), (aggjkr_type, 1.99e-7, 0, 0), (other, 0, 3e-7, 0))) + f"""
pair_style hybrid aggjkr zero 1e-7
pair_coeff * * aggjkr {ICE_FILE} {names}
pair_coeff 1 2 zero
pair_coeff {other} {other} zero
timestep 1e-9
run 0
""")
        lmp.close()
        text = open(log).read()
    assert "pair aggjkr: timestep 1e-09 resolves the period" in text


def test_write_data_of_mixed_types_does_not_warn(tmp_path):
    """Two types from the material file, the unlike pair mixed: write_data's
    default 'pair ii' holds all a reader needs, so LAMMPS has nothing to
    warn about; read back, the unlike contact has the same force."""
    data = str(tmp_path / "two.data")
    with tempfile.TemporaryDirectory() as d:
        log = os.path.join(d, "log.lammps")
        lmp = new_lammps(log)
        lmp.commands_string(grain_box(types=2, grains=((1, 0, 0, 0), (2, 1.99e-7, 0, 0))) + f"""
pair_style aggjkr
pair_coeff * * {ICE_FILE} ice ice
run 0
write_data {data}
""")
        f_before = force_on(lmp, 2)[0]
        lmp.close()
        text = open(log).read()
    assert "Not all mixed pair coeffs" not in text
    if LAMMPS_DATE < 20230802:
        return    # there the style cannot be defined before read_data (doc/pair_aggjkr.rst)
    lmp = new_lammps()
    lmp.commands_string(f"units si\natom_style sphere\natom_modify map array\n"
                        f"pair_style aggjkr\nread_data {data}\ncomm_modify vel yes\n"
                        "neighbor 2e-8 bin\ntimestep 1e-11\nrun 0\n")
    f_after = force_on(lmp, 2)[0]
    lmp.close()
    assert f_after == f_before and abs(f_before) > 1e-9


def test_poisson_ratio_one_half_is_accepted_and_above_refused():
    """nu = 0.5 (incompressible): E* = E / (2 (1 - nu^2)) stays finite, and
    the force is the JKR law of that contact; nu > 0.5 is refused."""
    lmp = new_lammps()
    lmp.commands_string(grain_box(grains=((0, 0, 0), (1.99e-7, 0, 0))) +
                        "pair_style aggjkr\npair_coeff 1 1 7e9 0.5 0.1 0.7168\nrun 0\n")
    f = force_on(lmp, 2)[0]
    lmp.close()
    contact = jkr.Contact.pair(R_GRAIN, 7e9, 0.5, 0.1, 0.7168)
    assert contact.delta0 != pytest.approx(ICE_PAIR.delta0, rel=1e-3)    # E* moved
    assert f == pytest.approx(roots_force(contact, (2e-7 - 1.99e-7) / contact.delta0), rel=1e-9)
    raises(TWO_GRAINS + "pair_style aggjkr\npair_coeff 1 1 7e9 0.51 0.1 0.7168\n",
           "Poisson ratio nu = 0.51 must lie in (-1, 0.5]")


# ---------------------------------------------------------------- found by tests/faults/fuzz_input.py

def test_grains_at_one_place_are_refused():
    """A grain twice at one centre (a data file with a line repeated):
    no direction between them, and the run went on in NaN."""
    raises(grain_box(grains=((0, 0, 0), (0, 0, 0), (1.99e-7, 0, 0))) +
           f"pair_style aggjkr\npair_coeff * * {ICE_FILE} ice\nrun 0\n",
           "grains 1 and 2 overlap by more than half their diameters")


@pytest.mark.parametrize("where", ["pair", "wall"])
def test_damping_that_diverges_at_this_timestep_is_refused(where):
    """C_D = 1e10 kg/m/s: the damping alone takes a contact's relative
    velocity past -1 x itself in one step of 10 ps (dt x C_D a0 / m* > 2),
    and the run went on in NaN; C_D = 10 (dt x rate = 0.5-0.6) runs."""
    pair = ("pair_coeff 1 1 7e9 0.25 0.1 {cd}" if where == "pair"
            else f"pair_coeff * * {ICE_FILE} ice")
    wall = "fix w all wall/aggjkr zlo -5e-7 zhi 5e-7" + (
        " material 7e9 0.25 0.1 {cd}" if where == "wall" else "")
    deck = grain_box("p p f", grains=((0, 0, -3.99e-7), (1.99e-7, 0, -3.99e-7))) + \
        f"pair_style aggjkr\n{pair}\n{wall}\nfix nve all nve\nrun 10\n"
    raises(deck.format(cd="1e10"), "each step amplifies")
    lmp = new_lammps()
    lmp.commands_string(deck.format(cd="10"))
    assert np.isfinite(force_on(lmp, 2)).all()
    lmp.close()


def test_periodic_box_check_covers_only_the_aggjkr_types():
    """Under hybrid, a type of another sub-style may hold grains as wide as
    the box (pair zero needs no radius); the check that a grain would touch
    its own periodic image is for aggjkr's grains, and still catches them."""
    deck = grain_box(types=2, grains=((1, 0, 0, 0), (1, 1.99e-7, 0, 0), (2, 0, 3e-7, 0))) + \
        f"""set type {{big}} diameter 2e-6
pair_style hybrid aggjkr zero 1e-7
pair_coeff * * aggjkr {ICE_FILE} ice NULL
pair_coeff 1 2 zero
pair_coeff 2 2 zero
run 0
"""
    lmp = new_lammps()
    lmp.commands_string(deck.format(big=2))
    assert force_on(lmp, 2)[0] != 0
    lmp.close()
    raises(deck.format(big=1), "not less than the periodic box length")


def test_divergent_damping_is_refused_only_for_runs_that_take_steps(tmp_path):
    """C_D = 1e10 (dt x rate > 2): run 0 and write_data integrate nothing
    and go through; the run that takes steps is refused."""
    deck = grain_box("p p f", grains=((0, 0, -3.99e-7), (1.99e-7, 0, -3.99e-7))) + \
        "pair_style aggjkr\npair_coeff 1 1 7e9 0.25 0.1 1e10\nfix nve all nve\nrun 0\n" + \
        f"write_data {tmp_path / 'pile.data'}\n"
    lmp = new_lammps()
    lmp.commands_string(deck)
    assert np.isfinite(force_on(lmp, 2)).all()
    with pytest.raises(Exception) as err:
        lmp.command("run 10")
    lmp.close()
    assert "the damping of types 1 1 slows a contact" in str(err.value)
    assert (tmp_path / "pile.data").exists()


def test_rerun_gives_the_runs_forces(tmp_path):
    """rerun skips Pair::setup(): the force loop must still find its one-type
    fast path. Without damping the forces depend on positions only, so
    rerunning a run's dump gives its forces (blind to which velocities a
    rerun uses: that needs damping)."""
    run = grain_box(grains=((0, 0, 0), (1.99e-7, 0, 0), (0, 1.99e-7, 0))) + f"""
pair_style aggjkr
pair_coeff 1 1 7e9 0.25 0.1 0
set atom 2 vx -1
fix nve all nve
dump d all custom 5 run.dump id x y z vx vy vz fx fy fz
dump_modify d format float %.17g
run 20
"""
    rerun = grain_box(grains=((0, 0, 0), (1.99e-7, 0, 0), (0, 1.99e-7, 0))) + f"""
pair_style aggjkr
pair_coeff 1 1 7e9 0.25 0.1 0
dump d all custom 5 rerun.dump id fx fy fz
dump_modify d format float %.17g
rerun run.dump dump x y z vx vy vz
"""
    rc, out = run_lmp(run, str(tmp_path))
    assert rc == 0, out
    rc, out = run_lmp(rerun, str(tmp_path))
    assert rc == 0, out
    from test_aggregate_forces import block_at
    for step in (5, 10, 15, 20):
        a = block_at(str(tmp_path / "run.dump"), "ATOMS", step)
        b = block_at(str(tmp_path / "rerun.dump"), "ATOMS", step)
        a, b = a[np.argsort(a[:, 0])], b[np.argsort(b[:, 0])]
        assert np.abs(a[:, 7:10]).max() > 1e-9
        np.testing.assert_allclose(b[:, 1:4], a[:, 7:10], rtol=1e-12,
                                   atol=1e-12 * np.abs(a[:, 7:10]).max())
