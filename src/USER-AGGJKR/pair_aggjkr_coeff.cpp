/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR package for LAMMPS

   pair_style aggjkr, its coefficients: pair_coeff (numbers, a material
   file, or 'mix'), the mixing of unlike types, and the coefficients in
   restart and data files. The material rules themselves are
   aggjkr_material.h; the force loop is pair_aggjkr.cpp.
------------------------------------------------------------------------- */

#include "aggjkr_args.h"
#include "pair_aggjkr.h"

#include "aggjkr_jkr_law.h"
#include "aggjkr_material.h"
#include "aggjkr_tangential_law.h"
#include "atom.h"
#include "comm.h"
#include "error.h"
#include "memory.h"
#include "potential_file_reader.h"
#include "utils.h"

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

using namespace LAMMPS_NS;
using AggJKR::Contact;

// pair restart data: the settings (write_restart_settings, which pair_style
// hybrid writes alone), then the coefficients. The settings begin with the
// format, negative (data that begins with 0 or 1, setflag[1][1], is of
// format 1); format 3 has the settings tangential and check_cores
static constexpr int RESTART_FORMAT = -3;

/* ----------------------------------------------------------------------
   the per-type-pair arrays: coefficients, their mixed constants, and the
   contact constants of monodisperse type pairs
------------------------------------------------------------------------- */

void PairAggJKR::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  memory->create(cutsq, n, n, "pair:cutsq");
  pairmat = (Material **) memory->smalloc(n * sizeof(Material *), "pair:pairmat");
  fixed_contact = (Contact **) memory->smalloc(n * sizeof(Contact *), "pair:fixed_contact");
  Material *mblock = (Material *) memory->smalloc(n * n * sizeof(Material), "pair:pairmat");
  Contact *cblock = (Contact *) memory->smalloc(n * n * sizeof(Contact), "pair:fixed_contact");
  fixed_tangential = (AggJKR::Tangential **) memory->smalloc(n * sizeof(AggJKR::Tangential *),
                                                             "pair:fixed_tangential");
  auto *tblock = (AggJKR::Tangential *) memory->smalloc(n * n * sizeof(AggJKR::Tangential),
                                                        "pair:fixed_tangential");
  for (int i = 0; i < n; i++) {
    pairmat[i] = mblock + i * n;
    fixed_contact[i] = cblock + i * n;
    fixed_tangential[i] = tblock + i * n;
  }
  memory->create(estar, n, n, "pair:estar");
  memory->create(gamma_ij, n, n, "pair:gamma");
  memory->create(damping_ij, n, n, "pair:damping");
  memory->create(gstar, n, n, "pair:gstar");
  memory->create(gtwist, n, n, "pair:gtwist");
  memory->create(nu_ij, n, n, "pair:nu");
  memory->create(roll_crit_ij, n, n, "pair:roll_crit");
  memory->create(explicit_coeff, n, n, "pair:explicit_coeff");
  memory->create(fixed_flag, n, n, "pair:fixed_flag");
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      setflag[i][j] = explicit_coeff[i][j] = fixed_flag[i][j] = 0;
      estar[i][j] = gamma_ij[i][j] = damping_ij[i][j] = 0.0;
      gstar[i][j] = gtwist[i][j] = nu_ij[i][j] = roll_crit_ij[i][j] = 0.0;
      pairmat[i][j] = Material{0.0, 0.0, 0.0, 0.0, 0.0};
    }
  type_rmin = new double[n];
  type_rmax = new double[n];
  type_mmin = new double[n];
}

/* ----------------------------------------------------------------------
   pair_coeff I J E nu gamma C_D
   pair_coeff * * FILE mat1 mat2 ... (one material name per atom type)
------------------------------------------------------------------------- */

