/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR package for LAMMPS

   fix wall/aggjkr: squeezing walls with the JKR law of pair aggjkr
------------------------------------------------------------------------- */

#include "fix_wall_aggjkr.h"

#include "aggjkr_jkr_law.h"
#include "aggjkr_material.h"
#include "aggjkr_tangential_law.h"

#include "aggjkr_compat.h"
#include "aggjkr_restart.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_aggjkr_stats.h"
#include "force.h"
#include "lammps.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "pair_aggjkr.h"
#include "update.h"
#include "utils.h"

#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;
using AggJKR::Contact;

enum { BOTTOM = 0, TOP = 1 };

/* ---------------------------------------------------------------------- */

FixWallAggJKR::FixWallAggJKR(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), pair(nullptr), state(nullptr)
{
  if (!atom->radius_flag || !atom->rmass_flag)
    error->all(FLERR, "Fix wall/aggjkr needs per-atom radius and mass: use 'atom_style sphere'");
  if (domain->zperiodic)
    error->all(FLERR,
               "Fix wall/aggjkr needs a non-periodic z boundary for its walls: use e.g. "
               "'boundary p p f'");

  const std::string usage =
      "fix ID group wall/aggjkr zlo Z0 zhi Z1 [squeeze exp TAU | squeeze velocity V | "
      "squeeze none] [material E nu gamma C_D [xi_r_crit]] [tangential none|wada] "
      "[resume yes|no]";
  bool have_lo = false, have_hi = false;
  squeeze = NONE;
  tau = speed = 0.0;
  tangential_keyword = -1;
  frictional = false;
  advancing = false;
  resume = false;
  restored = contacts_restored = false;

  int iarg = 3;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "zlo" || key == "zhi") {
      if (iarg + 2 > narg) error->all(FLERR, "Missing value after {}: {}", key, usage);
      const double z = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (key == "zlo") {
        zlo = z;
        have_lo = true;
      } else {
        zhi0 = z;
        have_hi = true;
      }
      iarg += 2;
    } else if (key == "squeeze") {
      if (iarg + 2 > narg) error->all(FLERR, "Missing squeeze mode: {}", usage);
      const std::string mode = arg[iarg + 1];
      if (mode == "none") {
        squeeze = NONE;
        iarg += 2;
      } else if (mode == "exp" || mode == "velocity") {
        if (iarg + 3 > narg) error->all(FLERR, "squeeze {} needs a value: {}", mode, usage);
        const double value = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
        if (mode == "exp") {
          if (value <= 0.0)
            error->all(FLERR, "fix wall/aggjkr: squeeze exp time scale {} must be > 0", value);
          squeeze = EXPONENTIAL;
          tau = value;
        } else {
          squeeze = VELOCITY;
          speed = value;
        }
        iarg += 3;
      } else
        error->all(FLERR, "Unknown squeeze mode '{}': use exp, velocity or none", mode);
    } else if (key == "material") {
      if (iarg + 5 > narg) error->all(FLERR, "material needs E nu gamma C_D: {}", usage);
      AggJKR::Material m{0.0, 0.0, 0.0, 0.0, 0.0};
      m.E = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      m.nu = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      m.gamma = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
      m.damping = utils::numeric(FLERR, arg[iarg + 4], false, lmp);
      iarg += 5;
      // optional: the critical rolling displacement, for tangential wada
      if (iarg < narg && utils::is_double(arg[iarg]))
        m.roll_crit = utils::numeric(FLERR, arg[iarg++], false, lmp);
      const std::string problem = AggJKR::material_problem(m);
      if (!problem.empty()) error->all(FLERR, "fix wall/aggjkr material: {}", problem);
      wall_material.assign(1, m);
    } else if (key == "tangential") {
      if (iarg + 2 > narg) error->all(FLERR, "tangential needs none or wada: {}", usage);
      const std::string model = arg[iarg + 1];
      if (model == "none") tangential_keyword = PairAggJKR::TANGENTIAL_NONE;
      else if (model == "wada") tangential_keyword = PairAggJKR::TANGENTIAL_WADA;
      else
        error->all(FLERR, "fix wall/aggjkr: unknown tangential model '{}': none or wada", model);
      iarg += 2;
    } else if (key == "resume") {
      resume = AggJKRCompat::yes_no(error, "resume", iarg, narg, arg, usage);
      iarg += 2;
    } else
      error->all(FLERR, "Unknown fix wall/aggjkr keyword '{}': {}", key, usage);
  }
  if (!have_lo || !have_hi) error->all(FLERR, "Fix wall/aggjkr needs zlo and zhi: {}", usage);
  if (zhi0 <= zlo)
    error->all(FLERR, "Fix wall/aggjkr: top wall zhi = {} must lie above the bottom wall zlo = {}",
               zhi0, zlo);
  // a wall on the box face is fine, also when printed with rounding
  const double slack = 1e-12 * domain->zprd;
  if (zlo < domain->boxlo[2] - slack || zhi0 > domain->boxhi[2] + slack)
    error->all(FLERR,
               "Fix wall/aggjkr: walls at z = {} and {} lie outside the box ({} to {}); "
               "enlarge the box in z or move the walls",
               zlo, zhi0, domain->boxlo[2], domain->boxhi[2]);

  scalar_flag = 1;
  vector_flag = 1;
  size_vector = NVECTOR;
  global_freq = 1;
  extscalar = 1;
  extvector = -1;
  extlist = new int[NVECTOR];
  // forces, works, energies and counts grow with the system; the rest not
  const int ext[NVECTOR] = {1, 1, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0};
  for (int k = 0; k < NVECTOR; k++) extlist[k] = ext[k];
  energy_global_flag = 1;
  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;

  elapsed_time = 0.0;
  prev_force[0] = prev_force[1] = 0.0;
  prev_position[0] = prev_position[1] = 0.0;
  for (double &s : step_sum) s = 0.0;
  for (double &t : totals) t = 0.0;
  reduced = false;
  checked_start = false;
  adapting = inserting = false;

  // room for the springs when the walls will have friction: the keyword
  // says so, or pair aggjkr is defined (as decks do first) with it. The
  // width cannot change later (restart files, atoms in flight)
  auto *pair_now = PairAggJKR::instance(lmp, "Fix wall/aggjkr");
  const bool springs = tangential_keyword >= 0
      ? tangential_keyword == PairAggJKR::TANGENTIAL_WADA
      : (pair_now && pair_now->frictional());
  state_width = springs ? 2 + 2 * AggJKR::TANGENTIAL_HISTORY : 2;
  // a migrating grain carries its state: comm's exchange buffers must
  // hold it (LAMMPS sizes them from maxexchange)
  maxexchange = state_width;
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
}

