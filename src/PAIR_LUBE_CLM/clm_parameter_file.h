/* ----------------------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only
------------------------------------------------------------------------- */

// Named parameter sets of pair lubricate/clm in a LAMMPS potential file:
// lines "name kn kt mu F_CL" after a first line with DATE: and UNITS:
// (potentials/ness_sun_2016.clm). Read by rank 0, broadcast to all ranks.

#ifndef LUBECLM_CLM_PARAMETER_FILE_H
#define LUBECLM_CLM_PARAMETER_FILE_H

#include "pointers.h"

#include <string>

namespace LAMMPS_NS {

struct ClmParameterSet {
  double kn, kt, mu, fcl;
};

class ClmParameterFile : protected Pointers {
 public:
  explicit ClmParameterFile(class LAMMPS *lmp) : Pointers(lmp) {}
  // the set `name` of `file` (searched like every potential file: as given,
  // then in $LAMMPS_POTENTIALS); an error on all ranks if it is absent
  ClmParameterSet read(const std::string &file, const std::string &name);
};

}    // namespace LAMMPS_NS

#endif
