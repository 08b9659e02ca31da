# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""The three build routes of the README: LAMMPS with the package compiled in
(CMake, the default build), the legacy make route ('make yes-user-aggjkr'),
and the plugin ('plugin load')."""
import glob
import os
import re
import shutil
import subprocess

import numpy as np
import pytest

from conftest import LMP, ROOT, grain_box, needs_lammps, read_state, run_lmp

PKG = os.path.join(ROOT, "src", "USER-AGGJKR")
PRISTINE = os.environ.get("AGGJKR_LAMMPS_PRISTINE", "")
PLUGIN = os.environ.get("AGGJKR_PLUGIN", "")
# two grains in contact: the force one LAMMPS build gives and another must
CONTACT_FORCE_DECK = grain_box(grains=((0, 0, 0), (1.99e-7, 0, 0))) + f"""
pair_style aggjkr
pair_coeff * * {ROOT}/potentials/ice.aggjkr ice
run 0
print "FORCE $(fx[2]:%.17g)"
"""


def package_styles():
    """(kind, name) for every style the package's headers declare."""
    styles = []
    for h in sorted(glob.glob(os.path.join(PKG, "*.h"))):
        for kind, name in re.findall(r"^(Pair|Fix|Compute)Style\(([^,]+),", open(h).read(), re.M):
            styles.append((kind.lower(), name))
    return styles


def test_lmp_lists_package_and_every_style():
    out = subprocess.run([LMP, "-h"], capture_output=True, text=True).stdout
    pkgs = out.split("Installed packages:")[1].split("List of individual style")[0].split()
    assert "USER-AGGJKR" in pkgs
    for want in ("GRANULAR", "MOLECULE", "OPENMP", "PLUGIN", "PYTHON"):
        assert want in pkgs
    styles = package_styles()
    assert ("pair", "aggjkr") in styles
    for kind, name in styles:
        if name.isupper():
            continue        # internal styles (like NEIGH_HISTORY) are not listed
        section = re.split(rf"\* {kind.capitalize()} styles:?\n", out)[1].split("* ")[0]
        assert name in section.split(), f"{kind} style {name} missing from lmp -h"


def test_plugin_registers_every_style_and_computes(tmp_path):
    assert os.path.exists(PLUGIN), PLUGIN
    deck = f"plugin load {PLUGIN}\nplugin list\n" + CONTACT_FORCE_DECK
    rc, out = run_lmp(deck, str(tmp_path))
    assert rc == 0, out
    for kind, name in package_styles():
        if name.endswith("/omp"):
            continue        # the plugin carries the plain styles (README, Build routes)
        assert re.search(rf"{kind} style plugin {re.escape(name)}\b", out, re.I), \
            f"plugin does not register {kind} {name}"
    # the plugin's code replaces the compiled-in styles
    assert "Overriding built-in pair style aggjkr from plugin" in out
    f_plugin = float(out.split("FORCE ")[1].split()[0])
    rc, out2 = run_lmp(deck.replace(f"plugin load {PLUGIN}", ""), str(tmp_path))
    assert rc == 0, out2
    assert f_plugin == float(out2.split("FORCE ")[1].split()[0]) != 0.0


# three grains in contact, sliding, rolling and twisting on each other for
# 2000 steps: the state the tangential springs' loop leaves
FRICTION_DECK = grain_box(grains=((0, 0, 0), (1.99e-7, 0, 0), (1.0e-7, 1.72e-7, 0))) + f"""
pair_style aggjkr tangential wada
pair_coeff * * {ROOT}/potentials/ice.aggjkr ice
velocity all create 1e4 4928 dist gaussian
set atom 2 omega 2e6 -1e6 3e6
set atom 3 omega -1e6 4e6 1e6
fix nve all nve/sphere
run 2000
write_dump all custom state.dump id x y z omegax omegay omegaz modify format float %.17g
"""


def test_plugin_friction_is_the_compiled_in_code(tmp_path):
    """The plugin's tangential springs give what the compiled-in style
    gives, to the last bit (the same code, built without -fopenmp)."""
    states = []
    for plugin in (True, False):
        deck = (f"plugin load {PLUGIN}\n" if plugin else "") + FRICTION_DECK
        rc, out = run_lmp(deck, str(tmp_path))
        assert rc == 0, out
        assert ("Overriding built-in pair style aggjkr from plugin" in out) == plugin
        states.append(read_state(tmp_path / "state.dump"))
    assert np.array_equal(states[0], states[1])
    # the springs acted: the grains spin otherwise than they were set to
    assert not np.allclose(states[1][1:, 4:], [[2e6, -1e6, 3e6], [-1e6, 4e6, 1e6]], rtol=1e-3)


