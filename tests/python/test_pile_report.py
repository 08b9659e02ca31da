# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""pile-report and its readers (aggjkr.pile) on run directories written in
the deck's file formats from known curves, so that every number of the
report has an independent expected value; and on broken directories."""
import glob
import os
import shutil

import numpy as np
import pytest

from aggjkr.cli import main
from aggjkr.analysis import pile
from aggjkr.io import pile_run
from aggjkr.io.readers import FormatError
from aggjkr.physics import model
from aggjkr.reports import pile_compare, pile_report

P = model.DEFAULT
R_AGG_R = 12
R_AGG = R_AGG_R * P.r
TAU = 2.5e-5
L0, PHI0 = 1.9e-5, 0.0735
H = L0 * PHI0           # L_z phi, constant in a squeeze
BOX = 6 * R_AGG


def curve_rows(n=400, phi_end=0.66):
    """Rows as an exp squeeze writes them, with P = the model's P(phi),
    <Z_str> = (6/0.64) phi_str, <Z> = 20 (phi - phi3) and a V_rot,RMS that
    drops by 100x around phi_str = 0.5 (steepest in log V there)."""
    t = np.linspace(0, TAU * np.log(phi_end / PHI0), n)
    Lz = L0 * np.exp(-t / TAU)
    phi = H / Lz
    s = phi / P.phi_agg
    Pm, _ = model.pressure(phi, R_AGG)
    Pm = np.nan_to_num(Pm, nan=0.0)
    V_ch = 2 * np.pi * R_AGG / TAU
    V_rot = V_ch * 10.0 ** (-np.tanh((s - 0.5) / 0.03))  # log V falls fastest at 0.5
    Z = np.maximum(model.Z_grain(phi, R_AGG), 0)
    cols = [np.arange(n) * 1000, t, Lz, phi, Pm, Pm, model.Z_str(s), model.delta_agg(s, R_AGG),
            V_rot, V_rot, np.full(n, V_ch), Z, Z]
    return np.array(cols).T


def write_ave_time(path, names, rows, fix="curve"):
    with open(path, "w") as f:
        f.write(f"# Time-averaged data for fix {fix}\n# TimeStep {' '.join(names)}\n")
        for r in rows:
            f.write(" ".join(f"{int(r[0])}" if k == 0 else f"{v:.10g}" for k, v in enumerate(r))
                    + "\n")


def write_vector(path, names, blocks):
    with open(path, "w") as f:
        f.write("# Time-averaged data for fix v\n# TimeStep Number-of-rows\n"
                f"# Row {' '.join(names)}\n")
        for step, a in blocks:
            f.write(f"{step} {len(a)}\n")
            for k, r in enumerate(a):
                f.write(f"{k + 1} " + " ".join(f"{v:.10g}" for v in r) + "\n")


def write_dump(path, blocks, cols, box):
    with open(path, "w") as f:
        for step, a in blocks:
            f.write(f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ENTRIES\n{len(a)}\n"
                    "ITEM: BOX BOUNDS pp pp ff\n")
            for lo, hi in box:
                f.write(f"{lo} {hi}\n")
            f.write(f"ITEM: ENTRIES {' '.join(cols)}\n")
            for r in a:
                f.write(" ".join(f"{v:.10g}" for v in r) + "\n")


def make_run(d, rows=None):
    rows = curve_rows() if rows is None else rows
    names = [f"c{k}" for k in range(12)]
    write_ave_time(d / "compression.txt", names, rows)
    write_ave_time(d / "totals.txt", [f"t{k}" for k in range(9)],
                   [[r[0], 1, 0, 0, 0, 0, 0, 0, 1.0, 1.1] for r in rows], fix="totals")
    snaps = rows[::50]
    theta = np.arange(0, 90, 10.0)
    iso = np.cos(np.radians(theta)) - np.cos(np.radians(theta + 10))
    write_vector(d / "angles.txt", ["c1", "c2", "c3", "c4", "c5", "c6"],
                 [(int(r[0]), np.c_[theta, theta + 10, iso, iso, theta, theta]) for r in snaps])
    z = np.linspace(0, 1, 20)
    write_vector(d / "section.txt", ["s1", "s2"],
                 [(int(r[0]), np.c_[z * r[2], np.full(20, r[3])]) for r in snaps])
    box = [(0, BOX), (0, BOX), (0, L0)]
    # contacts with delta_agg uniform in [0, 4 r]: the CDF at 2 r is 0.5
    cont = np.c_[np.ones(41), np.full(41, 2), np.zeros(41), np.linspace(0, 4 * P.r, 41),
                 np.linspace(0, 90, 41)]
    write_dump(d / "contacts.dump", [(int(r[0]), cont) for r in snaps],
               ["c_cont[1]", "c_cont[2]", "c_cont[3]", "c_cont[4]", "c_cont[5]"], box)
    for r in snaps:
        g = np.c_[np.arange(1, 4), [1, 1, 2], [1e-6, 2e-6, 3e-6], [1e-6, 1e-6, 1e-6],
                  np.full(3, r[2] / 2), np.full(3, P.r)]
        write_dump(d / f"snapshot.{int(r[0])}.dump", [(int(r[0]), g)],
                   ["id", "mol", "x", "y", "z", "radius"], box)
    return rows


def test_summary_numbers_against_their_definitions(tmp_path):
    make_run(tmp_path)
    run = pile_run.PileRun(str(tmp_path))
    # tau recovered from L_z(t)
    assert pile.squeeze_tau(run) == pytest.approx(TAU, rel=1e-9)
    # the wall speed from the rows is L_z / tau, so P_dyn falls as 1/phi
    v = pile.wall_speed(run)
    assert v[1:-1] == pytest.approx(run.curve["L_z"][1:-1] / TAU, rel=2e-4)
    pd = model.P_dyn(run.curve["phi"], v)
    assert pd[-2] / pd[1] == pytest.approx(run.curve["phi"][1] / run.curve["phi"][-2], rel=1e-3)
    # measured = model by construction: every reached ratio is 1
    for s0, pt, pb, pm, stage, ratio in pile.pressure_table(run, R_AGG):
        if s0 <= 1.3:
            assert ratio == pytest.approx(1.0, rel=0.02), s0
    # (6/0.64) phi_str reaches 4 at phi_str = 4 * 0.64 / 6
    s = run.curve["phi"] / P.phi_agg
    assert pile.first_crossing(s, run.curve["Z_str"], 4.0) == pytest.approx(0.64 * 4 / 6, abs=2e-3)
    assert pile.rotation_drop(s, run.curve["V_rot"]) == pytest.approx(0.5, abs=0.01)


def test_exp_squeeze_dynamic_pressure_falls_with_phi():
    phi = np.array([0.1, 0.2, 0.4])
    pe = model.P_dyn_exp(phi, TAU, H)
    assert pe == pytest.approx(P.rho * H ** 2 / (2 * phi * TAU ** 2))
    assert pe[0] / pe[2] == pytest.approx(4.0)
    # the paper's estimate: 200 aggregates of 32 r, box 12 r_agg, tau = 2e-4 s
    r32 = 32 * P.r
    h = model.solid_height(200, r32, 12 * r32)
    assert model.P_dyn_exp(0.15, 2e-4, h) == pytest.approx(7.2, rel=0.01)
    # constant speed: rises with phi
    pv = model.P_dyn(phi, 0.31)
    assert pv[2] / pv[0] == pytest.approx(4.0)


def test_report_writes_every_figure_and_table(tmp_path):
    run_dir, out = tmp_path / "run", tmp_path / "out"
    run_dir.mkdir()
    make_run(run_dir)
    assert main(["pile-report", str(run_dir), "--r-agg", str(R_AGG_R), "--out", str(out)]) == 0
    drawn = pile_report.report(str(run_dir), R_AGG_R, str(tmp_path / "again"))
    # what the pressure figure shows: the file's P_top, the model, and the
    # P_dyn of this exp squeeze, 1/2 rho h^2 / (phi tau^2)
    x, y = drawn["pressure"].series[r"$P_{\rm top}$"]
    rows = curve_rows()
    np.testing.assert_allclose(x, rows[:, 3], rtol=1e-9)
    np.testing.assert_allclose(y, rows[:, 4], rtol=1e-9)
    x, y = drawn["pressure"].series[r"$P_{\rm dyn}$ of this squeeze"]
    np.testing.assert_allclose((y * x)[1:-1], 0.5 * P.rho * H ** 2 / TAU ** 2, rtol=1e-3)
    x, y = drawn["Z_str"].series[r"$(6/0.64)\,\phi_{\rm str}$"]
    np.testing.assert_allclose(y, 6 / 0.64 * x)
    x, y = drawn["Z"].series[r"$20(\phi-\phi_3)$, $\phi_3$ = 0.247"]
    np.testing.assert_allclose(y, 20 * (x - (0.3 - 0.02 * 32 / 12)))
    names = sorted(os.listdir(out))
    # and the model's figures that need no aggregate-force measurements
    # (a run without forces.txt has none of the other three)
    assert names == sorted([f + ".png" for f in pile_report.FIGURES + ("model_stages", "energy")]
                           + ["summary.md"])
    text = (out / "summary.md").read_text()
    assert "tau = 2.5e-05 s" in text
    assert "| 0.6 |" in text and "not reached" not in text.split("| 1.2 |")[0]
    # the snapshots chosen are those nearest the paper's phi values
    chosen = [phi for _, phi in pile_report._snapshot_choice(pile_run.PileRun(str(run_dir)))]
    assert chosen[0] == pytest.approx(PHI0, rel=1e-6)
    assert min(abs(np.array(chosen) - 0.292)) < 0.02


def test_stage1_table_gives_the_block_standard_error(tmp_path):
    """A pressure of +D in the lower half of four stage-1 windows and -D in
    the upper half: the mean
    over the window is about 0, the six blocks' means are +D, +D, +D, -D, -D,
    -D (the window is symmetric, the blocks contiguous), so the standard
    error is D sqrt(6/5) / sqrt(6) = D / sqrt(5), P is under two of them and
    the summary gives P / P_S1 as the bound 2 se / P_S1. A run stopped at
    phi_str 0.52 has not passed the windows of 0.5, 0.55 and 0.6 and says so."""
    D = 900.0
    rows = curve_rows(n=6000)
    s = rows[:, 3] / P.phi_agg
    apart = (0.3, 0.4, 0.5, 0.6)            # windows that do not overlap
    for s0 in apart:
        near = np.abs(s - s0) <= 0.05 * s0
        # rows are uniform in log phi: split the window at its middle in log
        rows[near, 4] = rows[near, 5] = np.where(s[near] < s0 * np.sqrt(0.95 * 1.05), D, -D)
    make_run(tmp_path, rows)
    run = pile_run.PileRun(str(tmp_path))
    assert [t[0] for t in pile_report.stage1_table(run, R_AGG, P)] == list(
        pile_report.STAGE1_PHI_STR)
    table = pile_report.stage1_table(run, R_AGG, P, phi_str_points=apart)
    for s0, mean, se, dyn, s1 in table:
        assert abs(mean) < 0.02 * D
        assert se == pytest.approx(D / np.sqrt(5), rel=0.03)
        sel = np.abs(s - s0) <= 0.05 * s0
        assert dyn == pytest.approx(np.mean(model.P_dyn(rows[sel, 3], pile.wall_speed(run)[sel])),
                                    rel=1e-9)
        # P_S1 of the paper's law at 12 r, from its definition
        x = (s0 - P.phi_min) / (P.phi_max - s0)
        assert s1 == pytest.approx(model.P_mid(R_AGG, P) * x ** (1 + 1 / P.n), rel=1e-12)
    text = "\n".join(pile_report.summary(run, R_AGG, P))
    row = [l for l in text.splitlines() if l.startswith("| 0.4 | ")][-1]
    bound = (table[1][1] + 2 * table[1][2]) / table[1][4]
    assert row.endswith(f"| < {bound:.2g} |")
    short = tmp_path / "short"
    short.mkdir()
    make_run(short, curve_rows(n=3000, phi_end=0.26))
    text = "\n".join(pile_report.summary(pile_run.PileRun(str(short)), R_AGG, P))
    # phi_str 0.52 lies inside the window of 0.5 (0.475-0.525): part of it
    # only, so no mean is given there either
    assert [l for l in text.splitlines() if l.startswith("| 0.5 | not reached in this run |")]
    assert [l for l in text.splitlines() if l.startswith("| 0.55 | not reached in this run |")]
    assert [l for l in text.splitlines() if l.startswith("| 0.6 | not reached in this run |")]
    assert "nan" not in text


def test_rotation_drop_is_not_placed_at_the_end_of_a_run():
    """log V_rot falling fastest at phi_str 0.5 is found there; a run that
    stops while V_rot still falls ever faster has no steepest point, and
    rotation_drop says so (nan) instead of giving the run's last phi_str."""
    s = np.linspace(0.2, 1.3, 2000)
    v = 10.0 ** (-np.tanh((s - 0.5) / 0.03))
    assert pile.rotation_drop(s, v) == pytest.approx(0.5, abs=0.005)
    cut = s <= 0.45
    assert np.isnan(pile.rotation_drop(s[cut], v[cut]))


