/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR package for LAMMPS

   normal aggjkr and damping aggjkr, the package's JKR law, and tangential,
   rolling and twisting wada, its springs of Wada et al. (2007), as
   granular sub-models (gran_sub_mod_aggjkr.h). The laws themselves are
   aggjkr_jkr_law.h and aggjkr_tangential_law.h, the checks and mixing of
   materials aggjkr_material.h.
------------------------------------------------------------------------- */

// Only where LAMMPS has the granular sub-model framework (2Aug2023 or
// newer, with the GRANULAR package): the CMake build leaves this file out
// elsewhere (USER-AGGJKR.cmake); in the make build it compiles to nothing.
#if defined(__has_include)
#if __has_include("gran_sub_mod.h")
#define AGGJKR_HAVE_GRAN_SUB_MOD 1
#endif
#endif

#ifdef AGGJKR_HAVE_GRAN_SUB_MOD

#include "gran_sub_mod_aggjkr.h"

#include "aggjkr_jkr_law.h"
#include "aggjkr_material.h"
#include "error.h"
#include "granular_model.h"

#include <cmath>
#include <string>

using namespace LAMMPS_NS;
using namespace Granular_NS;

/* ----------------------------------------------------------------------
   normal aggjkr E nu gamma: both bodies (two grains, or a grain and a
   wall) of this material, 1/E* = 2 (1 - nu^2) / E, as pair aggjkr's
   pair_coeff I J and fix wall/aggjkr
------------------------------------------------------------------------- */

GranSubModNormalAggJKR::GranSubModNormalAggJKR(GranularModel *gm, LAMMPS *lmp) :
    GranSubModNormal(gm, lmp)
{
  num_coeffs = 3;
  material_properties = 1;
  cohesive_flag = 1;
  // contacts last beyond touch (down to delta_c < 0): the pair or wall
  // keeps a contact flag per neighbour and gives it as gm->touch
  beyond_contact = 1;
  contact_radius_flag = 1;
  nsvector = 1;    // the contact radius a (pair granular's single(), fix wall/gran contacts)
  estar = gamma = 0.0;
  gstar = gtwist = nu_contact = 0.0;
  mixed = 0;
  c = AggJKR::Contact{};
  c_reff = -1.0;
  roll_crit = 0.0;
  roll_crit_known = false;
  y = y_delta = felastic = 0.0;
  damp = 0.0;    // no damping coefficient of its own: damping aggjkr has C_D
}

/* ---------------------------------------------------------------------- */

void GranSubModNormalAggJKR::coeffs_to_local()
{
  const AggJKR::Material m{coeffs[0], coeffs[1], coeffs[2], 0.0, 0.0};
  const std::string problem = AggJKR::material_problem(m);
  if (!problem.empty())
    error->all(FLERR, "Granular normal model aggjkr E nu gamma: {}", problem);
  Emod = m.E;
  poiss = m.nu;
  if (!mixed) {
    const AggJKR::ContactMaterial cm = AggJKR::mix(m, m);
    estar = cm.estar;
    gstar = cm.gstar;
    gtwist = cm.gtwist;
    nu_contact = cm.nu;
  }
  gamma = m.gamma;
  c_reff = -1.0;    // the cached contact constants are stale
}

/* ----------------------------------------------------------------------
   unlike types of pair granular that pair_coeff did not set: mixed from
   the two materials as pair aggjkr mixes them (aggjkr_material.h: 1/E*
   summed, geometric mean of gamma; for tangential wada 1/G* summed, G_t
   in series, the mean nu). The coefficients kept for restart files are a
   single material with that E* (and the mean nu).
------------------------------------------------------------------------- */

