# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""Figures and tables. model_report (the model and the JKR law alone),
single_aggregate (section 4), friction, pile_report (the paper's pile
figures), pile_compare (two piles side by side) and size_trend (the model
across r_agg) each register their commands with aggjkr.cli; pile_model
(the pile runs against the model, for pile_report and size_trend), plots
and text hold what they share and register none."""
