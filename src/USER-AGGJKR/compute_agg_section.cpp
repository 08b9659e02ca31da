/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR package for LAMMPS
------------------------------------------------------------------------- */

#include "aggjkr_args.h"
#include "compute_agg_section.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "fix_wall_aggjkr.h"
#include "memory.h"
#include "update.h"
#include "utils.h"

#include <cmath>

using namespace LAMMPS_NS;

ComputeAggSection::ComputeAggSection(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), wall(nullptr), local(nullptr)
{
  if (narg != 5)
    error->all(FLERR, "Illegal compute agg/section command: got '{}'; use 'compute ID group "
               "agg/section WALL_FIX_ID N'", AggJKR::args_text(narg, arg, 3));
  wall_id = arg[3];
  nbins = utils::inumeric(FLERR, arg[4], false, lmp);
  if (nbins < 1) error->all(FLERR, "Compute agg/section needs N >= 1 heights, got {}", nbins);
  if (!atom->radius_flag) error->all(FLERR, "Compute agg/section needs atom radii (atom_style sphere)");
  array_flag = 1;
  size_array_rows = nbins;
  size_array_cols = 2;
  extarray = 0;
  memory->create(array, nbins, 2, "agg/section:array");
  local = new double[nbins];
}

ComputeAggSection::~ComputeAggSection()
{
  memory->destroy(array);
  delete[] local;
}

void ComputeAggSection::init()
{
  wall = FixWallAggJKR::find(lmp, wall_id, "Compute agg/section");
}

/* row k: height z_k at the middle of the k-th of n equal slices of the gap,
   and the cross-section sum of the grains cut by the plane z = z_k */

void ComputeAggSection::compute_array()
{
  invoked_array = update->ntimestep;
  const double zlo = wall->bottom_now(), ztop = wall->top_now();
  const double dz = (ztop - zlo) / nbins;
  for (int k = 0; k < nbins; k++) local[k] = 0.0;
  double **x = atom->x;
  const double *radius = atom->radius;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double r = radius[i], z = x[i][2];
    const int k0 = std::max(0, (int) std::floor((z - r - zlo) / dz - 0.5));
    const int k1 = std::min(nbins - 1, (int) std::ceil((z + r - zlo) / dz - 0.5));
    for (int k = k0; k <= k1; k++) {
      const double h = zlo + (k + 0.5) * dz - z;
      const double a = r * r - h * h;
      if (a > 0.0) local[k] += M_PI * a;
    }
  }
  double *all = new double[nbins];
  MPI_Allreduce(local, all, nbins, MPI_DOUBLE, MPI_SUM, world);
  const double area = domain->xprd * domain->yprd;
  for (int k = 0; k < nbins; k++) {
    array[k][0] = zlo + (k + 0.5) * dz;
    array[k][1] = all[k] / area;
  }
  delete[] all;
}
