/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR package for LAMMPS

   Defines AGGJKR_HAVE_OPENMP_PACKAGE where LAMMPS's OPENMP package is
   installed (its headers can be found): the /omp styles build only then,
   so the package also builds into a LAMMPS without OPENMP.
------------------------------------------------------------------------- */

#ifndef LMP_AGGJKR_OMP_AVAILABLE_H
#define LMP_AGGJKR_OMP_AVAILABLE_H

#if defined(__has_include)
#if __has_include("thr_omp.h")
#define AGGJKR_HAVE_OPENMP_PACKAGE
#endif
#endif

#endif