void PairAggJKR::coeff(int narg, char **arg)
{
  if (!allocated) allocate();
  const int ntypes = atom->ntypes;

  if ((narg == 6 || narg == 7) && utils::is_double(arg[2])) {
    int ilo, ihi, jlo, jhi;
    utils::bounds(FLERR, arg[0], 1, ntypes, ilo, ihi, error);
    utils::bounds(FLERR, arg[1], 1, ntypes, jlo, jhi, error);
    Material m;
    m.E = utils::numeric(FLERR, arg[2], false, lmp);
    m.nu = utils::numeric(FLERR, arg[3], false, lmp);
    m.gamma = utils::numeric(FLERR, arg[4], false, lmp);
    m.damping = utils::numeric(FLERR, arg[5], false, lmp);
    m.roll_crit = narg == 7 ? utils::numeric(FLERR, arg[6], false, lmp) : 0.0;
    int count = 0;
    for (int i = ilo; i <= ihi; i++)
      for (int j = MAX(jlo, i); j <= jhi; j++) {
        set_pair(i, j, m);
        count++;
      }
    if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients: no type pair matched");
    return;
  }

  // I J mix: unlike types mix from their own materials (what write_data's
  // 'pair ij' writes for pairs that were not set explicitly)
  if (narg == 3 && strcmp(arg[2], "mix") == 0) {
    int ilo, ihi, jlo, jhi;
    utils::bounds(FLERR, arg[0], 1, ntypes, ilo, ihi, error);
    utils::bounds(FLERR, arg[1], 1, ntypes, jlo, jhi, error);
    int count = 0;
    for (int i = ilo; i <= ihi; i++)
      for (int j = MAX(jlo, i + 1); j <= jhi; j++) {
        explicit_coeff[i][j] = explicit_coeff[j][i] = 0;
        setflag[i][j] = 1;
        count++;
      }
    if (count == 0)
      error->all(FLERR, "pair_coeff {} {} mix: no pair of unlike types matched (a type mixes "
                 "only with another type)", arg[0], arg[1]);
    return;
  }

  if (narg >= 3 && !utils::is_double(arg[2])) {
    if (narg != 3 + ntypes)
      error->all(FLERR,
                 "pair_coeff * * FILE needs one material name per atom type: expected {} "
                 "names after '{}', got {}: '{}'",
                 ntypes, arg[2], narg - 3, AggJKR::args_text(narg, arg, 3));
    if (strcmp(arg[0], "*") != 0 || strcmp(arg[1], "*") != 0)
      error->all(FLERR, "pair_coeff with a material file must use '* *', not '{} {}'", arg[0],
                 arg[1]);
    Material *mat = new Material[ntypes + 1];
    int *found = new int[ntypes + 1];
    read_material_file(arg[2], narg - 3, &arg[3], mat, found);
    // NULL: a type of another pair_style hybrid sub-style
    std::vector<bool> mapped(ntypes + 1, true);
    for (int i = 1; i <= ntypes; i++) mapped[i] = strcmp(arg[2 + i], "NULL") != 0;
    for (int i = 1; i <= ntypes; i++) {
      if (mapped[i] && !found[i])
        error->all(FLERR, "Material '{}' for atom type {} not found in file {}; check the name "
                   "or add a line 'name E nu gamma C_D [xi_r_crit]' to the file", arg[2 + i], i,
                   arg[2]);
    }
    for (int i = 1; i <= ntypes; i++)
      if (mapped[i]) set_pair(i, i, mat[i]);
    // unlike types mix from their materials unless set explicitly later:
    // setflag stays 0 there, as LAMMPS expects of pairs it mixes (init_one
    // mixes them; write_data knows that 'pair ii' suffices)
    for (int i = 1; i <= ntypes; i++)
      for (int j = i + 1; j <= ntypes; j++) {
        if (!mapped[i] || !mapped[j]) continue;
        explicit_coeff[i][j] = 0;
        setflag[i][j] = 0;
      }
    delete[] mat;
    delete[] found;
    return;
  }

  error->all(FLERR,
             "Incorrect args for pair coefficients '{}': use 'pair_coeff I J E nu gamma C_D "
             "[xi_r_crit]' or 'pair_coeff * * FILE material1 ... materialN' (one name per atom "
             "type)", AggJKR::args_text(narg, arg));
}