void GranSubModNormalAggJKR::mix_coeffs(double *icoeffs, double *jcoeffs)
{
  const AggJKR::Material a{icoeffs[0], icoeffs[1], icoeffs[2], 0.0, 0.0};
  const AggJKR::Material b{jcoeffs[0], jcoeffs[1], jcoeffs[2], 0.0, 0.0};
  const AggJKR::ContactMaterial cm = AggJKR::mix(a, b);
  estar = cm.estar;
  gstar = cm.gstar;
  gtwist = cm.gtwist;
  nu_contact = cm.nu;
  mixed = 1;
  coeffs[0] = 2.0 * (1.0 - cm.nu * cm.nu) * cm.estar;
  coeffs[1] = cm.nu;
  coeffs[2] = cm.gamma;
  coeffs_to_local();
}

/* ---------------------------------------------------------------------- */

void GranSubModNormalAggJKR::init()
{
  // LAMMPS's damping models read their coefficient from the normal model,
  // which has none here
  if (gm->damping_model->name != "aggjkr")
    error->all(FLERR,
               "Granular normal model aggjkr needs 'damping aggjkr C_D' (C_D = 0 for none): it "
               "has no damping coefficient for damping {}",
               gm->damping_model->name);
}

/* ---------------------------------------------------------------------- */

void GranSubModNormalAggJKR::set_contact(double reff)
{
  if (reff == c_reff) return;
  c = AggJKR::make_contact(reff, estar, gamma, 0.0);
  c_reff = reff;
  // grains of another size than those pulloff_distance() was asked about
  // (pair granular asks for the largest of each type pair only): the
  // law's range of each new R*, on the rank that evaluates the contact
  const std::string why = range_problem(c, reff, gm->radi, gm->radj);
  if (!why.empty())
    error->one(FLERR, "Granular normal model aggjkr: {}, for the contact of grains of radii "
               "{:.4g} and {:.4g}", why, gm->radi, gm->radj);
}

/* ----------------------------------------------------------------------
   the law's range for a contact of effective radius reff and constants
   contact (aggjkr_material.h),
   as pair aggjkr checks it, with rolling wada also its xi_r_crit against R*
------------------------------------------------------------------------- */

std::string GranSubModNormalAggJKR::range_problem(const AggJKR::Contact &contact, double reff,
                                                  double radi, double radj)
{
  return AggJKR::contact_problem(contact, reff, radi + radj, rolling_critical_displacement());
}

double GranSubModNormalAggJKR::rolling_critical_displacement()
{
  if (!roll_crit_known) {
    const auto *rolling = dynamic_cast<GranSubModRollingWada *>(gm->rolling_model);
    roll_crit = rolling ? rolling->critical_displacement() : 0.0;
    roll_crit_known = true;
  }
  return roll_crit;
}

/* ----------------------------------------------------------------------
   hysteresis: a contact forms at touch (delta >= 0) and lasts while
   delta >= delta_c; gm->touch is the state from the last step
------------------------------------------------------------------------- */

bool GranSubModNormalAggJKR::touch()
{
  // apart and not yet touching (delta < 0), without the square root
  if (!gm->touch && gm->rsq > gm->radsum * gm->radsum) return false;
  set_contact(gm->Reff);
  return AggJKR::in_contact(c, gm->touch, gm->radsum - sqrt(gm->rsq));
}

/* ----------------------------------------------------------------------
   how far beyond touch a contact lasts (-delta_c), for the neighbour
   cutoff of pair granular and the surface search of fix wall/gran/region;
   called outside a contact's evaluation. A radius of 0 is a flat wall
   (fix wall/gran/region asks with radj = 0), R* = the other radius, as
   GranularModel::check_contact() takes it.
------------------------------------------------------------------------- */

double GranSubModNormalAggJKR::pulloff_distance(double radi, double radj)
{
  if (radi < 0.0 || radj < 0.0 || (radi == 0.0 && radj == 0.0)) return 0.0;
  const double reff = (radi == 0.0 || radj == 0.0) ? radi + radj
                                                   : AggJKR::reduced_radius(radi, radj);
  const AggJKR::Contact contact = AggJKR::make_contact(reff, estar, gamma, 0.0);
  // the law's range for these grains: pair granular asks here in init_one
  // on every rank, fix wall/gran/region per grain on its owner, hence
  // error->one
  const std::string why = range_problem(contact, reff, radi, radj);
  if (!why.empty())
    error->one(FLERR, "Granular normal model aggjkr: {}, for grains of radii {:.4g} and {:.4g}",
               why, radi, radj);
  return -contact.delta_c;
}

