# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""aggjkr-build: CPE aggregates, RBD packings and hierarchical piles
(doc/model.rst section 4), checked on the files the tool writes."""
import filecmp
import os
import subprocess

import numpy as np
import pytest
from scipy.spatial import cKDTree

from aggjkr.physics import jkr
from aggjkr.io.datafile import DataFile
from conftest import ROOT

BUILD = os.path.join(os.environ["AGGJKR_BIN"], "aggjkr-build")
r = 1e-7
ICE = jkr.Contact.pair(r, 7e9, 0.25, 0.1)


def build(tmp_path, *args, name="out.data"):
    out = str(tmp_path / name)
    res = subprocess.run([BUILD, *args, "--out", out], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    return out, res.stdout



@pytest.fixture(scope="module")
def cpe32(tmp_path_factory):
    out, txt = build(tmp_path_factory.mktemp("cpe"), "cpe", "--r-agg", "32")
    return DataFile(out), txt


def test_cpe_exact_count_and_inside(cpe32):
    d, _ = cpe32
    assert len(d.id) == 16384          # round(0.5 * 32^3)
    rad = np.linalg.norm(d.x, axis=1)
    assert rad.max() <= 31 * r * (1 + 1e-12)   # centres within r_agg - r
    assert np.allclose(d.diameter, 2 * r)
    assert np.all(d.mol == 1)


def test_cpe_spacing_is_equilibrium(cpe32):
    d, _ = cpe32
    tree = cKDTree(d.x)
    dist, _ = tree.query(d.x, k=2)
    nearest = dist[:, 1]
    # no two grains closer than 2r - delta0, and neighbours sit exactly there
    assert nearest.min() >= (2 * r - ICE.delta0) * (1 - 1e-12)
    assert np.abs(nearest.min() - (2 * r - ICE.delta0)) < 1e-12 * r


def test_cpe_coordination(cpe32):
    d, txt = cpe32
    tree = cKDTree(d.x)
    pairs = tree.query_pairs(2 * r)            # pairs at <= 2r: in contact
    z = np.zeros(len(d.id))
    for i, j in pairs:
        z[i] += 1
        z[j] += 1
    sites = float(txt.split(" grains of ")[1].split()[0])
    expected = 12 * len(d.id) / sites
    interior = np.linalg.norm(d.x, axis=1) < 32 * r - 3 * r
    assert abs(z[interior].mean() - expected) < 0.3
    assert z.mean() < z[interior].mean()       # surface grains have fewer
    # a change detector, not a physical value: the all-grain mean this
    # builder gives at 32 r (8.42, results/tau1e-4/r32-s*.csv.gz start there);
    # the paper quotes only "about 8" at 64 r
    assert abs(z.mean() - 8.4) < 0.2
    # the tool's own summary agrees with this independent count
    assert f"mean coordination {z.mean():.3f}" in txt


def test_deterministic(tmp_path):
    a, _ = build(tmp_path, "cpe", "--r-agg", "12", "--seed", "7", name="a.data")
    b, _ = build(tmp_path, "cpe", "--r-agg", "12", "--seed", "7", name="b.data")
    c, _ = build(tmp_path, "cpe", "--r-agg", "12", "--seed", "8", name="c.data")
    assert filecmp.cmp(a, b, shallow=False)
    assert not filecmp.cmp(a, c, shallow=False)
    p, _ = build(tmp_path, "pile", "--n-agg", "5", "--r-agg", "10", "--seed", "3", name="p.data")
    q, _ = build(tmp_path, "pile", "--n-agg", "5", "--r-agg", "10", "--seed", "3", name="q.data")
    assert filecmp.cmp(p, q, shallow=False)


def min_image_xy(dx, L):
    dx = dx.copy()
    dx[..., :2] -= L[:2] * np.round(dx[..., :2] / L[:2])
    return dx


@pytest.fixture(scope="module")
def rbd2000(tmp_path_factory):
    out, txt = build(tmp_path_factory.mktemp("rbd"), "rbd", "--n-spheres", "2000",
                     "--r-agg", "32")
    c = np.loadtxt(out + ".centres.txt")
    d = DataFile(out)
    return c, d, txt


def test_rbd_no_overlap_and_supported(rbd2000):
    c, d, _ = rbd2000
    R = 32 * r
    L = d.lengths
    n = len(c)
    assert np.allclose(np.sort(d.unwrapped()[:, 2]), np.sort(c[:, 2]))
    supported = np.abs(c[:, 2] - R) < 1e-9 * R          # on the floor
    dirs = []
    for i in range(n):
        dx = min_image_xy(c[i] - c, L)
        dist = np.linalg.norm(dx, axis=1)
        dist[i] = np.inf
        assert dist.min() >= 2 * R * (1 - 1e-9), f"sphere {i} overlaps"
        touching = (np.abs(dist - 2 * R) < 1e-9 * R) & (c[:, 2] < c[i, 2])
        if touching.any():
            supported[i] = True
            for j in np.nonzero(touching)[0]:
                dirs.append(abs(dx[j, 2]) / dist[j])
    assert supported.all(), "a sphere hangs in the air"
    # contact directions: angle to z. Isotropic would give half within 60
    # deg of z; the paper finds RBD contacts biased towards the vertical
    # but gives no number. 0.6 is a margin above isotropy, not a value of
    # the paper: it fails if the builder's contacts lose that bias
    cos_t = np.array(dirs)
    frac_below_60 = np.mean(cos_t > 0.5)
    assert frac_below_60 > 0.6, frac_below_60


def slab_volume(z, R, lo, hi):
    """Volume of spheres of radius R centred at heights z inside lo < z' < hi."""
    def cap_below(h):   # volume of a sphere below height h relative to its centre
        h = np.clip(h, -R, R)
        return np.pi * (R + h) ** 2 * (2 * R - h) / 3.0
    return np.sum(cap_below(hi - z) - cap_below(lo - z))


