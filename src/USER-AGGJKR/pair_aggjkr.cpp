/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR package for LAMMPS

   pair_style aggjkr: JKR grains with contact hysteresis and damping,
   after Arakawa, Furuichi & Nishiura (hierarchical granular piles);
   optionally the sliding, rolling and twisting springs of Wada et al.
   This file: the style's set-up, its checks and the force loop; the
   coefficients (pair_coeff, mixing, restart and data files) are
   pair_aggjkr_coeff.cpp.
------------------------------------------------------------------------- */

#include "pair_aggjkr.h"

#include "aggjkr_contact_batch.h"
#include "aggjkr_jkr_law.h"
#include "aggjkr_material.h"
#include "aggjkr_tangential_law.h"

#include "aggjkr_compat.h"
#include "aggjkr_cores.h"
#include "aggjkr_kernels.h"
#include "atom.h"
#include "comm.h"
#include "compute.h"
#include "domain.h"
#include "error.h"
#include "fix_aggjkr_stats.h"
#include "fix_dummy.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "output.h"
#include "update.h"
#include "utils.h"

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using namespace LAMMPS_NS;
using AggJKR::Contact;
using AggJKR::OUT_DISSIPATED;
using AggJKR::OUT_FX;
using AggJKR::OUT_FY;
using AggJKR::OUT_FZ;
using AggJKR::OUT_STIFFENING;
using AggJKR::OUT_TIX;
using AggJKR::OUT_TIY;
using AggJKR::OUT_TIZ;
using AggJKR::OUT_TJX;
using AggJKR::OUT_TJY;
using AggJKR::OUT_TJZ;

static const char HISTORY_ID[] = "NEIGH_HISTORY_AGGJKR";
static const char DUMMY_SUFFIX[] = "_DUMMY";
static const char STATS_ID[] = "AGGJKR_STATS";
// values per pair in fix NEIGH_HISTORY besides its contact flag: without
// friction none is needed, but 29Sep2021 fails with zero ("Neighbor
// history overflow"); with friction the tangential springs
static constexpr int HISTORY_VALUES = 1;
static constexpr double BIG = 1.0e300;
// the timestep warning: fewer steps than this per equilibrium contact period
static constexpr double STEPS_PER_PERIOD = 50.0;

// the springs' constants of a contact whose normal constants are c: the
// stored ones where the types' radii are fixed, else derived from c
inline AggJKR::Tangential PairAggJKR::contact_tangential(int itype, int jtype, const Contact &c,
                                                         double radi, double radj) const
{
  return fixed_flag[itype][jtype] ? fixed_tangential[itype][jtype]
                                  : tangential_of(itype, jtype, c, radi, radj);
}

/* ---------------------------------------------------------------------- */

PairAggJKR::PairAggJKR(LAMMPS *lmp) : Pair(lmp)
{
  single_enable = 1;
  no_virial_fdotr_compute = 1;
  restartinfo = 1;
  writedata = 1;
  // contacts persist beyond touch (down to delta_c < 0): fix NEIGH_HISTORY
  // must keep the state of pairs that no longer overlap geometrically
  beyond_contact = 1;

  nextra = NSTATS;
  pvector = new double[NSTATS];
  for (int k = 0; k < NSTATS; k++) pvector[k] = 0.0;
  single_extra = 5;
  svector = new double[single_extra];

  pairmat = nullptr;
  estar = gamma_ij = damping_ij = gstar = gtwist = nu_ij = roll_crit_ij = nullptr;
  explicit_coeff = fixed_flag = nullptr;
  fixed_contact = nullptr;
  fixed_tangential = nullptr;
  uniform_type = 0;
  check_cores = false;
  tangential = TANGENTIAL_NONE;
  restart_tangential = -1;
  history_values = 0;
  type_rmin = type_rmax = type_mmin = nullptr;
  adapting = inserting = false;
  batch = new ContactBatch;
  velocities_every_step = false;

  // the IDs of the internal fixes: a second aggjkr sub-style of pair_style
  // hybrid gets its own (suffix _2, _3, ...); a single instance keeps the
  // plain IDs, so restart files map back onto them
  std::string suffix;
  for (int n = 2; modify->find_fix(HISTORY_ID + suffix) >= 0 ||
       modify->find_fix(HISTORY_ID + suffix + DUMMY_SUFFIX) >= 0;
       n++)
    suffix = "_" + std::to_string(n);
  id_history = HISTORY_ID + suffix;
  id_stats = STATS_ID + suffix;

  // placeholders keep the fix order of the input script (as pair granular)
  fix_history = nullptr;
  fix_dummy = dynamic_cast<FixDummy *>(
      modify->add_fix(id_history + DUMMY_SUFFIX + " all DUMMY"));
  fix_stats = nullptr;
}

/* ---------------------------------------------------------------------- */

PairAggJKR::~PairAggJKR()
{
  delete[] pvector;
  delete[] svector;
  delete batch;
  for (const std::string &id : {id_history, id_history + DUMMY_SUFFIX, id_stats})
    if (modify->find_fix(id) >= 0) modify->delete_fix(id);

  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->sfree(pairmat[0]);    // the n x n blocks behind the row pointers
    memory->sfree(pairmat);
    memory->sfree(fixed_contact[0]);
    memory->sfree(fixed_tangential[0]);
    memory->sfree(fixed_tangential);
    memory->destroy(estar);
    memory->destroy(gamma_ij);
    memory->destroy(damping_ij);
    memory->destroy(gstar);
    memory->destroy(gtwist);
    memory->destroy(nu_ij);
    memory->destroy(roll_crit_ij);
    memory->destroy(explicit_coeff);
    memory->destroy(fixed_flag);
    memory->sfree(fixed_contact);
    delete[] type_rmin;
    delete[] type_rmax;
    delete[] type_mmin;
  }
}

/* ---------------------------------------------------------------------- */

static const char SETTINGS_USAGE[] =
    "pair_style aggjkr [tangential none|wada] [check_cores yes|no]";

