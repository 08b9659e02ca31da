# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""The Python analysis package (tools/python/aggjkr): the semi-analytic
model against the paper's statements and hand computations, the numpy JKR
twin against the C++ header (through LAMMPS), fits, readers, plots, CLI."""
import os
import subprocess

import numpy as np
import pytest

from aggjkr.io import readers
from aggjkr.physics import fit, jkr, model
from aggjkr.reports import plots
from conftest import R_GRAIN, new_lammps, place, two_grains

r = R_GRAIN


# ---------------------------------------------------------------- model vs paper

@pytest.mark.parametrize("ragg", [32, 64])
def test_S1_and_S2_cross_twice(ragg):
    s = np.linspace(0.1501, 0.6399, 20000)
    c = model.crossings(s, model.P_S1(s, ragg * r), model.P_S2(s, ragg * r))
    assert len(c) == 2, c


def test_small_aggregates_do_not_cross():
    s = np.linspace(0.1501, 0.6399, 20000)
    assert len(model.crossings(s, model.P_S1(s, 16 * r), model.P_S2(s, 16 * r))) == 0


def test_first_crossing_tends_to_0_45():
    first = [model.stage_boundaries(n * r)[0] for n in (32, 64, 256, 4096)]
    assert all(a > b for a, b in zip(first, first[1:]))          # decreasing
    assert first[-1] == pytest.approx(0.45, abs=0.005)
    assert model.Z_str(first[-1]) == pytest.approx(4.2, abs=0.1)  # <Z_str> ~ 4


def test_order_of_magnitude_estimates():
    # P_rot ~ 200 (r_agg/32r)^(-3/2) Pa
    for n in (32, 64, 128):
        assert model.P_rot(n * r) == pytest.approx(200 * (n / 32) ** -1.5, rel=0.05)
    assert model.yield_stress(5.0, 32 * r) == pytest.approx(1.0e6, rel=0.01)
    assert model.P_dyn(0.15, 0.31) == pytest.approx(7.0, rel=0.05)
    assert model.V_ch(32 * r, 2e-4) == pytest.approx(2 * np.pi * 3.2e-6 / 2e-4)


def test_stage1_by_hand():
    # phi_str = 0.3: ((0.3-0.15)/(0.64-0.3))^2 = (0.15/0.34)^2 = 0.194637...
    # P_mid(32 r) = 240 Pa -> 46.7128 Pa; at 64 r P_mid = 240 / 2^1.5 = 84.853 Pa
    assert model.P_S1(0.3, 32 * r) == pytest.approx(240 * (0.15 / 0.34) ** 2, rel=1e-12)
    assert model.P_S1(0.3, 32 * r) == pytest.approx(46.7128, rel=1e-5)
    assert model.P_S1(0.3, 64 * r) == pytest.approx(84.8528 * 0.1946367, rel=1e-5)


def test_stage2_by_hand():
    # phi_str = 0.55, r_agg = 32 r = 3.2 um:
    #   <Z_str> = 6/0.64 * 0.55 = 5.15625
    #   delta_comp = 0.5 * 6.4 um * (1 - (0.55/0.45)^(-1/3)) = 3.2 um * 0.0647021 = 0.207047 um
    #   > 1.5 r = 0.15 um, so <delta_agg> = 0.207047 um
    #   F = 5 N/m * (0.207047 - 0.15) um = 0.285234 uN (below F_max = 5 uN)
    #   P = 1.2 * 5.15625 * 0.285234e-6 / (4 pi (3.2e-6)^2) * (6.4 - 0.207047)/6.4 * 0.55
    #     = 1.76484e-6 / 1.28680e-10 * 0.967649 * 0.55 = 13715 * 0.532207 = 7299.4 Pa
    delta = 3.2e-6 * (1 - (0.55 / 0.45) ** (-1 / 3))
    assert model.delta_agg(0.55, 3.2e-6) == pytest.approx(delta, rel=1e-12)
    assert delta == pytest.approx(0.207047e-6, rel=1e-5)
    F = 5.0 * (delta - 0.15e-6)
    P = 1.2 * 5.15625 * F / (4 * np.pi * 3.2e-6 ** 2) * (6.4e-6 - delta) / 6.4e-6 * 0.55
    assert model.P_S2(0.55, 3.2e-6) == pytest.approx(P, rel=1e-12)
    assert P == pytest.approx(7299.4, rel=1e-4)
    # below the threshold <delta_agg> is the offset and F = 0
    assert model.delta_agg(0.40, 3.2e-6) == pytest.approx(1.5 * r)
    assert model.P_S2(0.40, 3.2e-6) == 0.0


def test_stage3_by_hand():
    # phi = 0.7, r_agg = 32 r: phi3 = 0.3 - 0.02 = 0.28, <Z> = 20 * 0.42 = 8.4
    #   <delta> = delta0 + 0.5 (2r - delta0) (1 - (0.7/0.64)^(-1/3))
    c = jkr.Contact.pair(r, 7e9, 0.25, 0.1)
    d = c.delta0 + 0.5 * (2 * r - c.delta0) * (1 - (0.7 / 0.64) ** (-1 / 3))
    assert model.Z_grain(0.7, 32 * r) == pytest.approx(8.4)
    assert model.delta_grain(0.7) == pytest.approx(d, rel=1e-12)
    P = 1.1 * 8.4 * c.force(d) / (4 * np.pi * r * r) * (2 * r - d) / (2 * r) * 0.7
    assert model.P_S3(0.7, 32 * r) == pytest.approx(P, rel=1e-12)
    assert np.isnan(model.P_S3(0.6, 32 * r))      # only beyond jamming


def test_aggregate_force_law():
    ra = 64 * r
    # k = 10 N/m, F_max = 20 uN, delta_crit = 2 um + 0.15 um
    assert model.k_agg(ra) == pytest.approx(10.0)
    assert model.F_max(ra) == pytest.approx(20e-6)
    assert model.delta_crit(ra) == pytest.approx(2.15e-6)
    d = np.array([0.1e-6, 1.15e-6, 3e-6])
    np.testing.assert_allclose(model.aggregate_force(d, ra), [0, 10e-6, 20e-6])


def test_parameters_are_overridable():
    base = model.P_S2(0.55, 3.2e-6)
    assert model.P_S2(0.55, 3.2e-6, c2=2.4) == pytest.approx(2 * base)
    p = model.DEFAULT.with_(P_mid32=480.0)
    assert model.P_S1(0.3, 3.2e-6, p) == pytest.approx(2 * model.P_S1(0.3, 3.2e-6))


def test_combined_curve_stages():
    phi = np.linspace(0.08, 0.9, 500)
    P, stage = model.pressure(phi, 32 * r)
    assert set(np.unique(stage)) == {1, 2, 3}
    assert np.all(np.diff(stage) >= 0)            # stages in order


# ---------------------------------------------------------------- numpy JKR = C++

def test_numpy_jkr_table1():
    p = jkr.Contact.pair(r, 7e9, 0.25, 0.1)
    w = jkr.Contact.wall(r, 7e9, 0.25, 0.1)
    assert round(p.delta0 * 1e9, 3) == 1.020 and round(w.delta0 * 1e9, 3) == 1.286
    assert round(p.a0 * 1e9, 2) == 12.37 and round(w.a0 * 1e9, 2) == 19.64
    assert round(p.Fc * 1e9, 2) == 47.12 and round(w.Fc * 1e9, 2) == 94.25
    assert p.break_work / (p.Fc * p.delta0) == pytest.approx(1.2734, abs=5e-5)


def test_numpy_jkr_equals_cpp_header():
    """Forces from pair aggjkr (the C++ header inside LAMMPS) equal the numpy twin."""
    c = jkr.Contact.pair(r, 7e9, 0.25, 0.1)
    lmp = new_lammps()
    two_grains(lmp)
    place(lmp, 0.5)
    for s in (4.0, 2.0, 1.0, 0.3, -0.2, -0.5, -0.8):
        f = place(lmp, s)
        assert f == pytest.approx(float(c.force(s * c.delta0)), rel=1e-12, abs=1e-13 * c.Fc)
    lmp.close()


# ---------------------------------------------------------------- fits

def test_fit_recovers_aggregate_law():
    rng = np.random.default_rng(3)
    ra = 32 * r
    d = np.linspace(0, 2.5e-6, 400)
    F = model.aggregate_force(d, ra, k=4.2, Fmax=6e-6) + rng.normal(0, 0.1e-6, d.size)
    res = fit.fit_aggregate_force(d, F, ra)
    assert res.values["k_agg"] == pytest.approx(4.2, rel=0.03)
    assert res.values["F_max"] == pytest.approx(6e-6, rel=0.02)
    assert abs(res.values["k_agg"] - 4.2) < 4 * res.errors["k_agg"]
    assert res.values["Y_agg"] == pytest.approx(2 * res.values["k_agg"] / (np.pi * ra))


def test_fit_stage1_and_c2_c3():
    rng = np.random.default_rng(5)
    ra = 32 * r
    s = np.linspace(0.2, 0.5, 60)
    P = model.P_S1(s, ra, P_mid32=300.0, n=1.5) * np.exp(rng.normal(0, 0.05, s.size))
    res = fit.fit_stage1(s, P, ra)
    assert res.values["P_mid"] == pytest.approx(300.0, rel=0.05)
    assert res.values["n"] == pytest.approx(1.5, rel=0.1)
    s2 = np.linspace(0.5, 1.0, 40)
    P2 = model.P_S2(s2, ra, c2=1.7) * np.exp(rng.normal(0, 0.05, s2.size))
    ok = P2 > 0
    assert fit.fit_c2(s2[ok], P2[ok], ra).values["c2"] == pytest.approx(1.7, rel=0.05)
    phi = np.linspace(0.66, 0.85, 30)
    P3 = model.P_S3(phi, ra, c3=0.9) * np.exp(rng.normal(0, 0.05, phi.size))
    assert fit.fit_c3(phi, P3, ra).values["c3"] == pytest.approx(0.9, rel=0.05)


def test_fits_reject_bad_input():
    with pytest.raises(ValueError):
        fit.fit_aggregate_force([1e-7, 2e-7], [0.0, 1e-7], 32 * r)
    with pytest.raises(ValueError):
        fit.fit_aggregate_force(np.zeros(10), np.zeros(9), 32 * r)


# ---------------------------------------------------------------- readers

def test_read_log_and_errors(tmp_path):
    log = tmp_path / "log.lammps"
    lmp = new_lammps(str(log))
    two_grains(lmp)
    lmp.command("run 0")
    lmp.close()
    blocks = readers.read_log(str(log))
    assert "Step" in blocks[0] and "c_jkr[1]" in blocks[0]
    empty = tmp_path / "empty.log"
    empty.write_text("LAMMPS (4 Feb 2025)\nno thermo here\n")
    with pytest.raises(readers.FormatError, match="no thermo block"):
        readers.read_log(str(empty))



def test_read_log_keeps_the_row_after_fix_halt(tmp_path):
    """fix halt prints its message before the thermo row of the step it
    stops on (as the pile deck's runs end): that row is the block's last."""
    log = tmp_path / "log.lammps"
    log.write_text("Step Temp\n0 1.5\n10 1.25\nWARNING: something\n20 1\n"
                   "Fix halt condition for fix-id stop met on step 30 with value 0.66\n"
                   "30 0.5\nLoop time of 0.01 on 1 procs for 30 steps\n")
    (block,) = readers.read_log(str(log))
    assert list(block["Step"]) == [0, 10, 20, 30]


def test_read_csv_errors(tmp_path):
    good = tmp_path / "f.csv"
    good.write_text("time,delta_wall,F_top\n0,0,0\n1,2,3\n")
    d = readers.read_csv(str(good), required=("delta_wall",))
    assert list(d["F_top"]) == [0, 3]
    bad = tmp_path / "bad.csv"
    bad.write_text("time,delta_wall,F_top\n0,0\n")
    with pytest.raises(readers.FormatError, match="columns"):
        readers.read_csv(str(bad))
    # a bad row is named by its line in the file
    bad.write_text("time,delta_wall,F_top\n0,0,0\n# note\n1,2,3\n4,5\n")
    with pytest.raises(readers.FormatError, match=r"bad.csv:5: 2 values where the rows before have 3"):
        readers.read_csv(str(bad))
    bad.write_text("time,delta_wall,F_top\n0,0,0\n1,,3\n")
    with pytest.raises(readers.FormatError, match=r"bad.csv:3: could not convert string '' to float"):
        readers.read_csv(str(bad))
    with pytest.raises(readers.FormatError, match="missing columns"):
        readers.read_csv(str(good), required=("Z_agg",))


def _gzipped(path):
    import gzip
    out = str(path) + ".gz"
    with open(path, "rb") as f, gzip.open(out, "wb") as g:
        g.write(f.read())
    return out


def _same(a, b):
    assert list(a) == list(b)
    for k in a:
        np.testing.assert_array_equal(a[k], b[k])


def test_readers_take_gzip(tmp_path):
    """Every reader gives the same values from a file and from its .gz (the
    large files of examples/*/results are committed compressed)."""
    log = tmp_path / "log.lammps"
    log.write_text("LAMMPS (4 Feb 2025)\nStep Temp PotEng\n0 1.5 -2e-18\n10 1.25 -3e-18\n"
                   "Loop time of 0.01\nStep Temp PotEng\n10 1.25 -3e-18\n20 1 -4e-18\n"
                   "Loop time of 0.01\n")
    plain, packed = readers.read_log(str(log)), readers.read_log(_gzipped(log))
    assert len(plain) == len(packed) == 2
    for a, b in zip(plain, packed):
        _same(a, b)
    csv = tmp_path / "r16-s1.csv"
    csv.write_text("time,delta_wall,F_top\n0,0,0\n1e-9,2e-10,3.5e-9\n# a comment\n2e-9,4e-10,7e-9\n")
    _same(readers.read_csv(str(csv)), readers.read_csv(_gzipped(csv), required=("F_top",)))
    ave = tmp_path / "compression.txt"
    ave.write_text("# Time-averaged data for fix out\n# TimeStep v_phi v_P\n0 0.08 1.5\n"
                   "2000 0.0801 -3.25e2\n")
    _same(readers.read_ave_time(str(ave)), readers.read_ave_time(_gzipped(ave)))
    vec = tmp_path / "section.txt"
    vec.write_text("# Time-averaged data for fix out\n# TimeStep Number-of-rows\n"
                   "# Row c_sect[1] c_sect[2]\n0 2\n1 0.5 0.25\n2 1.5 0.75\n"
                   "100 2\n1 0.5 0.5\n2 1.5 1e-3\n")
    plain, packed = readers.read_ave_time_vector(str(vec)), readers.read_ave_time_vector(
        _gzipped(vec))
    assert [s for s, _ in plain] == [s for s, _ in packed] == [0, 100]
    for (_, a), (_, b) in zip(plain, packed):
        _same(a, b)


def test_committed_csv_gz_reads_as_its_plain_text(tmp_path):
    """A committed single-aggregate force.csv.gz and the same file gunzipped
    read to the same values, and the run's fit is the same from either."""
    import gzip
    from conftest import ROOT
    from aggjkr.analysis.single import summarize
    packed = os.path.join(ROOT, "examples", "single-aggregate", "results", "tau1e-4",
                          "r32-s1.csv.gz")
    plain = tmp_path / "r32-s1.csv"
    with gzip.open(packed, "rb") as g:
        plain.write_bytes(g.read())
    _same(readers.read_csv(packed), readers.read_csv(str(plain)))
    a, b = summarize(packed), summarize(str(plain))
    assert (a.k, a.F_max, a.Z_end) == (b.k, b.F_max, b.Z_end)


# ---------------------------------------------------------------- plots and CLI

def test_plots_show_their_data(tmp_path):
    d = np.linspace(0, 2e-6, 100)
    F = model.aggregate_force(d, 32 * r)
    res = fit.fit_aggregate_force(d, F + 1e-9, 32 * r)
    out = plots.force_displacement(str(tmp_path / "f.png"), d, F, F, np.full(d.size, 8.0), res,
                                   32 * r)
    assert os.path.getsize(out) > 0
    x, y = out.series["top wall"]
    np.testing.assert_allclose(x, d * 1e6)
    np.testing.assert_allclose(y, F * 1e6)
    # the compression-curve figure: the combined model as model.pressure gives
    # it, and P_dyn rising as phi for a constant speed, falling as 1/phi for
    # an exp squeeze
    out = plots.compression_curve(str(tmp_path / "p.png"), 32 * r, v_wall=0.31)
    x, y = out.series["semi-analytic model"]
    P, _ = model.pressure(x, 32 * r)
    np.testing.assert_allclose(y, P)
    x, y = out.series["dynamic pressure, v_wall = 0.31 m/s"]
    np.testing.assert_allclose(y / x, 0.5 * 1000 * 0.31 ** 2)
    h = model.solid_height(200, 32 * r, 12 * 32 * r)
    out = plots.compression_curve(str(tmp_path / "q.png"), 32 * r, tau=2e-4, solid_height=h)
    x, y = out.series["dynamic pressure, exp squeeze tau = 0.0002 s"]
    np.testing.assert_allclose(y * x, 0.5 * 1000 * h ** 2 / 2e-4 ** 2)
    with pytest.raises(ValueError, match="not both"):
        plots.compression_curve(str(tmp_path / "z.png"), 32 * r, v_wall=0.31, tau=2e-4)
    with pytest.raises(ValueError, match="no data"):
        plots.force_displacement(str(tmp_path / "x.png"), [], [])


def test_plateau_first_fit_recovers_a_ringing_law_and_holds_still():
    """A 16 r law (k = 2.5 N/m, F_max = 1.25 uN) with ringing of its own
    size on the rising branch and noise on the plateau, as at tau = 1e-5 s:
    the plateau-first fit finds k and F_max within 2 of its errors; two
    curves that differ only in the plateau's noise (what round-off does to
    a run after its first part) give k within 3%, where the joint fit may
    hop; a curve that rises to its end has no plateau."""
    R = 16 * r
    d = np.linspace(0, 1.5e-6, 600)
    law = model.aggregate_force(d, R)
    ring = np.where((d > 0.18e-6) & (d < 0.5e-6), 1.0e-6 * np.sin(d / 0.02e-6), 0.0)
    ks = []
    for seed in (1, 2):
        rng = np.random.default_rng(seed)
        noise = np.where(d > 0.6e-6, 0.3e-6 * rng.standard_normal(d.size), 0.0)
        res = fit.fit_plateau_first(d, law + ring + noise, R)
        assert abs(res.values["k_agg"] - 2.5) < 2 * res.errors["k_agg"]
        assert abs(res.values["F_max"] - 1.25e-6) < 2 * res.errors["F_max"]
        assert res.errors["k_agg"] > 0.02    # the bootstrap sees the ringing
        ks.append(res.values["k_agg"])
    assert abs(ks[0] / ks[1] - 1) < 0.03
    assert fit.fit_plateau_first(d, 2.5 * np.clip(d - 0.15e-6, 0, None), R) is None
    # a softer aggregate, yielding at 0.95 um, past the window's start (0.81
    # um): its rising rows would pull F_max down, so there is no plateau
    soft = model.aggregate_force(d, R, k=2.5 / 1.6, Fmax=1.25e-6)
    assert fit.fit_plateau_first(d, soft, R) is None


def test_cli(tmp_path):
    env = dict(os.environ)
    csv = tmp_path / "force.csv"
    d = np.linspace(0, 1.5e-6, 200)
    F = model.aggregate_force(d, 16 * r)
    with open(csv, "w") as f:
        f.write("time,delta_wall,F_top,F_bottom,Z_agg,grains\n")
        for x, y in zip(d, F):
            f.write(f"0,{x},{y},{y},8,2048\n")
    res = subprocess.run(["/usr/bin/python3", "-m", "aggjkr", "fit-single", str(csv), "--r-agg",
                          "16"], capture_output=True, text=True, env=env)
    assert res.returncode == 0, res.stderr
    assert "k_agg = 2.5" in res.stdout
    res = subprocess.run(["/usr/bin/python3", "-m", "aggjkr", "model", "--r-agg", "32", "--n",
                          "50"], capture_output=True, text=True, env=env)
    assert res.returncode == 0 and res.stdout.startswith("phi,phi_str,P,stage")
    assert len(res.stdout.splitlines()) == 51
    res = subprocess.run(["/usr/bin/python3", "-m", "aggjkr", "fit-single", str(tmp_path / "no"),
                          "--r-agg", "16"], capture_output=True, text=True, env=env)
    assert res.returncode == 1 and "error" in res.stderr


def test_read_ave_time_vector_from_a_run(tmp_path):
    """The package's computes through fix ave/time mode vector, read back."""
    from conftest import ICE_FILE as ice
    lmp = new_lammps()
    lmp.commands_string(f"""
        units si
        atom_style sphere
        boundary p p f
        region box block 0 4e-6 0 4e-6 0 4e-6
        create_box 1 box
        fix prop all property/atom mol ghost yes
        create_atoms 1 single 1e-6 1e-6 1e-6 units box
        create_atoms 1 single 3e-6 3e-6 3e-6 units box
        set atom 1 mol 1
        set atom 2 mol 2
        set type 1 diameter 2e-7
        comm_modify vel yes
        neighbor 2e-8 bin
        pair_style aggjkr
        pair_coeff * * {ice} ice
        fix walls all wall/aggjkr zlo 0 zhi 4e-6
        compute sect all agg/section walls 8
        fix out all ave/time 1 1 1 c_sect[*] mode vector file {tmp_path}/section.txt
        run 2
        """)
    lmp.close()
    blocks = readers.read_ave_time_vector(str(tmp_path / "section.txt"))
    assert [b[0] for b in blocks] == [0, 1, 2]
    step, cols = blocks[-1]
    values = list(cols.values())        # Row, then c_sect[1] (z), c_sect[2]
    np.testing.assert_allclose(values[0], np.arange(1, 9))
    np.testing.assert_allclose(values[1], (np.arange(8) + 0.5) * 0.5e-6)
    with pytest.raises(readers.FormatError):
        readers.read_ave_time(str(tmp_path / "section.txt"))


def test_model_without_stage_crossing_follows_stage_1_to_phi_max():
    """At 12 r the S1 and S2 curves do not cross (as at 16 r in the paper):
    the combined curve is S1 up to phi_str = 0.64, S2 above, never the zero
    that P_S2 is while <delta_agg> = delta_off."""
    r_agg = 12 * model.DEFAULT.r
    assert np.isnan(model.stage_boundaries(r_agg)[0])
    s = np.array([0.3, 0.45, 0.6, 0.7, 1.0])
    P, stage = model.pressure(s * model.DEFAULT.phi_agg, r_agg)
    assert list(stage) == [1, 1, 1, 2, 2]
    assert P[:3] == pytest.approx(model.P_S1(s[:3], r_agg))
    assert P[3:] == pytest.approx(model.P_S2(s[3:], r_agg))
    assert np.all(P > 0)


def test_fit_reports_no_plateau_when_the_curve_keeps_rising():
    """A curve that is still on its linear branch at the end, or whose last
    points rise in spikes, has no F_max: the fit says so (nan) instead of
    putting a plateau at its last point."""
    rng = np.random.default_rng(3)
    d = np.linspace(0, 1.5e-6, 300)
    r_agg = 16 * r
    linear = model.aggregate_force(d, r_agg, k=3.0, Fmax=np.inf)
    res = fit.fit_aggregate_force(d, linear * (1 + 0.05 * rng.standard_normal(d.size)), r_agg)
    assert np.isnan(res.values["F_max"])
    assert res.values["k_agg"] == pytest.approx(3.0, rel=0.05)
    # a plateau at 1.2 uN reached at a third of the run is found
    flat = model.aggregate_force(d, r_agg, k=3.0, Fmax=1.2e-6)
    res = fit.fit_aggregate_force(d, flat * (1 + 0.05 * rng.standard_normal(d.size)), r_agg)
    assert res.values["F_max"] == pytest.approx(1.2e-6, rel=0.03)
    # a plateau followed by a steep final rise (a spike) is not a plateau at the end
    spiky = np.where(d > 1.2e-6, flat + 3.0 * (d - 1.2e-6) * 4, flat)
    assert np.isnan(fit.fit_aggregate_force(d, spiky, r_agg).values["F_max"])


def _squeeze_times(d, tau, r_agg=16 * r):
    """The times of the single-aggregate deck's squeeze at delta_wall d: the
    walls start at +-r_agg and close as L_z = 2 r_agg exp(-t/tau), so
    t = -tau ln(1 - delta/(2 r_agg))."""
    return -tau * np.log1p(-d / (2 * r_agg))


def _write_run(path, k, Fmax, r_agg, d_end, bottom_factor=1.0, seed=0, tau=1e-4):
    """A force.csv of the single-aggregate deck (times from _squeeze_times)."""
    d = np.linspace(0, d_end, 400)
    t = _squeeze_times(d, tau, r_agg)
    rng = np.random.default_rng(seed)
    F = model.aggregate_force(d, r_agg, k=k, Fmax=Fmax) * (1 + 0.01 * rng.standard_normal(d.size))
    with open(path, "w") as f:
        f.write("step,time,delta_wall,F_top,F_bottom,Z_agg,grains\n")
        for n, (ti, x, y) in enumerate(zip(t, d, F)):
            f.write(f"{n},{ti!r},{x!r},{y},{bottom_factor * y},{8.4 - 1e5 * x},16384\n")


def test_section4_table_and_scaling_figure(tmp_path):
    """Runs drawn from the section-4 law with known k and F_max (1% noise):
    the fits return them, the means and sds are numpy's, a run that ends on
    its linear branch shows no F_max, and the figure draws the paper's laws."""
    from aggjkr.analysis.single import name_of, summarize
    from aggjkr.reports import single_aggregate
    truth = {(16, 1): (2.4, 1.3e-6), (16, 2): (2.8, 1.1e-6), (32, 1): (5.5, 5.0e-6),
             (32, 2): (5.1, 4.6e-6)}
    paths = []
    for (ra, seed), (k, F) in truth.items():
        p = tmp_path / f"r{ra}-s{seed}.csv"
        _write_run(p, k, F, ra * r, 1.5e-6 if ra == 16 else 2e-6, bottom_factor=0.98, seed=seed)
        paths.append(str(p))
    # r = 32 r, seed 3: stops at 0.9 um, below delta_crit = 1.15 um
    p = tmp_path / "r32-s3.csv"
    _write_run(p, 5.3, 5e-6, 32 * r, 0.9e-6, seed=3)
    paths.append(str(p))
    runs = [summarize(p) for p in paths]
    by = {(x.r_agg_r, x.seed): x for x in runs}
    for key, (k, F) in truth.items():
        assert by[key].k == pytest.approx(k, rel=0.02)
        assert by[key].F_max == pytest.approx(F, rel=0.02)
        assert by[key].top_bottom == pytest.approx(0.02, abs=1e-3)
        assert by[key].Z_start == pytest.approx(8.4)
        assert by[key].tau == pytest.approx(1e-4, rel=1e-9)
    assert np.isnan(by[(32, 3)].F_max) and by[(32, 3)].k == pytest.approx(5.3, rel=0.02)
    text = single_aggregate.table(runs)
    assert "not reached by 0.9 um" in text
    ks = [by[(32, s)].k for s in (1, 2, 3)]
    assert f"| 32 r | mean ± sd of 3 | {np.mean(ks):.3g} ± {np.std(ks, ddof=1):.2g} |" in text
    Fs = [by[(32, s)].F_max for s in (1, 2)]
    assert f"{np.mean(Fs) * 1e6:.3g} ± {np.std(Fs, ddof=1) * 1e6:.2g} (2 with a plateau)" in text
    fig = single_aggregate.scaling_figure(str(tmp_path / "s4.png"), runs)
    assert "tau = 1e-4 s" in fig.titles[0]
    x, y = fig.series["mean (k)"]
    np.testing.assert_allclose(x, [16, 32])
    np.testing.assert_allclose(y[1], np.mean(ks))
    x, y = fig.series["paper: 5 µN $\\times\\ (r_{\\rm agg}/32r)^2$"]
    np.testing.assert_allclose(y, 5.0 * (x / 32) ** 2, rtol=1e-12)
    with pytest.raises(ValueError, match="r_agg and seed"):
        name_of(str(tmp_path / "force.csv"))


def test_force_curves_figure_draws_every_seed_with_the_mean_fit(tmp_path):
    """The paper's Figs. 15, 16, 19: one figure per r_agg with each seed's
    curve, the law at the seeds' mean k and F_max, and the paper's law; the
    CLI writes one per r_agg; runs of two r_agg in one figure are refused."""
    from aggjkr.cli import main
    from aggjkr.analysis.single import summarize
    from aggjkr.reports import single_aggregate
    truth = {1: (2.4, 1.3e-6), 2: (2.8, 1.1e-6), 3: (2.6, 1.2e-6)}
    paths = []
    for seed, (k, F) in truth.items():
        p = tmp_path / f"r16-s{seed}.csv"
        _write_run(p, k, F, 16 * r, 1.5e-6, seed=seed)
        paths.append(str(p))
    runs = [summarize(p) for p in paths]
    fig = single_aggregate.force_curves_figure(str(tmp_path / "c.png"), runs)
    assert "Fig. 19" in fig.titles[0]
    for seed in truth:
        assert f"seed {seed}" in fig.series and f"seed {seed} [1]" in fig.series
    law = next(v for k, v in fig.series.items() if k.startswith("law, mean fit of 3"))
    assert law[1].max() * 1e-6 == pytest.approx(np.mean([x.F_max for x in runs]), rel=1e-12)
    assert law[1].max() * 1e-6 == pytest.approx(np.mean([F for _, F in truth.values()]), rel=0.02)
    x, y = next(v for k, v in fig.series.items() if k.startswith("paper's law at 16 r"))
    assert y.max() == pytest.approx(5.0 / 4, rel=1e-12)          # 5 uN (16/32)^2
    other = tmp_path / "r32-s1.csv"
    _write_run(other, 5.0, 5e-6, 32 * r, 2e-6, seed=1)
    with pytest.raises(ValueError, match="one r_agg"):
        single_aggregate.force_curves_figure(str(tmp_path / "d.png"),
                                             runs + [summarize(str(other))])
    out = tmp_path / "curves"
    assert main(["section4", *paths, str(other), "--out", str(tmp_path / "s.png"),
                 "--curves", str(out)]) == 0
    assert sorted(os.listdir(out)) == ["force_curves_r16.png", "force_curves_r32.png"]


def test_jkr_law_figure_is_the_contact_law():
    """The paper's Fig. 3, against the law written out here: delta/delta0 =
    3 x^2 - 2 x^(1/2) and F/Fc = 4 x^3 - 4 x^(3/2) on the drawn branch, the
    contact forming at delta = 0 with F = -8/9 Fc and breaking at
    -(9/16)^(1/3) delta0 from a = 6^(-2/3) a0."""
    import tempfile
    with tempfile.TemporaryDirectory() as d:
        fig = plots.jkr_law(os.path.join(d, "jkr.png"))
    s, x = fig.series["in contact"]
    np.testing.assert_allclose(s, 3 * x ** 2 - 2 * np.sqrt(x), atol=1e-12)
    s2, F = fig.series["in contact [1]"]
    np.testing.assert_allclose(F, 4 * x ** 3 - 4 * x ** 1.5, atol=1e-12)
    assert x.min() == pytest.approx(6 ** (-2 / 3), rel=1e-9)
    brk = next(v for k, v in fig.series.items() if k.startswith("contact breaks") and "[1]" not in k)
    np.testing.assert_allclose(brk[0], -(9 / 16) ** (1 / 3), rtol=1e-12)
    forms = fig.series["contact forms (approach) [1]"]
    assert forms[1][1] == pytest.approx(-8 / 9, rel=1e-9)


def test_section4_refuses_a_csv_without_the_columns(tmp_path):
    p = tmp_path / "r16-s1.csv"
    p.write_text("time,delta_wall,F_top\n0,0,0\n1,1e-7,1e-7\n")
    res = subprocess.run(["/usr/bin/python3", "-m", "aggjkr", "section4", str(p), "--out",
                          str(tmp_path / "x.png")], capture_output=True, text=True)
    assert res.returncode == 1
    assert "missing columns ['F_bottom', 'Z_agg']" in res.stderr
    assert not (tmp_path / "x.png").exists()


def test_fit_takes_a_softening_curve_as_past_its_plateau():
    """A curve that rises on the law's slope to F_max and then softens
    (falls at half the slope, as 32 r runs do after their peak) is past its
    yield point: the fit returns F_max, not 'not reached'."""
    R = 32 * r
    k, Fmax = 5.5, 5e-6
    d = np.linspace(0, 2e-6, 400)
    d_crit = Fmax / k + 1.5 * r
    F = np.where(d < d_crit, model.aggregate_force(d, R, k=k, Fmax=Fmax),
                 Fmax - 0.5 * k * (d - d_crit))
    res = fit.fit_aggregate_force(d, F, R)
    assert np.isfinite(res.values["F_max"])
    assert res.values["k_agg"] == pytest.approx(k, rel=0.15)


def test_friction_pairs_runs_by_seed_and_reports_the_change(tmp_path):
    """python3 -m aggjkr friction: runs drawn from the section-4 law, a
    frictional one 3x stiffer with twice the plateau for the same seed;
    the table gives both fits and the change, pairs only matching seeds,
    and the figure draws each pair."""
    from aggjkr.reports import friction
    plain, wada = tmp_path / "plain", tmp_path / "wada"
    plain.mkdir()
    wada.mkdir()
    for seed in (1, 2):
        _write_run(plain / f"r16-s{seed}.csv", 2.5, 1.2e-6, 16 * r, 1.5e-6, seed=seed)
        _write_run(wada / f"r16-s{seed}.csv", 7.5, 2.4e-6, 16 * r, 1.5e-6, seed=10 + seed)
    _write_run(wada / "r16-s3.csv", 7.5, 2.4e-6, 16 * r, 1.5e-6, seed=13)   # no partner
    matched = friction.pairs(sorted(str(p) for p in plain.iterdir()),
                             sorted(str(p) for p in wada.iterdir()))
    assert [(m[0], m[1]) for m in matched] == [(16, 1), (16, 2)]
    for _, _, a, b in matched:
        assert b.k / a.k == pytest.approx(3.0, rel=0.04)
        assert b.F_max / a.F_max == pytest.approx(2.0, rel=0.04)
    text = friction.table(matched)
    # k 3x: the table's change of k_agg for seed 1, as it prints it
    ka1, kb1 = matched[0][2].k, matched[0][3].k
    assert f"(+{100 * (kb1 / ka1 - 1):.0f}%)" in text
    ka = [a.k for _, _, a, _ in matched]
    kb = [b.k for _, _, _, b in matched]
    assert (f"| 16 r | mean ± sd of 2 | {np.mean(ka):.3g} ± {np.std(ka, ddof=1):.2g} -> "
            f"{np.mean(kb):.3g} ± {np.std(kb, ddof=1):.2g} |") in text
    fig = friction.figure(str(tmp_path / "f.png"), matched)
    assert "seed 1, tangential wada" in fig.series
    assert fig.titles[1] == "r_agg = 16 r, tau = 1e-4 s"
    with pytest.raises(ValueError, match="same r_agg and seed"):
        friction.pairs([str(plain / "r16-s1.csv")], [str(wada / "r16-s3.csv")])
    # a pair squeezed at two rates is refused: the rate moves the curves too
    fast = tmp_path / "fast"
    fast.mkdir()
    _write_run(fast / "r16-s1.csv", 7.5, 2.4e-6, 16 * r, 1.5e-6, seed=11, tau=1e-5)
    with pytest.raises(ValueError, match="one tau"):
        friction.pairs([str(plain / "r16-s1.csv")], [str(fast / "r16-s1.csv")])


def _hardening_at(x, d_peak, trough):
    """F_top of _write_failing_run on its hardening branch at delta_wall x:
    a straight line from the trough, 20 nm past the peak, to 12 uN at 1.5 um."""
    return trough + (12e-6 - trough) * (x - d_peak - 20e-9) / (1.5e-6 - d_peak - 20e-9)


def _write_hardening_run(path, tau=1e-4):
    """A curve that only hardens, at 8 N/m to 1.5 um: no failure."""
    x = np.linspace(0, 1.5e-6, 301)
    path.write_text("step,time,delta_wall,F_top,F_bottom,Z_agg,grains\n" + "\n".join(
        f"{n},{ti!r},{xi!r},{8.0 * xi!r},{8.0 * xi!r},8.8,16384"
        for n, (ti, xi) in enumerate(zip(_squeeze_times(x, tau), x))) + "\n")


def _write_failing_run(path, rise=200.0, peak=10e-6, trough=1.5e-6, tau=1e-4):
    """A frictional curve built by hand: nothing until 0.2 um but a small
    spike at 0.1 um, a straight climb to the peak, a fall to the trough
    within 20 nm, then hardening to 12 uN at 1.5 um; <Z_agg> 8.8 up to the
    peak and 8.1 after it; the times of a 16 r aggregate squeezed at tau."""
    x = np.linspace(0.0, 1.5e-6, 3001)                    # 0.5 nm apart
    d_peak = 0.2e-6 + peak / rise
    F = np.zeros_like(x)
    F[np.isclose(x, 0.1e-6)] = 0.3e-6
    up = (x > 0.2e-6) & (x <= d_peak)
    F[up] = rise * (x[up] - 0.2e-6)
    down = (x > d_peak) & (x <= d_peak + 20e-9)
    F[down] = peak + (trough - peak) * (x[down] - d_peak) / 20e-9
    late = x > d_peak + 20e-9
    F[late] = _hardening_at(x[late], d_peak, trough)
    k_peak = int(np.argmax(np.where(x < 0.5e-6, F, 0.0)))
    Z = np.where(np.arange(len(x)) <= k_peak, 8.8, 8.1)
    rows = "\n".join(f"{n},{ti!r},{xi!r},{Fi!r},{Fi!r},{Zi},16384"
                     for n, (ti, xi, Fi, Zi) in enumerate(zip(_squeeze_times(x, tau), x, F, Z)))
    path.write_text("step,time,delta_wall,F_top,F_bottom,Z_agg,grains\n" + rows + "\n")
    return d_peak


def test_first_failure_finds_the_peak_the_trough_and_the_climb(tmp_path):
    """friction.first_failure on a curve built by hand: the peak (not the
    small early spike, below a quarter of the highest force), the lowest
    force after it, <Z_agg> at both, and the slope of the straight climb;
    a curve that only hardens has no failure."""
    from types import SimpleNamespace
    from aggjkr.reports import friction
    p = tmp_path / "r16-s1.csv"
    d_peak = _write_failing_run(p)
    curve = readers.read_csv(str(p))
    f = friction.first_failure(curve)
    assert f.F == pytest.approx(10e-6, rel=1e-3)
    assert f.delta == pytest.approx(d_peak, abs=1e-9)
    assert f.F_after == pytest.approx(1.5e-6, rel=1e-2)
    assert f.delta_after == pytest.approx(d_peak + 20e-9, abs=1e-9)
    assert (f.Z_before, f.Z_after) == (8.8, 8.1)
    assert f.rise == pytest.approx(200.0, rel=1e-6)
    row = friction.failure_table([(16, 1, None, SimpleNamespace(curve=curve))])
    assert f"| 16 r | 1 | 10 at {d_peak * 1e6:.3f} | 1.5 at {(d_peak + 20e-9) * 1e6:.3f} | " \
        "8.80 -> 8.10 | 200 |" in row
    q = tmp_path / "r16-s2.csv"
    _write_hardening_run(q)
    assert friction.first_failure(readers.read_csv(str(q))) is None


def test_friction_compare_cuts_both_runs_at_the_shorter_ones_end(tmp_path):
    """python3 -m aggjkr friction-compare: one seed at one tau run twice, the
    second stopped at delta_wall = 1.1 um (a job's walltime) and failing at
    9.5 uN instead of 10. Both are measured over delta_wall <= 1.1 um: the
    end force is the first run's hardening line in the last 5% of that
    range (its middle, 1.0725 um), not at its own end of 1.5 um; two taus
    are refused."""
    from aggjkr.reports import friction
    first, second = tmp_path / "first", tmp_path / "second"
    first.mkdir()
    second.mkdir()
    d1 = _write_failing_run(first / "r16-s1.csv", peak=10e-6, trough=1.5e-6)
    d2 = _write_failing_run(second / "r16-s1.csv", peak=9.5e-6, trough=2e-6)
    lines = (second / "r16-s1.csv").read_text().splitlines()
    kept = [lines[0]] + [w for w in lines[1:] if float(w.split(",")[2]) <= 1.1e-6]
    (second / "r16-s1.csv").write_text("\n".join(kept) + "\n")
    res = subprocess.run(["/usr/bin/python3", "-m", "aggjkr", "friction-compare",
                          "--first", str(first / "r16-s1.csv"), "--second", str(second / "r16-s1.csv"),
                          "--labels", "old constant", "new constant", "--out", str(tmp_path / "kt.png")],
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    assert "first: old constant; second: new constant; tau = 1e-4 s" in res.stdout
    assert (tmp_path / "kt.png").stat().st_size > 0
    row = next(line for line in res.stdout.splitlines() if line.startswith("| 16 r | 1 |"))
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert cells[2] == "1.1"
    assert cells[4] == f"10 at {d1 * 1e6:.3f} -> 9.5 at {d2 * 1e6:.3f} (-5.0%)"
    climbs = [float(v) for v in cells[5].split(" (")[0].split(" -> ")]
    assert climbs == pytest.approx([200.0, 200.0], rel=1e-2)
    a, b = _hardening_at(1e-6, d1, 1.5e-6), _hardening_at(1e-6, d2, 2e-6)
    assert cells[6] == f"{a * 1e6:.3g} -> {b * 1e6:.3g} ({b / a - 1:+.0%})"
    a, b = _hardening_at(1.0725e-6, d1, 1.5e-6), _hardening_at(1.0725e-6, d2, 2e-6)
    assert cells[7] == f"{a * 1e6:.3g} -> {b * 1e6:.3g} ({b / a - 1:+.0%})"
    assert cells[8] == "8.1 -> 8.1 (+0%)"
    _write_failing_run(second / "r16-s2.csv", tau=1e-5)
    _write_failing_run(first / "r16-s2.csv", tau=1e-4)
    with pytest.raises(ValueError, match="at one tau"):
        friction.same_tau_pairs([str(first / "r16-s2.csv")], [str(second / "r16-s2.csv")])


def test_friction_rate_puts_one_seed_at_two_taus_side_by_side(tmp_path):
    """python3 -m aggjkr friction-rate: one seed at tau = 1e-4 s failing at
    10 uN and at 1e-5 s failing at 9.5 uN; the row gives both taus' first
    failures and their difference, F_top near 1 um (the hardening line's
    value there: a window mean of a straight line is its middle) and at the
    end; runs given the wrong way round are refused."""
    from aggjkr.reports import friction
    slow, fast = tmp_path / "slow", tmp_path / "fast"
    slow.mkdir()
    fast.mkdir()
    d_slow = _write_failing_run(slow / "r16-s1.csv", peak=10e-6, trough=1.5e-6, tau=1e-4)
    d_fast = _write_failing_run(fast / "r16-s1.csv", peak=9.5e-6, trough=2e-6, tau=1e-5)
    res = subprocess.run(["/usr/bin/python3", "-m", "aggjkr", "friction-rate",
                          "--slow", str(slow / "r16-s1.csv"), "--fast", str(fast / "r16-s1.csv")],
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    assert "slow: tau = 1e-4 s" in res.stdout
    row = next(line for line in res.stdout.splitlines() if line.startswith("| 16 r | 1 |"))
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert cells[2] == "1e-05"
    assert cells[4] == f"10 at {d_slow * 1e6:.3f} vs 9.5 at {d_fast * 1e6:.3f} (+5.3%)"
    a, b = _hardening_at(1e-6, d_slow, 1.5e-6), _hardening_at(1e-6, d_fast, 2e-6)
    assert cells[5] == f"{a * 1e6:.3g} vs {b * 1e6:.3g} ({a / b - 1:+.0%})"
    # the end: the last 5% of delta_wall, 1.425-1.5 um, its middle 1.4625 um
    a, b = _hardening_at(1.4625e-6, d_slow, 1.5e-6), _hardening_at(1.4625e-6, d_fast, 2e-6)
    assert cells[6] == f"{a * 1e6:.3g} vs {b * 1e6:.3g} ({a / b - 1:+.0%})"
    with pytest.raises(ValueError, match="give the slower runs to --slow"):
        friction.rate_pairs([str(fast / "r16-s1.csv")], [str(slow / "r16-s1.csv")])
    # a fast run that only hardens has no first failure to compare
    _write_hardening_run(fast / "r16-s2.csv", tau=1e-5)
    _write_failing_run(slow / "r16-s2.csv", tau=1e-4)
    text = friction.rate_table(friction.rate_pairs([str(slow / "r16-s2.csv")],
                                                   [str(fast / "r16-s2.csv")]))
    assert f"| 10 at {d_slow * 1e6:.3f} vs none |" in text


def test_plotted_figures_keep_their_own_series_and_titles():
    """Each figure's .series and .titles are its own: filling one figure's
    leaves the next figure's empty."""
    first = plots.Plotted("first.png", {"a": ([0.0], [1.0])}, ["first"])
    first.series["b"] = ([1.0], [2.0])
    first.titles.append("panel")
    second = plots.Plotted("second.png")
    assert second.series == {} and second.titles == []
    assert second == "second.png" and sorted(first.series) == ["a", "b"]

