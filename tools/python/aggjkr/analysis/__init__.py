# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""Measurements on runs that io has read, free of figures: pile (the
numbers of a pile run's compression curve: pressures, crossings, the drop
of V_rot, the squeeze's tau), single (a single-aggregate run's section-4
fit and measures, means and spreads over runs) and pile_model (pile runs
against the model: the fitted force law, the comparison per phi_str, the
implied c2 and c3, the in-pile force per delta_agg bin). Imports physics
and io, never reports."""