/* ---------------------------------------------------------------------- */

FixWallAggJKR::~FixWallAggJKR()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(state);
  delete[] extlist;
}

/* ---------------------------------------------------------------------- */

int FixWallAggJKR::setmask()
{
  return POST_FORCE;
}

/* ---------------------------------------------------------------------- */

void FixWallAggJKR::init()
{
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix wall/aggjkr does not support run_style respa: use run_style verlet");
  if (resume && !restored)
    error->all(FLERR,
               "Fix wall/aggjkr {}: 'resume yes', but no state of a fix wall/aggjkr with ID {} was "
               "read from a restart file: the file was written by another deck, the fix ID "
               "changed, or (LAMMPS before 2Aug2023, which matches the style's suffix too) it "
               "was written with -sf omp and read without, or the other way. Give a restart "
               "file written with this fix, or drop 'resume yes' to start the squeeze anew",
               id, id);
  pair = PairAggJKR::instance(lmp, "Fix wall/aggjkr");
  // the walls' tangential model: the keyword's, else the pair's
  frictional = tangential_keyword >= 0 ? tangential_keyword == PairAggJKR::TANGENTIAL_WADA
                                       : (pair && pair->frictional());
  if (frictional && state_width == 2)
    error->all(FLERR,
               "Fix wall/aggjkr {} has no room for the tangential springs that pair_style aggjkr "
               "tangential wada gives its walls: define the pair style before the fix, or give "
               "the fix 'tangential wada'",
               id);
  if (frictional && (!atom->omega_flag || !atom->torque_flag))
    error->all(FLERR,
               "Fix wall/aggjkr tangential wada needs per-atom angular velocity and torque: use "
               "'atom_style sphere'");
  if (frictional && own_material()) {
    const std::string problem = AggJKR::friction_problem(wall_material[0].roll_crit);
    if (!problem.empty())
      error->all(FLERR,
                 "Fix wall/aggjkr tangential wada: {}; give 'material E nu gamma C_D xi_r_crit'",
                 problem);
  }
  if (!own_material()) {
    if (!pair)
      error->all(FLERR,
                 "Fix wall/aggjkr takes the grain material from pair_style aggjkr; define that "
                 "pair style or give the fix 'material E nu gamma C_D'");
    // only the types of the fix group's grains need one (pair_style hybrid
    // may give other types to other styles)
    std::vector<int> local(atom->ntypes + 1, 0), used(atom->ntypes + 1, 0);
    for (int i = 0; i < atom->nlocal; i++)
      if (atom->mask[i] & groupbit) local[atom->type[i]] = 1;
    MPI_Allreduce(local.data(), used.data(), atom->ntypes + 1, MPI_INT, MPI_MAX, world);
    for (int t = 1; t <= atom->ntypes; t++) {
      if (!used[t]) continue;
      if (!pair->type_material(t))
        error->all(FLERR,
                   "Fix wall/aggjkr needs the material of atom type {} (grains of the fix "
                   "group have it): set pair_coeff {} {} of pair aggjkr or give the fix "
                   "'material E nu gamma C_D'",
                   t, t, t);
      const std::string problem =
          frictional ? AggJKR::friction_problem(pair->type_material(t)->roll_crit) : "";
      if (!problem.empty())
        error->all(FLERR,
                   "Fix wall/aggjkr tangential wada, atom type {}: {}; add it as the sixth "
                   "column of the material file or pair_coeff's fifth value",
                   t, problem);
    }
  }
  adapting = inserting = false;
  for (int ifix = 0; ifix < modify->nfix; ifix++) {
    const Fix *fix = modify->fix[ifix];
    if (utils::strmatch(fix->style, "^adapt")) adapting = true;
    if (utils::strmatch(fix->style, "^pour") || utils::strmatch(fix->style, "^deposit"))
      inserting = true;
  }
  // each type's wall constants, once per run rather than per contact
  type_wall.assign(atom->ntypes + 1, AggJKR::ContactMaterial{});
  type_has_wall.assign(atom->ntypes + 1, 0);
  for (int t = 1; t <= atom->ntypes; t++) {
    const AggJKR::Material *m = own_material() ? &wall_material[0] : pair->type_material(t);
    if (!m) continue;
    type_wall[t] = AggJKR::mix(*m, *m);
    type_has_wall[t] = 1;
  }

  // a constant-speed top wall must not pass the bottom one during this run
  if (squeeze == VELOCITY && speed > 0.0 && update->endstep > update->ntimestep) {
    const double t_end = elapsed() + (update->endstep - update->ntimestep) * update->dt;
    if (top_position(t_end) <= zlo) {
      const double left = (top_position(elapsed()) - zlo) / (speed * update->dt);
      error->all(FLERR,
                 "Fix wall/aggjkr: the top wall, moving at {}, would reach the bottom wall "
                 "before the run ends, after about {:.0f} more steps; run fewer steps or lower "
                 "the speed",
                 speed, left);
    }
  }
}

