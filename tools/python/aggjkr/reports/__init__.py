# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""Figures and tables, each module registering its own commands with
aggjkr.cli: model_report (the model and the JKR law alone), single_aggregate
(section 4), friction, pile_report (the paper's pile figures), pile_model
(the pile runs against the model), pile_compare (two piles side by side);
plots holds what they share."""
