# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""aggjkr: analysis of USER-AGGJKR runs (LAMMPS) and the semi-analytic model
of Arakawa, Furuichi & Nishiura for hierarchical granular piles.

Laid out by role:
  physics/  jkr, model, fit            the laws and the model, no files
  io/       readers, datafile, pile_run   what LAMMPS and aggjkr-build write
  analysis/ pile, pile_model, single   numbers measured on what io read
  reports/  single_aggregate, friction, pile_report, pile_compare,
            size_trend, model_report (each registers its commands);
            plots, text (shared)       figures and tables
  cli       python3 -m aggjkr COMMAND
"""