/* ----------------------------------------------------------------------
   the walls' damping against the timestep, as pair aggjkr checks its own:
   beyond dt x C_D a0 / m = 2 each step amplifies a grain's velocity
   against the wall and the run diverges (the grain's mass: a wall does
   not move)
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   each grain's wall contact within the law's range (aggjkr_material.h):
   a flat wall has R* = r and overlaps up to r. resized: during a run, for
   grains that fix adapt, pour or deposit changed
------------------------------------------------------------------------- */

void FixWallAggJKR::check_contact_range(bool resized)
{
  tagint outside = 0;    // the largest ID of a grain outside the range
  int outside_i = -1;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit) || !type_has_wall[atom->type[i]]) continue;
    const double r = atom->radius[i];
    if (atom->tag[i] > outside && !wall_range_problem(atom->type[i], r).empty()) {
      outside = atom->tag[i];
      outside_i = i;
    }
  }
  tagint outside_all = 0;
  MPI_Allreduce(&outside, &outside_all, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  if (!outside_all) return;
  // the owner's grain to every rank (as check_grains_inside does), so that
  // all ranks word the same message and stop together
  int me_bad = outside == outside_all ? comm->me : comm->nprocs, who = 0;
  MPI_Allreduce(&me_bad, &who, 1, MPI_INT, MPI_MIN, world);
  double grain[2] = {0.0, 0.0};
  if (comm->me == who) grain[0] = atom->type[outside_i], grain[1] = atom->radius[outside_i];
  MPI_Bcast(grain, 2, MPI_DOUBLE, who, world);
  const int type = (int) grain[0];
  const double r = grain[1];
  const std::string why = wall_range_problem(type, r);
  if (resized)
    error->all(FLERR,
               "Fix wall/aggjkr {}: at step {} atom {} (type {}, radius {:.4g}), which fix adapt "
               "resized or fix pour or fix deposit inserted, lies outside the contact law's "
               "range at a wall ({}). Keep the grains' radii within the range of the run's "
               "start, or change that fix",
               id, update->ntimestep, outside_all, type, r, why);
  error->all(FLERR,
             "Fix wall/aggjkr {}: {}, for atom {} (type {}, radius {:.4g}) at a wall. Check the "
             "materials' units and the grains' diameters",
             id, why, outside_all, type, r);
}

std::string FixWallAggJKR::wall_range_problem(int type, double r) const
{
  return AggJKR::contact_problem(wall_contact(type, r), r, r,
                                 frictional ? type_wall[type].roll_crit : 0.0);
}

