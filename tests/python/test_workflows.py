# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""Workflows that can crash, stop at start or give silently wrong numbers
unless the code sees them (found by the second robustness review): each
works, or stops with an error that names the cause and the remedy."""
import os
import subprocess
import tempfile

import numpy as np
import pytest

from conftest import (BIN, ICE_FILE, ICE_PAIR, ICE_WALL, R_GRAIN, force_on, grain_box, needs_lammps,
                      new_lammps, run_lmp)
from test_robustness import raises

ROOT = os.path.join(os.path.dirname(__file__), "..", "..")
PILE_DECK = os.path.join(ROOT, "examples", "pile-compression", "in.pile-compression")
POTENTIALS = os.path.join(ROOT, "potentials")

ONE_GRAIN_ON_WALL = grain_box("p p f", (0, 1e-6), ((0, 0, R_GRAIN - ICE_WALL.delta0),)) + f"""
pair_style aggjkr
pair_coeff * * {ICE_FILE} ice
fix nve all nve
"""


def test_resume_with_another_zlo_is_refused(tmp_path):
    """The walls' restart state holds zlo too: resuming the squeeze with
    another zlo would move the top wall by dzlo (1 - exp(-t/tau))."""
    restart = str(tmp_path / "w.restart")
    lmp = new_lammps()
    lmp.commands_string(ONE_GRAIN_ON_WALL + "fix w all wall/aggjkr zlo 0 zhi 9e-7 squeeze exp 1e-6\n"
                        f"run 100\nwrite_restart {restart}\n")
    lmp.close()
    resumed = (f"units si\nread_restart {restart}\nneighbor 2e-8 bin\ncomm_modify vel yes\n"
               f"pair_style aggjkr\npair_coeff * * {ICE_FILE} ice\n")
    msg = raises(resumed + "fix w all wall/aggjkr zlo 1e-8 zhi 9e-7 squeeze exp 1e-6 resume yes\n",
                 "zlo 0 and zhi")
    assert "zlo 1e-08" in msg and "another ID starts a new squeeze at t = 0" in msg
    # the same settings resume
    lmp = new_lammps()
    lmp.commands_string(resumed + "fix w all wall/aggjkr zlo 0 zhi 9e-7 squeeze exp 1e-6 resume yes\n"
                        "run 10\n")
    lmp.close()


def test_grains_behind_a_wall_are_found_after_a_restart_too(tmp_path):
    restart = str(tmp_path / "w.restart")
    lmp = new_lammps()
    lmp.commands_string(grain_box("p p f", (-5e-7, 1e-6), ((0, 0, R_GRAIN - ICE_WALL.delta0),))
                        + f"pair_style aggjkr\npair_coeff * * {ICE_FILE} ice\nfix nve all nve\n"
                        "fix w all wall/aggjkr zlo 0 zhi 9e-7 squeeze none\n"
                        f"run 10\nwrite_restart {restart}\n")
    lmp.close()
    raises(f"units si\nread_restart {restart}\nneighbor 2e-8 bin\ncomm_modify vel yes\n"
           f"pair_style aggjkr\npair_coeff * * {ICE_FILE} ice\nset atom 1 z -1e-8\n"
           "fix w all wall/aggjkr zlo 0 zhi 9e-7 squeeze none resume yes\nrun 0\n",
           "start behind a wall")


def small_pile(tmp_path):
    out = str(tmp_path / "p.data")
    subprocess.run([os.path.join(BIN, "aggjkr-build"), "pile", "--n-agg", "8", "--r-agg", "10",
                    "--box", "5", "--seed", "2", "--out", out], check=True, capture_output=True)
    return out


def test_two_grain_example_settles_at_delta0(tmp_path):
    """examples/two-grain as its README runs it: the grains stick and come
    to rest at the equilibrium compression delta0 with no force; the
    energy balance is constant once the contact has formed, and its one
    error, at the snap-in (the force jumps from 0 to -(8/9) F_c at touch),
    is first order: below F_c v dt (F_c = 4.71e-8 N, v = 1 m/s, dt = 1e-11 s)."""
    deck = os.path.join(ROOT, "examples", "two-grain", "in.two-grain")
    rc, out = run_lmp(f"include {deck}\n", str(tmp_path), 1, ["-var", "potentials", POTENTIALS])
    assert rc == 0, out[-2000:]
    head = out.index("Step")
    rows = np.array([[float(x) for x in l.split()] for l in
                     out[head:out.index("Loop time", head)].splitlines()[1:]])
    step, delta, force, etot = rows[:, 0], rows[:, 2], rows[:, 3], rows[:, 8]
    assert delta[-1] == pytest.approx(1.0, abs=1e-6) and abs(force[-1]) < 1e-12 * ICE_PAIR.Fc
    formed = step >= 3000
    assert np.ptp(etot[formed]) < 1e-6 * etot[0]
    assert abs(etot[-1] - etot[0]) < ICE_PAIR.Fc * 1.0 * 1e-11


def test_pile_deck_squeezes_at_constant_speed_to_phi_end(tmp_path):
    data = small_pile(tmp_path)
    vars_ = f"-var data {data} -var ragg 10 -var potentials {POTENTIALS} -var every 500"
    deck = f"include {PILE_DECK}\n"
    # the documented command: -var squeeze velocity -var squeeze_arg V
    rc, out = run_lmp(deck, str(tmp_path), 1,
                      (vars_ + " -var squeeze velocity -var squeeze_arg 10 -var phi_end 0.095")
                      .split())
    assert rc == 0, out
    assert "Fix halt condition for fix-id stop met" in out
    rows = np.loadtxt(tmp_path / "compression.txt", comments="#", ndmin=2)
    assert rows[-1, 3] > 0.095 and rows[-2, 3] <= 0.095
    # the wall moved at the speed given: L_z falls by 10 m/s x time
    np.testing.assert_allclose(np.diff(rows[:, 2]) / np.diff(rows[:, 1]), -10.0, rtol=1e-9)
    # without the speed the deck says what is missing
    rc, out = run_lmp(deck, str(tmp_path), 1, (vars_ + " -var squeeze velocity").split())
    assert rc != 0 and "needs the wall speed: -var squeeze_arg V" in out


@needs_lammps(20230802, "pair aggjkr defined before the box (to read a data file's PairIJ Coeffs)")
def test_write_data_pair_ij_reads_back_with_mixed_types(tmp_path):
    """write_data ... pair ij with two types, one pair mixed: read_data
    takes the file back and the forces are the same."""
    data = str(tmp_path / "two.data")
    two_types = grain_box(grains=((1, 0, 0, 0), (2, 1.98e-7, 0, 0)), types=2)
    lmp = new_lammps()
    lmp.commands_string(two_types + f"pair_style aggjkr\npair_coeff * * {ICE_FILE} ice ice\n"
                        "pair_coeff 2 2 9e9 0.3 0.1 0.7168\n"
                        f"run 0\nwrite_data {data} pair ij\n")
    f_before = force_on(lmp, 2)
    lmp.close()
    text = open(data).read()
    assert "1 2 mix" in text
    lmp = new_lammps()
    lmp.commands_string(f"units si\natom_style sphere\npair_style aggjkr\nread_data {data}\n"
                        "neighbor 2e-8 bin\ncomm_modify vel yes\nrun 0\n")
    np.testing.assert_allclose(force_on(lmp, 2), f_before, rtol=1e-12)
    lmp.close()


def test_wall_stops_a_grain_without_material(tmp_path):
    """pair_style hybrid gives type 2 to another style; fix deposit drops a
    type-2 grain against the bottom wall during the run, after the check
    at init: an error that says so, not a null-pointer crash."""
    mol = tmp_path / "grain.mol"
    mol.write_text("# one grain of type 2\n\n1 atoms\n\nCoords\n\n1 0 0 0\n\nTypes\n\n1 2\n\n"
                   f"Diameters\n\n1 2e-7\n\nMasses\n\n1 {1000 * 4 / 3 * np.pi * R_GRAIN ** 3}\n")
    box = grain_box("p p f", (0, 1e-6), ((1, 0, 0, 5e-7),), types=2)
    raises(box + f"pair_style hybrid aggjkr granular\npair_coeff * * aggjkr {ICE_FILE} ice NULL\n"
           "pair_coeff * 2 granular hertz/material 1e9 0.3 0.3 tangential linear_nohistory 0 0\n"
           f"molecule grain {mol}\nregion low block -2e-7 2e-7 -2e-7 2e-7 9e-8 9.5e-8\n"
           "fix w all wall/aggjkr zlo 0 zhi 9e-7 squeeze none\nfix nve all nve\n"
           "fix dep all deposit 1 0 1 4711 region low mol grain\nrun 10\n",
           "of atom type 2 reached a wall")


def test_two_aggjkr_instances_under_hybrid_name_the_cause():
    box = grain_box("p p f", (0, 1e-6), ((1, 0, 0, 5e-7), (2, 3e-7, 0, 5e-7)), types=2)
    hybrid = (box + f"pair_style hybrid aggjkr aggjkr\npair_coeff * * aggjkr 1 {ICE_FILE} ice NULL\n"
              f"pair_coeff * * aggjkr 2 {ICE_FILE} NULL ice\npair_coeff 1 2 none\n")
    raises(hybrid + "fix w all wall/aggjkr zlo 0 zhi 9e-7\nrun 0\n",
           "pair_style hybrid has several")
    raises(hybrid + "fix m all property/atom mol ghost yes\ncompute z all agg/coordination\n"
           "run 0\n", "pair_style hybrid has several")


def test_single_follows_special_bonds():
    """compute pair/local reports what the pair applies: nothing for a
    bonded pair whose special_bonds lj factor is 0. With coul 1 LAMMPS
    keeps the pair in the neighbour list (lj 0 and coul 0 would drop it,
    and single() would never be asked), so the pair and single() must
    exclude it themselves; lj 0.5 keeps it interacting in full (special
    factors do not scale a contact). LAMMPS 29Sep2021 refuses lj 0 with coul
    1, since its fix NEIGH_HISTORY drops the special bits."""
    from conftest import LAMMPS_DATE
    deck = f"""