def test_rbd_bulk_filling_factor(rbd2000):
    c, d, _ = rbd2000
    R = 32 * r
    L = d.lengths
    top = c[:, 2].max()
    lo, hi = 0.2 * top, 0.8 * top       # away from the floor and the ragged surface
    phi = slab_volume(c[:, 2], R, lo, hi) / (L[0] * L[1] * (hi - lo))
    assert abs(phi - 0.15) < 0.02, phi


@pytest.fixture(scope="module")
def pile(tmp_path_factory):
    out, txt = build(tmp_path_factory.mktemp("pile"), "pile", "--n-agg", "30", "--r-agg", "10",
                     "--seed", "5")
    return out, DataFile(out), txt


def test_pile_counts_and_whole_aggregates(pile):
    _, d, _ = pile
    per = 500                                   # round(0.5 * 10^3)
    assert len(d.id) == 30 * per
    assert np.array_equal(np.bincount(d.mol)[1:], np.full(30, per))
    u = d.unwrapped()
    for m in range(1, 31):
        g = u[d.mol == m]
        centre = g.mean(axis=0)
        assert np.linalg.norm(g - centre, axis=1).max() < 10 * r   # whole: within r_agg
    # inside the box, above the floor, box just above the top aggregate
    assert np.all(d.x[:, :2] >= d.box[:2, 0]) and np.all(d.x[:, :2] < d.box[:2, 1])
    assert u[:, 2].min() >= r * (1 - 1e-9)
    assert d.box[2, 1] - u[:, 2].max() < 2.5 * r


@pytest.mark.parametrize("box,n_agg", [(6, 50), (12, 200), (5, 35)])
def test_pile_at_the_papers_aspect(tmp_path, box, n_agg):
    """--n-agg paper keeps the paper's 200 aggregates per (12 r_agg)^2 of
    floor, and the builder states the solid height N (4 pi / 3) r_agg^3 / L^2
    (5.82 r_agg at that aspect); a thinner pile is warned about."""
    # small sparse aggregates: the aspect counts spheres of r_agg only
    out, txt = build(tmp_path, "pile", "--n-agg", "paper", "--box", str(box), "--r-agg", "4",
                     "--phi-agg", "0.25", "--seed", "2")
    d = DataFile(out)
    assert len(np.unique(d.mol)) == n_agg == round(200 / 144 * box ** 2)
    height = n_agg * 4 / 3 * np.pi / box ** 2
    assert f"solid height at phi_str = 1: {height:.3f} r_agg" in txt
    assert "warning" not in txt
    _, thin = build(tmp_path, "pile", "--n-agg", "20", "--box", "6", "--r-agg", "4",
                    "--phi-agg", "0.25", name="thin.data")
    assert f"solid height at phi_str = 1: {20 * 4 / 3 * np.pi / 36:.3f} r_agg" in thin
    assert "warning: thinner than the paper's aspect" in thin


def test_pile_aggregates_apart(pile):
    _, d, _ = pile
    L = d.lengths
    x = d.x - d.box[:, 0]
    x[:, 2] = d.x[:, 2]
    tree = cKDTree(np.mod(x, [L[0], L[1], 1e3]), boxsize=[L[0], L[1], 1e3])
    pairs = np.array(sorted(tree.query_pairs(2 * r * (1 - 1e-9))))
    # neighbours inside an aggregate sit at 2r - delta0: there are such pairs
    assert len(pairs) > 0.5 * len(d.mol)
    assert np.all(d.mol[pairs[:, 0]] == d.mol[pairs[:, 1]]), \
        "grains of different aggregates closer than 2r"


