/* ----------------------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only

   Numeric command arguments whose errors name the argument and the usage:
   utils::numeric() alone says only "Expected floating point parameter
   instead of 'x'", which does not tell a user which of six numbers, or that
   a keyword came where a number belongs. (utils::numeric itself refuses a
   number out of a double's range, 1e309.)
------------------------------------------------------------------------- */

#ifndef LMP_LUBECLM_INPUT_ARGS_H
#define LMP_LUBECLM_INPUT_ARGS_H

#include "error.h"
#include "lammps.h"
#include "utils.h"

#include <algorithm>
#include <string>
#include <vector>

namespace LubeCLM {

// `command` names the command ("Pair style lubricate/clm"), `usage` its syntax
inline double number_arg(LAMMPS_NS::LAMMPS *lmp, const std::string &command, const std::string &name,
                         const std::string &value, const std::string &usage)
{
  if (!LAMMPS_NS::utils::is_double(value))
    lmp->error->all(FLERR, "{}: {} must be a number, got '{}' (usage: {})", command, name, value,
                    usage);
  return LAMMPS_NS::utils::numeric(FLERR, value, false, lmp);
}

inline int integer_arg(LAMMPS_NS::LAMMPS *lmp, const std::string &command, const std::string &name,
                       const std::string &value, const std::string &usage)
{
  if (!LAMMPS_NS::utils::is_integer(value))
    lmp->error->all(FLERR, "{}: {} must be an integer, got '{}' (usage: {})", command, name, value,
                    usage);
  return LAMMPS_NS::utils::inumeric(FLERR, value, false, lmp);
}

// a keyword given twice would silently keep its last value: an error instead
inline void require_once(LAMMPS_NS::LAMMPS *lmp, const std::string &command,
                         std::vector<std::string> &seen, const std::string &key)
{
  if (std::find(seen.begin(), seen.end(), key) != seen.end())
    lmp->error->all(FLERR, "{}: keyword {} is given twice", command, key);
  seen.push_back(key);
}

}    // namespace LubeCLM

#endif
