/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR package for LAMMPS

   normal aggjkr and damping aggjkr, the package's JKR law as granular
   sub-models (gran_sub_mod_aggjkr.h). The law itself is aggjkr_jkr_law.h,
   the checks and mixing of materials aggjkr_material.h.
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
  mixed = 0;
  c = AggJKR::Contact{};
  c_reff = -1.0;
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
  if (!mixed) estar = AggJKR::mix(m, m).estar;
  gamma = m.gamma;
  c_reff = -1.0;    // the cached contact constants are stale
}

/* ----------------------------------------------------------------------
   unlike types of pair granular that pair_coeff did not set: mixed from
   the two materials as pair aggjkr mixes them (aggjkr_material.h: 1/E*
   summed, geometric mean of gamma). The coefficients kept for restart
   files are a single material with that E* (and the mean nu).
------------------------------------------------------------------------- */

void GranSubModNormalAggJKR::mix_coeffs(double *icoeffs, double *jcoeffs)
{
  const AggJKR::Material a{icoeffs[0], icoeffs[1], icoeffs[2], 0.0, 0.0};
  const AggJKR::Material b{jcoeffs[0], jcoeffs[1], jcoeffs[2], 0.0, 0.0};
  const AggJKR::ContactMaterial cm = AggJKR::mix(a, b);
  estar = cm.estar;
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
  // the law's range for these grains (aggjkr_material.h), as pair aggjkr
  // checks it: pair granular asks here in init_one on every rank, fix
  // wall/gran/region per grain on its owner, hence error->one
  const std::string why = AggJKR::contact_problem(contact, reff, radi + radj, 0.0);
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

#endif