units si
atom_style hybrid sphere bond
atom_modify map array
boundary p p p
region box block -5e-7 5e-7 -5e-7 5e-7 -5e-7 5e-7
create_box 1 box bond/types 1 extra/bond/per/atom 1 extra/special/per/atom 1
create_atoms 1 single 0 0 0
create_atoms 1 single 1.98e-7 0 0
set group all diameter 2e-7
set group all density 1000
comm_modify vel yes
neighbor 2e-8 bin
bond_style zero
bond_coeff 1
pair_style aggjkr
pair_coeff * * {ICE_FILE} ice
compute pl all pair/local force
compute sum all reduce sum c_pl inputs local
thermo_style custom step c_sum
create_bonds single/bond 1 1 2
"""
    if LAMMPS_DATE < 20230802:
        # (compute reduce's 'inputs local' is newer than 29Sep2021)
        old = deck.replace("compute sum all reduce sum c_pl inputs local\n", "").replace(
            "thermo_style custom step c_sum\n", "")
        with tempfile.TemporaryDirectory() as d:
            log = os.path.join(d, "log.lammps")
            lmp = new_lammps(log)
            with pytest.raises(Exception):
                lmp.commands_string(old + "special_bonds lj 0 1 1 coul 1 1 1\nrun 0\n")
            lmp.close()
            assert "cannot exclude bonded pairs with special_bonds lj 0" in open(log).read()
        return
    from lammps import LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR
    lmp = new_lammps()
    lmp.commands_string(deck + "special_bonds lj 0.5 1 1 coul 1 1 1\nrun 0\n")
    f_half = force_on(lmp, 2)[0]
    assert abs(f_half) > 1e-9
    assert lmp.extract_compute("sum", LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR) == pytest.approx(
        abs(f_half), rel=1e-12)
    lmp.commands_string("special_bonds lj 0 1 1 coul 1 1 1\nrun 0\n")
    assert np.allclose(force_on(lmp, 2), 0.0)
    assert lmp.extract_compute("sum", LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR) == 0.0
    lmp.close()