void PairAggJKR::settings(int narg, char **arg)
{
  // every pair_style command starts from the defaults
  check_cores = false;
  tangential = TANGENTIAL_NONE;
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "check_cores") == 0) {
      check_cores = AggJKRCompat::yes_no(error, "check_cores", iarg, narg, arg, SETTINGS_USAGE);
      iarg += 2;
    } else if (strcmp(arg[iarg], "tangential") == 0) {
      if (iarg + 2 > narg)
        error->all(FLERR, "pair_style aggjkr: tangential needs a model: {}", SETTINGS_USAGE);
      if (strcmp(arg[iarg + 1], "none") == 0) tangential = TANGENTIAL_NONE;
      else if (strcmp(arg[iarg + 1], "wada") == 0) tangential = TANGENTIAL_WADA;
      else
        error->all(FLERR,
                   "pair_style aggjkr: unknown tangential model '{}': none (frictionless, the "
                   "default) or wada (sliding, rolling and twisting springs, Wada et al. 2007)",
                   arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR, "Illegal pair_style aggjkr command: unknown keyword '{}': {}", arg[iarg],
                 SETTINGS_USAGE);
    }
  }
}

/* ---------------------------------------------------------------------- */

void PairAggJKR::init_style()
{
  if (!atom->radius_flag || !atom->rmass_flag)
    error->all(FLERR, "Pair style aggjkr needs per-atom radius and mass: use 'atom_style sphere'");
  if (comm->ghost_velocity == 0)
    error->all(FLERR,
               "Pair style aggjkr needs ghost-atom velocities for its damping: add "
               "'comm_modify vel yes' to the input");

  if (frictional()) check_friction_setup();
  AggJKRCompat::request_half_history_list(neighbor, this, instance_me);
  // who re-evaluates contacts after a step: the computes of this run ask
  // in their init (after this); LAMMPS's computes that call single()
  // (pair/local, group/group, stress/mop) do not announce their steps
  velocity_users.clear();
  velocities_every_step = false;
  for (int ic = 0; ic < modify->ncompute; ic++)
    for (const char *style : {"^pair/local", "^group/group", "^stress/mop"})
      if (utils::strmatch(modify->compute[ic]->style, style)) velocities_every_step = true;
  aggjkr_check_threads_and_cores(lmp, "Pair aggjkr", "check_cores yes", check_cores);
#if !AGGJKR_MODERN_LAMMPS
  // 29Sep2021's fix NEIGH_HISTORY clears the special bits of the neighbor
  // list, so a bonded pair that special_bonds keeps in the list (lj 0 but
  // coul not 0) could not be told apart and would interact
  if (atom->molecular)
    for (int k = 1; k <= 3; k++)
      if (force->special_lj[k] == 0.0 && force->special_coul[k] != 0.0)
        error->all(FLERR,
                   "Pair aggjkr cannot exclude bonded pairs with special_bonds lj 0 and coul "
                   "{} on this LAMMPS (its fix NEIGH_HISTORY drops the special bits); set "
                   "coul 0 as well, or use LAMMPS 2Aug2023 or newer",
                   force->special_coul[k]);
#endif

  // the contact-state fix replaces its placeholder so fix order stays put.
  // Never its /omp variant (trysuffix 0): FixNeighHistoryOMP (LAMMPS
  // 4Feb2025) drops, at each neighbor-list build, the state of pairs that
  // no longer overlap (it ignores beyond_contact), i.e. every contact in
  // the attractive band between delta_c and 0. The plain fix runs outside
  // the threaded force loop, so aggjkr/omp can use it as it is.
  if (fix_history == nullptr) {
    // the history of a restart file has the width of the model it was
    // written with, and the fix would misread another width
    if (restart_tangential >= 0 && restart_tangential != tangential)
      error->all(FLERR,
                 "Pair aggjkr: the restart file's contacts were written with tangential {}, "
                 "this input asks for tangential {}; the contact history cannot change model "
                 "at a restart: keep the model of the restart file, or start from a data file "
                 "(where contacts form anew)",
                 restart_tangential == TANGENTIAL_WADA ? "wada" : "none",
                 frictional() ? "wada" : "none");
    const int values = frictional() ? AggJKR::TANGENTIAL_HISTORY : HISTORY_VALUES;
    fix_history = dynamic_cast<FixNeighHistory *>(modify->replace_fix(
        id_history + DUMMY_SUFFIX, id_history + " all NEIGH_HISTORY " + std::to_string(values),
        0));
    fix_history->pair = this;
    fix_dummy = nullptr;
    history_values = values;
  } else {
    int ifix = modify->find_fix(id_history);
    if (ifix < 0) error->all(FLERR, "Pair aggjkr lost its fix {}", id_history);
    fix_history = dynamic_cast<FixNeighHistory *>(modify->fix[ifix]);
    const int values = frictional() ? AggJKR::TANGENTIAL_HISTORY : HISTORY_VALUES;
    if (history_values != values)
      error->all(FLERR,
                 "Pair aggjkr: the tangential model changed between runs (pair_style aggjkr "
                 "tangential ...); the contacts' history cannot change its model: keep the "
                 "model of the first run, or start a new simulation");
  }
  // created here, not in the constructor: read_restart makes the pair before
  // it reads the fixes' global state, which add_fix() hands to the new fix
  int ifix = modify->find_fix(id_stats);
  if (ifix < 0)
    fix_stats = static_cast<FixAggJKRStats *>(modify->add_fix(id_stats + " all AGGJKR_STATS"));
  else
    fix_stats = static_cast<FixAggJKRStats *>(modify->fix[ifix]);

  // per-type radius range and lightest grain: cutoffs, cached constants,
  // and the timestep check
  const int ntypes = atom->ntypes;
  double *rmin = new double[ntypes + 1], *rmax = new double[ntypes + 1];
  double *mmin = new double[ntypes + 1];
  for (int i = 0; i <= ntypes; i++) {
    rmin[i] = mmin[i] = BIG;
    rmax[i] = 0.0;
  }
  tagint bad = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = atom->type[i];
    if (atom->radius[i] <= 0.0) bad = MAX(bad, atom->tag[i]);
    rmin[t] = MIN(rmin[t], atom->radius[i]);
    rmax[t] = MAX(rmax[t], atom->radius[i]);
    mmin[t] = MIN(mmin[t], atom->rmass[i]);
  }
  tagint bad_all;
  MPI_Allreduce(&bad, &bad_all, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  if (bad_all)
    error->all(FLERR,
               "Pair aggjkr: atom {} has radius 0 (a point particle); JKR grains need a "
               "diameter > 0: set it in the data file or with 'set ... diameter'",
               bad_all);
  MPI_Allreduce(rmin, type_rmin, ntypes + 1, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(rmax, type_rmax, ntypes + 1, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(mmin, type_mmin, ntypes + 1, MPI_DOUBLE, MPI_MIN, world);
  delete[] rmin;
  delete[] rmax;
  delete[] mmin;

  // a grain as wide as a periodic box would touch itself (and LAMMPS's
  // communication would build a ghost shell of box lengths / cutoff images
  // per side: atom_style sphere's default diameter of 1 in SI units in a
  // box of micrometres exhausts the memory before any message)
  const double prd[3] = {domain->xprd, domain->yprd, domain->zprd};
  const int periodic[3] = {domain->xperiodic, domain->yperiodic, domain->zperiodic};
  for (int t = 1; t <= ntypes; t++)
    for (int d = 0; d < 3; d++)
      if (explicit_coeff[t][t] && periodic[d] && 2.0 * type_rmax[t] >= prd[d])
        error->all(FLERR,
                   "Pair aggjkr: grains of atom type {} have diameters up to {:.4g}, not less "
                   "than the periodic box length {:.4g} in {}: a grain would touch its own "
                   "periodic image. Set the grains' size (atom_style sphere's default diameter "
                   "is 1 in the current units): 'set group all diameter D' or the data file",
                   t, 2.0 * type_rmax[t], prd[d], "xyz"[d]);

  // Grains that fix pour or fix deposit insert during a run must be covered
  // by the cutoff (their largest radius, as pair granular takes it), and
  // grains that fix adapt resizes make constants cached per type stale:
  // such types get per-contact constants.
  radius_varies.assign(ntypes + 1, 0);
  style_pair.assign((size_t) (ntypes + 1) * (ntypes + 1), 0);
  uniform_type = -1;    // found at the first force evaluation
  adapting = inserting = false;
  for (int ifix = 0; ifix < modify->nfix; ifix++) {
    Fix *fix = modify->fix[ifix];
    if (utils::strmatch(fix->style, "^adapt")) adapting = true;
    if (!utils::strmatch(fix->style, "^pour") && !utils::strmatch(fix->style, "^deposit"))
      continue;
    inserting = true;
    for (int t = 1; t <= ntypes; t++) {
      int itype = t;
      const auto *rad = static_cast<double *>(fix->extract("radius", itype));
      if (rad && *rad > 0.0) {
        type_rmax[t] = MAX(type_rmax[t], *rad);
        radius_varies[t] = 1;
      }
    }
  }
  if (adapting) radius_varies.assign(ntypes + 1, 1);

  // fix NEIGH_HISTORY keys a contact by its partner's atom ID: IDs
  // renumbered since the last run (delete_atoms compress yes, reset_atoms
  // id) would hand contact states to other pairs
  fix_stats->check_ids_unchanged();
}

/* ---------------------------------------------------------------------- */

Contact PairAggJKR::pair_contact(int itype, int jtype, double radi, double radj) const
{
  return AggJKR::make_contact(AggJKR::reduced_radius(radi, radj), estar[itype][jtype],
                              gamma_ij[itype][jtype], damping_ij[itype][jtype]);
}

AggJKR::Tangential PairAggJKR::pair_tangential(int itype, int jtype, double radi,
                                               double radj) const
{
  return tangential_of(itype, jtype, pair_contact(itype, jtype, radi, radj), radi, radj);
}

AggJKR::Tangential PairAggJKR::tangential_of(int itype, int jtype, const Contact &c,
                                             double radi, double radj) const
{
  return AggJKR::make_tangential(c, AggJKR::reduced_radius(radi, radj), gstar[itype][jtype],
                                 gtwist[itype][jtype], nu_ij[itype][jtype],
                                 roll_crit_ij[itype][jtype]);
}

/* ----------------------------------------------------------------------
   tangential wada needs rotating grains: omega and torque per atom, and
   an integrator that turns torques into rotation
------------------------------------------------------------------------- */

void PairAggJKR::check_friction_setup()
{
  if (!atom->omega_flag || !atom->torque_flag)
    error->all(FLERR,
               "Pair aggjkr tangential wada needs per-atom angular velocity and torque: use "
               "'atom_style sphere' (this atom style has no {})",
               atom->omega_flag ? "torque" : "omega");
  bool rotating = false, translating = false;
  for (int ifix = 0; ifix < modify->nfix; ifix++) {
    const Fix *fix = modify->fix[ifix];
    if (!fix->time_integrate) continue;
    if (utils::strmatch(fix->style, "sphere") || utils::strmatch(fix->style, "^rigid") ||
        utils::strmatch(fix->style, "^move"))
      rotating = true;
    else
      translating = true;
  }
  if (translating && !rotating && comm->me == 0)
    error->warning(FLERR,
                   "Pair aggjkr tangential wada: no fix integrates the grains' rotation (fix "
                   "nve is translation only), so the rolling and twisting torques do nothing: "
                   "use fix nve/sphere");
}

/* ----------------------------------------------------------------------
   cutoff covers the largest grains of both types plus the break distance
------------------------------------------------------------------------- */

double PairAggJKR::init_one(int i, int j)
{
  if (setflag[i][j] == 0) {
    if (!explicit_coeff[i][i] || !explicit_coeff[j][j])
      error->all(FLERR, "All pair coeffs are not set: pair aggjkr needs pair_coeff {} {}", i, j);
  }
  mix_pair(i, j);

  const bool present = type_rmax[i] > 0.0 && type_rmax[j] > 0.0;
  fixed_flag[i][j] = fixed_flag[j][i] = present && !radius_varies[i] && !radius_varies[j] &&
      type_rmin[i] == type_rmax[i] && type_rmin[j] == type_rmax[j];
  double cut = 0.0;
  if (present) {
    // the contact of the largest grains: the constants when all grains of
    // both types are alike, and (delta0 grows with R*) the break distance
    const Contact c = pair_contact(i, j, type_rmax[i], type_rmax[j]);
    fixed_contact[i][j] = fixed_contact[j][i] = c;
    // a type with no grains yet has only the radius fix pour will insert
    const double rmin[2] = {type_rmin[i] < BIG ? type_rmin[i] : type_rmax[i],
                            type_rmin[j] < BIG ? type_rmin[j] : type_rmax[j]};
    const double rmax[2] = {type_rmax[i], type_rmax[j]};
    check_contact_range(i, j, rmin, rmax, false);
    cut = type_rmax[i] + type_rmax[j] - c.delta_c;
    if (frictional()) {
      const std::string problem = AggJKR::friction_problem(roll_crit_ij[i][j]);
      if (!problem.empty())
        error->all(FLERR,
                   "Pair aggjkr tangential wada, types {} {}: {}; add it as the sixth column "
                   "of the material file ('name E nu gamma C_D xi_r_crit') or to pair_coeff",
                   i, j, problem);
      fixed_tangential[i][j] = fixed_tangential[j][i] =
          pair_tangential(i, j, type_rmax[i], type_rmax[j]);
    }
  }
  style_pair[i * (atom->ntypes + 1) + j] = 1;
  return cut;
}

/* ----------------------------------------------------------------------
   the law's range for grains of types i and j with radii from rmin[0] to
   rmax[0] and from rmin[1] to rmax[1]: a0/R* is largest for the smallest
   grains, the overlap in units of delta0 (which grows as R*^(1/3)) for a
   large grain on a small one, so all four pairings of the extremes.
   Before the neighbor lists are built: a cutoff past the grains (E too
   small) would hang the run in LAMMPS's binning and communication
------------------------------------------------------------------------- */

void PairAggJKR::check_contact_range(int i, int j, const double *rmin, const double *rmax,
                                     bool resized)
{
  for (const double ri : {rmin[0], rmax[0]})
    for (const double rj : {rmin[1], rmax[1]}) {
      const double rstar = AggJKR::reduced_radius(ri, rj);
      const std::string why =
          AggJKR::contact_problem(pair_contact(i, j, ri, rj), rstar, ri + rj,
                                  frictional() ? roll_crit_ij[i][j] : 0.0);
      if (why.empty()) continue;
      if (resized)
        error->all(FLERR,
                   "Pair aggjkr: at step {} grains of types {} {} with radii {:.4g} and {:.4g}, "
                   "which fix adapt resized or fix pour or fix deposit inserted, lie outside "
                   "the contact law's range ({}). Keep the grains' radii within the range of "
                   "the run's start, or change that fix",
                   update->ntimestep, i, j, ri, rj, why);
      error->all(FLERR,
                 "Pair aggjkr: {}, for grains of types {} {} with radii {:.4g} and {:.4g}. "
                 "Check the material's units (the file's UNITS tag, or SI) and the grains' "
                 "diameters",
                 why, i, j, ri, rj);
    }
}

/* ----------------------------------------------------------------------
   grains that fix adapt resized (any step) or fix pour or fix deposit
   inserted (at a reneighboring) may lie outside the sizes init_one()
   checked: the law's range for the radii present now, and (fix adapt)
   none larger than the cutoff was set for. One reduction per such step.
------------------------------------------------------------------------- */

void PairAggJKR::check_changed_radii()
{
  if (!adapting && !(inserting && neighbor->ago == 0)) return;
  const int ntypes = atom->ntypes;
  std::vector<double> rmin, rmax;
  radius_extremes(lmp, 1, rmin, rmax);    // group all
  for (int t = 1; t <= ntypes; t++)
    if (rmax[t] > type_rmax[t]) {
      check_radii_within_cutoff();    // names the grain that grew
      break;
    }
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++) {
      if (!style_pair[i * (ntypes + 1) + j] || rmax[i] == 0.0 || rmax[j] == 0.0) continue;
      const double lo[2] = {rmin[i], rmin[j]}, hi[2] = {rmax[i], rmax[j]};
      check_contact_range(i, j, lo, hi, true);
    }
}

/* ----------------------------------------------------------------------
   per atom type the smallest and the largest radius of the grains of a
   group on all ranks (rmax 0 for a type with none); one reduction
------------------------------------------------------------------------- */

void PairAggJKR::radius_extremes(LAMMPS *lmp, int groupbit, std::vector<double> &rmin,
                                 std::vector<double> &rmax)
{
  const Atom *atom = lmp->atom;
  const int n = atom->ntypes + 1;
  // the smallest radius and the largest one negated: one MIN reduction
  std::vector<double> local(2 * n, BIG), all(2 * n);
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const int t = atom->type[i];
    local[2 * t] = MIN(local[2 * t], atom->radius[i]);
    local[2 * t + 1] = MIN(local[2 * t + 1], -atom->radius[i]);
  }
  MPI_Allreduce(local.data(), all.data(), 2 * n, MPI_DOUBLE, MPI_MIN, lmp->world);
  rmin.assign(n, BIG);
  rmax.assign(n, 0.0);
  for (int t = 0; t < n; t++)
    if (all[2 * t] < BIG) {
      rmin[t] = all[2 * t];
      rmax[t] = -all[2 * t + 1];
    }
}