@pytest.fixture
def lammps_copy(tmp_path_factory):
    """A private copy of the pristine LAMMPS tree (src and cmake copied,
    the rest hard-linked), with the package registered by its script."""
    assert os.path.isdir(PRISTINE), PRISTINE
    dest = str(tmp_path_factory.mktemp("lammps") / "lammps")
    os.makedirs(dest)
    for entry in os.listdir(PRISTINE):
        src = os.path.join(PRISTINE, entry)
        if entry in ("src", "cmake"):
            shutil.copytree(src, os.path.join(dest, entry), symlinks=True)
        elif os.path.isdir(src):
            subprocess.run(["cp", "-al", src, dest], check=True)
    res = subprocess.run(["sh", os.path.join(PKG, "install-into-lammps.sh"), dest],
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    # registering twice changes nothing
    before = open(os.path.join(dest, "cmake", "CMakeLists.txt")).read()
    subprocess.run(["sh", os.path.join(PKG, "install-into-lammps.sh"), dest], check=True,
                   capture_output=True)
    assert open(os.path.join(dest, "cmake", "CMakeLists.txt")).read() == before
    return dest


def test_make_route(lammps_copy):
    src = os.path.join(lammps_copy, "src")
    run = lambda *a: subprocess.run(["make", *a], cwd=src, capture_output=True, text=True)
    res = run("yes-user-aggjkr")
    assert res.returncode == 0, res.stdout + res.stderr
    for f in glob.glob(os.path.join(PKG, "*.cpp")) + glob.glob(os.path.join(PKG, "*.h")):
        assert os.path.exists(os.path.join(src, os.path.basename(f)))
    status = run("package-status").stdout
    assert "Installed YES: package USER-AGGJKR" in status
    # the make build's style headers pick the package up, and its sources
    # compile in the make layout (src/ as the include directory)
    subprocess.run(["sh", "Make.sh", "style"], cwd=src, check=True, capture_output=True)
    assert '#include "pair_aggjkr.h"' in open(os.path.join(src, "style_pair.h")).read()
    std = "-std=c++17" if int(os.environ.get("AGGJKR_LAMMPS_DATE", "20250204")) > 20220000 \
        else "-std=c++11"
    # gran_sub_mod_aggjkr.cpp without GRANULAR installed (no gran_sub_mod.h
    # in src/; 29Sep2021 has none at all): it must compile, to nothing
    for f in ("pair_aggjkr.cpp", "fix_aggjkr_stats.cpp", "gran_sub_mod_aggjkr.cpp"):
        res = subprocess.run(["mpicxx", std, "-O0", "-c", "-I.", "-DLAMMPS_SMALLBIG", f, "-o",
                              "/dev/null"], cwd=src, capture_output=True, text=True)
        assert res.returncode == 0, res.stderr
    res = run("no-user-aggjkr")
    assert res.returncode == 0
    assert not os.path.exists(os.path.join(src, "pair_aggjkr.cpp"))


# the README's CCFLAGS for the make build (Build routes, 2.): the contact
# loops vectorise only with them
MAKE_ROUTE_FLAGS = ("-fno-math-errno", "-fopenmp-simd", "-DAGGJKR_OPENMP_SIMD")


@needs_lammps(20230802, "the make-route build (run on the default LAMMPS only, for CI time)")
def test_make_route_builds_and_runs(lammps_copy, tmp_path):
    """The legacy make build, as the README gives it: 'make yes-granular
    yes-user-aggjkr', then 'make mpi' with the flags the README adds to
    CCFLAGS. It links, its lmp lists the package, the package's files are
    compiled with the flags, and it gives the CMake build's force."""
    src = os.path.join(lammps_copy, "src")
    for target in ("yes-granular", "yes-user-aggjkr"):
        res = subprocess.run(["make", target], cwd=src, capture_output=True, text=True)
        assert res.returncode == 0, res.stdout + res.stderr
    # ccache, with paths relative to the copy, makes a second build cheap
    cc = "ccache mpicxx" if shutil.which("ccache") else "mpicxx"
    env = dict(os.environ, CCACHE_BASEDIR=lammps_copy, CCACHE_NOHASHDIR="true")
    res = subprocess.run(["make", f"-j{os.cpu_count()}", "mpi", f"CC={cc}", "LINK=mpicxx",
                          "CCFLAGS=" + " ".join(("-g", "-O3") + MAKE_ROUTE_FLAGS)],
                         cwd=src, capture_output=True, text=True, env=env)
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-3000:]
    compiles = [l for l in res.stdout.splitlines() if "pair_aggjkr.cpp" in l and " -c " in l]
    assert compiles and all(flag in l for l in compiles for flag in MAKE_ROUTE_FLAGS)
    lmp_make = os.path.join(src, "lmp_mpi")
    out = subprocess.run([lmp_make, "-h"], capture_output=True, text=True).stdout
    assert "USER-AGGJKR" in out.split("Installed packages:")[1].split("List of")[0]
    deck = CONTACT_FORCE_DECK
    forces = []
    for exe in (lmp_make, LMP):
        w = tmp_path / os.path.basename(exe)
        w.mkdir()
        (w / "in.deck").write_text(deck)
        res = subprocess.run([exe, "-nocite", "-in", "in.deck"], cwd=w, capture_output=True,
                             text=True)
        assert res.returncode == 0, res.stdout + res.stderr
        forces.append(float(res.stdout.split("FORCE ")[1].split()[0]))
    assert forces[0] != 0.0
    assert forces[0] == pytest.approx(forces[1], rel=1e-12)
    # this build has no OPENMP package: no /omp styles, and -sf omp is
    # LAMMPS's error, not a silent run with the plain styles
    assert "aggjkr/omp" not in out
    w = tmp_path / os.path.basename(lmp_make)
    res = subprocess.run([lmp_make, "-nocite", "-sf", "omp", "-in", "in.deck"], cwd=w,
                         capture_output=True, text=True)
    assert res.returncode != 0
    assert "Using suffix omp without OPENMP package installed" in res.stdout + res.stderr


