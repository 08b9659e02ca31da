# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""examples/pile-compression/in.pile-compression as a batch user runs it:
resumed from its own restart file, it continues the straight run (squeeze,
totals, counters, output rows), with frictionless and with frictional
grains, and bad input stops it with a message."""
import os
import subprocess

import numpy as np
import pytest

from aggjkr.io import readers
from conftest import LAMMPS_DATE, LMP, MPIRUN, POTENTIALS, ROOT, needs_lammps, new_lammps

DECK = os.path.join(ROOT, "examples", "pile-compression", "in.pile-compression")
# a small pile whose top aggregate touches the top wall at once; tau is
# short so that the wall does work and contacts form within a few hundred steps
VARS = dict(ragg=10, tau=1e-6, every=100, snapshots=300, balance_every=100,
            potentials=POTENTIALS)
OUTPUTS = ("compression.txt", "totals.txt", "angles.txt", "section.txt")


def run_deck(workdir, np_ranks=2, **extra):
    v = dict(VARS, **extra)
    cmd = ["stdbuf", "-o0", LMP, "-nocite", "-in", DECK, "-log", "log.lammps"]
    for k, val in v.items():
        cmd += ["-var", k, str(val)]
    if np_ranks > 1:
        cmd = [MPIRUN, "-np", str(np_ranks), "--allow-run-as-root", "--oversubscribe"] + cmd
    res = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True,
                         env=dict(os.environ, OMP_NUM_THREADS="1"))
    return res.returncode, res.stdout + res.stderr


def rows(path):
    """Data rows of a fix ave/time file as text; a resumed run repeats the
    fix's header comments, which are not rows."""
    with open(path) as f:
        return [l for l in f.read().splitlines() if l.strip() and not l.startswith("#")]


def restart_state(path):
    lmp = new_lammps()
    lmp.command(f"read_restart {path}")
    lmp.command("fix mol all property/atom mol ghost yes")
    tag = lmp.numpy.extract_atom("id")
    order = np.argsort(tag)
    x = np.array(lmp.numpy.extract_atom("x"))[order]
    v = np.array(lmp.numpy.extract_atom("v"))[order]
    omega = np.array(lmp.numpy.extract_atom("omega"))[order]
    lmp.close()
    return x, v, omega


def resume_tools(function, *args):
    """A function of tools/resume.sh, as run.sh and pile.slurm call it;
    its output (resume_outputs: the deck variables to add)."""
    script = f'. "{ROOT}/tools/resume.sh"; {function} "$@"'
    res = subprocess.run(["bash", "-c", script, "resume"] + [str(a) for a in args],
                         capture_output=True, text=True, check=True)
    return res.stdout.split()


# The resume as run.sh and pile.slurm make it: outputs cut back to the
# restart step, and where fix ave/time cannot append (29Sep2021) fresh
# files (-var fmode file) joined to the rows before.
# With friction the contact springs (fix NEIGH_HISTORY) and the angular
# velocities cross the restart too; both runs use the deck's 2e-11 s
# (with friction it would halve it) so that the squeeze gets as far
@pytest.mark.parametrize("tangential", ["none", "wada"])
def test_resume_continues_the_straight_run(pile10, tmp_path, tangential):
    straight, split = tmp_path / "straight", tmp_path / "split"
    straight.mkdir()
    split.mkdir()
    model = dict(tangential=tangential, dt=2e-11)
    rc, out = run_deck(straight, data=pile10, steps=600, **model)
    assert rc == 0, out
    rc, out = run_deck(split, data=pile10, steps=300, **model)
    assert rc == 0, out
    added = resume_tools("resume_outputs", split, LMP, 300)
    assert added == ([] if LAMMPS_DATE >= 20230802 else ["-var", "fmode", "file"])
    rc, out = run_deck(split, data=pile10, steps=300, restart="pile.restart.300",
                       **dict(model, **dict(zip(added[1::3], added[2::3]))))
    assert rc == 0, out
    resume_tools("join_outputs", split)

    # the top wall did work and grain contacts formed and broke: the
    # comparison below covers a squeeze in progress, not a pile at rest
    tot = readers.read_ave_time(str(straight / "totals.txt"))
    assert tot["f_pile_walls[10]"][-1] > 0 and tot["c_jkr[3]"][-1] > 0

    for name in OUTPUTS:
        a, b = rows(straight / name), rows(split / name)
        if name in ("compression.txt", "totals.txt"):
            steps = [int(r.split()[0]) for r in b]
            assert steps == list(range(0, 601, 100)), f"{name}: rows for steps {steps}"
        # every row, printed to 6 digits, as in the straight run
        assert a == b, name
    # the dump of aggregate contacts: one block per snapshot step, no repeats
    for d in (straight, split):
        with open(d / "contacts.dump") as f:
            blocks = f.read().count("ITEM: TIMESTEP")
        assert blocks == 3
    # the state at the end agrees to round-off: the restart re-orders atoms
    # and ghosts, so forces are summed in another order (about 1e-16 each
    # step), which grows over the 300 steps after the restart
    xa, va, wa = restart_state(straight / "pile.restart.600")
    xb, vb, wb = restart_state(split / "pile.restart.600")
    assert np.abs(xa - xb).max() < 1e-12 * 1e-7
    assert np.abs(va - vb).max() < 1e-9 * np.abs(va).max()
    if tangential == "wada":
        # the torques turned the grains (fix nve/sphere), the same in both
        assert np.abs(wa).max() > 0
        assert np.abs(wa - wb).max() < 1e-9 * np.abs(wa).max()


