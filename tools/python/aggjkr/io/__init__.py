# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""Input and output: readers (LAMMPS logs, fix print CSV, fix ave/time),
datafile (aggjkr-build's data files), pile_run (a pile run's directory as
one PileRun; what is measured on it is aggjkr.analysis)."""
