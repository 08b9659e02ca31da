/* -*- c++ -*- ----------------------------------------------------------
   USER-AGGJKR package for LAMMPS

   Bookkeeping shared by pair aggjkr and fix wall/aggjkr: running totals
   that are integrated over time once per timestep, and carried through
   restart files as sums over ranks.
------------------------------------------------------------------------- */

#ifndef LMP_AGGJKR_STEP_H
#define LMP_AGGJKR_STEP_H

#include "lmptype.h"

#include <cstdio>
#include <cstring>
#include <mpi.h>

namespace AggJKR {
using LAMMPS_NS::bigint;

/* Forces are evaluated more than once at some timesteps (the setup of a
   following run, 'run 0'), and a rate such as the damping power must enter
   its time integral once per step. advance() is told the step of each
   evaluation and says whether it is a new one; has_previous() whether an
   earlier step exists to integrate from (not at the first evaluation, nor
   after a restart). A step counter that goes back (reset_timestep) is a new
   step too. */
class StepOnce {
 public:
  bool advance(bigint step)
  {
    if (seen && step == last) return false;
    previous = seen;
    seen = true;
    last = step;
    return true;
  }
  bool has_previous() const { return previous; }
  void restart() { seen = previous = false; }

 private:
  bigint last = -1;
  bool seen = false, previous = false;
};

/* Running totals kept as per-rank shares (the global value is their sum).
   In a restart file: 'head' values as given, then the summed totals; rank 0
   writes. On reading, rank 0 takes the whole total, the others zero, so the
   sum over ranks is unchanged on any number of ranks. */
inline void write_summed(FILE *fp, MPI_Comm world, int me, const double *head, int nhead,
                         const double *totals, int ntotals)
{
  double buf[32];
  for (int k = 0; k < nhead; k++) buf[k] = head[k];
  MPI_Allreduce(totals, buf + nhead, ntotals, MPI_DOUBLE, MPI_SUM, world);
  if (me == 0) {
    const int size = (nhead + ntotals) * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(buf, sizeof(double), nhead + ntotals, fp);
  }
}

inline void read_summed(const char *restart_buf, int me, double *head, int nhead,
                        double *totals, int ntotals)
{
  double buf[32];
  memcpy(buf, restart_buf, (nhead + ntotals) * sizeof(double));
  for (int k = 0; k < nhead; k++) head[k] = buf[k];
  for (int k = 0; k < ntotals; k++) totals[k] = me == 0 ? buf[nhead + k] : 0.0;
}

}    // namespace AggJKR

#endif