/* ----------------------------------------------------------------------
   after init_one() has seen every type pair of this style: under pair_style
   hybrid that is not the pair (ntypes, ntypes), which may belong to
   another sub-style, so the checks that need all pairs run here
------------------------------------------------------------------------- */

void PairAggJKR::setup()
{
  check_timestep();
  // only a full setup (run, minimize) may continue the kept step; rerun's
  // minimal setup evaluates states read from elsewhere
  fix_stats->begin_setup();
}

/* one type has grains, all of one radius: the force loop's fast path */

void PairAggJKR::find_uniform_type()
{
  int present_types = 0;
  uniform_type = 0;
  for (int t = 1; t <= atom->ntypes; t++)
    if (type_rmax[t] > 0.0) {
      present_types++;
      uniform_type = t;
    }
  if (present_types != 1 || !fixed_flag[uniform_type][uniform_type]) uniform_type = 0;
}

/* ----------------------------------------------------------------------
   warn when dt resolves the stiffest equilibrium contact poorly
------------------------------------------------------------------------- */

void PairAggJKR::check_timestep()
{
  const int ntypes = atom->ntypes;
  double period = BIG, rate = 0.0;
  int rate_i = 0, rate_j = 0;
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++) {
      if (!style_pair[i * (ntypes + 1) + j]) continue;    // another hybrid sub-style's
      // types with grains now (not only grains fix pour will insert)
      if (type_rmin[i] == BIG || type_rmin[j] == BIG || estar[i][j] <= 0.0) continue;
      const Contact c = pair_contact(i, j, type_rmin[i], type_rmin[j]);
      const double meff = type_mmin[i] * type_mmin[j] / (type_mmin[i] + type_mmin[j]);
      period = MIN(period, AggJKR::contact_period(c, meff));
      if (AggJKR::damping_rate(c, meff) > rate) {
        rate = AggJKR::damping_rate(c, meff);
        rate_i = i;
        rate_j = j;
      }
      // the sliding spring is stiffer than the normal one and moves less mass
      if (frictional())
        period = MIN(period, AggJKR::sliding_period(
                                 pair_tangential(i, j, type_rmin[i], type_rmin[j]), meff));
    }
  if (period == BIG) return;
  // the damping alone: beyond dt x rate = 2 every step amplifies the
  // contact's relative velocity, and the run ends in NaN (a run that takes
  // steps: run 0 and minimize integrate nothing)
  if (update->whichflag == 1 && update->nsteps > 0 && update->dt * rate > 2.0)
    error->all(FLERR,
               "Pair aggjkr: the damping of types {} {} slows a contact at a rate C_D a0 / m* = "
               "{:.4g} /s; with timestep {:.4g} (dt x rate = {:.3g} > 2) each step amplifies the "
               "contact's relative velocity and the run diverges: lower C_D or the timestep",
               rate_i, rate_j, rate, update->dt, update->dt * rate);
  // one rule: 50 steps per period of the stiffest equilibrium contact
  if (update->dt > period / STEPS_PER_PERIOD && comm->me == 0) {
    error->warning(FLERR,
                   "pair aggjkr: timestep {:.4g} resolves the period {:.4g} of the stiffest "
                   "equilibrium contact (its normal or, with friction, sliding spring) with "
                   "fewer than {:.0f} steps; use a timestep of {:.3g} or less",
                   update->dt, period, STEPS_PER_PERIOD, period / STEPS_PER_PERIOD);
  }
}