/* ---------------------------------------------------------------------- */

double GranSubModNormalAggJKR::calculate_contact_radius()
{
  set_contact(gm->Reff);
  y = AggJKR::contact_radius_root(gm->delta * c.delta0_inv);
  y_delta = gm->delta;
  return (y * y) * c.a0;
}

/* ---------------------------------------------------------------------- */

double GranSubModNormalAggJKR::calculate_forces()
{
  // GranularModel asks for the contact radius first (contact_radius_flag)
  if (y_delta != gm->delta || c_reff != gm->Reff) gm->contact_radius = calculate_contact_radius();
  felastic = AggJKR::elastic_force(c.Fc, y);
  if (gm->calculate_svector) gm->svector[index_svector] = gm->contact_radius;
  return felastic;
}

/* ----------------------------------------------------------------------
   the normal force the tangential sub-models limit friction with, as for
   LAMMPS's jkr: |F_E + 2 Fc|
------------------------------------------------------------------------- */

void GranSubModNormalAggJKR::set_fncrit()
{
  Fncrit = fabs(felastic + 2.0 * c.Fc);
}

/* ----------------------------------------------------------------------
   damping aggjkr C_D: F_D = C_D a d(delta)/dt, d(delta)/dt = -vnnr
------------------------------------------------------------------------- */

GranSubModDampingAggJKR::GranSubModDampingAggJKR(GranularModel *gm, LAMMPS *lmp) :
    GranSubModDamping(gm, lmp)
{
  num_coeffs = 1;
  contact_radius_flag = 1;
  normal = nullptr;
  damp = damp_prefactor = 0.0;
}

/* ---------------------------------------------------------------------- */

void GranSubModDampingAggJKR::coeffs_to_local()
{
  // the material rules' check of C_D (on the paper's ice otherwise)
  AggJKR::Material m = AggJKR::ICE;
  m.damping = coeffs[0];
  const std::string problem = AggJKR::material_problem(m);
  if (!problem.empty()) error->all(FLERR, "Granular damping model aggjkr C_D: {}", problem);
  damp = m.damping;
}

/* ---------------------------------------------------------------------- */

void GranSubModDampingAggJKR::init()
{
  // its own coefficient, not the normal model's (GranSubModDamping::init)
  normal = dynamic_cast<GranSubModNormalAggJKR *>(gm->normal_model);
  if (!normal)
    error->all(FLERR,
               "Granular damping model aggjkr needs the normal model aggjkr (its contact "
               "radius), not {}",
               gm->normal_model->name);
}

/* ---------------------------------------------------------------------- */

double GranSubModDampingAggJKR::calculate_forces()
{
  const AggJKR::Contact &cn = normal->contact();
  const double y = normal->root();
  // C_D a, which the tangential sub-models scale their damping with
  damp_prefactor = damp * cn.a0 * (y * y);
  return AggJKR::damping_force(damp * cn.a0, y, -gm->vnnr);
}

/* ----------------------------------------------------------------------
   tangential wada: the sliding, rolling and twisting springs of pair
   aggjkr tangential wada, no coefficients of its own: G*, G_t and nu come
   from the normal model's material (1/G* = 2 (2 - nu1)(1 + nu1)/E1 +
   2 (2 - nu2)(1 + nu2)/E2, 1/G_t = 1/G1 + 1/G2), xi_r_crit from rolling
   wada. History: zeta (3), xi (3), phi, a/a0 of the last step
   (TANGENTIAL_HISTORY values), negated for the partner of a pair as fix
   NEIGH_HISTORY does for pair aggjkr (the law's orientation sign reads
   the symmetric values right from either side).
------------------------------------------------------------------------- */

