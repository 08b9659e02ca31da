/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR: the OpenMP threads and MPI ranks of a run against the cores
   they may run on (CPU affinity, cores per node), for any style whose
   threaded loops would otherwise take turns on too few cores.
------------------------------------------------------------------------- */

#ifndef LMP_AGGJKR_CORES_H
#define LMP_AGGJKR_CORES_H

#include <string>

namespace LAMMPS_NS {

/* A rank bound to fewer cores than it has OpenMP threads (mpirun binds
   each rank to one core by default) runs its threads in turn: a warning,
   or with 'strict' an error. With 'strict' also ranks x threads per node
   above the node's online cores is an error. 'who' opens the messages
   (e.g. "Pair aggjkr"), 'keyword' names the setting that makes it strict
   (e.g. "check_cores yes"). Collective. */
void aggjkr_check_threads_and_cores(class LAMMPS *lmp, const std::string &who,
                             const std::string &keyword, bool strict);

}    // namespace LAMMPS_NS

#endif