def test_a_run_stopped_in_stage_1_reports_what_it_has_not_reached(tmp_path):
    """A run read before it gets far (a job still going, or one that stopped
    at phi_str 0.24): what needs later rows reads 'not reached', never nan."""
    run_dir = tmp_path / "run"
    run_dir.mkdir()
    make_run(run_dir, curve_rows(n=100, phi_end=0.12))
    assert main(["pile-report", str(run_dir), "--r-agg", str(R_AGG_R),
                 "--out", str(tmp_path / "out")]) == 0
    text = (tmp_path / "out" / "summary.md").read_text()
    assert "nan" not in text
    assert "<Z_str> first reaches 4 at phi_str = not reached in this run" in text
    assert "V_rot,RMS falls fastest at phi_str = not reached in this run" in text
    # nor a claim about rows it does not have, nor a bare dash for a number
    assert "P_dyn / measured P above phi_str = 0.3: not reached in this run" in text
    assert "below 10% throughout" not in text
    assert "<Z_str> first reaches 4: not reached in this run" in text


def test_repeated_rows_kept_once(tmp_path):
    rows = curve_rows(n=50)
    make_run(tmp_path, rows)
    # a killed job resumed from its last restart: rows 30..39 twice
    with open(tmp_path / "compression.txt", "a") as f:
        f.write("# Time-averaged data for fix curve\n# TimeStep " +
                " ".join(f"c{k}" for k in range(12)) + "\n")
        for r in rows[30:40]:
            f.write(" ".join(f"{int(r[0])}" if k == 0 else f"{v:.10g}" for k, v in enumerate(r))
                    + "\n")
    with pytest.warns(UserWarning, match="10 repeated step"):
        c = pile_run.read_curve(str(tmp_path / "compression.txt"))
    assert list(c["step"]) == list(rows[:, 0])


