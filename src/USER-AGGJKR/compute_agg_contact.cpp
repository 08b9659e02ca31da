/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR package for LAMMPS
------------------------------------------------------------------------- */

#include "compute_agg_contact.h"

#include "aggjkr_aggregates.h"
#include "aggjkr_compat.h"
#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "pair_aggjkr.h"
#include "update.h"
#include "utils.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

using namespace LAMMPS_NS;

static constexpr double RAD2DEG = 180.0 / M_PI;

/* compute ID group agg/contact CHUNK_ID R_AGG [bins N] [dmax D] [forces yes|no] */

ComputeAggContact::ComputeAggContact(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), centres(nullptr), pair(nullptr), nbins(9), forces(false),
    ghosts_checked(false), friction_warned(false), stale_warned(false),
    stress_sum(0.0), outside_pairs(0.0), nlocal_rows(0)
{
  const std::string usage =
      "use 'compute ID group agg/contact CHUNK_ID R_AGG [bins N] [dmax D] [forces yes|no]'";
  if (narg < 5) error->all(FLERR, "Illegal compute agg/contact command: " + usage);
  centres = new AggregateCentres(lmp, arg[3], "agg/contact");
  r_agg = utils::numeric(FLERR, arg[4], false, lmp);
  if (r_agg <= 0.0)
    error->all(FLERR, "Compute agg/contact: aggregate radius R_AGG = {} must be > 0", r_agg);
  dmax = 0.25 * r_agg;
  for (int iarg = 5; iarg < narg; iarg += 2) {
    if (iarg + 1 >= narg) error->all(FLERR, "Compute agg/contact: {} needs a value", arg[iarg]);
    if (strcmp(arg[iarg], "bins") == 0) {
      nbins = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (nbins < 1) error->all(FLERR, "Compute agg/contact: bins = {} must be >= 1", nbins);
    } else if (strcmp(arg[iarg], "dmax") == 0) {
      dmax = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(dmax > 0.0)) error->all(FLERR, "Compute agg/contact: dmax = {} must be > 0", dmax);
    } else if (strcmp(arg[iarg], "forces") == 0) {
      forces = AggJKRCompat::yes_no(error, "Compute agg/contact forces", iarg, narg, arg, usage);
    } else
      error->all(FLERR, "Unknown compute agg/contact keyword '{}': use bins, dmax or forces",
                 arg[iarg]);
  }
  vector_flag = 1;
  // with forces: the steps it is invoked on are announced to it, and the
  // pair keeps its force velocities there
  timeflag = forces ? 1 : 0;
  size_vector = forces ? 5 : 3;
  extvector = 0;
  array_flag = 1;
  size_array_rows = nbins;
  size_array_cols = 6;
  extarray = 0;
  local_flag = 1;
  size_local_cols = forces ? 9 : 5;
  size_local_rows = 0;
  vector = new double[size_vector];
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
  ghosts_checked = false;
  if (!forces) return;
  pair = PairAggJKR::instance(lmp, "Compute agg/contact forces yes");
  if (!pair)
    error->all(FLERR,
               "Compute agg/contact forces yes sums the grain contacts of pair_style aggjkr, "
               "which is not defined (or is one of several under pair_style hybrid: give "
               "the aggregates one aggjkr instance)");
  pair->request_force_velocities(this);
  // once per compute: a deck's every run would repeat it
  if (pair->frictional() && !friction_warned && comm->me == 0) {
    friction_warned = true;
    error->warning(FLERR,
                   "Compute agg/contact forces yes sums the normal (JKR and damping) forces "
                   "of the grain contacts; the sliding springs of 'tangential wada' are left "
                   "out of the aggregate forces and the stress");
  }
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
      pairs.push_back({i + 1, j + 1, d, 2.0 * r_agg - d, theta, {0.0, 0.0, 0.0}, 0.0});
    }
  }
  if (forces) sum_forces();
}

/* The force each aggregate pair transmits: the normal forces of the grain
   contacts whose grains lie in different aggregates (pair aggjkr's law at
   this step's positions and velocities), summed per pair of aggregates
   over all ranks; and sum F_z l_z over all such pairs, l the branch vector
   between the centres (minimum image), whose quotient by the volume is
   the Love-Weber contact stress sigma_zz (compressive positive). */

