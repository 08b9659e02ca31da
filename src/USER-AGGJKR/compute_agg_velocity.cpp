/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR package for LAMMPS
------------------------------------------------------------------------- */

#include "compute_agg_velocity.h"

#include "aggjkr_aggregates.h"
#include "atom.h"
#include "error.h"
#include "fix_wall_aggjkr.h"
#include "memory.h"
#include "update.h"
#include "utils.h"

#include <cmath>
#include <vector>

using namespace LAMMPS_NS;

/* compute ID group agg/velocity CHUNK_ID WALL_FIX_ID R_AGG */

ComputeAggVelocity::ComputeAggVelocity(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), centres(nullptr), wall(nullptr), maxrows(0)
{
  if (narg != 6)
    error->all(FLERR, "Illegal compute agg/velocity command: use 'compute ID group agg/velocity "
               "CHUNK_ID WALL_FIX_ID R_AGG'");
  centres = new AggregateCentres(lmp, arg[3], "agg/velocity");
  wall_id = arg[4];
  r_agg = utils::numeric(FLERR, arg[5], false, lmp);
  if (r_agg <= 0.0)
    error->all(FLERR, "Compute agg/velocity: aggregate radius R_AGG = {} must be > 0", r_agg);
  vector_flag = 1;
  size_vector = 3;
  extvector = 0;
  array_flag = 1;
  size_array_cols = 2;
  size_array_rows = 0;
  size_array_rows_variable = 1;
  extarray = 0;
  vector = new double[3];
  array = nullptr;
}

ComputeAggVelocity::~ComputeAggVelocity()
{
  delete centres;
  delete[] vector;
  memory->destroy(array);
}

void ComputeAggVelocity::init()
{
  centres->init();
  wall = FixWallAggJKR::find(lmp, wall_id, "Compute agg/velocity");
}

void ComputeAggVelocity::evaluate()
{
  const int n = centres->compute(groupbit);
  const int *ichunk = centres->ichunk;

  // K_rot per aggregate: kinetic energy about the aggregate's own motion
  std::vector<double> local(n, 0.0), krot(n, 0.0);
  double **v = atom->v;
  const double *rmass = atom->rmass;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit) || ichunk[i] <= 0) continue;
    const int c = ichunk[i] - 1;
    const double m = rmass ? rmass[i] : atom->mass[atom->type[i]];
    double du2 = 0.0;
    for (int d = 0; d < 3; d++) {
      const double du = v[i][d] - centres->vcm[3 * c + d];
      du2 += du * du;
    }
    local[c] += 0.5 * m * du2;
  }
  MPI_Allreduce(local.data(), krot.data(), n, MPI_DOUBLE, MPI_SUM, world);

  if (n > maxrows) {
    memory->destroy(array);
    maxrows = n;
    memory->create(array, maxrows, 2, "agg/velocity:array");
  }
  size_array_rows = n;
  const double zlo = wall->bottom_now();
  const double Lz = wall->top_now() - zlo;
  const double vwall = wall->wall_speed_now();
  double sum_tra = 0.0, sum_rot = 0.0;
  int nagg = 0;
  for (int c = 0; c < n; c++) {
    array[c][0] = array[c][1] = 0.0;
    if (centres->mass[c] <= 0.0) continue;
    const double *vc = &centres->vcm[3 * c];
    const double vref_z = -(centres->com[3 * c + 2] - zlo) * vwall / Lz;
    const double vtra =
        std::sqrt(vc[0] * vc[0] + vc[1] * vc[1] + (vc[2] - vref_z) * (vc[2] - vref_z));
    const double inertia = 0.4 * centres->mass[c] * r_agg * r_agg;
    const double vrot = r_agg * std::sqrt(krot[c] / (0.5 * inertia));
    array[c][0] = vtra;
    array[c][1] = vrot;
    sum_tra += vtra * vtra;
    sum_rot += vrot * vrot;
    nagg++;
  }
  vector[0] = nagg ? std::sqrt(sum_tra / nagg) : 0.0;
  vector[1] = nagg ? std::sqrt(sum_rot / nagg) : 0.0;
  const double tau = wall->squeeze_tau();
  vector[2] = tau > 0.0 ? 2.0 * M_PI * r_agg / tau : 0.0;
}

void ComputeAggVelocity::compute_vector()
{
  invoked_vector = update->ntimestep;
  evaluate();
}

void ComputeAggVelocity::compute_array()
{
  invoked_array = update->ntimestep;
  evaluate();
}
