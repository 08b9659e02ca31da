/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR package for LAMMPS
------------------------------------------------------------------------- */

#include "fix_aggjkr_stats.h"

#include "aggjkr_restart.h"
#include "comm.h"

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

void FixAggJKRStats::write_restart(FILE *fp)
{
  AggJKR::write_summed(fp, world, comm->me, nullptr, 0, totals, NTOTALS);
}

void FixAggJKRStats::restart(char *buf)
{
  AggJKR::read_summed(buf, comm->me, nullptr, 0, totals, NTOTALS);
}