/* ----------------------------------------------------------------------
   grains that fix adapt resized (any step) or fix pour or fix deposit
   inserted (at a reneighboring) may lie outside the range checked at
   setup. A flat wall's range is worst at a type's smallest radius (a0/r,
   xi_r_crit/r) or its largest (overlap r in delta0 ~ r^(1/3)): those two
   per type, one reduction; the grain is named only when one fails
------------------------------------------------------------------------- */

void FixWallAggJKR::check_changed_radii()
{
  if (!adapting && !(inserting && neighbor->ago == 0)) return;
  std::vector<double> rmin, rmax;
  PairAggJKR::radius_extremes(lmp, groupbit, rmin, rmax);
  for (int t = 1; t <= atom->ntypes; t++) {
    if (!type_has_wall[t] || rmax[t] == 0.0) continue;
    if (!wall_range_problem(t, rmin[t]).empty() || !wall_range_problem(t, rmax[t]).empty()) {
      check_contact_range(true);
      return;
    }
  }
}

/* ---------------------------------------------------------------------- */

void FixWallAggJKR::check_damping_step()
{
  double rate = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit) || !type_has_wall[atom->type[i]]) continue;
    const Contact c = wall_contact(atom->type[i], atom->radius[i]);
    rate = MAX(rate, AggJKR::damping_rate(c, atom->rmass[i]));
  }
  double rate_all = 0.0;
  MPI_Allreduce(&rate, &rate_all, 1, MPI_DOUBLE, MPI_MAX, world);
  // a run that takes steps (run 0 and minimize integrate nothing)
  if (update->whichflag == 1 && update->nsteps > 0 && update->dt * rate_all > 2.0)
    error->all(FLERR,
               "Fix wall/aggjkr {}: the walls' damping slows a grain at a rate C_D a0 / m = "
               "{:.4g} /s; with timestep {:.4g} (dt x rate = {:.3g} > 2) each step amplifies "
               "the grain's velocity against the wall and the run diverges: lower C_D or the "
               "timestep",
               id, rate_all, update->dt, update->dt * rate_all);
}

/* ---------------------------------------------------------------------- */

void FixWallAggJKR::setup(int /*vflag*/)
{
  if (!checked_start) {
    check_grains_inside();
    check_contacts_restored();
  }
  checked_start = true;
  check_contact_range(false);
  check_damping_step();
  apply_walls(false);
}

/* ----------------------------------------------------------------------
   LAMMPS hands a fix its global restart state whether or not the style
   has a suffix, but its per-atom state only under the exact style name
   that wrote it: wall/aggjkr and wall/aggjkr/omp (-sf omp) are two names,
   and a resume under the other one has the walls' time and totals but
   none of the grains' wall contacts
------------------------------------------------------------------------- */

void FixWallAggJKR::check_contacts_restored()
{
  if (!restored) return;
  int mine = contacts_restored ? 1 : 0, any = 0;
  MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, world);
  if (any || atom->natoms == 0) return;
  const std::string msg = fmt::format(
      "Fix wall/aggjkr {}: the restart file gave the walls' time and totals but not the "
      "grains' wall contacts: LAMMPS hands per-atom state only to a fix of the style that "
      "wrote it, and wall/aggjkr and wall/aggjkr/omp are two styles. Resume as the file was "
      "written, with or without -sf omp (the pair style may change)",
      id);
  if (resume) error->all(FLERR, msg);
  if (comm->me == 0) error->warning(FLERR, msg);
}

/* ----------------------------------------------------------------------
   grains whose centres lie behind a wall when the fix starts are an error
------------------------------------------------------------------------- */

void FixWallAggJKR::check_grains_inside()
{
  const double ztop = top_position(elapsed());
  bigint nbad = 0;
  tagint first = 0;
  double zfirst = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double z = atom->x[i][2];
    if (z < zlo || z > ztop) {
      if (nbad == 0) {
        first = atom->tag[i];
        zfirst = z;
      }
      nbad++;
    }
  }
  bigint all;
  MPI_Allreduce(&nbad, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all) {
    int me_bad = nbad > 0 ? comm->me : comm->nprocs;
    int who;
    MPI_Allreduce(&me_bad, &who, 1, MPI_INT, MPI_MIN, world);
    double info[2] = {(double) first, zfirst};
    MPI_Bcast(info, 2, MPI_DOUBLE, who, world);
    error->all(FLERR,
               "Fix wall/aggjkr: {} grain(s) start behind a wall (e.g. atom {} at z = {}, walls at "
               "{} and {}); move the walls or the grains",
               all, (tagint) info[0], info[1], zlo, ztop);
  }
}

