# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""aggjkr: analysis of USER-AGGJKR runs (LAMMPS) and the semi-analytic model
of Arakawa, Furuichi & Nishiura for hierarchical granular piles.

Modules
-------
jkr      numpy twin of src/USER-AGGJKR/aggjkr_jkr_law.h (the JKR contact law)
datafile read the LAMMPS data files written by aggjkr-build
model    the semi-analytic compression model (sections 4-5)
fit      fits of the model to runs, with uncertainties
readers  LAMMPS log, fix print CSV and fix ave/time readers
plots    PNG plots
section4, friction           single-aggregate reports
pile, pile_report, pile_compare, pile_model
                             pile runs: files, the paper's figure set, two runs
                             side by side, the runs against the model
"""

__all__ = ["jkr", "datafile", "model", "fit", "readers", "plots", "section4", "friction",
           "pile", "pile_report", "pile_compare", "pile_model"]