/* ---------------------------------------------------------------------- */

void PairAggJKR::set_pair(int i, int j, const Material &m)
{
  const std::string problem = AggJKR::material_problem(m);
  if (!problem.empty()) error->all(FLERR, "pair aggjkr: types {} {}: {}", i, j, problem);
  pairmat[i][j] = pairmat[j][i] = m;
  explicit_coeff[i][j] = explicit_coeff[j][i] = 1;
  setflag[i][j] = 1;
}

/* ----------------------------------------------------------------------
   a contact of types i and j: explicit coefficients describe both bodies
   as that material; otherwise each type's own material (pair_coeff I I)
   with 1/E* and 1/G* summed, geometric means for gamma, C_D and
   xi_r_crit, and the mean nu in the sliding limit
------------------------------------------------------------------------- */

void PairAggJKR::mix_pair(int i, int j)
{
  if (!explicit_coeff[i][j] && (!explicit_coeff[i][i] || !explicit_coeff[j][j]))
    error->all(FLERR,
               "pair aggjkr: coefficients for types {} {} are not set and cannot be mixed: "
               "set pair_coeff {} {} and {} {}, or {} {} directly",
               i, j, i, i, j, j, i, j);
  const AggJKR::ContactMaterial m = explicit_coeff[i][j]
      ? AggJKR::mix(pairmat[i][j], pairmat[i][j])
      : AggJKR::mix(pairmat[i][i], pairmat[j][j]);
  estar[i][j] = m.estar;
  gamma_ij[i][j] = m.gamma;
  damping_ij[i][j] = m.damping;
  gstar[i][j] = m.gstar;
  gtwist[i][j] = m.gtwist;
  nu_ij[i][j] = m.nu;
  roll_crit_ij[i][j] = m.roll_crit;
  estar[j][i] = estar[i][j];
  gamma_ij[j][i] = gamma_ij[i][j];
  damping_ij[j][i] = damping_ij[i][j];
  gstar[j][i] = gstar[i][j];
  gtwist[j][i] = gtwist[i][j];
  nu_ij[j][i] = nu_ij[i][j];
  roll_crit_ij[j][i] = roll_crit_ij[i][j];
}

/* ---------------------------------------------------------------------- */

void PairAggJKR::read_material_file(const std::string &file, int nnames, char **names,
                                    Material *mat, int *found)
{
  const int ntypes = atom->ntypes;
  for (int i = 0; i <= ntypes; i++) {
    found[i] = 0;
    mat[i] = Material{0.0, 0.0, 0.0, 0.0, 0.0};
  }

  // rank 0 reads the file (units checked against its UNITS: tag); a
  // malformed line must stop every rank with the same message
  std::string failure;
  if (comm->me == 0) {
    try {
      PotentialFileReader reader(lmp, file, "aggjkr material");
      char *line;
      while ((line = reader.next_line(5))) {
        std::string name;
        Material m;
        const std::string problem = AggJKR::parse_material_line(line, name, m);
        if (!problem.empty()) throw std::runtime_error(problem);
        for (int k = 0; k < nnames; k++)
          if (name == names[k]) {
            mat[k + 1] = m;
            found[k + 1] = 1;
          }
      }
    } catch (std::exception &e) {
      failure = e.what();
    }
  }
  int nfail = failure.size();
  MPI_Bcast(&nfail, 1, MPI_INT, 0, world);
  if (nfail) {
    failure.resize(nfail);
    MPI_Bcast(&failure[0], nfail, MPI_CHAR, 0, world);
    error->all(FLERR,
               "pair aggjkr: cannot read material file {}: {}. Each line must be 'name E nu "
               "gamma C_D [xi_r_crit]' with numbers in the file's units",
               file, failure);
  }
  MPI_Bcast(found, ntypes + 1, MPI_INT, 0, world);
  MPI_Bcast(mat, AggJKR::MATERIAL_VALUES * (ntypes + 1), MPI_DOUBLE, 0, world);
}