def test_join_outputs_after_a_kill_at_any_point(tmp_path):
    """join_outputs (tools/resume.sh) puts the rows set aside before a
    resume back in front, whatever a kill left: the fresh file with a few
    rows or none, no fresh file yet, the join already written but the
    rows set aside not yet removed; and a second call changes nothing."""
    head = "# Time-averaged data\n# TimeStep v_t\n"
    before = head + "".join(f"{s} {s}\n" for s in range(0, 600, 100))
    after = head + "600 600\n700 700\n"
    whole = before + "600 600\n700 700\n"
    cases = {"fresh rows": (after, whole), "fresh, no rows yet": (head, before),
             "no fresh file": (None, before), "joined, not cleaned": (whole, whole)}
    for name, (fresh, expect) in cases.items():
        d = tmp_path / name.replace(" ", "_").replace(",", "")
        d.mkdir()
        (d / "compression.txt.before").write_text(before)
        if fresh is not None:
            (d / "compression.txt").write_text(fresh)
        for _ in range(2):
            resume_tools("join_outputs", d)
            assert (d / "compression.txt").read_text() == expect, name
            assert not (d / "compression.txt.before").exists(), name


def test_restart_files_are_kept_when_lammps_cannot_start(tmp_path):
    """A LAMMPS that does not start where the resume check runs (a wrong
    path, an MPI stack that needs srun) must not make every restart file
    look cut short and set it aside: the check stops and says so."""
    (tmp_path / "pile.restart.600").write_text("a restart file")
    script = f'. "{ROOT}/tools/resume.sh"; newest_readable_restart "$1" /bin/false'
    res = subprocess.run(["bash", "-c", script, "resume", str(tmp_path)], capture_output=True,
                         text=True)
    assert res.returncode != 0 and "does not start here" in res.stderr, res.stderr
    assert (tmp_path / "pile.restart.600").exists()


FAKE_LMP = """#!/bin/sh
# stands in for LAMMPS reading a restart file: the file's text says how it ends
[ "$1" = -h ] && exit 0
while [ $# -gt 0 ]; do [ "$1" = -var ] && [ "$2" = f ] && f=$3; shift; done
case $(cat "$f") in
  whole) exit 0 ;;
  cut) echo "ERROR: Incomplete or corrupted LAMMPS restart file (src/read_restart.cpp:1)"; exit 1 ;;
  crash) kill -SEGV $$ ;;
  *) echo "ERROR: Restart file format revision incompatible with current LAMMPS version"; exit 1 ;;
esac
"""


def newest_readable(run, lmp):
    script = f'. "{ROOT}/tools/resume.sh"; newest_readable_restart "$1" "$2"'
    return subprocess.run(["bash", "-c", script, "resume", str(run), str(lmp)],
                          capture_output=True, text=True)


