"""aggjkr: analysis of USER-AGGJKR runs (LAMMPS) and the semi-analytic model
of Arakawa, Furuichi & Nishiura for hierarchical granular piles.

Modules
-------
jkr      numpy twin of src/USER-AGGJKR/aggjkr_jkr_law.h (the JKR contact law)
datafile read the LAMMPS data files written by aggjkr-build
"""

__all__ = ["jkr", "datafile"]