/* ---------------------------------------------------------------------- */

void PairAggJKR::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  check_changed_radii();
  const bool continuing = begin_forces();
  Tally tally;
  contact_loop(0, list->inum, atom->f, atom->torque, *batch, eflag, tally, nullptr);
  if (continuing) fix_stats->release_force_velocities();
  finish_step(tally);
}

/* ----------------------------------------------------------------------
   before a force evaluation (both styles): the velocities that whoever
   needs them later will find; at a run's setup the overlap check, and the
   velocities of the step it continues (FixAggJKRStats::continuing), which
   the caller releases after its loop. Returns whether they are in use.
------------------------------------------------------------------------- */

bool PairAggJKR::begin_forces()
{
  // after init_one() has seen every pair of this style (also for rerun,
  // whose minimal setup skips Pair::setup())
  if (uniform_type < 0) find_uniform_type();
  keep_force_velocities();
  if (!update->setupflag) {
    fix_stats->end_setup();
    return false;
  }
  check_overlaps();
  if (!fix_stats->continuing()) return false;
  fix_stats->use_force_velocities();
  return true;
}

/* ----------------------------------------------------------------------
   the contacts of neighbor-list entries iifrom..iito-1: forces into f,
   the step's counts into tally; thr is the thread's data for the /omp
   style (nullptr here). Instantiated for the common case of one kind of
   contact (UNIFORM: one grain type of one radius), whose batch carries no
   per-contact constants, for newton on and off, and with and without
   FRICTION (the tangential springs: the frictionless instances carry no
   spring history or torques, so their loop stays as short and as
   vectorisable as the normal law alone).
------------------------------------------------------------------------- */

