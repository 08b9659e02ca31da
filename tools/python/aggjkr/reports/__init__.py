# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""Figures and tables. model_report (the model and the JKR law alone),
single_aggregate (section 4), friction, pile_report (the paper's pile
figures and the runs against the model), pile_compare (two piles side by
side), pile_width (a pile beside seeds of another width) and size_trend
(the model across r_agg) each register their commands with aggjkr.cli and
import no other report; plots and text hold the presentation they share
and register none. The numbers they share are
aggjkr.analysis."""
