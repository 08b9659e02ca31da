# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""pile-width: a pile beside seeds of another width. On runs written from
known curves (test_pile_model's stage2_run: the walls' pressure a set
multiple of the model's P_S2), so every c2 is known beforehand."""
import numpy as np
import pytest

from aggjkr.io.readers import FormatError
from aggjkr.reports import pile_width
from aggjkr.analysis import pile_model
from test_pile_model import single_csv, stage2_run
from test_pile_report import R_AGG, R_AGG_R, TAU, curve_rows, make_run

T_975_2 = 4.303      # Student's t, 97.5% point, 2 degrees of freedom (a table's value)


def test_prediction_interval_is_the_textbook_one():
    m, sd, n, half = pile_width.prediction_interval([1.8, 2.0, 2.2])
    assert (m, n) == (pytest.approx(2.0), 3) and sd == pytest.approx(0.2)
    assert half == pytest.approx(T_975_2 * 0.2 * np.sqrt(1 + 1 / 3), rel=1e-3)
    assert np.isnan(pile_width.prediction_interval([2.0])[3])


@pytest.mark.parametrize("factor, inside", [(2.0, True), (4.0, False)])
def test_c2_of_a_pile_against_the_seeds_scatter(tmp_path, factor, inside):
    law = pile_model.ForceLaw(R_AGG, [single_csv(tmp_path / "r12-s1.csv")])
    seeds = []
    for k, f in enumerate((1.8, 2.0, 2.2)):
        stage2_run(tmp_path / f"seed{k}", f, law)
        seeds.append(str(tmp_path / f"seed{k}"))
    stage2_run(tmp_path / "pile", factor, law)
    out = pile_width.report(str(tmp_path / "pile"), seeds, R_AGG_R, [str(tmp_path / "r12-s1.csv")],
                            str(tmp_path / "out"))
    text = open(out["summary"]).read()
    row = next(l for l in text.splitlines() if l.startswith("| c2 |"))
    cells = [c.strip() for c in row.strip("|").split("|")]
    # c2 = 1.2 x the factor of P_S2; the seeds' mean 2.4, sd 0.24
    assert float(cells[1]) == pytest.approx(1.2 * factor, rel=1e-3)
    assert cells[2].startswith("2.4 ± 0.24 (3)")
    assert float(cells[3]) == pytest.approx((1.2 * factor - 2.4) / 0.24, abs=0.02)
    assert cells[4] == ("inside" if inside else "**outside**")
    assert ("within" if inside else "beyond") + " the seeds' scatter" in text
    assert "F_agg / law" in text and "sigma_zz / walls at phi_str 1.0 | - |" in text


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