@pytest.mark.parametrize("damage", ["missing", "empty", "truncated", "truncated_dump",
                                    "too_few_columns"])
def test_bad_run_directory_writes_nothing(tmp_path, damage, capsys):
    run_dir, out = tmp_path / "run", tmp_path / "out"
    run_dir.mkdir()
    make_run(run_dir)
    target = run_dir / ("contacts.dump" if damage == "truncated_dump" else "compression.txt")
    text = target.read_text()
    if damage == "missing":
        target.unlink()
    elif damage == "empty":
        target.write_text("")
    elif damage in ("truncated", "truncated_dump"):
        target.write_text(text[:len(text) // 2 - 7])
    else:
        write_ave_time(target, ["a", "b"], [[0, 1, 2], [1000, 1, 2], [2000, 1, 2]])
    assert main(["pile-report", str(run_dir), "--r-agg", "12", "--out", str(out)]) == 1
    err = capsys.readouterr().err
    assert target.name in err
    assert not out.exists()
    assert not [p for p in os.listdir(tmp_path) if p.startswith(".pile-report")]


def test_run_directory_of_gzipped_files_reads_as_the_plain_one(tmp_path):
    """PileRun takes NAME.gz where NAME is absent (the large files of the
    committed runs are gzipped), with require_all and without, the box from
    contacts.dump.gz included; the plain file wins where both are there."""
    import gzip
    plain, packed = tmp_path / "plain", tmp_path / "packed"
    plain.mkdir()
    make_run(plain)
    shutil.copytree(plain, packed)
    names = ("compression.txt", "totals.txt", "angles.txt", "section.txt", "contacts.dump")
    for name in names:
        with open(packed / name, "rb") as f, gzip.open(packed / (name + ".gz"), "wb") as g:
            g.write(f.read())
        os.unlink(packed / name)
    for require_all in (True, False):
        a = pile_run.PileRun(str(plain), require_all=require_all)
        b = pile_run.PileRun(str(packed), require_all=require_all)
        for k in a.curve:
            np.testing.assert_array_equal(a.curve[k], b.curve[k])
        for k in a.totals:
            np.testing.assert_array_equal(a.totals[k], b.totals[k])
        for attr in ("angles", "section", "contacts"):
            x, y = getattr(a, attr), getattr(b, attr)
            assert [s for s, _ in x] == [s for s, _ in y]
            for (_, tx), (_, ty) in zip(x, y):
                for k in tx:
                    np.testing.assert_array_equal(tx[k], ty[k])
    for p in glob.glob(str(packed / "snapshot.*.dump")):
        os.unlink(p)
    b = pile_run.PileRun(str(packed), require_all=False)
    assert b.box_area() == pytest.approx(BOX * BOX)
    (packed / "compression.txt").write_text("not a fix ave/time file\n")
    with pytest.raises(FormatError, match="compression.txt: not a fix ave/time"):
        pile_run.PileRun(str(packed), require_all=False)


def test_read_dump_refuses_truncated_block(tmp_path):
    box = [(0, 1), (0, 1), (0, 1)]
    write_dump(tmp_path / "d.dump", [(0, np.ones((4, 2)))], ["a", "b"], box)
    lines = (tmp_path / "d.dump").read_text().splitlines()
    (tmp_path / "d.dump").write_text("\n".join(lines[:-1]) + "\n")
    with pytest.raises(FormatError, match="3 of 4 rows"):
        pile_run.read_dump(str(tmp_path / "d.dump"))


@pytest.mark.parametrize("r_agg_r, names, tau", [
    (12, ("r12-s1-t1e-5", "r12-s2-t1e-5", "r12-s3-t1e-5"), "1e-5"), (16, ("r16-s1-t1e-5",), "1e-5"),
    (12, ("r12-s1-t2.5e-5",), "2.5e-5"), (12, ("r12-box8.5-s1-t1e-5",), "1e-5")])
def test_reference_runs_keep_the_papers_aspect_and_redraw(tmp_path, r_agg_r, names, tau):
    """examples/pile-compression/results-aspect: three seeds of 12 r and one
    of 16 r at the paper's aspect, seed 1 of 12 r squeezed 2.5x more
    slowly, and a 12 r pile of twice the area at the same aspect. Facts that a wrong commit would break:
    the solid height N (4 pi/3) r_agg^3 / L^2 is the paper's 5.82 r_agg (L_z
    phi is constant through the squeeze), the squeeze is exp with the
    stated tau, the runs reach stage 3, and in stage 2 the two walls feel
    the same pressure (quasi-static: the paper finds P_top = P_bottom
    there). The report redraws from what is committed, the model's figures
    included."""
    from conftest import ROOT
    base = os.path.join(ROOT, "examples", "pile-compression", "results-aspect")
    dirs = [os.path.join(base, name) for name in names]
    r_agg = r_agg_r * P.r
    for d in dirs:
        run = pile_run.PileRun(d, require_all=False)
        c = run.curve
        h = c["L_z"] * c["phi"] / P.phi_agg / r_agg
        np.testing.assert_allclose(h, 200 / 144 * 4 * np.pi / 3, rtol=1e-4)
        assert pile.thin_pile_warning(run, r_agg, P.phi_agg) is None
        assert pile.squeeze_tau(run) == pytest.approx(float(tau), rel=1e-4)
        assert c["phi"][-1] >= 0.64
        s = c["phi"] / P.phi_agg
        stage2 = (s >= 0.8) & (s <= 1.25)
        mean = pile.wall_pressure(run)
        # each output swings by ~6% between the walls; their means agree
        # (no systematic difference: measured 0.4% and 0.002% at 12 r, 0.08% at 16 r)
        assert abs(np.mean((c["P_top"] - c["P_bottom"])[stage2])) < 0.02 * np.mean(mean[stage2])
    single = sorted(os.path.join(ROOT, "examples", "single-aggregate", "results", "tau1e-4",
                                 f"r{r_agg_r}-s{k}.csv.gz") for k in range(1, 6))
    drawn = pile_report.report(dirs[0], r_agg_r, str(tmp_path / "figs"), seeds=dirs[1:],
                               single=single)
    assert set(pile_report.FIGURES) | {"model_stages", "energy", "aggregate_force",
                                       "contact_stress", "rotation", "summary"} == set(drawn)


def test_stage_2_of_the_reference_pile_does_not_depend_on_the_rate():
    """Seed 1 of 12 r squeezed at tau = 1e-5 s and 2.5e-5 s: in stage 2
    (phi_str 0.8 and 1.0) the pile is quasi-static (P_dyn under 1% of P),
    so the two squeezes bear the same pressure within what two runs of one
    pile differ by (the three seeds' sd there is 1.5-5%, so two
    realisations differ by up to about 2.8 x sqrt(2) x 5% = 14%: bound
    15%); and the slow one's P_dyn is (1/2.5)^2 of the fast one's."""
    from conftest import ROOT
    base = os.path.join(ROOT, "examples", "pile-compression", "results-aspect")
    fast, slow = pile_compare.load_rates(os.path.join(base, "r12-s1-t1e-5"),
                                         os.path.join(base, "r12-s1-t2.5e-5"))
    for s0 in (0.8, 1.0):
        press, dyn = [], []
        for run in (fast, slow):
            c = run.curve
            sel = pile.rows_near(c["phi"] / P.phi_agg, s0)
            assert sel.sum() >= 20
            press.append(np.mean(pile.wall_pressure(run)[sel]))
            dyn.append(np.mean(model.P_dyn(c["phi"], pile.wall_speed(run))[sel]))
        assert dyn[0] < 0.01 * press[0] and dyn[1] < 0.01 * press[1]
        assert abs(press[1] / press[0] - 1) < 0.15, (s0, press)
        assert dyn[1] / dyn[0] == pytest.approx(1 / 2.5 ** 2, rel=0.02)


def test_the_thin_pile_is_warned_about():
    """results/ (20 aggregates in 6 r_agg) is 2.33 r_agg high at phi_str = 1:
    the report's warning names the cause."""
    from conftest import ROOT
    run = pile_run.PileRun(os.path.join(ROOT, "examples", "pile-compression", "results"))
    text = pile.thin_pile_warning(run, R_AGG, P.phi_agg)
    assert text is not None and "2.33 r_agg high" in text and "--n-agg paper" in text


def make_pair(d, change):
    """Run directories d/without and d/with: the known curves, and those
    rows as change(rows) alters them in place."""
    without, with_ = d / "without", d / "with"
    without.mkdir()
    with_.mkdir()
    rows = curve_rows()
    make_run(without, rows)
    changed = rows.copy()
    change(changed)
    make_run(with_, changed)
    return without, with_, rows, changed


def test_pile_compare_against_known_curves(tmp_path, capsys):
    """pile-compare on two runs of one squeeze, the frictional one's
    pressures 3x and its <Z_str> 0.5 below: the table gives the ratio 3 and
    the means of each run at every phi_str, the figure each run's curves."""
    def frictional(rows):
        rows[:, 4:6] *= 3.0
        rows[:, 6] -= 0.5
    without, with_, rows, rows3 = make_pair(tmp_path, frictional)
    out = tmp_path / "compare.png"
    assert main(["pile-compare", "--without", str(without), "--with", str(with_),
                 "--r-agg", str(R_AGG_R), "--out", str(out)]) == 0
    text = capsys.readouterr().out
    runs = pile_compare.load(str(without), str(with_))
    s = rows[:, 3] / P.phi_agg
    for line in pile_compare.table(runs, R_AGG):
        if not line.startswith("| 0.45 |"):
            continue
        assert line in text
        cells = [c.strip() for c in line.strip("|").split("|")]
        sel = np.abs(s - 0.45) <= 0.05 * 0.45
        p0 = np.mean(rows[sel, 4])
        assert cells[1] == f"{p0:.4g} -> {3 * p0:.4g}"
        assert cells[2] == "3"
        z0 = np.mean(rows[sel, 6])
        assert cells[4] == f"{z0:.3g} -> {z0 - 0.5:.3g}"
        break
    else:
        raise AssertionError("no row for phi_str = 0.45")
    # (6/0.64) phi_str - 0.5 reaches 4 at phi_str = 4.5 * 0.64 / 6
    assert "<Z_str> first reaches 4 at phi_str = 0.427 -> 0.480" in text
    drawn = pile_compare.figure(str(tmp_path / "again.png"), runs, R_AGG)
    # <Z_str> panel (the first with the bare label), and the pressures
    x, y = drawn.series["tangential wada"]
    np.testing.assert_allclose(x, s, rtol=1e-9)
    np.testing.assert_allclose(y, rows3[:, 6], rtol=1e-9)
    label = r", mean of both walls, $\pm$5% in $\phi$"
    _, p_without = drawn.series["frictionless" + label]
    _, p_with = drawn.series["tangential wada" + label]
    np.testing.assert_allclose(p_with, 3 * p_without, rtol=1e-9)
    np.testing.assert_allclose(p_without, pile.running_mean(rows[:, 3], rows[:, 4]), rtol=1e-9)
    assert out.exists()


def test_pile_compare_of_two_settings_names_them_and_gives_the_asked_phi_str(tmp_path, capsys):
    """--labels names the two runs in the table and the figure, --phi-str
    sets the table's rows: one row per phi_str asked, each the ratio of the
    known curves (2x), and a phi_str beyond the runs is said not reached."""
    def stiffer(rows):
        rows[:, 4:6] *= 2.0
    first, second, rows, _ = make_pair(tmp_path, stiffer)
    out = tmp_path / "kt.png"
    assert main(["pile-compare", "--without", str(first), "--with", str(second),
                 "--r-agg", str(R_AGG_R), "--out", str(out), "--labels", "soft", "stiff",
                 "--phi-str", "0.5", "0.7", "9"]) == 0
    text = capsys.readouterr().out
    assert "soft -> stiff" in text and "| stiff / soft |" in text
    rows_printed = [l for l in text.splitlines() if l.startswith("| ") and l[2].isdigit()]
    assert [l.split("|")[1].strip() for l in rows_printed] == ["0.5", "0.7", "9"]
    assert [l.split("|")[3].strip() for l in rows_printed[:2]] == ["2", "2"]
    assert "not reached by both" in rows_printed[2]
    assert "nan" not in text and out.exists()


def test_pile_compare_refuses_runs_of_different_squeezes(tmp_path, capsys):
    def faster(rows):
        rows[:, 1] *= 0.5           # the same L_z in half the time: tau / 2
    without, with_, _, _ = make_pair(tmp_path, faster)
    assert main(["pile-compare", "--without", str(without), "--with", str(with_),
                 "--r-agg", str(R_AGG_R), "--out", str(tmp_path / "c.png")]) == 1
    err = capsys.readouterr().err
    assert "squeezed differently: tau" in err and "-var tangential" in err
    assert not (tmp_path / "c.png").exists()


def test_pile_rate_gives_the_fast_runs_bias(tmp_path, capsys):
    """pile-rate on one pile squeezed at tau and 2.5 tau (the same L_z rows
    in 2.5x the time and steps), the slow run's pressures 0.8x the fast one's: the
    table gives the ratio 0.8 at every phi_str, and P_dyn = 1/2 rho phi
    v_wall^2 of the slow run is (1/2.5)^2 of the fast one's; runs of two
    piles, or in the wrong order, are refused."""
    def slower(rows):
        rows[:, 0] *= 2.5           # 2.5x the steps of the same dt
        rows[:, 1] *= 2.5
        rows[:, 4:6] *= 0.8
    fast, slow, rows, _ = make_pair(tmp_path, slower)
    out = tmp_path / "rate.png"
    assert main(["pile-rate", "--fast", str(fast), "--slow", str(slow), "--r-agg", str(R_AGG_R),
                 "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert f"tau = {TAU:.4g} s (fast) and {2.5 * TAU:.4g} s (slow)" in text
    s = rows[:, 3] / P.phi_agg
    checked = 0
    for line in text.splitlines():
        if not line.startswith(("| 0.8 |", "| 1 |")):
            continue
        cells = [c.strip() for c in line.strip("|").split("|")]
        s0 = float(cells[0])
        sel = np.abs(s - s0) <= 0.05 * s0
        p0 = np.mean(0.5 * (rows[sel, 4] + rows[sel, 5]))
        assert cells[1] == f"{p0:.4g} -> {0.8 * p0:.4g}" and cells[2] == "0.8"
        dyn_fast, dyn_slow = (float(v) for v in cells[3].split(","))
        assert dyn_slow / dyn_fast == pytest.approx(1 / 2.5 ** 2, rel=2e-3)   # 3 digits printed
        v = H / rows[sel, 3] / TAU                      # the fast wall's speed, L_z / tau
        assert dyn_fast == pytest.approx(np.mean(0.5 * P.rho * rows[sel, 3] * v ** 2), rel=2e-3)
        checked += 1
    assert checked == 2 and out.exists()
    assert "nan" not in text            # S1 beyond phi_max is said to have ended
    # refused: the slow run given as --fast; and two different piles
    assert main(["pile-rate", "--fast", str(slow), "--slow", str(fast), "--r-agg", str(R_AGG_R),
                 "--out", str(tmp_path / "x.png")]) == 1
    assert "must be squeezed more slowly" in capsys.readouterr().err
    other = tmp_path / "other"
    other.mkdir()
    moved = rows.copy()
    moved[:, 3] *= 1.01
    make_run(other, moved)
    assert main(["pile-rate", "--fast", str(fast), "--slow", str(other), "--r-agg", str(R_AGG_R),
                 "--out", str(tmp_path / "y.png")]) == 1
    assert "not the same pile" in capsys.readouterr().err


def test_committed_friction_pair_is_one_squeeze_and_redraws(tmp_path):
    """examples/pile-compression/results-friction holds the same pile
    squeezed without (none/) and with friction (wada/) to phi >= 0.65 at
    one tau and dt: pile-compare accepts them as one squeeze, and each
    redraws its figure set."""
    from conftest import ROOT
    base = os.path.join(ROOT, "examples", "pile-compression", "results-friction")
    runs = pile_compare.load(os.path.join(base, "none"), os.path.join(base, "wada"))
    for run in runs:
        assert run.curve["phi"][-1] >= 0.65
        assert pile.squeeze_tau(run) == pytest.approx(2e-5, rel=1e-3)
    lines = pile_compare.table(runs, 10 * P.r)
    assert not [l for l in lines if "not reached" in l]
    # the same pile: the same solid height in both runs, and the same dt
    h = [pile.measured_solid_height(run, P.phi_agg) for run in runs]
    assert h[0] == pytest.approx(h[1], rel=1e-9)
    dt = [np.median(np.diff(run.curve["time"]) / np.diff(run.curve["step"])) for run in runs]
    assert dt[0] == pytest.approx(1e-11, rel=1e-9) and dt[1] == pytest.approx(1e-11, rel=1e-9)
    for name in ("none", "wada"):
        drawn = pile_report.report(os.path.join(base, name), 10, str(tmp_path / name))
        # what the pressure figure draws is the committed curve
        x, y = drawn["pressure"].series[r"$P_{\rm top}$"]
        run = pile_run.PileRun(os.path.join(base, name))
        np.testing.assert_allclose(y, run.curve["P_top"], rtol=1e-12)


def test_collected_run_reads_as_the_run(tmp_path):
    """examples/pile-compression/collect.sh: the committed form of a run
    (large files gzipped, the snapshots asked for, no restart files) reads
    as the same PileRun as the run directory itself."""
    import subprocess
    from conftest import ROOT
    src = tmp_path / "run"
    src.mkdir()
    rows = make_run(src, curve_rows(n=1000))     # compression.txt past 100 KB: gzipped
    assert os.path.getsize(src / "compression.txt") > 100_000
    (src / "pile.restart.1000").write_text("not committed")
    (src / "log.lammps").write_text("LAMMPS (4 Feb 2025)\n")
    with open(src / "forces.txt", "w") as f:         # one row per measured restart state
        for r in rows[::50]:
            f.write(" ".join(f"{v:.10g}" for v in (r[0], r[3], r[2], r[4], r[5], 0.7 * r[4],
                                                   40, 0, 0, 0, 0, 0)) + "\n")
    for r in rows[::50]:
        agg = np.c_[np.ones(3), [2, 3, 4], np.full(3, 2 * R_AGG), np.array([1, 4, 8]) * P.r,
                    [10, 40, 80], np.zeros((3, 3)), [1e-7, 2e-7, 3e-7]]
        write_dump(src / f"aggforces.{int(r[0])}.dump", [(int(r[0]), agg)],
                   [f"c_cont[{k}]" for k in range(1, 10)], [(0, BOX), (0, BOX), (0, r[2])])
    first, last = int(rows[0, 0]), int(rows[::50][-1, 0])
    script = os.path.join(ROOT, "examples", "pile-compression", "collect.sh")
    res = subprocess.run(["bash", script, str(src), str(tmp_path / "out")], capture_output=True,
                         text=True)
    assert res.returncode == 0, res.stderr
    out = tmp_path / "out"
    names = sorted(p.name for p in out.iterdir())
    assert "compression.txt.gz" in names and "compression.txt" not in names
    assert [n for n in names if n.startswith("snapshot.")] == sorted(
        [f"snapshot.{first}.dump.gz", f"snapshot.{last}.dump.gz"])
    assert not any("restart" in n for n in names)
    assert "log.lammps.gz" in names and f"aggforces.{first}.dump.gz" in names
    a, b = pile_run.PileRun(str(src)), pile_run.PileRun(str(out))
    for k in a.curve:
        np.testing.assert_array_equal(a.curve[k], b.curve[k])
    assert a.box_area() == b.box_area()
    (fa, da), (fb, db) = a.forces(), b.forces()
    assert fa is not None and sorted(da) == sorted(db) == sorted(int(r[0]) for r in rows[::50])
    for k in fa:
        np.testing.assert_array_equal(fa[k], fb[k])
    for step in da:
        for k in da[step]:
            np.testing.assert_array_equal(da[step][k], db[step][k])
    # a second collection into the same, non-empty folder is refused
    res = subprocess.run(["bash", script, str(src), str(out)], capture_output=True, text=True)
    assert res.returncode != 0 and "not empty" in res.stderr
    # a snapshot step that is not there is refused before anything is written
    res = subprocess.run(["bash", script, str(src), str(tmp_path / "none"), str(first), "7"],
                         capture_output=True, text=True)
    assert res.returncode != 0 and "snapshot.7.dump" in res.stderr
    assert not (tmp_path / "none").exists()


def test_rate_bias_stage1_table_of_a_continuation(tmp_path):
    """bench/rate_bias/compare.py --stage1: the continuation's stage-1
    table from rate.txt's columns, past its first --skip-steps steps. The
    walls carry 700 and 854 Pa past them (and 1e6 Pa before: the new wall
    fix's transient), so every phi_str whose window the kept rows span reads
    777 ± 0, with the squeeze's own P_dyn = rho phi (L_z / tau)^2 / 2; the
    window of phi_str 0.3, where the kept rows start, is not covered."""
    import subprocess
    from conftest import ROOT
    rows = curve_rows(n=2000, phi_end=0.66)
    write_ave_time(tmp_path / "compression.txt", [f"c{k}" for k in range(12)], rows)
    seg = rows[(rows[:, 3] / P.phi_agg > 0.25) & (rows[:, 3] / P.phi_agg < 0.62)][:, :9].copy()
    seg[:, 0] -= seg[0, 0] - 400_000
    seg[:, 4], seg[:, 5] = 700.0, 854.0
    # the transient runs into the window of phi_str 0.3 (+-5%)
    skip = int(seg[np.argmax(seg[:, 3] / P.phi_agg >= 0.29), 0]) - 400_000
    seg[seg[:, 0] < 400_000 + skip, 4:6] = 1e6
    write_ave_time(tmp_path / "rate.txt", [f"r{k}" for k in range(8)], seg, fix="curve")
    res = subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "bench", "rate_bias", "compare.py"),
                          str(tmp_path / "compression.txt"), str(tmp_path / "rate.txt"),
                          "--skip-steps", str(skip), "--stage1", str(R_AGG_R)],
                         capture_output=True, text=True,
                         env=dict(os.environ, PYTHONPATH=os.pathsep.join(
                             p for p in (os.path.join(ROOT, "tools", "python"),
                                         os.environ.get("PYTHONPATH")) if p)))
    assert res.returncode == 0, res.stderr
    table = {l.split("|")[1].strip(): [c.strip() for c in l.split("|")[2:-1]]
             for l in res.stdout.splitlines() if l.startswith("| 0.")}
    assert table["0.4"][0] == table["0.5"][0] == table["0.55"][0] == "777 ± 0"
    assert table["0.3"][0].startswith("not covered")
    assert "not reached" in table["0.6"][0]     # the segment ends at 0.62 < 1.05 x 0.6
    s = seg[:, 3] / P.phi_agg
    sel = np.abs(s - 0.5) <= 0.05 * 0.5
    hand = np.mean(0.5 * P.rho * seg[sel, 3] * (seg[sel, 2] / TAU) ** 2)
    assert float(table["0.5"][1]) == pytest.approx(hand, abs=1.0)
