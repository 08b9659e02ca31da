/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR: the few places where LAMMPS 29Sep2021 and current LAMMPS
   differ in API. Style code calls these helpers and reads the same for
   both. Current LAMMPS is recognised by npair_bin.h (the templated
   neighbor-pair classes, 2023 and later), which 29Sep2021 lacks.
------------------------------------------------------------------------- */

#ifndef LMP_AGGJKR_COMPAT_H
#define LMP_AGGJKR_COMPAT_H

#include "error.h"
#include "neighbor.h"
#include "neigh_request.h"

#include <string>

#if defined(__has_include)
#if __has_include("npair_bin.h")
#define AGGJKR_MODERN_LAMMPS 1
#endif
#endif
#ifndef AGGJKR_MODERN_LAMMPS
#define AGGJKR_MODERN_LAMMPS 0
#endif

namespace LAMMPS_NS {
namespace AggJKRCompat {

  // the value of a yes/no keyword (utils::logical is not in 29Sep2021)
  inline bool yes_no(Error *error, const std::string &keyword, int iarg, int narg, char **arg,
                     const std::string &usage)
  {
    if (iarg + 2 > narg) error->all(FLERR, keyword + " needs yes or no: " + usage);
    const std::string value = arg[iarg + 1];
    if (value != "yes" && value != "no")
      error->all(FLERR, keyword + " takes yes or no, not '" + value + "': " + usage);
    return value == "yes";
  }

  // half neighbor list whose per-pair contact state lives in fix NEIGH_HISTORY
  template <class Requester>
  inline void request_half_history_list(Neighbor *neighbor, Requester *req, int instance)
  {
#if AGGJKR_MODERN_LAMMPS
    (void) instance;
    neighbor->add_request(req, NeighConst::REQ_HISTORY);
#else
    int irequest = neighbor->request(req, instance);
    neighbor->requests[irequest]->history = 1;
#endif
  }

  // occasional full neighbor list for a compute
  template <class Requester>
  inline void request_occasional_full_list(Neighbor *neighbor, Requester *req, int instance)
  {
#if AGGJKR_MODERN_LAMMPS
    (void) instance;
    neighbor->add_request(req, NeighConst::REQ_FULL | NeighConst::REQ_OCCASIONAL);
#else
    int irequest = neighbor->request(req, instance);
    neighbor->requests[irequest]->pair = 0;
    neighbor->requests[irequest]->compute = 1;
    neighbor->requests[irequest]->half = 0;
    neighbor->requests[irequest]->full = 1;
    neighbor->requests[irequest]->occasional = 1;
#endif
  }

  // forward communication of a fix's per-atom data (owner -> ghost)
  template <class Comm, class Requester> inline void forward_comm_fix(Comm *comm, Requester *f)
  {
#if AGGJKR_MODERN_LAMMPS
    comm->forward_comm(f);
#else
    comm->forward_comm_fix(f);
#endif
  }
  // reverse communication of a compute's per-atom data (ghost -> owner)
  template <class Comm, class Requester> inline void reverse_comm_compute(Comm *comm, Requester *c)
  {
#if AGGJKR_MODERN_LAMMPS
    comm->reverse_comm(c);
#else
    comm->reverse_comm_compute(c);
#endif
  }

}    // namespace AggJKRCompat
}    // namespace LAMMPS_NS

#endif
