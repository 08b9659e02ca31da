/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR package for LAMMPS
------------------------------------------------------------------------- */

#include "aggjkr_cores.h"

#include "comm.h"
#include "error.h"
#include "lammps.h"

#include <cstring>
#include <thread>
#include <vector>
#if defined(__linux__)
#include <sched.h>
#endif

using namespace LAMMPS_NS;

static int cores_of_this_process()
{
#if defined(__linux__) && defined(CPU_COUNT)
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof(set), &set) == 0) return CPU_COUNT(&set);
#endif
  return (int) std::thread::hardware_concurrency();
}

void LAMMPS_NS::aggjkr_check_threads_and_cores(LAMMPS *lmp, const std::string &who,
                                        const std::string &keyword, bool strict)
{
  Comm *comm = lmp->comm;
  Error *error = lmp->error;
  MPI_Comm world = lmp->world;
  // package omp sets one thread count for all ranks; the binding is per rank
  const int nthreads = comm->nthreads;
  int bound = cores_of_this_process();
  if (bound <= 0) bound = nthreads;    // unknown: nothing to say
  int fewest = bound;
  MPI_Allreduce(&bound, &fewest, 1, MPI_INT, MPI_MIN, world);
  if (nthreads > fewest) {
    const std::string msg = fmt::format(
        "{}: a rank has {} OpenMP threads but may run on only {} core(s) (its CPU "
        "affinity); its threads take turns. Bind each rank to as many cores as threads (Open "
        "MPI: mpirun --map-by slot:PE={} or --bind-to none) or lower 'package omp'",
        who, nthreads, fewest, nthreads);
    if (strict) error->all(FLERR, msg);
    if (comm->me == 0) error->warning(FLERR, msg);
  }
  if (!strict) return;

  // ranks on this node: by processor name (MPI-1, also in LAMMPS's MPI stubs)
  char name[MPI_MAX_PROCESSOR_NAME] = {0};
  int len = 0;
  MPI_Get_processor_name(name, &len);
  std::vector<char> names((size_t) comm->nprocs * MPI_MAX_PROCESSOR_NAME);
  MPI_Allgather(name, MPI_MAX_PROCESSOR_NAME, MPI_CHAR, names.data(), MPI_MAX_PROCESSOR_NAME,
                MPI_CHAR, world);
  int ranks_here = 0;
  for (int p = 0; p < comm->nprocs; p++)
    if (strncmp(name, &names[(size_t) p * MPI_MAX_PROCESSOR_NAME], MPI_MAX_PROCESSOR_NAME) == 0)
      ranks_here++;
  const int online = (int) std::thread::hardware_concurrency();
  // the lowest rank on an oversubscribed node names it, and all ranks stop
  // together (error->one from several ranks at once lost the message)
  const int over = (online > 0 && ranks_here * nthreads > online) ? comm->me : comm->nprocs;
  int first = comm->nprocs;
  MPI_Allreduce(&over, &first, 1, MPI_INT, MPI_MIN, world);
  if (first == comm->nprocs) return;
  int numbers[2] = {ranks_here, online};
  MPI_Bcast(numbers, 2, MPI_INT, first, world);
  MPI_Bcast(name, MPI_MAX_PROCESSOR_NAME, MPI_CHAR, first, world);
  name[MPI_MAX_PROCESSOR_NAME - 1] = '\0';
  error->all(FLERR,
             "{} ({}): {} ranks x {} OpenMP threads on node {} need {} cores, but it has {}; "
             "use fewer ranks per node or fewer threads",
             who, keyword, numbers[0], nthreads, name, numbers[0] * nthreads, numbers[1]);
}
