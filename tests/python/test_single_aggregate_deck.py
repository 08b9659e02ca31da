# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""examples/single-aggregate (in.single-aggregate and run.sh) as a batch
user runs it: resumed from its own restart file it continues the squeeze
and force.csv of the straight run, run.sh carries on after a job was
killed, and a restart file of another squeeze is refused."""
import os
import shutil
import subprocess

import numpy as np

from aggjkr.io import readers
from conftest import BIN, LMP, POTENTIALS, ROOT

HERE = os.path.join(ROOT, "examples", "single-aggregate")
DECK = os.path.join(HERE, "in.single-aggregate")
# a 10 r aggregate squeezed fast (tau = 1e-6 s), so that within a few
# thousand steps both walls hold contacts and grain contacts form and break
VARS = dict(ragg=10, tau=1e-6, dmax=4, every=100, restart_every=4000, potentials=POTENTIALS)


def run_deck(workdir, **extra):
    cmd = ["stdbuf", "-o0", LMP, "-nocite", "-in", DECK, "-log", "log.lammps"]
    for k, val in dict(VARS, **extra).items():
        cmd += ["-var", k, str(val)]
    res = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True,
                         env=dict(os.environ, OMP_NUM_THREADS="1"))
    return res.returncode, res.stdout + res.stderr


def build_aggregate(path):
    subprocess.run([os.path.join(BIN, "aggjkr-build"), "cpe", "--r-agg", "10", "--seed", "3",
                    "--out", str(path)], check=True, capture_output=True)


def data_lines(path):
    with open(path) as f:
        return [l for l in f.read().splitlines()[1:] if l.strip() and not l.startswith("#")]


def test_resume_continues_the_squeeze(tmp_path):
    data = tmp_path / "cpe10.data"
    build_aggregate(data)
    straight, split = tmp_path / "straight", tmp_path / "split"
    for d in (straight, split):
        d.mkdir()
        rc, out = run_deck(d, data=data)
        assert rc == 0, out
    # the split run: the straight run's files up to its restart at step 4000
    (split / "force.csv").write_text(
        "\n".join((straight / "force.csv").read_text().splitlines()[:42]) + "\n")
    rc, out = run_deck(split, restart="aggregate.restart.4000")
    assert rc == 0, out
    assert "finished: delta_wall = 4.000 r" in out

    a = readers.read_csv(str(straight / "force.csv"))
    b = readers.read_csv(str(split / "force.csv"))
    # every output step once, in order, to the end
    assert list(b["step"]) == list(a["step"]) and np.all(np.diff(b["step"]) == 100)
    # the squeeze carried on: the wall is where the straight run had it
    np.testing.assert_allclose(b["delta_wall"], a["delta_wall"], rtol=1e-12, atol=0)
    # a squeeze in progress: both walls hold grains and push on average,
    # and grain contacts changed
    late = a["step"] > 4000
    for col in ("F_top", "F_bottom"):
        assert np.all(a[col][late] != 0) and np.mean(a[col][late]) > 0, col
    assert np.ptp(a["Z_agg"]) > 0.05
    # rows up to the restart are the straight run's; the first ones after it
    # agree to 1e-3. They are not bit-identical: at the start of a run LAMMPS
    # evaluates the forces at the restart step with the full-step velocities
    # (the step itself used the half-step ones), and the damping depends on
    # velocity. A squeeze restarted at t = 0, or wall contacts forgotten,
    # would be off by order 1.
    assert data_lines(split / "force.csv")[:41] == data_lines(straight / "force.csv")[:41]
    after = (a["step"] > 4000) & (a["step"] <= 4500)
    for col in ("F_top", "F_bottom"):
        np.testing.assert_allclose(b[col][after], a[col][after], rtol=1e-3, err_msg=col)
    np.testing.assert_array_equal(b["Z_agg"][after], a["Z_agg"][after])


def test_restart_of_another_squeeze_is_refused(tmp_path):
    data = tmp_path / "cpe10.data"
    build_aggregate(data)
    rc, out = run_deck(tmp_path, data=data)
    assert rc == 0, out
    rc, out = run_deck(tmp_path, restart="aggregate.restart.4000", tau=2e-6)
    assert rc != 0
    # the wall's own error, naming both settings (not LAMMPS's "Reading
    # restart file" line, which every resumed run prints)
    assert "the restart file was written with squeeze exp (tau 1e-06" in out, out[-2000:]
    assert "this fix has squeeze exp (tau 2e-06" in out, out[-2000:]


def test_run_sh_carries_on_after_a_killed_job(tmp_path):
    data = tmp_path / "cpe10.data"
    build_aggregate(data)
    first = tmp_path / "first"
    first.mkdir()
    rc, out = run_deck(first, data=data)
    assert rc == 0, out
    full = readers.read_csv(str(first / "force.csv"))
    # the state of a job killed at step 5200: restart files up to 4000, and
    # force.csv rows past it
    job = tmp_path / "job"
    job.mkdir()
    shutil.copy(first / "aggregate.restart.4000", job)
    lines = (first / "force.csv").read_text().splitlines()
    (job / "force.csv").write_text("\n".join(lines[:54]) + "\n")
    env = dict(os.environ, AGGJKR_OUT=str(job), AGGJKR_BIN=BIN,
               AGGJKR_DECK_VARS=f"-var dmax {VARS['dmax']} -var every {VARS['every']}")
    res = subprocess.run([os.path.join(HERE, "run.sh"), "10", "3", "1", "1e-6"], env=env,
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stdout + res.stderr
    assert "resuming from" in res.stdout and (job / "done").exists()
    b = readers.read_csv(str(job / "force.csv"))
    assert list(b["step"]) == list(full["step"])
    # run again: a finished run is not run twice
    res = subprocess.run([os.path.join(HERE, "run.sh"), "10", "3", "1", "1e-6"], env=env,
                         capture_output=True, text=True)
    assert res.returncode == 0 and "finished already" in res.stdout
