# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""The documented pip install of the analysis package (tools/python/
pyproject.toml) works with what setup.sh installs, without a network, and
leaves the work tree as git sees it clean."""
import os
import subprocess
import sys

from conftest import ROOT


def git_status():
    if not os.path.isdir(os.path.join(ROOT, ".git")):
        return None
    return subprocess.run(["git", "-C", ROOT, "status", "--porcelain", "--", "tools/python"],
                          capture_output=True, text=True).stdout


def test_pip_install_into_a_folder_runs_the_command(tmp_path):
    src = os.path.join(ROOT, "tools", "python")
    before = git_status()
    target = tmp_path / "site"
    res = subprocess.run([sys.executable, "-m", "pip", "install", "--no-build-isolation",
                          "--no-deps", "--no-index", "--target", str(target), src],
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stdout + res.stderr
    run = subprocess.run([str(target / "bin" / "aggjkr"), "--help"], capture_output=True,
                         text=True, cwd=tmp_path,
                         env=dict(os.environ, PYTHONPATH=str(target)))
    assert run.returncode == 0 and "usage:" in run.stdout, run.stdout + run.stderr
    # the command ran from the installed copy, not from the sources
    show = subprocess.run([sys.executable, "-c", "import aggjkr; print(aggjkr.__file__)"],
                          capture_output=True, text=True, cwd=tmp_path,
                          env=dict(os.environ, PYTHONPATH=str(target)))
    assert show.stdout.startswith(str(target)), show.stdout
    assert git_status() == before, "pip left files in the work tree:\n" + git_status()