void ComputeAggContact::sum_forces()
{
  pair->check_contact_flags("Compute agg/contact forces yes");
  if (!pair->force_velocities_current() && !stale_warned && comm->me == 0) {
    stale_warned = true;
    error->warning(FLERR,
                   "Compute agg/contact forces yes is evaluated at step {}, a step that was not "
                   "announced to it (e.g. a variable used between runs): the grains' velocities "
                   "are no longer those the forces used, so the damping part of the forces "
                   "differs from what the pair applied. Use it in thermo, dumps or fix ave/* "
                   "during a run, or after 'run 0'",
                   update->ntimestep);
  }
  if (!ghosts_checked) {
    check_ghost_molecules(lmp, "Compute agg/contact forces yes");
    ghosts_checked = true;
  }

  // aggregate (chunk) of each molecule ID, known on every rank: ghosts have
  // molecule IDs, not chunk indices
  const tagint *mol = atom->molecule;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  tagint molmax = 0, molmax_all = 0;
  for (int i = 0; i < nall; i++) molmax = std::max(molmax, mol[i]);
  MPI_Allreduce(&molmax, &molmax_all, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  std::vector<int> chunk_of(molmax_all + 1, 0), chunk_all(molmax_all + 1, 0);
  for (int i = 0; i < nlocal; i++)
    if (centres->ichunk[i] > 0) chunk_of[mol[i]] = centres->ichunk[i];
  MPI_Allreduce(chunk_of.data(), chunk_all.data(), molmax_all + 1, MPI_INT, MPI_MAX, world);

  const int n = centres->nchunk;
  std::unordered_map<long, int> row;
  for (int k = 0; k < (int) pairs.size(); k++) row[(long) pairs[k].i * (n + 1) + pairs[k].j] = k;
  // per listed pair 3 force components; then the stress sum; then a flag
  // per aggregate pair found touching outside the list (dense only if used)
  std::vector<double> local(3 * pairs.size() + 1, 0.0);
  std::unordered_map<long, double> outside;
  const double *c = centres->com.data();
  const int newton_pair = force->newton_pair;
  double **x = atom->x;
  const int *mask = atom->mask;
  pair->for_each_contact([&](int i, int j) {
    if (!(mask[i] & groupbit) || !(mask[j] & groupbit) || mol[i] == mol[j]) return;
    const int ai = chunk_all[mol[i]], aj = chunk_all[mol[j]];
    if (ai <= 0 || aj <= 0) return;
    // with newton off a pair with a ghost is in both owners' lists
    const double share = (newton_pair || j < nlocal) ? 1.0 : 0.5;
    const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
    const double fpair = share * pair->contact_fpair(i, j, dx, dy, dz);
    // force on aggregate lo from aggregate hi
    const int lo = ai < aj ? ai : aj, hi = ai < aj ? aj : ai;
    const double sign = (ai == lo) ? 1.0 : -1.0;
    const double f[3] = {sign * fpair * dx, sign * fpair * dy, sign * fpair * dz};
    // branch vector from hi's centre to lo's
    double l[3];
    for (int d = 0; d < 3; d++) l[d] = c[3 * (lo - 1) + d] - c[3 * (hi - 1) + d];
    domain->minimum_image(l[0], l[1], l[2]);
    local.back() += f[2] * l[2];
    const long key = (long) lo * (n + 1) + hi;
    auto it = row.find(key);
    if (it == row.end()) {
      outside[key] = 1.0;
      return;
    }
    for (int d = 0; d < 3; d++) local[3 * it->second + d] += f[d];
  });
  std::vector<double> all(local.size(), 0.0);
  MPI_Allreduce(local.data(), all.data(), (int) local.size(), MPI_DOUBLE, MPI_SUM, world);
  for (int k = 0; k < (int) pairs.size(); k++) {
    Pair &p = pairs[k];
    double u[3];
    for (int d = 0; d < 3; d++) u[d] = c[3 * (p.i - 1) + d] - c[3 * (p.j - 1) + d];
    domain->minimum_image(u[0], u[1], u[2]);
    for (int d = 0; d < 3; d++) p.f[d] = all[3 * k + d];
    p.fn = p.d > 0.0 ? (p.f[0] * u[0] + p.f[1] * u[1] + p.f[2] * u[2]) / p.d : 0.0;
  }
  stress_sum = all.back();
  // aggregate pairs in grain contact but farther apart than 2 r_agg: the
  // same pair may be found on several ranks, so count distinct keys
  std::vector<long> keys;
  for (const auto &kv : outside) keys.push_back(kv.first);
  int nk = (int) keys.size();
  std::vector<int> counts(comm->nprocs), displs(comm->nprocs, 0);
  MPI_Allgather(&nk, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  int total = 0;
  for (int r = 0; r < comm->nprocs; r++) {
    displs[r] = total;
    total += counts[r];
  }
  std::vector<long> every(total > 0 ? total : 1);
  MPI_Allgatherv(keys.data(), nk, MPI_LONG, every.data(), counts.data(), displs.data(), MPI_LONG,
                 world);
  std::sort(every.begin(), every.begin() + total);
  outside_pairs = (double) (std::unique(every.begin(), every.begin() + total) - every.begin());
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
  if (forces) {
    vector[3] = stress_sum;
    vector[4] = outside_pairs;
  }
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
   aggregate I, aggregate J, d_agg, delta_agg, angle to z (degrees); with
   forces yes the force on I from J (x, y, z) and its component along the
   line from J's centre to I's (positive: the pair pushes apart) */

void ComputeAggContact::compute_local()
{
  invoked_local = update->ntimestep;
  find_contacts();
  const int rows = comm->me == 0 ? (int) pairs.size() : 0;
  if (rows > nlocal_rows || !array_local) {
    memory->destroy(array_local);
    nlocal_rows = rows > 0 ? rows : 1;
    memory->create(array_local, nlocal_rows, size_local_cols, "agg/contact:array_local");
  }
  for (int k = 0; k < rows; k++) {
    array_local[k][0] = pairs[k].i;
    array_local[k][1] = pairs[k].j;
    array_local[k][2] = pairs[k].d;
    array_local[k][3] = pairs[k].delta;
    array_local[k][4] = pairs[k].theta * RAD2DEG;
    if (forces) {
      for (int d = 0; d < 3; d++) array_local[k][5 + d] = pairs[k].f[d];
      array_local[k][8] = pairs[k].fn;
    }
  }
  size_local_rows = rows;
}

double ComputeAggContact::memory_usage()
{
  return (double) pairs.capacity() * sizeof(Pair) +
      (double) nlocal_rows * size_local_cols * sizeof(double);
}
