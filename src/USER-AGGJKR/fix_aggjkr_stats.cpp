/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR package for LAMMPS
------------------------------------------------------------------------- */

#include "fix_aggjkr_stats.h"

#include "aggjkr_compat.h"
#include "aggjkr_restart.h"
#include "atom.h"
#include "comm.h"
#include "error.h"
#include "memory.h"
#include "update.h"

#include <cstring>
#include <limits>

using namespace LAMMPS_NS;

// per atom in exchange and restart: the ID seen, the force velocities, the
// end-of-step velocities
static constexpr int PER_ATOM = 1 + 2 * FixAggJKRStats::VELOCITIES;

FixAggJKRStats::FixAggJKRStats(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), force_velocities(nullptr), force_step(-1), id_seen(nullptr),
    end_velocities(nullptr), carried(false), armed(false), prepared(false), saved_v(nullptr),
    saved_omega(nullptr)
{
  restart_global = 1;
  restart_peratom = 1;
  // grains that create_atoms, fix deposit or fix pour add get no ID of an
  // atom that held their slot before (set_arrays), so the ID check passes
  create_attribute = 1;
  maxexchange = PER_ATOM;
  comm_forward = VELOCITIES;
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
  memory->destroy(force_velocities);
  memory->destroy(end_velocities);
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
  memory->grow(force_velocities, nmax, VELOCITIES, "aggjkr/stats:force_velocities");
  memory->grow(end_velocities, nmax, VELOCITIES, "aggjkr/stats:end_velocities");
}

void FixAggJKRStats::copy_arrays(int i, int j, int /*delflag*/)
{
  id_seen[j] = id_seen[i];
  for (int k = 0; k < VELOCITIES; k++) {
    force_velocities[j][k] = force_velocities[i][k];
    end_velocities[j][k] = end_velocities[i][k];
  }
}

void FixAggJKRStats::set_arrays(int i)
{
  id_seen[i] = 0.0;
  // a new grain has no velocity to continue from: NaN equals no velocity
  for (int k = 0; k < VELOCITIES; k++)
    force_velocities[i][k] = end_velocities[i][k] = std::numeric_limits<double>::quiet_NaN();
}

int FixAggJKRStats::pack_exchange(int i, double *buf)
{
  buf[0] = id_seen[i];
  for (int k = 0; k < VELOCITIES; k++) {
    buf[1 + k] = force_velocities[i][k];
    buf[1 + VELOCITIES + k] = end_velocities[i][k];
  }
  return PER_ATOM;
}

int FixAggJKRStats::unpack_exchange(int nlocal, double *buf)
{
  id_seen[nlocal] = buf[0];
  for (int k = 0; k < VELOCITIES; k++) {
    force_velocities[nlocal][k] = buf[1 + k];
    end_velocities[nlocal][k] = buf[1 + VELOCITIES + k];
  }
  return PER_ATOM;
}

/* the restart file holds each grain's velocities at the end of the step
   it was written at (they are atom->v then, or at a write_restart between
   runs, what post_run kept) */

int FixAggJKRStats::pack_restart(int i, double *buf)
{
  buf[0] = 1 + PER_ATOM;    // this fix's values for the atom, the count included
  buf[1] = id_seen[i];
  for (int k = 0; k < VELOCITIES; k++) {
    buf[2 + k] = force_velocities[i][k];
    buf[2 + VELOCITIES + k] = end_velocities[i][k];
  }
  if (update->whichflag) {    // in a run: the end of this step is now
    for (int k = 0; k < 3; k++) {
      buf[2 + VELOCITIES + k] = atom->v[i][k];
      buf[2 + VELOCITIES + 3 + k] = atom->omega_flag ? atom->omega[i][k] : 0.0;
    }
  }
  return 1 + PER_ATOM;
}

void FixAggJKRStats::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  const int values = static_cast<int>(extra[nlocal][m]) - 1;
  // restart() has checked the file's format; another count is a damaged file
  if (values != PER_ATOM)
    error->one(FLERR, "Pair aggjkr: the restart file's per-atom state has {} values, its "
               "format has {}: the file is damaged", values, PER_ATOM);
  set_arrays(nlocal);
  id_seen[nlocal] = extra[nlocal][m + 1];
  for (int k = 0; k < VELOCITIES; k++) {
    force_velocities[nlocal][k] = extra[nlocal][m + 2 + k];
    end_velocities[nlocal][k] = extra[nlocal][m + 2 + VELOCITIES + k];
  }
}

int FixAggJKRStats::size_restart(int /*nlocal*/)
{
  return 1 + PER_ATOM;
}

int FixAggJKRStats::maxsize_restart()
{
  return 1 + PER_ATOM;
}

/* ----------------------------------------------------------------------
   the velocities of the step's force evaluation (the pair calls this at
   its start, before the integrator moves them on)
------------------------------------------------------------------------- */

// grain i's velocity and spin (0 without per-atom spins) into row[i]
static void copy_velocity(const Atom *atom, int i, double **row)
{
  for (int k = 0; k < 3; k++) {
    row[i][k] = atom->v[i][k];
    row[i][3 + k] = atom->omega_flag ? atom->omega[i][k] : 0.0;
  }
}