/* ---------------------------------------------------------------------- */

FixWallAggJKR *FixWallAggJKR::find(LAMMPS *lmp, const std::string &id, const std::string &who)
{
  const int ifix = lmp->modify->find_fix(id);
  if (ifix < 0)
    lmp->error->all(FLERR,
                    "{}: fix ID '{}' does not exist; give the ID of the fix wall/aggjkr", who, id);
  auto wall = dynamic_cast<FixWallAggJKR *>(lmp->modify->fix[ifix]);
  if (!wall) lmp->error->all(FLERR, "{}: fix '{}' is not a fix wall/aggjkr", who, id);
  return wall;
}

/* ---------------------------------------------------------------------- */


double FixWallAggJKR::top_position(double t) const
{
  switch (squeeze) {
    case EXPONENTIAL:
      return zlo + (zhi0 - zlo) * exp(-t / tau);
    case VELOCITY:
      return zhi0 - speed * t;
    default:
      return zhi0;
  }
}

double FixWallAggJKR::top_velocity(double t) const
{
  switch (squeeze) {
    case EXPONENTIAL:
      return -(top_position(t) - zlo) / tau;
    case VELOCITY:
      return -speed;
    default:
      return 0.0;
  }
}

/* ---------------------------------------------------------------------- */

Contact FixWallAggJKR::wall_contact(int itype, double radius) const
{
  // a flat wall: R* = r
  const AggJKR::ContactMaterial &m = type_wall[itype];
  return AggJKR::make_contact(radius, m.estar, m.gamma, m.damping);
}

/* ----------------------------------------------------------------------
   JKR force of one grain on one wall (positive: pushes grain and wall
   apart), with the contact's hysteresis kept in state[i][wall]
------------------------------------------------------------------------- */

double FixWallAggJKR::wall_force(int i, int wall, double delta, double rate, double vwall,
                                 bool advance, WallSums &sums)
{
  const bool was = state[i][wall] > 0.5;
  if (!was && delta < 0.0) return 0.0;
  // init() checks the types the group had then; a grain added later (fix
  // deposit, create_atoms) may be of a type that pair aggjkr leaves alone.
  // Noted here and stopped after the loop, which may be an OpenMP region
  // (wall/aggjkr/omp), where an error would abort the process
  if (!type_has_wall[atom->type[i]]) {
    if (sums.untyped == 0) {
      sums.untyped = atom->tag[i];
      sums.untyped_type = atom->type[i];
    }
    return 0.0;
  }
  const Contact c = wall_contact(atom->type[i], atom->radius[i]);
  if (!AggJKR::in_contact(c, was, delta)) {
    state[i][wall] = 0.0;
    sums.break_energy += AggJKR::break_energy_ratio() * c.Fc * c.delta0;
    if (frictional)    // and what the springs held at the last step
      sums.break_energy += AggJKR::stored_spring_energy(
          wall_tangential(atom->type[i], atom->radius[i], c),
          &state[i][2 + AggJKR::TANGENTIAL_HISTORY * wall]);
    return 0.0;
  }
  if (frictional && !was)    // a new contact's springs are relaxed
    for (int q = 0; q < AggJKR::TANGENTIAL_HISTORY; q++)
      state[i][2 + AggJKR::TANGENTIAL_HISTORY * wall + q] = 0.0;
  state[i][wall] = 1.0;
  const AggJKR::ContactForce cf = AggJKR::contact_force(c, delta, rate);
  sums.energy += cf.energy;
  sums.contacts[wall] += 1.0;
  sums.power += cf.damping * rate;
  if (frictional) wall_springs(i, wall, c, delta, vwall, advance, sums);
  return cf.elastic + cf.damping;
}

/* ----------------------------------------------------------------------
   the tangential springs of grain i on a wall (flat, not rotating, moving
   along z at vwall): force in the wall's plane and torque on the grain
------------------------------------------------------------------------- */

AggJKR::Tangential FixWallAggJKR::wall_tangential(int itype, double radius,
                                                  const Contact &c) const
{
  // the wall is an elastic body of the contact's material (as its E*):
  // G* and G_t of two like bodies
  const AggJKR::ContactMaterial &m = type_wall[itype];
  return AggJKR::make_tangential(c, radius, m.gstar, m.gtwist, m.nu, m.roll_crit);
}

