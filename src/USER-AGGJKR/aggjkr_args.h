/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR package for LAMMPS

   A command's arguments as one line, so that an error about their number
   or their form can show the user what the style was given.
------------------------------------------------------------------------- */

#ifndef LMP_AGGJKR_ARGS_H
#define LMP_AGGJKR_ARGS_H

#include <string>

namespace AggJKR {

// 'a b c' from arg[first] ... arg[narg - 1]
inline std::string args_text(int narg, char **arg, int first = 0)
{
  std::string text;
  for (int i = first; i < narg; i++) {
    if (i > first) text += ' ';
    text += arg[i];
  }
  return text;
}

}    // namespace AggJKR

#endif
