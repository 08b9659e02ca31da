# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""aggjkr: analysis of USER-AGGJKR runs (LAMMPS) and the semi-analytic model
of Arakawa, Furuichi & Nishiura for hierarchical granular piles.

Modules
-------
jkr      numpy twin of src/USER-AGGJKR/aggjkr_jkr_law.h (the JKR contact law)
datafile read the LAMMPS data files written by aggjkr-build
model    the semi-analytic compression model (sections 4-5)
fit      fits of the model to runs, with uncertainties
readers  LAMMPS log, fix print CSV and fix ave/time readers; run LAMMPS from Python
plots    PNG plots
"""

__all__ = ["jkr", "datafile", "model", "fit", "readers", "plots"]