void PairAggJKR::contact_loop(int iifrom, int iito, double **f, double **torque,
                              ContactBatch &b, int eflag, Tally &tally, void *thr)
{
  const bool uniform = uniform_type != 0;
  if (frictional()) {
    if (force->newton_pair) {
      if (uniform) contact_loop_t<true, true, true>(iifrom, iito, f, torque, b, eflag, tally, thr);
      else contact_loop_t<false, true, true>(iifrom, iito, f, torque, b, eflag, tally, thr);
    } else {
      if (uniform) contact_loop_t<true, false, true>(iifrom, iito, f, torque, b, eflag, tally, thr);
      else contact_loop_t<false, false, true>(iifrom, iito, f, torque, b, eflag, tally, thr);
    }
  } else {
    if (force->newton_pair) {
      if (uniform) contact_loop_t<true, true, false>(iifrom, iito, f, torque, b, eflag, tally, thr);
      else contact_loop_t<false, true, false>(iifrom, iito, f, torque, b, eflag, tally, thr);
    } else {
      if (uniform) contact_loop_t<true, false, false>(iifrom, iito, f, torque, b, eflag, tally, thr);
      else contact_loop_t<false, false, false>(iifrom, iito, f, torque, b, eflag, tally, thr);
    }
  }
}

template <bool UNIFORM, bool NEWTON, bool FRICTION>
void PairAggJKR::contact_loop_t(int iifrom, int iito, double **f, double **torque,
                                ContactBatch &b, int eflag, Tally &tally, void *thr)
{
  double **x = atom->x;
  double **v = atom->v;
  const double *radius = atom->radius;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;

  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  int **firsttouch = fix_history->firstflag;
  double **firsthistory = fix_history->firstvalue;

  const double ebreak = AggJKR::break_energy_ratio();
  const double *special_lj = force->special_lj;
  b.n = 0;

  // one kind of contact: its constants once, in element 0 of the batch's
  // per-contact arrays (which contact_forces_uniform reads)
  Contact cu{};
  double radsum_u = 0.0, rbreaksq_u = 0.0;
  if (UNIFORM) {
    cu = fixed_contact[uniform_type][uniform_type];
    radsum_u = 2.0 * type_rmax[uniform_type];
    rbreaksq_u = (radsum_u - cu.delta_c) * (radsum_u - cu.delta_c);
    b.radsum[0] = radsum_u;
    b.delta0_inv[0] = cu.delta0_inv;
    b.Fc[0] = cu.Fc;
    b.damp_a0[0] = cu.damping * cu.a0;
    b.energy_scale[0] = cu.Fc * cu.delta0;
    if (FRICTION) b.tangential[0] = fixed_tangential[uniform_type][uniform_type];
  }

  // pass 1 (branchy, scalar): contact state and geometry; contacts that
  // exist go to the batch, which is evaluated in vectorised chunks
  for (int ii = iifrom; ii < iito; ii++) {
    const int i = ilist[ii];
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2];
    const double vxi = v[i][0], vyi = v[i][1], vzi = v[i][2];
    const double radi = radius[i];
    const int itype = type[i];
    const int *jlist = firstneigh[i];
    int *touch = firsttouch[i];
    double *history = FRICTION ? firsthistory[i] : nullptr;
    const int jnum = numneigh[i];

    for (int jj = 0; jj < jnum; jj++) {
      // bonded pairs with special_bonds factor 0 do not interact (as in
      // pair granular); other factors do not scale a contact
      if ((jlist[jj] >> SBBITS) && special_lj[sbmask(jlist[jj])] == 0.0) {
        touch[jj] = 0;
        continue;
      }
      const int j = jlist[jj] & NEIGHMASK;
      // with friction: this pair's springs in fix NEIGH_HISTORY
      double *springs = FRICTION ? &history[AggJKR::TANGENTIAL_HISTORY * jj] : nullptr;
      const double dx = xi - x[j][0];
      const double dy = yi - x[j][1];
      const double dz = zi - x[j][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      const double radsum = UNIFORM ? radsum_u : radi + radius[j];
      // a pair counts once over all ranks: half on each rank with newton off
      const double share = (NEWTON || j < nlocal) ? 1.0 : 0.5;

      if (!touch[jj]) {
        if (rsq > radsum * radsum) continue;    // not touched yet: no force
        touch[jj] = 1;
        tally.formed += share;
        // a new contact's springs are relaxed
        if (FRICTION)
          for (int m = 0; m < AggJKR::TANGENTIAL_HISTORY; m++) springs[m] = 0.0;
      }

      // delta < delta_c, i.e. past the tangent point: the contact snaps
      if (UNIFORM) {
        if (rsq > rbreaksq_u) {
          touch[jj] = 0;
          tally.broken += share;
          tally.break_energy += share * ebreak * cu.Fc * cu.delta0;
          if (FRICTION)
            tally.break_energy += share * AggJKR::stored_spring_energy(b.tangential[0], springs);
          continue;
        }
      } else {
        const int jtype = type[j];
        const Contact c = fixed_flag[itype][jtype] ? fixed_contact[itype][jtype]
                                                   : pair_contact(itype, jtype, radi, radius[j]);
        const double rbreak = radsum - c.delta_c;
        if (rsq > rbreak * rbreak) {
          touch[jj] = 0;
          tally.broken += share;
          tally.break_energy += share * ebreak * c.Fc * c.delta0;
          if (FRICTION)
            tally.break_energy += share *
                AggJKR::stored_spring_energy(contact_tangential(itype, jtype, c, radi, radius[j]),
                                             springs);
          continue;
        }
        const int k = b.n;
        b.radsum[k] = radsum;
        b.delta0_inv[k] = c.delta0_inv;
        b.Fc[k] = c.Fc;
        b.damp_a0[k] = c.damping * c.a0;
        b.energy_scale[k] = c.Fc * c.delta0;
        if (FRICTION) {    // from the c above: make_contact once per contact
          b.lever_share[k] = radi / radsum;
          b.tangential[k] = contact_tangential(itype, jtype, c, radi, radius[j]);
        }
      }

      const int k = b.n++;
      b.i[k] = i;
      b.j[k] = j;
      b.dx[k] = dx;
      b.dy[k] = dy;
      b.dz[k] = dz;
      b.rsq[k] = rsq;
      b.vdot[k] = (vxi - v[j][0]) * dx + (vyi - v[j][1]) * dy + (vzi - v[j][2]) * dz;
      if (!NEWTON) b.share[k] = share;
      if (FRICTION) {
        b.history[k] = springs;
        memcpy(&b.staged[AggJKR::TANGENTIAL_HISTORY * k], springs,
               AggJKR::TANGENTIAL_HISTORY * sizeof(double));
      }
      if (b.n == ContactBatch::SIZE)
        evaluate_batch<UNIFORM, NEWTON, FRICTION>(b, f, torque, eflag, tally, thr);
    }
  }
  evaluate_batch<UNIFORM, NEWTON, FRICTION>(b, f, torque, eflag, tally, thr);
}

