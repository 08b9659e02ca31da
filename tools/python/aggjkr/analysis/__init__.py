# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""Measurements on runs that io has read, free of files and figures: pile
(the numbers of a pile run's compression curve: pressures, crossings, the
drop of V_rot, the squeeze's tau)."""
