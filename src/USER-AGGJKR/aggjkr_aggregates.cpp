/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR package for LAMMPS
------------------------------------------------------------------------- */

#include "aggjkr_aggregates.h"

#include "atom.h"
#include "comm.h"
#include "compute_chunk_atom.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "memory.h"
#include "modify.h"
#include "utils.h"

using namespace LAMMPS_NS;

AggregateCentres::AggregateCentres(LAMMPS *lmp, const std::string &id, const std::string &style) :
    Pointers(lmp), nchunk(0), ichunk(nullptr), chunk_id(id), who(style), cchunk(nullptr)
{
}

void AggregateCentres::init()
{
  const int icompute = modify->find_compute(chunk_id);
  if (icompute < 0)
    error->all(FLERR,
               "Compute {}: chunk compute ID '{}' does not exist; define it first, e.g. "
               "'compute {} all chunk/atom molecule'",
               who, chunk_id, chunk_id);
  cchunk = dynamic_cast<ComputeChunkAtom *>(modify->compute[icompute]);
  if (!cchunk || std::string(modify->compute[icompute]->style) != "chunk/atom")
    error->all(FLERR, "Compute {}: '{}' is not a compute chunk/atom", who, chunk_id);
}

int AggregateCentres::compute(int groupbit)
{
  nchunk = cchunk->setup_chunks();
  cchunk->compute_ichunk();
  ichunk = cchunk->ichunk;

  // per aggregate: mass, 3 mass-weighted positions, 3 momenta
  const int nsums = 7 * nchunk;
  std::vector<double> local(nsums, 0.0), all(nsums, 0.0);
  double **x = atom->x;
  double **v = atom->v;
  const double *rmass = atom->rmass;
  const double *tmass = atom->mass;
  const int *type = atom->type;
  const imageint *image = atom->image;
  const int *mask = atom->mask;
  bigint outside = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (ichunk[i] <= 0) {
      outside++;
      continue;
    }
    const int c = ichunk[i] - 1;
    const double m = rmass ? rmass[i] : tmass[type[i]];
    double u[3];
    domain->unmap(x[i], image[i], u);
    double *row = &local[7 * c];
    row[0] += m;
    for (int d = 0; d < 3; d++) {
      row[1 + d] += m * u[d];
      row[4 + d] += m * v[i][d];
    }
  }
  MPI_Allreduce(local.data(), all.data(), nsums, MPI_DOUBLE, MPI_SUM, world);
  // a grain in no aggregate is left out of every sum: the statistics would
  // be silently those of a different pile
  bigint outside_all = 0;
  MPI_Allreduce(&outside, &outside_all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (outside_all)
    error->all(FLERR,
               "Compute {}: {} grain(s) of the group belong to no aggregate of compute {} "
               "(molecule ID 0?): read the data file's Molecules section with 'read_data FILE "
               "fix MOLFIX NULL Molecules', or build the pile with aggjkr-build",
               who, outside_all, chunk_id);

  mass.assign(nchunk, 0.0);
  com.assign(3 * nchunk, 0.0);
  vcm.assign(3 * nchunk, 0.0);
  for (int c = 0; c < nchunk; c++) {
    const double *row = &all[7 * c];
    mass[c] = row[0];
    if (row[0] <= 0.0) continue;
    for (int d = 0; d < 3; d++) {
      com[3 * c + d] = row[1 + d] / row[0];
      vcm[3 * c + d] = row[4 + d] / row[0];
    }
    // back into the box, as com/chunk does not, so minimum images work
    domain->remap(&com[3 * c]);
  }
  return nchunk;
}

void LAMMPS_NS::check_ghost_molecules(LAMMPS *lmp, const std::string &who)
{
  Atom *atom = lmp->atom;
  if (!atom->molecule_flag)
    lmp->error->all(FLERR,
                    "{} needs molecule IDs (aggregate membership): read the data file with 'fix "
                    "ID all property/atom mol ghost yes' and 'read_data ... fix ID NULL "
                    "Molecules', or use a molecular atom style",
                    who);
  // without any fix property/atom that communicates ghosts, the IDs cannot
  // be right once ghosts exist, even where this step has none
  bool bordered = atom->molecular != 0;
  for (int k = 0; k < atom->nextra_border; k++)
    if (utils::strmatch(lmp->modify->fix[atom->extra_border[k]]->style, "^property/atom"))
      bordered = true;
  if (!bordered)
    lmp->error->all(FLERR,
                    "{} needs the molecule IDs of ghost atoms: define the fix property/atom "
                    "that holds 'mol' with 'ghost yes', e.g. 'fix mol all property/atom mol "
                    "ghost yes'",
                    who);
  const int nall = atom->nlocal + atom->nghost;
  double **ids = nullptr;
  lmp->memory->create(ids, atom->nmax > 0 ? atom->nmax : 1, 1, "aggjkr:ghost_mol");
  for (int i = 0; i < atom->nlocal; i++) ids[i][0] = (double) atom->molecule[i];
  lmp->comm->forward_comm_array(1, ids);
  int stale = 0;
  for (int i = atom->nlocal; i < nall; i++)
    if (ids[i][0] != (double) atom->molecule[i]) stale = 1;
  lmp->memory->destroy(ids);
  int stale_all = 0;
  MPI_Allreduce(&stale, &stale_all, 1, MPI_INT, MPI_MAX, lmp->world);
  if (stale_all)
    lmp->error->all(FLERR,
                    "{} needs the molecule IDs of ghost atoms, and they are not communicated: "
                    "define the fix property/atom that holds 'mol' with 'ghost yes', e.g. 'fix "
                    "mol all property/atom mol ghost yes'",
                    who);
}
