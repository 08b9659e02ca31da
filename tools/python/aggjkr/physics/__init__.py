# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""The physics, free of files and figures: jkr (the contact law, numpy twin
of src/USER-AGGJKR/aggjkr_jkr_law.h), model (the semi-analytic compression
model), fit (the model fitted to runs)."""