/* ----------------------------------------------------------------------
   the step's counts into the running totals and the global vector; the
   damping power enters its time integral at each step of a run, not when
   the setup of a run evaluates the forces
------------------------------------------------------------------------- */

void PairAggJKR::finish_step(const Tally &tally)
{
  double *totals = fix_stats->totals;
  totals[FixAggJKRStats::FORMED] += tally.formed;
  totals[FixAggJKRStats::BROKEN] += tally.broken;
  totals[FixAggJKRStats::BREAK_ENERGY] += tally.break_energy;
  if (!update->setupflag) totals[FixAggJKRStats::DAMPING_ENERGY] += tally.power * update->dt;
  totals[FixAggJKRStats::SLIP_ENERGY] += tally.slip_energy;
  totals[FixAggJKRStats::STIFFENING] += tally.stiffening;
  pvector[CONTACTS] = tally.contacts;
  pvector[FORMED] = totals[FixAggJKRStats::FORMED];
  pvector[BROKEN] = totals[FixAggJKRStats::BROKEN];
  pvector[DAMPING_ENERGY] = totals[FixAggJKRStats::DAMPING_ENERGY];
  pvector[BREAK_ENERGY] = totals[FixAggJKRStats::BREAK_ENERGY];
  pvector[SLIP_ENERGY] = totals[FixAggJKRStats::SLIP_ENERGY];
  pvector[STIFFENING] = totals[FixAggJKRStats::STIFFENING];
}

/* ----------------------------------------------------------------------
   pass 2 (vectorised): contact radii of the batch; pass 3: forces, and
   with friction the tangential springs of each contact
------------------------------------------------------------------------- */

