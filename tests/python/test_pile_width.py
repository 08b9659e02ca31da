# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""pile-width: a pile beside seeds of another width. On runs written from
known curves (test_pile_model's stage2_run: the walls' pressure a set
multiple of the model's P_S2), so every c2 is known beforehand."""
import numpy as np
import pytest

from aggjkr.io.readers import FormatError
from aggjkr.reports import pile_width
from aggjkr.analysis import pile_model
from aggjkr.physics import model
from test_pile_model import single_csv, stage2_run, two_state_run
from test_pile_report import R_AGG, R_AGG_R, TAU, curve_rows, make_run

T_975_2 = 4.303      # Student's t, 97.5% point, 2 degrees of freedom (a table's value)


def test_prediction_interval_is_the_textbook_one():
    m, sd, n, half = pile_width.prediction_interval([1.8, 2.0, 2.2])
    assert (m, n) == (pytest.approx(2.0), 3) and sd == pytest.approx(0.2)
    assert half == pytest.approx(T_975_2 * 0.2 * np.sqrt(1 + 1 / 3), rel=1e-3)
    assert np.isnan(pile_width.prediction_interval([2.0])[3])


def _seeds(tmp_path, law, factors=(1.8, 2.0, 2.2)):
    seeds = []
    for k, f in enumerate(factors):
        stage2_run(tmp_path / f"seed{k}", f, law)
        seeds.append(str(tmp_path / f"seed{k}"))
    return seeds


def _row(text, name):
    row = next(l for l in text.splitlines() if l.startswith(f"| {name} |"))
    return [c.strip() for c in row.strip("|").split("|")]


# c2 = 1.2 x the factor of P_S2: the seeds' 2.4 ± 0.24, their prediction
# interval 2.4 ± 4.303 x 0.24 x sqrt(4/3) = 1.21-3.59; 2.5 x gives c2 = 3.0,
# z = 2.5: inside it, though outside the mean's own 2 sd / sqrt(n)
@pytest.mark.parametrize("factor, inside", [(2.0, True), (2.5, True), (4.0, False)])
def test_c2_of_a_pile_against_the_seeds_scatter(tmp_path, factor, inside):
    law = pile_model.ForceLaw(R_AGG, [single_csv(tmp_path / "r12-s1.csv")])
    seeds = _seeds(tmp_path, law)
    stage2_run(tmp_path / "pile", factor, law)
    out = pile_width.report(str(tmp_path / "pile"), seeds, R_AGG_R, [str(tmp_path / "r12-s1.csv")],
                            str(tmp_path / "out"))
    text = open(out["summary"]).read()
    cells = _row(text, "c2")
    assert float(cells[1]) == pytest.approx(1.2 * factor, rel=1e-3)
    assert cells[2].startswith("2.4 ± 0.24 (3)")
    assert float(cells[3]) == pytest.approx((1.2 * factor - 2.4) / 0.24, abs=0.02)
    half = T_975_2 * 0.24 * np.sqrt(4 / 3)
    lo, hi = (float(x) for x in cells[4].split(":")[0].split(" to "))
    assert (lo, hi) == (pytest.approx(2.4 - half, rel=2e-3), pytest.approx(2.4 + half, rel=2e-3))
    assert cells[4].endswith("inside" if inside else "**outside**")
    assert ("within" if inside else "beyond") + " the seeds' scatter" in text
    # no forces measured: no sigma_zz or F_agg / law, and said so
    assert _row(text, "sigma_zz / walls at phi_str 1.0")[1] == "-"
    assert "Not reached or not measured by the pile: " in text


def test_a_pile_stopped_inside_a_window_gives_no_number_there(tmp_path):
    """A pile cut at phi_str 1.1 spans the windows of 0.8 and 1.0 (+-5%),
    not that of 1.2 nor the stage-2 window 0.8-1.25 of c2: those are not
    given (a mean over part of a window would be biased), and said so."""
    law = pile_model.ForceLaw(R_AGG, [single_csv(tmp_path / "r12-s1.csv")])
    seeds = _seeds(tmp_path, law)
    d = tmp_path / "pile"
    d.mkdir()
    rows = curve_rows()
    rows = rows[rows[:, 3] / 0.5 <= 1.1]
    make_run(d, rows)
    out = pile_width.report(str(d), seeds, R_AGG_R, [str(tmp_path / "r12-s1.csv")],
                            str(tmp_path / "out"))
    text = open(out["summary"]).read()
    assert _row(text, "P (Pa) at phi_str 1.0")[1] != "-"
    assert _row(text, "P (Pa) at phi_str 1.2")[1] == "-"
    assert _row(text, "c2")[1] == "-"
    assert "c2: not comparable (the pile has no c2" in text


def test_one_seed_or_identical_seeds_give_no_interval(tmp_path):
    """One seed has no sd; three copies of one run have sd 0: neither gives
    an interval, and the summary says so without printing nan."""
    law = pile_model.ForceLaw(R_AGG, [single_csv(tmp_path / "r12-s1.csv")])
    stage2_run(tmp_path / "pile", 2.0, law)
    (tmp_path / "one").mkdir()
    one = _seeds(tmp_path / "one", law, (2.0,))
    for seeds, why in ((one, "1 seed(s)"), ([str(tmp_path / "pile")] * 3, "3 seed(s)")):
        out = pile_width.report(str(tmp_path / "pile"), seeds, R_AGG_R,
                                [str(tmp_path / "r12-s1.csv")], str(tmp_path / "out"))
        text = open(out["summary"]).read()
        assert f"c2: not comparable ({why} with a c2: an interval needs two or more" in text
        assert _row(text, "c2")[3:] == ["-", "-"] and "nan" not in text


def test_piles_of_different_squeezes_are_refused(tmp_path):
    d = tmp_path / "slow"
    d.mkdir()
    rows = curve_rows()
    rows[:, 1] *= 2.0            # the same L_z over twice the time: tau doubled
    make_run(d, rows)
    e = tmp_path / "fast"
    e.mkdir()
    make_run(e)
    with pytest.raises(FormatError, match=f"tau = {2 * TAU:.4g} s .* needs one squeeze"):
        pile_width.report(str(e), [str(d)], R_AGG_R, [], str(tmp_path / "out"))


def test_states_table_lists_each_state_from_stage_2(tmp_path):
    """The state-by-state F_agg / law: the state at phi_str 1.0 alone (0.5
    is before stage 2), with its 3 pairs at 4 r and 2 uN over the law."""
    run, law = two_state_run(tmp_path)
    (s, by_bin), = pile_width.states_table(run, law)
    assert s == pytest.approx(1.0)
    n, ratio = by_bin[(3, 6)]
    assert n == 3
    assert ratio == pytest.approx(2e-6 / float(model.aggregate_force(4 * model.DEFAULT.r, R_AGG,
                                                                     law.params)), rel=1e-9)
    assert by_bin[(6, 10)][0] == 0 and np.isnan(by_bin[(6, 10)][1])
