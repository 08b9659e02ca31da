/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR package for LAMMPS
------------------------------------------------------------------------- */

#include "compute_agg_coordination.h"

#include "aggjkr_aggregates.h"
#include "aggjkr_compat.h"
#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "pair_aggjkr.h"
#include "update.h"
#include "utils.h"

using namespace LAMMPS_NS;

ComputeAggCoordination::ComputeAggCoordination(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pair(nullptr), nmax(0), z(nullptr), ghosts_checked(false)
{
  if (narg != 3) error->all(FLERR, "Illegal compute agg/coordination command: it takes no arguments");
  if (!atom->molecule_flag)
    error->all(FLERR,
               "Compute agg/coordination needs molecule IDs (aggregate membership) for <Z_agg>: "
               "read the data file with 'fix ID all property/atom mol ghost yes' and 'read_data ... "
               "fix ID NULL Molecules', or use a molecular atom style");
  vector_flag = 1;
  size_vector = 3;
  extvector = 0;
  peratom_flag = 1;
  size_peratom_cols = 0;
  comm_reverse = 2;
  vector = new double[size_vector];
}

ComputeAggCoordination::~ComputeAggCoordination()
{
  memory->destroy(z);
  memory->destroy(vector_atom);
  delete[] vector;
}

void ComputeAggCoordination::init()
{
  // <Z_agg> compares the molecule IDs of contacts whose partner is a
  // ghost: checked once per run, at the first count (ghosts exist then)
  ghosts_checked = false;
  pair = PairAggJKR::instance(lmp, "Compute agg/coordination");
  if (!pair)
    error->all(FLERR,
               "Compute agg/coordination counts the contacts of pair_style aggjkr; define it first");
}

/* count each contact for both grains; ghosts' counts go back to their owners */

void ComputeAggCoordination::count()
{
  const int nall = atom->nlocal + atom->nghost;
  if (nall > nmax) {
    nmax = atom->nmax;
    memory->destroy(z);
    memory->destroy(vector_atom);
    memory->create(z, nmax, 2, "agg/coordination:z");
    memory->create(vector_atom, nmax, "agg/coordination:vector_atom");
  }
  for (int i = 0; i < nall; i++) z[i][0] = z[i][1] = 0.0;

  pair->check_contact_flags("Compute agg/coordination");
  if (!ghosts_checked) {
    check_ghost_molecules(lmp, "Compute agg/coordination");
    ghosts_checked = true;
  }
  const tagint *mol = atom->molecule;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  pair->for_each_contact([&](int i, int j) {
    const double same = (mol[i] == mol[j]) ? 1.0 : 0.0;
    z[i][0] += 1.0;
    z[i][1] += same;
    if (newton_pair || j < nlocal) {
      z[j][0] += 1.0;
      z[j][1] += same;
    }
  });
  if (newton_pair) AggJKRCompat::reverse_comm_compute(comm, this);
}

void ComputeAggCoordination::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  count();
  for (int i = 0; i < atom->nlocal; i++)
    vector_atom[i] = (atom->mask[i] & groupbit) ? z[i][0] : 0.0;
}

void ComputeAggCoordination::compute_vector()
{
  invoked_vector = update->ntimestep;
  count();
  double local[3] = {0.0, 0.0, 0.0}, all[3];
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    local[0] += z[i][0];
    local[1] += z[i][1];
    local[2] += 1.0;
  }
  MPI_Allreduce(local, all, 3, MPI_DOUBLE, MPI_SUM, world);
  vector[0] = all[2] > 0 ? all[0] / all[2] : 0.0;
  vector[1] = all[2] > 0 ? all[1] / all[2] : 0.0;
  vector[2] = all[2];
}

int ComputeAggCoordination::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    buf[m++] = z[i][0];
    buf[m++] = z[i][1];
  }
  return m;
}

void ComputeAggCoordination::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; k++) {
    z[list[k]][0] += buf[m++];
    z[list[k]][1] += buf[m++];
  }
}

double ComputeAggCoordination::memory_usage()
{
  return (double) nmax * 3 * sizeof(double);
}