void FixAggJKRStats::keep_force_velocities()
{
  for (int i = 0; i < atom->nlocal; i++) copy_velocity(atom, i, force_velocities);
  force_step = update->ntimestep;
}

/* the end of a run: what a next run's setup continues from */

void FixAggJKRStats::post_run()
{
  for (int i = 0; i < atom->nlocal; i++) copy_velocity(atom, i, end_velocities);
  carried = true;
  armed = prepared = false;
}

void FixAggJKRStats::begin_setup()
{
  armed = true;
  prepared = false;
}

void FixAggJKRStats::end_setup()
{
  armed = prepared = false;
}

bool FixAggJKRStats::continuing() const
{
  return carried && armed && update->setupflag && force_step == update->ntimestep;
}

/* per grain: the kept force velocities where its velocity is the one it
   had at the end of force_step (bit for bit), else its own; then to the
   ghosts as the change from the velocity they hold, which the setup's
   communication gave them with any shift of a deforming periodic box
   (fix deform remap v) included */

void FixAggJKRStats::prepare_continuation()
{
  double **v = atom->v, **omega = atom->omega;
  for (int i = 0; i < atom->nlocal; i++) {
    bool same = true;
    for (int k = 0; k < 3; k++) {
      same = same && v[i][k] == end_velocities[i][k];
      if (atom->omega_flag) same = same && omega[i][k] == end_velocities[i][3 + k];
    }
    if (!same) copy_velocity(atom, i, force_velocities);
  }
  AggJKRCompat::forward_comm_fix(comm, this);
  prepared = true;
}

void FixAggJKRStats::use_force_velocities()
{
  if (!prepared) prepare_continuation();
  // the kept arrays stand in for atom->v and atom->omega, laid out alike
  // (contiguous rows): copies of the rows, not a pointer swap, so that
  // nothing holding atom->v's address sees a stale array
  const int nall = atom->nlocal + atom->nghost;
  memory->create(saved_v, nall > 0 ? nall : 1, 3, "aggjkr/stats:saved_v");
  memory->create(saved_omega, nall > 0 ? nall : 1, 3, "aggjkr/stats:saved_omega");
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < 3; k++) {
      saved_v[i][k] = atom->v[i][k];
      atom->v[i][k] = force_velocities[i][k];
      if (atom->omega_flag) {
        saved_omega[i][k] = atom->omega[i][k];
        atom->omega[i][k] = force_velocities[i][3 + k];
      }
    }
}

void FixAggJKRStats::release_force_velocities()
{
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < 3; k++) {
      atom->v[i][k] = saved_v[i][k];
      if (atom->omega_flag) atom->omega[i][k] = saved_omega[i][k];
    }
  memory->destroy(saved_v);
  memory->destroy(saved_omega);
}

int FixAggJKRStats::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/,
                                      int * /*pbc*/)
{
  int m = 0;
  for (int i = 0; i < n; i++) {
    const int j = list[i];
    for (int k = 0; k < 3; k++) buf[m++] = force_velocities[j][k] - atom->v[j][k];
    for (int k = 0; k < 3; k++)
      buf[m++] = force_velocities[j][3 + k] - (atom->omega_flag ? atom->omega[j][k] : 0.0);
  }
  return m;
}

void FixAggJKRStats::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    for (int k = 0; k < 3; k++) force_velocities[i][k] = atom->v[i][k] + buf[m++];
    for (int k = 0; k < 3; k++)
      force_velocities[i][3 + k] = (atom->omega_flag ? atom->omega[i][k] : 0.0) + buf[m++];
  }
}

double FixAggJKRStats::memory_usage()
{
  return (double) atom->nmax * (1 + 2 * VELOCITIES) * sizeof(double);
}

int FixAggJKRStats::setmask()
{
  return 0;
}

/* Global restart data: the format tag FORMAT_2 - NTOTALS, the step of
   the kept force velocities, then the totals. Format 1 has the tag
   -NTOTALS, format 0 no tag (its first value, a total, is >= 0): both are
   refused by name. */

static constexpr double FORMAT_2 = -1002.0;

void FixAggJKRStats::write_restart(FILE *fp)
{
  const double head[2] = {FORMAT_2 - NTOTALS, (double) force_step};
  AggJKR::write_summed(fp, world, comm->me, head, 2, totals, NTOTALS);
}

void FixAggJKRStats::restart(char *buf)
{
  double first;
  memcpy(&first, buf, sizeof(double));
  if (first != FORMAT_2 - NTOTALS) {
    const int format = first <= FORMAT_2 ? 2 : (first < 0.0 ? 1 : 0);
    error->all(FLERR,
               "Pair aggjkr: the restart file holds its running totals in format {} (tag {}), "
               "this build reads format 2 with {} totals (tag {}) only: resume the run with "
               "the USER-AGGJKR version that wrote the file, or start anew from a data file "
               "(write_data with that version)",
               format, first, (int) NTOTALS, FORMAT_2 - NTOTALS);
  }
  double head[2];
  AggJKR::read_summed(buf, comm->me, head, 2, totals, NTOTALS);
  force_step = (bigint) head[1];
  carried = true;
}
