/* ----------------------------------------------------------------------
   USER-AGGJKR package for LAMMPS
------------------------------------------------------------------------- */

#include "fix_aggjkr_stats.h"

#include "comm.h"

#include <cstring>

using namespace LAMMPS_NS;

FixAggJKRStats::FixAggJKRStats(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
  restart_global = 1;
  for (double &t : totals) t = 0.0;
}

int FixAggJKRStats::setmask()
{
  return 0;
}

/* all ranks call this: sum the per-rank shares, rank 0 writes them */

void FixAggJKRStats::write_restart(FILE *fp)
{
  double global[NTOTALS];
  MPI_Allreduce(totals, global, NTOTALS, MPI_DOUBLE, MPI_SUM, world);
  if (comm->me == 0) {
    int size = NTOTALS * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(global, sizeof(double), NTOTALS, fp);
  }
}

/* the whole total goes to rank 0 so the sum over ranks is unchanged */

void FixAggJKRStats::restart(char *buf)
{
  double global[NTOTALS];
  memcpy(global, buf, sizeof(global));
  for (int k = 0; k < NTOTALS; k++) totals[k] = (comm->me == 0) ? global[k] : 0.0;
}