/* ---------------------------------------------------------------------- */

const PairAggJKR::Material *PairAggJKR::type_material(int itype) const
{
  if (!allocated || itype < 1 || itype > atom->ntypes || !explicit_coeff[itype][itype])
    return nullptr;
  return &pairmat[itype][itype];
}

/* ---------------------------------------------------------------------- */

void PairAggJKR::write_restart_settings(FILE *fp)
{
  const int format = RESTART_FORMAT;
  const int strict = check_cores ? 1 : 0;
  fwrite(&format, sizeof(int), 1, fp);
  fwrite(&tangential, sizeof(int), 1, fp);
  fwrite(&strict, sizeof(int), 1, fp);
}

/* ----------------------------------------------------------------------
   the model of the restart file's contacts is kept: init_style() stops a
   run whose input asks for another (the history would be misread)
------------------------------------------------------------------------- */

void PairAggJKR::read_restart_settings(FILE *fp)
{
  int values[3] = {0, TANGENTIAL_NONE, 0};
  if (comm->me == 0) utils::sfread(FLERR, &values[0], sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&values[0], 1, MPI_INT, 0, world);
  if (values[0] != RESTART_FORMAT)
    error->all(FLERR,
               "Pair aggjkr: the restart file holds the pair's settings and coefficients in "
               "format {}, this build reads format {} only: resume the run with the USER-AGGJKR "
               "version that wrote the file, or start anew from a data file (write_data with "
               "that version)",
               values[0] < 0 ? -values[0] : 1, -RESTART_FORMAT);
  if (comm->me == 0) utils::sfread(FLERR, &values[1], sizeof(int), 2, fp, nullptr, error);
  MPI_Bcast(&values[1], 2, MPI_INT, 0, world);
  tangential = restart_tangential = values[1];
  check_cores = values[2] != 0;
}

/* ---------------------------------------------------------------------- */

void PairAggJKR::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      fwrite(&explicit_coeff[i][j], sizeof(int), 1, fp);
      fwrite(&pairmat[i][j], sizeof(double), AggJKR::MATERIAL_VALUES, fp);
    }
}

/* ---------------------------------------------------------------------- */

void PairAggJKR::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (me == 0) {
        utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
        utils::sfread(FLERR, &explicit_coeff[i][j], sizeof(int), 1, fp, nullptr, error);
        utils::sfread(FLERR, &pairmat[i][j], sizeof(double), AggJKR::MATERIAL_VALUES, fp,
                      nullptr, error);
      }
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      MPI_Bcast(&explicit_coeff[i][j], 1, MPI_INT, 0, world);
      MPI_Bcast(&pairmat[i][j], AggJKR::MATERIAL_VALUES, MPI_DOUBLE, 0, world);
      pairmat[j][i] = pairmat[i][j];
      explicit_coeff[j][i] = explicit_coeff[i][j];
    }
}

/* ---------------------------------------------------------------------- */

void PairAggJKR::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++) {
    const Material &m = pairmat[i][i];
    fprintf(fp, "%d %.15g %.15g %.15g %.15g", i, m.E, m.nu, m.gamma, m.damping);
    if (m.roll_crit > 0.0) fprintf(fp, " %.15g", m.roll_crit);
    fputc('\n', fp);
  }
}

/* ---------------------------------------------------------------------- */

void PairAggJKR::write_data_all(FILE *fp)
{
  // read_data wants every pair: one that mixes says so (pair_coeff I J mix)
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (!explicit_coeff[i][j]) {
        fprintf(fp, "%d %d mix\n", i, j);
        continue;
      }
      const Material &m = pairmat[i][j];
      fprintf(fp, "%d %d %.15g %.15g %.15g %.15g", i, j, m.E, m.nu, m.gamma, m.damping);
      if (m.roll_crit > 0.0) fprintf(fp, " %.15g", m.roll_crit);
      fputc('\n', fp);
    }
}