def test_pile_reads_into_lammps(pile):
    from lammps import lammps
    out, d, _ = pile
    lmp = lammps(cmdargs=["-nocite", "-log", "none", "-screen", "none"])
    try:
        lmp.commands_string(f"""
            units si
            atom_style sphere
            boundary p p f
            fix mol all property/atom mol ghost yes
            read_data {out} fix mol NULL Molecules
            comm_modify vel yes
            neighbor 2e-8 bin
            pair_style aggjkr
            pair_coeff * * {os.environ['AGGJKR_ROOT']}/potentials/ice.aggjkr ice
            compute jkr all pair aggjkr
            thermo_style custom step pe c_jkr[1]
            run 0
        """)
        assert lmp.get_natoms() == 30 * 500
        mol = lmp.numpy.extract_atom("molecule")
        assert sorted(set(mol.tolist())) == list(range(1, 31))
        # aggregates start force-free: every neighbour pair at delta0, F_E = 0
        f = lmp.numpy.extract_atom("f")
        assert np.abs(f).max() < 1e-9 * ICE.Fc
        from conftest import jkr_stat
        assert jkr_stat(lmp, 1) > 0
    finally:
        lmp.close()


@pytest.mark.parametrize("args,needle", [
    (["cpe", "--r-agg", "-3"], "--r-agg must be > 0"),
    (["cpe", "--r-agg", "0"], "--r-agg must be > 0"),
    (["cpe", "--r-agg", "16", "--radius", "0"], "--radius must be a finite number > 0"),
    # sizes no container holds (the fuzzer found an abort and a segfault)
    (["cpe", "--r-agg", "1e300"], "--r-agg must be at most 1000"),
    (["rbd", "--n-spheres", "5", "--r-agg", "inf", "--box", "6"], "--r-agg must be at most 1000"),
    (["rbd", "--n-spheres", "5", "--r-agg", "8", "--box", "inf"], "--box must be at most 1000"),
    (["cpe", "--r-agg", "16", "--phi-agg", "0.75"], "close-packing"),
    (["cpe", "--r-agg", "8"], "aggregate too small"),
    (["rbd", "--n-spheres", "0", "--r-agg", "8"], "--n-spheres must be >= 1"),
    (["pile", "--n-agg", "0", "--r-agg", "16"], "--n-agg must be >= 1"),
    (["cpe", "--r-agg", "16", "--colour", "blue"], "unknown option"),
    (["cube", "--r-agg", "16"], "unknown mode"),
    # the pair's rules (aggjkr_material.h): no material the pair would refuse
    (["cpe", "--r-agg", "16", "--gamma", "0"], "surface energy gamma = 0 must be a finite number > 0"),
    (["cpe", "--r-agg", "16", "--nu", "0.51"], "Poisson ratio nu = 0.51 must lie in (-1, 0.5]"),
])
def test_bad_input(tmp_path, args, needle):
    out = tmp_path / "bad.data"
    res = subprocess.run([BUILD, *args, "--out", str(out)], capture_output=True, text=True)
    assert res.returncode != 0
    assert needle in res.stderr, res.stderr
    assert list(tmp_path.iterdir()) == [], "partial file left behind"


def test_unwritable_output(tmp_path):
    res = subprocess.run([BUILD, "cpe", "--r-agg", "12", "--out", "/nonexistent/dir/x.data"],
                         capture_output=True, text=True)
    assert res.returncode != 0 and "cannot write" in res.stderr


def test_ice_is_one_material_everywhere():
    """The paper's ice (E = 7 GPa, nu = 0.25, gamma = 0.1 J/m^2, C_D = 0.7168
    kg/m/s, xi_r_crit = 8 A) is the same in potentials/ice.aggjkr, in the
    C++ AggJKR::ICE (the builder's defaults, as its --help prints them) and in
    the Python package's jkr.ICE and model.DEFAULT."""
    from aggjkr.physics import model
    paper = dict(E=7.0e9, nu=0.25, gamma=0.1, damping=0.7168, roll_crit=8.0e-10)
    line = next(l.split() for l in open(os.path.join(ROOT, "potentials", "ice.aggjkr"))
                if l.split() and l.split()[0] == "ice")
    assert [float(v) for v in line[1:]] == list(paper.values())
    assert {k: jkr.ICE[k] for k in paper} == paper
    assert (model.DEFAULT.E, model.DEFAULT.nu, model.DEFAULT.gamma) == (7.0e9, 0.25, 0.1)
    text = subprocess.run([BUILD, "--help"], capture_output=True, text=True).stdout
    import re
    m = re.search(r"\[--E (\S+)\] \[--nu (\S+)\] \[--gamma (\S+)\] \(ice\)", text)
    assert m and [float(v) for v in m.groups()] == [7.0e9, 0.25, 0.1], text