void FixWallAggJKR::wall_springs(int i, int wall, const Contact &c, double delta, double vwall,
                                 bool advance, WallSums &sums)
{
  double **v = atom->v, **omega = atom->omega;
  const AggJKR::Tangential t = wall_tangential(atom->type[i], atom->radius[i], c);
  AggJKR::TangentialMotion m;
  // from the wall to the grain: up from the bottom wall, down from the top
  m.nx = m.ny = 0.0;
  m.nz = wall == BOTTOM ? 1.0 : -1.0;
  m.lever_i = atom->radius[i] - delta;    // the grain's centre to the wall
  m.lever_j = 0.0;
  m.vx = v[i][0];
  m.vy = v[i][1];
  m.vz = v[i][2] - vwall;
  m.wix = omega[i][0];
  m.wiy = omega[i][1];
  m.wiz = omega[i][2];
  m.wjx = m.wjy = m.wjz = 0.0;
  double *springs = &state[i][2 + AggJKR::TANGENTIAL_HISTORY * wall];
  AggJKR::TangentialHistory h{springs[0], springs[1], springs[2], springs[3],
                              springs[4], springs[5], springs[6], springs[7]};
  AggJKR::TangentialResult out;
  // x = a/a0 of the normal contact, as pair aggjkr passes it
  const double x = AggJKR::contact_radius_ratio(delta / c.delta0);
  AggJKR::tangential_step(t, m, x, advance ? update->dt : 0.0, h, out);
  const double values[AggJKR::TANGENTIAL_HISTORY] = {h.zeta_x, h.zeta_y, h.zeta_z, h.xi_x,
                                                     h.xi_y,   h.xi_z,   h.phi,  h.x_last};
  for (int q = 0; q < AggJKR::TANGENTIAL_HISTORY; q++) springs[q] = values[q];
  atom->f[i][0] += out.fx;
  atom->f[i][1] += out.fy;
  atom->f[i][2] += out.fz;
  atom->torque[i][0] += out.tix;
  atom->torque[i][1] += out.tiy;
  atom->torque[i][2] += out.tiz;
  sums.energy += out.energy;
  sums.slip_energy += out.dissipated;
  sums.stiffening += out.stiffening;
}

/* ----------------------------------------------------------------------
   the walls' forces on local grains from..to-1; their sums into sums
------------------------------------------------------------------------- */

void FixWallAggJKR::wall_range(int from, int to, double ztop, double vtop, WallSums &sums)
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  for (int i = from; i < to; i++) {
    if (!(mask[i] & groupbit)) continue;
    // bottom: delta = r - (z - zlo), grows as the grain moves down
    const double delta_bottom = radius[i] - (x[i][2] - zlo);
    // top: delta = r - (ztop - z), grows as the grain rises or the wall comes down
    const double delta_top = radius[i] - (ztop - x[i][2]);
    // most grains touch neither wall and are not held by one: skipped here
    // without the calls (wall_force returns 0 for them and changes nothing)
    if (delta_bottom < 0.0 && delta_top < 0.0 && state[i][BOTTOM] <= 0.5 && state[i][TOP] <= 0.5)
      continue;
    const double fb = wall_force(i, BOTTOM, delta_bottom, -v[i][2], 0.0, advancing, sums);
    const double ft = wall_force(i, TOP, delta_top, v[i][2] - vtop, vtop, advancing, sums);
    f[i][2] += fb - ft;
    sums.force[BOTTOM] += fb;
    sums.force[TOP] += ft;
  }
}

FixWallAggJKR::WallSums FixWallAggJKR::sum_walls(double ztop, double vtop)
{
  WallSums sums;
  wall_range(0, atom->nlocal, ztop, vtop, sums);
  return sums;
}

/* ---------------------------------------------------------------------- */

void FixWallAggJKR::post_force(int /*vflag*/)
{
  // a step of the run: the grains moved on by dt, and so does the wall
  elapsed_time += update->dt;
  check_changed_radii();
  apply_walls(true);
}