GranSubModTangentialWada::GranSubModTangentialWada(GranularModel *gm, LAMMPS *lmp) :
    GranSubModTangential(gm, lmp)
{
  num_coeffs = 0;
  size_history = AggJKR::TANGENTIAL_HISTORY;
  contact_radius_flag = 1;
  normal = nullptr;
  rolling = nullptr;
  out = AggJKR::TangentialResult{};
  gap = 0.0;
  k = damp = mu = 0.0;    // read only by LAMMPS's twisting marshall, refused below
}

/* ---------------------------------------------------------------------- */

void GranSubModTangentialWada::init()
{
  normal = dynamic_cast<GranSubModNormalAggJKR *>(gm->normal_model);
  if (!normal)
    error->all(FLERR,
               "Granular tangential model wada needs the normal model aggjkr (its contact "
               "radius and material), not {}",
               gm->normal_model->name);
  // the three springs are one law (aggjkr_tangential_law.h), as pair
  // aggjkr's tangential wada: rolling and twisting are not optional
  rolling = dynamic_cast<GranSubModRollingWada *>(gm->rolling_model);
  if (!rolling || gm->twisting_model->name != "wada")
    error->all(FLERR,
               "Granular tangential model wada needs 'rolling wada xi_r_crit' and 'twisting "
               "wada' (the three springs are one model), not rolling {} and twisting {}",
               gm->rolling_model->name, gm->twisting_model->name);
  // the law's contact geometry is that of two grains; LAMMPS's walls put
  // the contact point at another distance (GranularModel::calculate_forces)
  if (gm->contact_type != PAIR)
    error->all(FLERR,
               "Granular tangential model wada is for pair granular only, not fix wall/gran or "
               "fix wall/gran/region (fix wall/aggjkr has it at flat walls)");
}

/* ----------------------------------------------------------------------
   one step of the three springs (AggJKR::tangential_step) with the motion
   pair aggjkr gives it: contact point at r ri / (ri + rj) from i's centre,
   the history as stored, moved only in steps of a run (history_update)
------------------------------------------------------------------------- */

void GranSubModTangentialWada::calculate_forces()
{
  const AggJKR::Contact &c = normal->contact();
  const double y = normal->root();
  const AggJKR::Tangential t =
      AggJKR::make_tangential(c, gm->Reff, normal->shear_modulus(), normal->twisting_modulus(),
                              normal->contact_poisson(), rolling->critical_displacement());

  AggJKR::TangentialMotion m;
  m.nx = gm->nx[0];
  m.ny = gm->nx[1];
  m.nz = gm->nx[2];
  m.lever_i = gm->r * (gm->radi / gm->radsum);
  m.lever_j = gm->r - m.lever_i;
  m.vx = gm->vi[0] - gm->vj[0];
  m.vy = gm->vi[1] - gm->vj[1];
  m.vz = gm->vi[2] - gm->vj[2];
  m.wix = gm->omegai[0];
  m.wiy = gm->omegai[1];
  m.wiz = gm->omegai[2];
  m.wjx = gm->omegaj[0];
  m.wjy = gm->omegaj[1];
  m.wjz = gm->omegaj[2];

  double *history = &gm->history[history_index];
  AggJKR::TangentialHistory h{history[0], history[1], history[2], history[3],
                              history[4], history[5], history[6], history[7]};
  AggJKR::tangential_step(t, m, y * y, gm->history_update ? gm->dt : 0.0, h, out);
  gm->fs[0] = out.fx;
  gm->fs[1] = out.fy;
  gm->fs[2] = out.fz;
  // GranularModel::calculate_forces applies fs at radi - delta/2 from i's
  // centre and radj - delta/2 from j's; pair aggjkr at lever_i = r ri /
  // (ri + rj) and lever_j = r - lever_i. The arms differ by gap on i and
  // by -gap on j (their sums are both r): rolling wada adds the couple
  // that moves fs to pair aggjkr's point
  gap = (gm->radi - 0.5 * gm->delta) - m.lever_i;
  // pair granular's single() (compute pair/local) evaluates the contact
  // once more, on its stored history: that must leave the springs as they
  // are (under pair granular, the one framework user here, see init(),
  // only single() sets calculate_svector)
  if (gm->calculate_svector) return;
  history[0] = h.zeta_x;
  history[1] = h.zeta_y;
  history[2] = h.zeta_z;
  history[3] = h.xi_x;
  history[4] = h.xi_y;
  history[5] = h.xi_z;
  history[6] = h.phi;
  history[7] = h.x_last;
}