def test_cmake_in_tree_route(lammps_copy, tmp_path):
    res = subprocess.run(["cmake", "-S", os.path.join(lammps_copy, "cmake"), "-B",
                          str(tmp_path / "b"), "-DPKG_USER-AGGJKR=on", "-DPKG_GRANULAR=on",
                          "-DBUILD_MPI=on"], capture_output=True, text=True)
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-3000:]
    enabled = res.stdout.split("Enabled packages:")[1].splitlines()[0]
    assert "USER-AGGJKR" in enabled.replace(";", " ").split()


def configure(tmp_path, *args):
    res = subprocess.run(["cmake", "-S", ROOT, "-B", str(tmp_path / "cfg"), *args],
                         capture_output=True, text=True)
    res.stderr = " ".join(res.stderr.split())     # CMake wraps its messages
    return res


def test_wrong_lammps_source_dir_says_what_to_do(tmp_path):
    res = configure(tmp_path, f"-DLAMMPS_SOURCE_DIR={tmp_path / 'nowhere'}")
    assert res.returncode != 0
    assert "is not a LAMMPS source tree" in res.stderr
    assert "Point LAMMPS_SOURCE_DIR at the top of a LAMMPS tree" in res.stderr


def test_unsupported_lammps_version_is_refused(tmp_path):
    fake = tmp_path / "lammps-old"
    (fake / "src").mkdir(parents=True)
    (fake / "cmake").mkdir()
    (fake / "src" / "version.h").write_text('#define LAMMPS_VERSION "3 Mar 2020"\n')
    (fake / "cmake" / "CMakeLists.txt").write_text("project(lammps)\n")
    res = configure(tmp_path, f"-DLAMMPS_SOURCE_DIR={fake}")
    assert res.returncode != 0
    assert "20200303" in res.stderr and "not supported" in res.stderr
    assert "29Sep2021" in res.stderr


def test_unknown_debian_version_is_refused(tmp_path):
    res = configure(tmp_path, "-DAGGJKR_LAMMPS_VERSION=1Jan2019")
    assert res.returncode != 0
    assert "unknown LAMMPS version '1Jan2019'" in res.stderr
