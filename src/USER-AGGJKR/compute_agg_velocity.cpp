/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR package for LAMMPS
------------------------------------------------------------------------- */

#include "aggjkr_args.h"
#include "compute_agg_velocity.h"

#include "aggjkr_aggregates.h"
#include "atom.h"
#include "domain.h"
#include "error.h"
#include "fix_wall_aggjkr.h"
#include "math_extra.h"
#include "memory.h"
#include "update.h"
#include "utils.h"

#include <cmath>
#include <vector>

using namespace LAMMPS_NS;

/* L . I^-1 L / 2 for the angular momentum L and the symmetric inertia
   tensor I (xx yy zz xy xz yz); 0 for a tensor without an inverse (an
   aggregate of one grain, or grains on a line), which MathExtra::invert3
   would divide by a zero determinant */

static double rigid_rotation_energy(const double *L, const double *I)
{
  const double m[3][3] = {{I[0], I[3], I[4]}, {I[3], I[1], I[5]}, {I[4], I[5], I[2]}};
  if (!(MathExtra::det3(m) > 1e-12 * I[0] * I[1] * I[2])) return 0.0;
  double inverse[3][3], w[3];
  MathExtra::invert3(m, inverse);
  MathExtra::matvec(inverse, L, w);
  return 0.5 * MathExtra::dot3(w, L);
}

/* compute ID group agg/velocity CHUNK_ID WALL_FIX_ID R_AGG */

ComputeAggVelocity::ComputeAggVelocity(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), centres(nullptr), wall(nullptr), maxrows(0)
{
  if (narg != 6)
    error->all(FLERR, "Illegal compute agg/velocity command: got '{}'; use 'compute ID group "
               "agg/velocity CHUNK_ID WALL_FIX_ID R_AGG'", AggJKR::args_text(narg, arg, 3));
  centres = new AggregateCentres(lmp, arg[3], "agg/velocity");
  wall_id = arg[4];
  r_agg = utils::numeric(FLERR, arg[5], false, lmp);
  if (r_agg <= 0.0)
    error->all(FLERR, "Compute agg/velocity: aggregate radius R_AGG = {} must be > 0", r_agg);
  vector_flag = 1;
  size_vector = 4;
  extvector = 0;
  array_flag = 1;
  size_array_cols = 3;
  size_array_rows = 0;
  size_array_rows_variable = 1;
  extarray = 0;
  vector = new double[4];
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

  // per aggregate: K_rot, the kinetic energy about the aggregate's own
  // motion (the paper's, vibration included); the angular momentum L and
  // the inertia tensor about the centre, whose rigid-body part
  // K_rigid = L . I^-1 L / 2 leaves the grains' vibration out
  constexpr int NS = 10;    // K_rot, L (3), I (xx yy zz xy xz yz)
  std::vector<double> local(NS * n, 0.0), sums(NS * n, 0.0);
  double **x = atom->x;
  double **v = atom->v;
  const double *rmass = atom->rmass;
  const imageint *image = atom->image;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit) || ichunk[i] <= 0) continue;
    const int c = ichunk[i] - 1;
    const double m = rmass ? rmass[i] : atom->mass[atom->type[i]];
    double u[3], r[3], w[3];
    domain->unmap(x[i], image[i], u);
    for (int d = 0; d < 3; d++) {
      r[d] = u[d] - centres->com[3 * c + d];
      w[d] = v[i][d] - centres->vcm[3 * c + d];
    }
    // the centre was put back into the box: the nearest image of the grain
    domain->minimum_image(r[0], r[1], r[2]);
    double *row = &local[NS * c];
    row[0] += 0.5 * m * (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    row[1] += m * (r[1] * w[2] - r[2] * w[1]);
    row[2] += m * (r[2] * w[0] - r[0] * w[2]);
    row[3] += m * (r[0] * w[1] - r[1] * w[0]);
    const double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    row[4] += m * (r2 - r[0] * r[0]);
    row[5] += m * (r2 - r[1] * r[1]);
    row[6] += m * (r2 - r[2] * r[2]);
    row[7] -= m * r[0] * r[1];
    row[8] -= m * r[0] * r[2];
    row[9] -= m * r[1] * r[2];
  }
  MPI_Allreduce(local.data(), sums.data(), NS * n, MPI_DOUBLE, MPI_SUM, world);

  if (n > maxrows) {
    memory->destroy(array);
    maxrows = n;
    memory->create(array, maxrows, 3, "agg/velocity:array");
  }
  size_array_rows = n;
  const double zlo = wall->bottom_now();
  const double Lz = wall->top_now() - zlo;
  const double vwall = wall->wall_speed_now();
  double sum_tra = 0.0, sum_rot = 0.0, sum_rigid = 0.0;
  int nagg = 0;
  for (int c = 0; c < n; c++) {
    array[c][0] = array[c][1] = array[c][2] = 0.0;
    if (centres->mass[c] <= 0.0) continue;
    const double *vc = &centres->vcm[3 * c];
    const double vref_z = -(centres->com[3 * c + 2] - zlo) * vwall / Lz;
    const double vtra =
        std::sqrt(vc[0] * vc[0] + vc[1] * vc[1] + (vc[2] - vref_z) * (vc[2] - vref_z));
    const double inertia = 0.4 * centres->mass[c] * r_agg * r_agg;
    const double *row = &sums[NS * c];
    const double vrot = r_agg * std::sqrt(row[0] / (0.5 * inertia));
    const double vrigid = r_agg * std::sqrt(rigid_rotation_energy(row + 1, row + 4) /
                                            (0.5 * inertia));
    array[c][0] = vtra;
    array[c][1] = vrot;
    array[c][2] = vrigid;
    sum_tra += vtra * vtra;
    sum_rot += vrot * vrot;
    sum_rigid += vrigid * vrigid;
    nagg++;
  }
  vector[0] = nagg ? std::sqrt(sum_tra / nagg) : 0.0;
  vector[1] = nagg ? std::sqrt(sum_rot / nagg) : 0.0;
  const double tau = wall->squeeze_tau();
  vector[2] = tau > 0.0 ? 2.0 * M_PI * r_agg / tau : 0.0;
  vector[3] = nagg ? std::sqrt(sum_rigid / nagg) : 0.0;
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