void FixWallAggJKR::apply_walls(bool step_taken)
{
  const double t = elapsed();
  const double ztop = top_position(t);
  const double vtop = top_velocity(t);
  if (ztop <= zlo)
    error->all(FLERR,
               "Fix wall/aggjkr: the top wall reached the bottom wall at step {} ({}); stop the "
               "run earlier or squeeze more slowly",
               update->ntimestep,
               squeeze == EXPONENTIAL ? fmt::format("squeeze exp {}: the gap underflows", tau)
                                      : fmt::format("squeeze velocity {}", speed));

  // the springs move at the steps of a run, not at its setup
  advancing = step_taken;
  // a setup that continues a step (after read_restart or the previous
  // run) evaluates the walls with the velocities of that step's forces,
  // as pair aggjkr does its contacts (FixAggJKRStats::continuing)
  FixAggJKRStats *stats = pair ? pair->stats_fix() : nullptr;
  const bool continuing = !step_taken && stats && stats->continuing();
  if (continuing) stats->use_force_velocities();
  const WallSums sums = sum_walls(ztop, vtop);
  if (continuing) stats->release_force_velocities();
  if (sums.untyped) {
    const int itype = sums.untyped_type;
    error->one(FLERR,
               "Fix wall/aggjkr: grain {} of atom type {} reached a wall, and pair aggjkr has "
               "no material for that type (pair_coeff {} {}, or NULL under pair_style hybrid): "
               "give the fix 'material E nu gamma C_D', set the type's material, or keep such "
               "grains out of the fix group",
               sums.untyped, itype, itype, itype);
  }
  step_sum[STEP_FORCE_BOTTOM] = sums.force[BOTTOM];
  step_sum[STEP_FORCE_TOP] = sums.force[TOP];
  step_sum[STEP_WALL_ENERGY] = sums.energy;
  step_sum[STEP_CONTACTS_BOTTOM] = sums.contacts[BOTTOM];
  step_sum[STEP_CONTACTS_TOP] = sums.contacts[TOP];
  totals[TOTAL_BREAK_ENERGY] += sums.break_energy;
  totals[TOTAL_SLIP_ENERGY] += sums.slip_energy;
  totals[TOTAL_STIFFENING] += sums.stiffening;
  const double power_sum = sums.power;

  // running totals at each step of a run (not in the setup of one): work by
  // the walls (trapezoid in the force over each wall displacement since the
  // previous evaluation) and damping losses
  {
    const double pos[2] = {zlo, ztop};
    const double force[2] = {step_sum[STEP_FORCE_BOTTOM], step_sum[STEP_FORCE_TOP]};
    if (step_taken) {
      // a wall moving by dz does work F_wall_on_grains . dz on the grains:
      // +F at the bottom (force up, dz up), -F at the top
      totals[TOTAL_WORK_BOTTOM] +=
          0.5 * (prev_force[BOTTOM] + force[BOTTOM]) * (pos[BOTTOM] - prev_position[BOTTOM]);
      totals[TOTAL_WORK_TOP] -=
          0.5 * (prev_force[TOP] + force[TOP]) * (pos[TOP] - prev_position[TOP]);
      totals[TOTAL_DAMPING_ENERGY] += power_sum * update->dt;
    }
    for (int w = 0; w < 2; w++) {
      prev_force[w] = force[w];
      prev_position[w] = pos[w];
    }
  }
  reduced = false;
}

/* ---------------------------------------------------------------------- */

void FixWallAggJKR::reduce()
{
  if (reduced) return;
  // one reduction: the step's sums, the totals and the grains' volume
  constexpr int TOTAL = NSTEP_SUMS, VOLUME = NSTEP_SUMS + NTOTALS, NREDUCE = VOLUME + 1;
  double local[NREDUCE], all[NREDUCE];
  for (int k = 0; k < NSTEP_SUMS; k++) local[k] = step_sum[k];
  for (int k = 0; k < NTOTALS; k++) local[TOTAL + k] = totals[k];
  double vol = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) vol += atom->radius[i] * atom->radius[i] * atom->radius[i];
  local[VOLUME] = 4.0 * AggJKR::JKR_PI / 3.0 * vol;
  MPI_Allreduce(local, all, NREDUCE, MPI_DOUBLE, MPI_SUM, world);

  const double t = elapsed();
  const double ztop = top_position(t);
  const double area = domain->xprd * domain->yprd;
  global[FORCE_BOTTOM] = all[STEP_FORCE_BOTTOM];
  global[FORCE_TOP] = all[STEP_FORCE_TOP];
  global[PRESSURE_BOTTOM] = all[STEP_FORCE_BOTTOM] / area;
  global[PRESSURE_TOP] = all[STEP_FORCE_TOP] / area;
  global[GAP] = ztop - zlo;
  global[TOP_POSITION] = ztop;
  global[TOP_SPEED] = -top_velocity(t);
  global[FILLING] = all[VOLUME] / (area * (ztop - zlo));
  global[WORK_BOTTOM] = all[TOTAL + TOTAL_WORK_BOTTOM];
  global[WORK_TOP] = all[TOTAL + TOTAL_WORK_TOP];
  global[WALL_ENERGY] = all[STEP_WALL_ENERGY];
  global[DAMPING_ENERGY] = all[TOTAL + TOTAL_DAMPING_ENERGY];
  global[BREAK_ENERGY] = all[TOTAL + TOTAL_BREAK_ENERGY];
  global[CONTACTS_BOTTOM] = all[STEP_CONTACTS_BOTTOM];
  global[CONTACTS_TOP] = all[STEP_CONTACTS_TOP];
  global[SLIP_ENERGY] = all[TOTAL + TOTAL_SLIP_ENERGY];
  global[STIFFENING] = all[TOTAL + TOTAL_STIFFENING];
  global[SQUEEZE_TIME] = t;
  reduced = true;
}

