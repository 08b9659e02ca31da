# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""aggjkr.analysis.pile_model (and pile-report's model_summary): pile runs
against the model, on runs written from known curves (test_pile_report's
writers) whose pressures are set multiples of the model's, and on
single-aggregate curves of a known force law."""
import numpy as np
import pytest

from aggjkr.io import pile_run
from aggjkr.physics import model
from aggjkr.analysis import pile_model
from aggjkr.reports.pile_report import model_summary
from test_pile_report import R_AGG, curve_rows, make_run

P = model.DEFAULT
K, FMAX = 1.1, 0.6e-6        # a force law unlike the paper's scaled one (1.88 N/m, 0.70 uN)


def single_csv(path, k=K, Fmax=FMAX, tau=1e-4):
    """force.csv of a single aggregate squeezed as L_z = 2 r_agg exp(-t/tau),
    F = the section-4 law with this k and F_max."""
    t = np.linspace(0, tau * np.log(2 * R_AGG / (2 * R_AGG - 11 * P.r)), 600)
    dw = 2 * R_AGG * (1 - np.exp(-t / tau))
    F = model.aggregate_force(dw, R_AGG, k=k, Fmax=Fmax)
    with open(path, "w") as f:
        f.write("step,time,delta_wall,F_top,F_bottom,Z_agg\n")
        for n, (a, b, c) in enumerate(zip(t, dw, F)):
            f.write(f"{n},{a:.10g},{b:.10g},{c:.10g},{c:.10g},8.0\n")
    return str(path)


def hand_P_S2(phi_str, r_agg, k, Fmax, Z=None, delta=None):
    """Stage 2 written out from doc/model.rst sections 6-7 with its literal
    constants (c2 = 1.2, delta_off = 1.5 r, <Z_str> = (6/0.64) phi_str,
    <delta_agg> = max(delta_off, 0.5 2 r_agg [1 - (phi_str/0.45)^(-1/3)])),
    independent of aggjkr.physics.model."""
    r = 1e-7
    s = np.asarray(phi_str, dtype=float)
    Z = 6.0 / 0.64 * s if Z is None else np.asarray(Z, dtype=float)
    if delta is None:
        delta = np.maximum(1.5 * r, 0.5 * 2 * r_agg * (1 - (s / 0.45) ** (-1.0 / 3.0)))
    F = np.clip(k * (delta - 1.5 * r), 0.0, Fmax)
    return 1.2 * Z * F / (4 * np.pi * r_agg ** 2) * (2 * r_agg - delta) / (2 * r_agg) * s


def test_structure_form_and_force_law():
    """P_S2 from the paper's structure laws and from a pile's own (Z,
    delta_agg), each against the formula worked out by hand; the force law
    fitted at one r_agg means k (delta - delta_off) up to F_max there."""
    s = np.linspace(0.5, 1.3, 9)
    r32 = 32 * P.r
    np.testing.assert_allclose(model.P_S2(s, r32), hand_P_S2(s, r32, 5.0, 5e-6), rtol=1e-12)
    # one worked point: Z = 6, delta = 0.1 r_agg at 32 r: F = 5 N/m x 0.17 um
    # = 0.85 uN, P = 1.2 x 6 x 0.85e-6 / (4 pi (3.2 um)^2) x 0.95 = 45.18 kPa
    assert model.P_S2_of_structure(1.0, 6.0, 0.1 * r32, r32) == pytest.approx(45182, rel=1e-4)
    Z, d = np.full(9, 5.0), np.linspace(2, 9, 9) * P.r
    np.testing.assert_allclose(model.P_S2_of_structure(s, Z, d, R_AGG,
                                                       model.with_force_law(P, R_AGG, K, FMAX)),
                               hand_P_S2(s, R_AGG, K, FMAX, Z, d), rtol=1e-12)
    p = model.with_force_law(P, R_AGG, K, FMAX)
    assert model.aggregate_force(4 * P.r, R_AGG, p) == pytest.approx(K * 2.5 * P.r, rel=1e-12)
    assert model.aggregate_force(R_AGG, R_AGG, p) == pytest.approx(FMAX, rel=1e-12)


def test_force_law_from_single_aggregates(tmp_path):
    law = pile_model.ForceLaw(R_AGG, [single_csv(tmp_path / "r12-s1.csv"),
                                      single_csv(tmp_path / "r12-s2.csv", k=1.3)])
    assert law.k == pytest.approx(1.2, rel=0.02)
    assert law.F == pytest.approx(FMAX, rel=0.02)
    with pytest.raises(ValueError, match="not 16 r"):
        pile_model.ForceLaw(16 * P.r, [single_csv(tmp_path / "r12-s3.csv")])


def stage2_run(d, factor, law):
    """A run whose pressure is factor x P_S2 of the law, from the formula
    worked out by hand (the paper's structure laws in its columns)."""
    d.mkdir()
    rows = curve_rows()
    s = rows[:, 3] / P.phi_agg
    # written from the hand formula, read back through the package's model
    P2 = hand_P_S2(s, R_AGG, law.k, law.F)
    rows[:, 4] = rows[:, 5] = factor * P2
    make_run(d, rows)
    return pile_run.PileRun(str(d))


def test_comparison_and_implied_c2(tmp_path):
    law = pile_model.ForceLaw(R_AGG, [single_csv(tmp_path / "r12-s1.csv")])
    runs = [stage2_run(tmp_path / "a", 2.0, law), stage2_run(tmp_path / "b", 3.0, law)]
    rows = {r["s0"]: r for r in pile_model.comparison(runs, law)}
    for s0 in (0.8, 1.0, 1.2):
        r = rows[s0]
        assert r["n"] == 2
        assert r["P"] / r["S2"] == pytest.approx(2.5, rel=1e-6)
        assert r["P_sd"] / r["S2"] == pytest.approx(np.std([2, 3], ddof=1), rel=1e-6)
        assert r["S2_own"] == pytest.approx(r["S2"], rel=1e-9)   # own columns = the laws
    c = pile_model.implied_constants(runs, law)
    # geometric mean of 2 and 3, times the paper's c2 = 1.2
    assert c["c2"].values["c2"] == pytest.approx(1.2 * np.sqrt(6), rel=1e-3)
    assert c["c2_own"] == pytest.approx(1.2 * np.sqrt(6), rel=1e-3)
    text = "\n".join(model_summary(runs, law))
    assert "| 1 | " in text and "(2) |" in text
    assert f"{1.2 * np.sqrt(6):.3g}" in text


def test_size_trend_power_fit():
    """c2 = 4 at 12 r and 2 at 16 r: b = ln(1/2) / ln(16/12) = -2.409, and
    4 (r/12)^b = 1.2 at r = 12 (0.3)^(1/b) = 19.78 r; equal relative
    scatter at both sizes spreads that by the propagated sd."""
    from aggjkr.reports import size_trend
    f = size_trend.power_fit([12, 16], [4.0, 2.0], [0.4, 0.2])
    assert f["b"] == pytest.approx(np.log(0.5) / np.log(16 / 12), rel=1e-9)
    assert f["r12"] == pytest.approx(12 * 0.3 ** (1 / f["b"]), rel=1e-9)
    assert f["r12"] == pytest.approx(19.78, abs=0.01)
    assert f["r12_lo"] < f["r12"] < f["r12_hi"] and f["dof"] == 0
    # a third point on the same line changes nothing but the dof
    g = size_trend.power_fit([12, 16, 20], [4.0, 2.0, 4.0 * (20 / 12) ** f["b"]], [0.4, 0.2, 0.1])
    assert g["r12"] == pytest.approx(f["r12"], rel=1e-9) and g["dof"] == 1
    assert g["chi2"] == pytest.approx(0.0, abs=1e-20)
    # a third point off the line: chi2 by hand, and the range widened by
    # sqrt(chi2 / dof) against the unweighted-misfit covariance
    c3 = 3.0
    h = size_trend.power_fit([12, 16, 20], [4.0, 2.0, c3], [0.4, 0.2, 0.3])
    x, y = np.log([12, 16, 20]), np.log([4.0, 2.0, c3])
    w = 1 / np.array([0.1, 0.1, 0.1]) ** 2
    b, a = np.polyfit(x, y, 1)             # equal weights: the ordinary line
    assert h["b"] == pytest.approx(b, rel=1e-9)
    chi2 = float(np.sum(w * (y - a - b * x) ** 2))
    assert h["chi2"] == pytest.approx(chi2, rel=1e-9) and chi2 > 1
    sd_b = np.sqrt(chi2 / np.sum(w * (x - x.mean()) ** 2))
    assert h["b_sd"] == pytest.approx(sd_b, rel=1e-9)
    from scipy import stats
    assert h["p"] == pytest.approx(stats.chi2.sf(chi2, 1), rel=1e-9)


def _polyfit_reference(r, c2, sigma):
    """The weighted line, its unscaled covariance and chi2 from numpy's
    polyfit (an implementation independent of power_fit's)."""
    x, y = np.log(r), np.log(c2)
    (b, a), cov = np.polyfit(x, y, 1, w=1 / np.asarray(sigma), cov="unscaled")
    chi2 = float(np.sum(((y - a - b * x) / sigma) ** 2))
    return a, b, cov, chi2


def _r12_sd(a, b, cov):
    """1-sigma of ln r_agg at c2 = 1.2 by the delta method, cov over (b, a)."""
    x12 = (np.log(1.2) - a) / b
    g = np.array([-x12 / b, -1 / b])
    return x12, float(np.sqrt(g @ cov @ g))


def test_size_trend_power_fit_weights_and_widening():
    """Four sizes (2 degrees of freedom): each mean weighted by its standard
    error, sd / sqrt(n); the covariance widened by chi2 / dof when the
    points scatter more than their errors, left as it is when they scatter
    less; with no sd at all, the ordinary fit and no chi2 test."""
    from aggjkr.reports import size_trend
    r, c2 = np.array([12.0, 16, 20, 24]), np.array([4.3, 1.7, 1.3, 1.25])
    sd, n = np.array([0.11, 0.016, 0.03, 0.02]), np.array([3, 3, 2, 4])
    f = size_trend.power_fit(r, c2, sd, n)
    a, b, cov, chi2 = _polyfit_reference(r, c2, sd / c2 / np.sqrt(n))
    assert f["b"] == pytest.approx(b, rel=1e-9) and f["chi2"] == pytest.approx(chi2, rel=1e-9)
    assert chi2 / 2 > 1 and f["dof"] == 2 and f["tested"] and not f["one_run"]
    cov = cov * chi2 / 2
    assert f["b_sd"] == pytest.approx(np.sqrt(cov[0, 0]), rel=1e-9)
    x12, sx = _r12_sd(a, b, cov)
    assert f["r12_lo"] == pytest.approx(np.exp(x12 - sx), rel=1e-9)
    assert f["r12_hi"] == pytest.approx(np.exp(x12 + sx), rel=1e-9)
    # on a power law within errors far larger than the scatter: not narrowed
    c2_line = 4.3 * (r / 12) ** -2.0 * np.array([1.001, 0.999, 1.001, 0.999])
    g = size_trend.power_fit(r, c2_line, 0.2 * c2_line, n)
    a, b, cov, chi2 = _polyfit_reference(r, c2_line, 0.2 / np.sqrt(n))
    assert chi2 / 2 < 1 and g["b_sd"] == pytest.approx(np.sqrt(cov[0, 0]), rel=1e-9)
    # a size of one run (sd nan) takes the largest relative sd of the others
    h = size_trend.power_fit(r, c2, [0.11, 0.016, np.nan, 0.02], [3, 3, 1, 4])
    rel = np.array([0.11 / 4.3, 0.016 / 1.7, 0.11 / 4.3, 0.02 / 1.25])
    assert h["chi2"] == pytest.approx(
        _polyfit_reference(r, c2, rel / np.sqrt([3, 3, 1, 4]))[3], rel=1e-9) and h["one_run"]
    # no sd anywhere: the ordinary least-squares line and its errors, untested
    k = size_trend.power_fit(r, c2, [np.nan] * 4, [1] * 4)
    (b, a), cov = np.polyfit(np.log(r), np.log(c2), 1, cov=True)
    assert not k["tested"] and np.isnan(k["chi2"]) and np.isnan(k["p"])
    assert k["b"] == pytest.approx(b, rel=1e-9)
    assert k["b_sd"] == pytest.approx(np.sqrt(cov[0, 0]), rel=1e-9)


def test_size_trend_keeps_piles_of_another_width_out_of_the_trend():
    """A set of another box width (size-trend --wide) has its own rows but
    is not pooled with the seeds of its size: the trend is one width's."""
    from aggjkr.reports import size_trend
    rows = [dict(r=12, pooled=True, runs=[{"c2": 2.0}, {"c2": 3.0}]),
            dict(r=12, pooled=False, runs=[{"c2": 100.0}]),
            dict(r=16, pooled=True, runs=[{"c2": 1.5}])]
    (r12, m12, sd12, n12), (r16, m16, _, n16) = size_trend.pool_by_size(
        rows, [12, 16], lambda x: x["c2"])
    assert (r12, m12, n12, r16, m16, n16) == (12, 2.5, 2, 16, 1.5, 1)
    assert sd12 == pytest.approx(np.std([2.0, 3.0], ddof=1))


def two_state_run(tmp_path):
    """A run with forces measured at two states: phi_str 0.5 (three pairs at
    delta_agg = 4 r carrying 1 uN) and 1.0 (2 uN); its force law."""
    from test_pile_report import BOX, write_dump
    d = tmp_path / "run"
    d.mkdir()
    make_run(d)
    law = pile_model.ForceLaw(R_AGG, [single_csv(tmp_path / "r12-s1.csv")])
    with open(d / "forces.txt", "w") as f:
        for step, s, F in ((1000, 0.5, 1e-6), (2000, 1.0, 2e-6)):
            f.write(f"{step} {s * P.phi_agg} 1e-5 0 0 0 3 0 0 0 0 0\n")
            rows = np.c_[np.ones(3), [2, 3, 4], np.full(3, 2 * R_AGG), np.full(3, 4 * P.r),
                         np.zeros(3), np.zeros((3, 3)), np.full(3, F)]
            write_dump(d / f"aggforces.{step}.dump", [(step, rows)],
                       [f"c_cont[{k}]" for k in range(1, 10)], [(0, BOX), (0, BOX), (0, 1e-5)])
    return pile_run.PileRun(str(d)), law


def test_force_bins_over_the_states_of_one_stage(tmp_path):
    """force_bins with a phi_str window takes the measured states in it and
    no other: over 0.8-1.25 the 3-6 r median is 2 uN, over all 1.5 uN."""
    run, law = two_state_run(tmp_path)
    med = lambda window: next(b[3] for b in pile_model.force_bins([run], law, window)
                              if np.isclose(b[0], 3 * P.r))
    assert med((0.8, 1.25)) == pytest.approx(2e-6)
    assert med(None) == pytest.approx(1.5e-6)