/* ----------------------------------------------------------------------
   rolling wada xi_r_crit: the rolling spring of tangential wada, whose
   couple on i is R* n x fr (GranularModel::calculate_forces), its
   opposite on j. fr = k_r xi / R* (the law's rolling force), plus, for
   unlike radii, gap fs / R*: the framework's torques of fs are
   -(arm) n x fs with arms longer by gap on i and shorter by gap on j
   than pair aggjkr's, and the couple gap n x fs on i (its opposite on j)
   puts them back to pair aggjkr's torques
------------------------------------------------------------------------- */

GranSubModRollingWada::GranSubModRollingWada(GranularModel *gm, LAMMPS *lmp) :
    GranSubModRolling(gm, lmp)
{
  num_coeffs = 1;
  roll_crit = 0.0;
  tangential = nullptr;
}

/* ---------------------------------------------------------------------- */

void GranSubModRollingWada::coeffs_to_local()
{
  // the material rules' check of xi_r_crit (on the paper's ice otherwise)
  AggJKR::Material m = AggJKR::ICE;
  m.roll_crit = coeffs[0];
  std::string problem = AggJKR::material_problem(m);
  if (problem.empty()) problem = AggJKR::friction_problem(m.roll_crit);
  if (!problem.empty()) error->all(FLERR, "Granular rolling model wada: {}", problem);
  roll_crit = m.roll_crit;
}

/* ---------------------------------------------------------------------- */

void GranSubModRollingWada::init()
{
  tangential = dynamic_cast<GranSubModTangentialWada *>(gm->tangential_model);
  if (!tangential)
    error->all(FLERR,
               "Granular rolling model wada needs 'tangential wada' (the three springs are one "
               "model), not tangential {}",
               gm->tangential_model->name);
}

/* ---------------------------------------------------------------------- */

void GranSubModRollingWada::calculate_forces()
{
  const AggJKR::TangentialResult &out = tangential->result();
  const double shift = tangential->lever_gap() / gm->Reff;
  gm->fr[0] = out.roll_fx + shift * out.fx;
  gm->fr[1] = out.roll_fy + shift * out.fy;
  gm->fr[2] = out.roll_fz + shift * out.fz;
}

/* ----------------------------------------------------------------------
   twisting wada: the twisting spring of tangential wada, its torque on i
   along n (phi_crit = 1/(16 pi), no coefficients)
------------------------------------------------------------------------- */

GranSubModTwistingWada::GranSubModTwistingWada(GranularModel *gm, LAMMPS *lmp) :
    GranSubModTwisting(gm, lmp)
{
  num_coeffs = 0;
  tangential = nullptr;
}

/* ---------------------------------------------------------------------- */

void GranSubModTwistingWada::init()
{
  tangential = dynamic_cast<GranSubModTangentialWada *>(gm->tangential_model);
  if (!tangential)
    error->all(FLERR,
               "Granular twisting model wada needs 'tangential wada' (the three springs are one "
               "model), not tangential {}",
               gm->tangential_model->name);
}

/* ---------------------------------------------------------------------- */

void GranSubModTwistingWada::calculate_forces()
{
  gm->magtortwist = tangential->result().twist;
}

#endif
