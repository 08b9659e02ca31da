/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR package for LAMMPS
------------------------------------------------------------------------- */

#include "fix_aggjkr_stats.h"

#include "aggjkr_restart.h"
#include "atom.h"
#include "comm.h"
#include "error.h"
#include "memory.h"

#include <cstring>

using namespace LAMMPS_NS;

FixAggJKRStats::FixAggJKRStats(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), id_seen(nullptr)
{
  restart_global = 1;
  restart_peratom = 1;
  // grains that create_atoms, fix deposit or fix pour add get no ID of an
  // atom that held their slot before (set_arrays), so the ID check passes
  create_attribute = 1;
  maxexchange = 1;
  for (double &t : totals) t = 0.0;
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
}

FixAggJKRStats::~FixAggJKRStats()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(id_seen);
}

void FixAggJKRStats::check_ids_unchanged()
{
  bigint changed = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (id_seen[i] != 0.0 && id_seen[i] != (double) atom->tag[i]) changed++;
    id_seen[i] = (double) atom->tag[i];
  }
  bigint all = 0;
  MPI_Allreduce(&changed, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all)
    error->all(FLERR,
               "Pair aggjkr: {} atom(s) have other IDs than at the last run (delete_atoms with "
               "its default 'compress yes', or reset_atoms id): the contact states are kept by "
               "partner ID and would now belong to other pairs. Use 'delete_atoms ... compress "
               "no', or define pair_style aggjkr anew to start without contact states",
               all);
}

void FixAggJKRStats::grow_arrays(int nmax)
{
  memory->grow(id_seen, nmax, "aggjkr/stats:id_seen");
}

void FixAggJKRStats::copy_arrays(int i, int j, int /*delflag*/)
{
  id_seen[j] = id_seen[i];
}

void FixAggJKRStats::set_arrays(int i)
{
  id_seen[i] = 0.0;
}

int FixAggJKRStats::pack_exchange(int i, double *buf)
{
  buf[0] = id_seen[i];
  return 1;
}

int FixAggJKRStats::unpack_exchange(int nlocal, double *buf)
{
  id_seen[nlocal] = buf[0];
  return 1;
}

int FixAggJKRStats::pack_restart(int i, double *buf)
{
  buf[0] = 2.0;    // this fix's values for the atom, the count included
  buf[1] = id_seen[i];
  return 2;
}

void FixAggJKRStats::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  id_seen[nlocal] = extra[nlocal][m + 1];
}

int FixAggJKRStats::size_restart(int /*nlocal*/)
{
  return 2;
}

int FixAggJKRStats::maxsize_restart()
{
  return 2;
}

double FixAggJKRStats::memory_usage()
{
  return (double) atom->nmax * sizeof(double);
}

int FixAggJKRStats::setmask()
{
  return 0;
}

/* The totals are preceded by their count, negated: files written before
   the friction totals were added hold the four older totals only and begin with
   FORMED, which is never negative. */

static constexpr int OLDER_TOTALS = 4;

void FixAggJKRStats::write_restart(FILE *fp)
{
  const double count = -(double) NTOTALS;
  AggJKR::write_summed(fp, world, comm->me, &count, 1, totals, NTOTALS);
}

void FixAggJKRStats::restart(char *buf)
{
  double first;
  memcpy(&first, buf, sizeof(double));
  for (double &t : totals) t = 0.0;
  if (first < 0.0) {
    const int n = (int) -first;
    if (n > NTOTALS)
      error->all(FLERR, "Restart file holds {} pair aggjkr totals, this build knows {}: it was "
                 "written by a newer USER-AGGJKR", n, (int) NTOTALS);
    double count;
    AggJKR::read_summed(buf, comm->me, &count, 1, totals, n);
  } else {
    AggJKR::read_summed(buf, comm->me, nullptr, 0, totals, OLDER_TOTALS);
  }
}