def test_only_restart_files_cut_short_are_set_aside(tmp_path):
    """The newest restart file LAMMPS cannot read because it was cut short
    is renamed FILE.incomplete and the one before is taken; a file LAMMPS
    refuses for another reason (another LAMMPS's format) stops the resume
    with LAMMPS's error and renames nothing; with no restart file at all
    LAMMPS need not even start (a fresh pile.slurm job)."""
    lmp = tmp_path / "lmp"
    lmp.write_text(FAKE_LMP)
    lmp.chmod(0o755)
    run = tmp_path / "run"
    run.mkdir()
    (run / "pile.restart.100").write_text("whole")
    (run / "pile.restart.200").write_text("cut")
    res = newest_readable(run, lmp)
    assert res.returncode == 0 and res.stdout.strip() == "pile.restart.100", res.stderr
    assert (run / "pile.restart.200.incomplete").exists() and "cut short" not in res.stderr
    (run / "pile.restart.300").write_text("another format")
    res = newest_readable(run, lmp)
    assert res.returncode != 0 and "format revision incompatible" in res.stderr, res.stderr
    assert sorted(p.name for p in run.iterdir()) == [
        "pile.restart.100", "pile.restart.200.incomplete", "pile.restart.300"]
    # a LAMMPS that dies on a file (no ERROR line) is no proof of a cut file
    (run / "pile.restart.300").unlink()
    (run / "pile.restart.400").write_text("crash")
    res = newest_readable(run, lmp)
    assert res.returncode != 0 and "exit status 139" in res.stderr, res.stderr
    assert (run / "pile.restart.400").exists()
    empty = tmp_path / "empty"
    empty.mkdir()
    res = newest_readable(empty, "/bin/false")
    assert res.returncode == 0 and res.stdout == "", res.stderr


def test_fresh_files_on_a_resume_by_hand_are_refused(pile10, tmp_path):
    """-var fmode file on a resume would overwrite the outputs unless
    tools/resume.sh set them aside: the deck stops and says so."""
    rc, out = run_deck(tmp_path, np_ranks=1, data=pile10, steps=100)
    assert rc == 0, out
    kept = (tmp_path / "compression.txt").read_text()
    rc, out = run_deck(tmp_path, np_ranks=1, steps=100, restart="pile.restart.100", fmode="file")
    assert rc != 0 and "would overwrite compression.txt" in out, out[-2000:]
    assert (tmp_path / "compression.txt").read_text() == kept


def test_restart_of_another_deck_is_refused(pile10, tmp_path):
    lmp = new_lammps()
    lmp.commands_string(f"""
units si
atom_style sphere
boundary p p f
fix mol all property/atom mol ghost yes
read_data {pile10} fix mol NULL Molecules
write_restart {tmp_path / 'other.restart'}
""")
    lmp.close()
    rc, out = run_deck(tmp_path, np_ranks=1, restart="other.restart", steps=10)
    assert rc != 0
    assert "resume yes" in out and "pile_walls" in out and "another deck" in out


def test_data_without_molecules_is_refused(pile10, tmp_path):
    with open(pile10) as f:
        text = f.read()
    bare = tmp_path / "bare.data"
    bare.write_text(text[:text.index("Molecules")])
    rc, out = run_deck(tmp_path, np_ranks=1, data=str(bare), steps=10)
    assert rc != 0
    assert "belong to no aggregate" in out and "Molecules" in out


def test_phi_end_below_the_start_is_refused(pile10, tmp_path):
    rc, out = run_deck(tmp_path, np_ranks=1, data=pile10, phi_end=0.05, steps=10)
    assert rc != 0
    assert "ERROR: phi_end = 0.05 is not above phi" in out
    assert not os.path.exists(tmp_path / "compression.txt")


def test_resume_with_another_squeeze_is_refused(pile10, tmp_path):
    """The restart file carries the squeeze settings: resuming with another
    tau would make the top wall jump, and the wall fix says so."""
    rc, out = run_deck(tmp_path, np_ranks=1, data=pile10, steps=100)
    assert rc == 0, out
    rc, out = run_deck(tmp_path, np_ranks=1, restart="pile.restart.100", tau=2e-6, steps=10)
    assert rc != 0
    assert "the walls would jump" in out and "tau 1e-06" in out