template <bool UNIFORM, bool NEWTON, bool FRICTION>
void PairAggJKR::evaluate_batch(ContactBatch &b, double **f, double **torque, int eflag,
                                Tally &tally, void *thr)
{
  const int n = b.n;
  if (n == 0) return;
  (UNIFORM ? contact_forces_uniform : contact_forces)(n, b.rsq, b.radsum, b.vdot, b.delta0_inv,
                                                      b.Fc, b.damp_a0, b.xr, b.fpair, b.power);
  // with friction, the tangential springs (vectorised as well)
  constexpr int S = ContactBatch::SIZE;
  const double *tout = b.tangential_out;
  if (FRICTION)
    (UNIFORM ? tangential_forces_uniform : tangential_forces)(
        n, S, b.tangential, b.i, b.j, b.dx, b.dy, b.dz, b.rsq, b.xr, b.lever_share,
        &atom->v[0][0], &atom->omega[0][0], update->dt, !update->setupflag,
        b.staged, b.hist, b.tangential_out);

  // pass 3: scatter the forces (and torques), tally. The batch runs
  // through i in order (a half list): i's force is summed here and stored
  // once per i.
  const int nlocal = atom->nlocal;
  int icur = b.i[0];
  double fxi = 0.0, fyi = 0.0, fzi = 0.0;
  double txi = 0.0, tyi = 0.0, tzi = 0.0;
  for (int k = 0; k < n; k++) {
    const int i = b.i[k], j = b.j[k];
    if (i != icur) {
      f[icur][0] += fxi;
      f[icur][1] += fyi;
      f[icur][2] += fzi;
      fxi = fyi = fzi = 0.0;
      if (FRICTION) {
        torque[icur][0] += txi;
        torque[icur][1] += tyi;
        torque[icur][2] += tzi;
        txi = tyi = tzi = 0.0;
      }
      icur = i;
    }
    const double fpair = b.fpair[k];
    double fx = b.dx[k] * fpair, fy = b.dy[k] * fpair, fz = b.dz[k] * fpair;
    if (FRICTION) {
      fx += tout[OUT_FX * S + k];
      fy += tout[OUT_FY * S + k];
      fz += tout[OUT_FZ * S + k];
      txi += tout[OUT_TIX * S + k];
      tyi += tout[OUT_TIY * S + k];
      tzi += tout[OUT_TIZ * S + k];
    }
    fxi += fx;
    fyi += fy;
    fzi += fz;
    if (NEWTON || j < nlocal) {
      f[j][0] -= fx;
      f[j][1] -= fy;
      f[j][2] -= fz;
      if (FRICTION) {
        torque[j][0] += tout[OUT_TJX * S + k];
        torque[j][1] += tout[OUT_TJY * S + k];
        torque[j][2] += tout[OUT_TJZ * S + k];
      }
    }
    if (NEWTON) {
      tally.power += b.power[k];
    } else {
      tally.contacts += b.share[k];
      tally.power += b.share[k] * b.power[k];
    }
    if (FRICTION) {
      double *springs = b.history[k];
      memcpy(springs, &b.staged[AggJKR::TANGENTIAL_HISTORY * k],
             AggJKR::TANGENTIAL_HISTORY * sizeof(double));
      tally.slip_energy += (NEWTON ? 1.0 : b.share[k]) * tout[OUT_DISSIPATED * S + k];
      tally.stiffening += (NEWTON ? 1.0 : b.share[k]) * tout[OUT_STIFFENING * S + k];
    }
  }
  f[icur][0] += fxi;
  f[icur][1] += fyi;
  f[icur][2] += fzi;
  if (FRICTION) {
    torque[icur][0] += txi;
    torque[icur][1] += tyi;
    torque[icur][2] += tzi;
  }
  if (NEWTON) tally.contacts += n;
  // energy and virial: the tangential force is not along the centre line;
  // the springs' energy from their history as just written back (its
  // last-step a/a0 is this step's)
  if (FRICTION && evflag)
    for (int k = 0; k < n; k++) {
      const double spring_energy = eflag
          ? AggJKR::stored_spring_energy(b.tangential[UNIFORM ? 0 : k], b.history[k])
          : 0.0;
      tally_pair_xyz(b.i[k], b.j[k], nlocal, NEWTON, spring_energy, tout[OUT_FX * S + k],
                     tout[OUT_FY * S + k], tout[OUT_FZ * S + k], b.dx[k], b.dy[k], b.dz[k], thr);
    }
  if (evflag) {
    for (int k = 0; k < n; k++) {
      const double evdwl =
          eflag ? per_contact<UNIFORM>(b.energy_scale, k) * AggJKR::energy_ratio(b.xr[k]) : 0.0;
      tally_pair(b.i[k], b.j[k], nlocal, NEWTON, evdwl, b.fpair[k], b.dx[k], b.dy[k], b.dz[k],
                 thr);
    }
  }
  b.n = 0;
}

/* ---------------------------------------------------------------------- */

void PairAggJKR::check_contact_flags(const std::string &who) const
{
  int ready = list && fix_history && (list->inum == 0 || fix_history->firstflag);
  int ready_all = 0;
  MPI_Allreduce(&ready, &ready_all, 1, MPI_INT, MPI_MIN, world);
  if (!ready_all) error->all(FLERR, "{} needs a force evaluation first (run 0)", who);
}

void PairAggJKR::for_each_contact(const std::function<void(int, int)> &touch) const
{
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    const int *flag = fix_history->firstflag[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++)
      if (flag[jj]) touch(i, jlist[jj] & NEIGHMASK);
  }
}

/* ----------------------------------------------------------------------
   neighbor index of j in i's list, -1 if j is not a neighbor of i
------------------------------------------------------------------------- */

int PairAggJKR::find_touch(int i, int j) const
{
  if (!list || !fix_history || !fix_history->firstflag) return -1;
  const int jnum = list->numneigh[i];
  const int *jlist = list->firstneigh[i];
  for (int jj = 0; jj < jnum; jj++)
    if ((jlist[jj] & NEIGHMASK) == j) return fix_history->firstflag[i][jj];
  return -1;
}

/* ----------------------------------------------------------------------
   single pair (compute pair/local): force/r and energy, damping included.
   svector: delta, contact radius, F_elastic, F_damping, in contact (0/1)
------------------------------------------------------------------------- */

double PairAggJKR::single(int i, int j, int itype, int jtype, double rsq, double /*factor_coul*/,
                          double factor_lj, double &fforce)
{
  const double radi = atom->radius[i], radj = atom->radius[j];
  const double radsum = radi + radj;
  const double r = sqrt(rsq);
  const double delta = radsum - r;
  for (int k = 0; k < single_extra; k++) svector[k] = 0.0;
  svector[0] = delta;
  fforce = 0.0;
  // as in compute(): a bonded pair whose special_bonds factor is 0 does not
  // interact (other factors do not scale a contact)
  if (factor_lj == 0.0) return 0.0;

  // the pair may sit in either atom's list
  int state = find_touch(i, j);
  if (state < 0 && j < atom->nlocal) state = find_touch(j, i);
  const Contact c = pair_contact(itype, jtype, radi, radj);
  const bool was = (state > 0) || (state < 0 && delta >= 0.0);
  if (!AggJKR::in_contact(c, was, delta)) return 0.0;

  const AggJKR::ContactForce cf = normal_force(i, j, c, r);
  fforce = (cf.elastic + cf.damping) / r;
  svector[1] = cf.a;
  svector[2] = cf.elastic;
  svector[3] = cf.damping;
  svector[4] = 1.0;
  return cf.energy;
}

