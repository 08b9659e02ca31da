/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR package for LAMMPS

   Running totals of pair aggjkr and fix wall/aggjkr (energies, contact
   counters) in restart files: written as sums over ranks, read back so that
   the sum is the same on any number of ranks.
------------------------------------------------------------------------- */

#ifndef LMP_AGGJKR_RESTART_H
#define LMP_AGGJKR_RESTART_H

#include <cstdio>
#include <cstring>
#include <mpi.h>
#include <vector>

namespace AggJKR {

/* Running totals kept as per-rank shares (the global value is their sum).
   In a restart file: 'head' values as given, then the summed totals; rank 0
   writes. On reading, rank 0 takes the whole total, the others zero, so the
   sum over ranks is unchanged on any number of ranks. */
inline void write_summed(FILE *fp, MPI_Comm world, int me, const double *head, int nhead,
                         const double *totals, int ntotals)
{
  std::vector<double> buf(nhead + ntotals);
  for (int k = 0; k < nhead; k++) buf[k] = head[k];
  MPI_Allreduce(totals, buf.data() + nhead, ntotals, MPI_DOUBLE, MPI_SUM, world);
  if (me == 0) {
    const int size = (nhead + ntotals) * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(buf.data(), sizeof(double), nhead + ntotals, fp);
  }
}

inline void read_summed(const char *restart_buf, int me, double *head, int nhead,
                        double *totals, int ntotals)
{
  // the restart buffer need not be aligned for doubles: copied out first
  std::vector<double> buf(nhead + ntotals);
  memcpy(buf.data(), restart_buf, (nhead + ntotals) * sizeof(double));
  for (int k = 0; k < nhead; k++) head[k] = buf[k];
  for (int k = 0; k < ntotals; k++) totals[k] = me == 0 ? buf[nhead + k] : 0.0;
}

}    // namespace AggJKR

#endif
