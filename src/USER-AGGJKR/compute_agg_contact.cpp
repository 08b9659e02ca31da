/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR package for LAMMPS
------------------------------------------------------------------------- */

#include "compute_agg_contact.h"

#include "aggjkr_aggregates.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "memory.h"
#include "update.h"
#include "utils.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

static constexpr double RAD2DEG = 180.0 / M_PI;

/* compute ID group agg/contact CHUNK_ID R_AGG [bins N] [dmax D] */

ComputeAggContact::ComputeAggContact(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), centres(nullptr), nbins(9), nlocal_rows(0)
{
  if (narg < 5)
    error->all(FLERR, "Illegal compute agg/contact command: use 'compute ID group agg/contact "
               "CHUNK_ID R_AGG [bins N] [dmax D]'");
  centres = new AggregateCentres(lmp, arg[3], "agg/contact");
  r_agg = utils::numeric(FLERR, arg[4], false, lmp);
  if (r_agg <= 0.0)
    error->all(FLERR, "Compute agg/contact: aggregate radius R_AGG = {} must be > 0", r_agg);
  dmax = 0.25 * r_agg;
  for (int iarg = 5; iarg < narg; iarg += 2) {
    if (iarg + 1 >= narg) error->all(FLERR, "Compute agg/contact: {} needs a value", arg[iarg]);
    if (strcmp(arg[iarg], "bins") == 0) {
      nbins = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (nbins < 1) error->all(FLERR, "Compute agg/contact: bins must be >= 1");
    } else if (strcmp(arg[iarg], "dmax") == 0) {
      dmax = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (dmax <= 0.0) error->all(FLERR, "Compute agg/contact: dmax must be > 0");
    } else
      error->all(FLERR, "Unknown compute agg/contact keyword '{}': use bins or dmax", arg[iarg]);
  }
  vector_flag = 1;
  size_vector = 3;
  extvector = 0;
  array_flag = 1;
  size_array_rows = nbins;
  size_array_cols = 6;
  extarray = 0;
  local_flag = 1;
  size_local_cols = 5;
  size_local_rows = 0;
  vector = new double[3];
  memory->create(array, nbins, 6, "agg/contact:array");
  array_local = nullptr;
}

ComputeAggContact::~ComputeAggContact()
{
  delete centres;
  delete[] vector;
  memory->destroy(array);
  memory->destroy(array_local);
}

void ComputeAggContact::init()
{
  centres->init();
}

/* pairs of aggregates whose centres lie within 2 r_agg (the domain's
   minimum image: periodic dimensions, tilted boxes); every rank finds the
   same list. Found afresh
   at every call: a second 'run 0' at the same step may see moved atoms. */

void ComputeAggContact::find_contacts()
{
  const int n = centres->compute(groupbit);
  const double *c = centres->com.data();
  pairs.clear();
  for (int i = 0; i < n; i++) {
    if (centres->mass[i] <= 0.0) continue;
    for (int j = i + 1; j < n; j++) {
      if (centres->mass[j] <= 0.0) continue;
      double d3[3];
      for (int k = 0; k < 3; k++) d3[k] = c[3 * j + k] - c[3 * i + k];
      // centres lie in the box, so one image shift suffices (triclinic too)
      domain->minimum_image(d3[0], d3[1], d3[2]);
      const double d = std::sqrt(d3[0] * d3[0] + d3[1] * d3[1] + d3[2] * d3[2]);
      if (d > 2.0 * r_agg) continue;
      // angle of the contact direction to the z axis, folded into [0, 90] deg
      const double theta = d > 0.0 ? std::acos(std::fabs(d3[2]) / d) : 0.0;
      pairs.push_back({i + 1, j + 1, d, 2.0 * r_agg - d, theta});
    }
  }
}

void ComputeAggContact::compute_vector()
{
  invoked_vector = update->ntimestep;
  find_contacts();
  int nagg = 0;
  for (double m : centres->mass) nagg += (m > 0.0);
  double sum = 0.0;
  for (const auto &p : pairs) sum += p.delta;
  const double nc = (double) pairs.size();
  vector[0] = nc;
  vector[1] = nagg ? 2.0 * nc / nagg : 0.0;
  vector[2] = nc > 0 ? sum / nc : 0.0;
}

/* rows: angle bins of 90/N degrees (fraction of contacts, and the isotropic
   expectation cos(theta1) - cos(theta2)); delta_agg grid to dmax with the
   cumulative fraction of contacts at or below each value */

void ComputeAggContact::compute_array()
{
  invoked_array = update->ntimestep;
  find_contacts();
  const double nc = (double) pairs.size();
  for (int k = 0; k < nbins; k++) {
    const double t1 = 0.5 * M_PI * k / nbins, t2 = 0.5 * M_PI * (k + 1) / nbins;
    const double dk = dmax * (k + 1) / nbins;
    double in_bin = 0.0, below = 0.0;
    for (const auto &p : pairs) {
      if (p.theta >= t1 && (p.theta < t2 || (k == nbins - 1 && p.theta <= t2))) in_bin += 1.0;
      if (p.delta <= dk) below += 1.0;
    }
    array[k][0] = t1 * RAD2DEG;
    array[k][1] = t2 * RAD2DEG;
    array[k][2] = nc > 0 ? in_bin / nc : 0.0;
    array[k][3] = std::cos(t1) - std::cos(t2);
    array[k][4] = dk;
    array[k][5] = nc > 0 ? below / nc : 0.0;
  }
}

/* the contact list, held by rank 0 only so dump local writes it once:
   aggregate I, aggregate J, d_agg, delta_agg, angle to z (degrees) */

void ComputeAggContact::compute_local()
{
  invoked_local = update->ntimestep;
  find_contacts();
  const int rows = comm->me == 0 ? (int) pairs.size() : 0;
  if (rows > nlocal_rows || !array_local) {
    memory->destroy(array_local);
    nlocal_rows = rows > 0 ? rows : 1;
    memory->create(array_local, nlocal_rows, 5, "agg/contact:array_local");
  }
  for (int k = 0; k < rows; k++) {
    array_local[k][0] = pairs[k].i;
    array_local[k][1] = pairs[k].j;
    array_local[k][2] = pairs[k].d;
    array_local[k][3] = pairs[k].delta;
    array_local[k][4] = pairs[k].theta * RAD2DEG;
  }
  size_local_rows = rows;
}

double ComputeAggContact::memory_usage()
{
  return (double) pairs.capacity() * sizeof(Pair) + (double) nlocal_rows * 5 * sizeof(double);
}