/* ---------------------------------------------------------------------- */

PairAggJKR *PairAggJKR::instance(LAMMPS *lmp, const std::string &who)
{
  auto *pair = dynamic_cast<PairAggJKR *>(lmp->force->pair_match("^aggjkr", 0));
  if (pair) return pair;
  // pair_match finds none when several hybrid sub-styles match
  Pair *first = lmp->force->pair_match("^aggjkr", 0, 1);
  Pair *second = lmp->force->pair_match("^aggjkr", 0, 2);
  if (first && second && first != second)
    lmp->error->all(FLERR,
                    "{} works with one pair_style aggjkr, and pair_style hybrid has several: "
                    "give all grains one aggjkr sub-style (materials per type with pair_coeff "
                    "I J, or one material file with a name per type)",
                    who);
  return nullptr;
}

/* ----------------------------------------------------------------------
   After the force call of a step the integrator gives the local grains
   their new velocities, while ghosts keep the ones the forces used until
   the next step's communication. A contact re-evaluated at the end of the
   step (compute agg/contact forces yes, single() for compute pair/local)
   would mix the two, and its damping would depend on the periodic image
   and the rank count. So at the steps such a compute is invoked on, the
   local grains' velocities are kept as the forces used them. In a run's
   setup nothing moves before its output: the velocities in atom->v are
   the forces' own.
------------------------------------------------------------------------- */

void PairAggJKR::request_force_velocities(Compute *c)
{
  for (const Compute *u : velocity_users)
    if (u == c) return;
  velocity_users.push_back(c);
}

void PairAggJKR::keep_force_velocities()
{
  if (update->setupflag) return;
  const bigint step = update->ntimestep;
  // a run's last step and a restart step: the next run continues from them
  bool needed = velocities_every_step || step == update->laststep ||
      (output->restart_flag && step == output->next_restart);
  for (Compute *c : velocity_users)
    if (!needed && c->matchstep(step)) needed = true;
  if (needed) fix_stats->keep_force_velocities();
}

bool PairAggJKR::force_velocities_current() const
{
  return update->setupflag || fix_stats->force_step == update->ntimestep;
}

const double *PairAggJKR::force_velocity(int i) const
{
  // ghosts: atom->v holds what the step's forces used, except in a setup
  // that continues a step, whose ghosts received the kept velocities
  if (fix_stats->force_step == update->ntimestep &&
      (i < atom->nlocal || fix_stats->ghosts_continue()))
    return fix_stats->force_velocities[i];
  return atom->v[i];
}

/* the JKR and damping force of grains i and j in contact c at centre
   distance r, from their positions now and the velocities the step's
   forces used (single() and contact_fpair(); the force loop has its
   vectorised batch) */

AggJKR::ContactForce PairAggJKR::normal_force(int i, int j, const Contact &c, double r) const
{
  const double *vi = force_velocity(i), *vj = force_velocity(j);
  double **x = atom->x;
  const double delta_rate = -((vi[0] - vj[0]) * (x[i][0] - x[j][0]) +
                              (vi[1] - vj[1]) * (x[i][1] - x[j][1]) +
                              (vi[2] - vj[2]) * (x[i][2] - x[j][2])) /
      r;
  return AggJKR::contact_force(c, atom->radius[i] + atom->radius[j] - r, delta_rate);
}

double PairAggJKR::contact_fpair(int i, int j, double dx, double dy, double dz) const
{
  const double r = sqrt(dx * dx + dy * dy + dz * dz);
  const int itype = atom->type[i], jtype = atom->type[j];
  const Contact c = fixed_flag[itype][jtype]
      ? fixed_contact[itype][jtype]
      : pair_contact(itype, jtype, atom->radius[i], atom->radius[j]);
  const AggJKR::ContactForce cf = normal_force(i, j, c, r);
  return (cf.elastic + cf.damping) / r;
}

/* ----------------------------------------------------------------------
   at the setup of a run: no pair of grains overlaps by more than half
   their diameters. There no contact law holds, and grains at one place
   (a data file with a grain twice) have no direction between them: the
   run would go on in NaN. A run itself cannot bring grains this close.
------------------------------------------------------------------------- */

void PairAggJKR::check_overlaps()
{
  double **x = atom->x;
  const double *radius = atom->radius;
  tagint worst[2] = {0, 0};
  double worst_ratio = 0.5;    // centre distance over r_i + r_j: the closest pair below 0.5
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double r = sqrt(dx * dx + dy * dy + dz * dz);
      const double ratio = r / (radius[i] + radius[j]);
      if (ratio < worst_ratio) {
        worst_ratio = ratio;
        worst[0] = MIN(atom->tag[i], atom->tag[j]);
        worst[1] = MAX(atom->tag[i], atom->tag[j]);
      }
    }
  }
  struct {
    double ratio;
    int rank;
  } mine{worst_ratio, comm->me}, least{0.0, 0};
  MPI_Allreduce(&mine, &least, 1, MPI_DOUBLE_INT, MPI_MINLOC, world);
  if (least.ratio >= 0.5) return;
  MPI_Bcast(worst, 2, MPI_LMP_TAGINT, least.rank, world);
  error->all(FLERR,
             "Pair aggjkr: grains {} and {} overlap by more than half their diameters (centre "
             "distance {:.3g} of the sum of radii), where no contact law holds (two grains at "
             "one place in a data file?): move or delete one of them",
             worst[0], worst[1], least.ratio);
}

/* ----------------------------------------------------------------------
   grains must not outgrow the radius the cutoff was set for at init
------------------------------------------------------------------------- */

void PairAggJKR::check_radii_within_cutoff()
{
  tagint grown = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->radius[i] > type_rmax[atom->type[i]]) grown = MAX(grown, atom->tag[i]);
  tagint grown_all;
  MPI_Allreduce(&grown, &grown_all, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  if (grown_all)
    error->all(FLERR,
               "Pair aggjkr: atom {} grew larger than any grain of its type at the start of "
               "the run, for which the neighbor cutoff was set, and would miss contacts. With "
               "fix adapt diameter, grow the grains in several shorter runs",
               grown_all);
}

/* ---------------------------------------------------------------------- */

double PairAggJKR::memory_usage()
{
  const double n = atom->ntypes + 1;
  return n * n *
      (sizeof(Material) + sizeof(Contact) + sizeof(AggJKR::Tangential) + 6 * sizeof(double) +
       4 * sizeof(int));
}