double FixWallAggJKR::compute_scalar()
{
  reduce();
  return global[WALL_ENERGY];
}

double FixWallAggJKR::compute_vector(int n)
{
  reduce();
  return global[n];
}

/* ----------------------------------------------------------------------
   global restart: elapsed time and running totals (all ranks call this)
------------------------------------------------------------------------- */

// first value of the global restart data: the format, negative (data that
// begins with a value >= 0, the elapsed time, is of format 1)
static constexpr double RESTART_FORMAT = -4.0;
static constexpr int RESTART_HEAD = 7;

void FixWallAggJKR::write_restart(FILE *fp)
{
  // the squeeze settings go along so that a resumed run can check them
  const double head[RESTART_HEAD] = {RESTART_FORMAT, elapsed(), (double) squeeze, tau, speed,
                                     zhi0, zlo};
  AggJKR::write_summed(fp, world, comm->me, head, RESTART_HEAD, totals, NTOTALS);
}

void FixWallAggJKR::restart(char *buf)
{
  double first;
  memcpy(&first, buf, sizeof(double));
  if (first != RESTART_FORMAT)
    error->all(FLERR,
               "Fix wall/aggjkr {}: the restart file holds the walls' state in format {}, this "
               "build reads format {} only: resume the run with the USER-AGGJKR version that "
               "wrote the file, or start anew from a data file (write_data with that version)",
               id, first < 0.0 ? -first : 1.0, -RESTART_FORMAT);
  double head[RESTART_HEAD];
  AggJKR::read_summed(buf, comm->me, head, RESTART_HEAD, totals, NTOTALS);
  elapsed_time = head[1];
  // the wall's position is zlo + (zhi0 - zlo) f(t): other settings than
  // those the file was written with would move it at once
  const bool same = (int) head[2] == (int) squeeze && head[3] == tau && head[4] == speed &&
      head[5] == zhi0 && head[6] == zlo;
  if (!same) {
    const char *mode[3] = {"none", "exp", "velocity"};
    const int m = (int) head[2];
    error->all(FLERR,
               "Fix wall/aggjkr {}: the restart file was written with squeeze {} (tau {}, "
               "speed {}), zlo {} and zhi {}; this fix has squeeze {} (tau {}, speed {}), "
               "zlo {} and zhi {}: the walls would jump. Give the same settings (e.g. the "
               "same -var tau). A fix with another ID starts a new squeeze at t = 0 from "
               "the zlo and zhi of its command, with no wall contacts: to go on from the "
               "walls' present positions give it zlo and zhi where they are now",
               id, (m >= 0 && m <= 2) ? mode[m] : "?", head[3], head[4], head[6], head[5],
               mode[squeeze], tau, speed, zlo, zhi0);
  }
  // the grains are checked against the restored walls too (setup)
  restored = true;
}

/* ----------------------------------------------------------------------
   per-grain contact state: grows, migrates and is restarted with the grain
------------------------------------------------------------------------- */

double FixWallAggJKR::memory_usage()
{
  return (double) atom->nmax * state_width * sizeof(double);
}

void FixWallAggJKR::grow_arrays(int nmax)
{
  memory->grow(state, nmax, state_width, "wall/aggjkr:state");
}

void FixWallAggJKR::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int q = 0; q < state_width; q++) state[j][q] = state[i][q];
}

void FixWallAggJKR::set_arrays(int i)
{
  for (int q = 0; q < state_width; q++) state[i][q] = 0.0;
}

int FixWallAggJKR::pack_exchange(int i, double *buf)
{
  for (int q = 0; q < state_width; q++) buf[q] = state[i][q];
  return state_width;
}

int FixWallAggJKR::unpack_exchange(int nlocal, double *buf)
{
  for (int q = 0; q < state_width; q++) state[nlocal][q] = buf[q];
  return state_width;
}

int FixWallAggJKR::pack_restart(int i, double *buf)
{
  // first value: the count including itself, as other fixes expect
  buf[0] = 1 + state_width;
  for (int q = 0; q < state_width; q++) buf[1 + q] = state[i][q];
  return 1 + state_width;
}

void FixWallAggJKR::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  // the file's width: a frictionless file has the contact flags only, and
  // its springs start relaxed here
  const int width = MIN(static_cast<int>(extra[nlocal][m]) - 1, state_width);
  contacts_restored = true;
  set_arrays(nlocal);
  for (int q = 0; q < width; q++) state[nlocal][q] = extra[nlocal][m + 1 + q];
}

int FixWallAggJKR::size_restart(int /*nlocal*/)
{
  return 1 + state_width;
}

int FixWallAggJKR::maxsize_restart()
{
  return 1 + state_width;
}
