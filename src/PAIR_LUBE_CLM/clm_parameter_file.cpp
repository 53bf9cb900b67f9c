/* ----------------------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only
------------------------------------------------------------------------- */

#include "clm_parameter_file.h"

#include "comm.h"
#include "error.h"
#include "potential_file_reader.h"
#include "utils.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

using namespace LAMMPS_NS;

namespace {
const char *const VALUE_NAMES[4] = {"kn", "kt", "mu", "F_CL"};
}

ClmParameterSet ClmParameterFile::read(const std::string &file, const std::string &name)
{
  // found flag + kn kt mu F_CL, filled on rank 0
  double buf[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
  std::vector<std::string> known;
  if (comm->me == 0) {
    // the reader checks UNITS: against the units in use, and stops on rank 0
    // with the path it tried when the file cannot be opened
    PotentialFileReader reader(lmp, file, "lubricate/clm");
    char *line;
    while ((line = reader.next_line(5))) {
      try {
        ValueTokenizer values(line);
        const std::string set = values.next_string();
        if (values.count() != 5)
          error->one(FLERR,
                     "Pair coeff lubricate/clm: set {} in {} needs 4 values kn kt mu F_CL, has {}",
                     set, file, values.count() - 1);
        // a set given twice is an error whichever set is asked for: the file is ambiguous
        if (std::find(known.begin(), known.end(), set) != known.end())
          error->one(FLERR, "Pair coeff lubricate/clm: set {} appears twice in {}", set, file);
        known.push_back(set);
        // decimal numbers only, as on the pair_coeff line (strtod would take nan, inf, 0x1p3)
        double set_values[4];
        for (int m = 0; m < 4; m++) {
          const std::string word = values.next_string();
          set_values[m] = utils::is_double(word) ? std::strtod(word.c_str(), nullptr) : NAN;
          if (!std::isfinite(set_values[m]))
            error->one(FLERR,
                       "Pair coeff lubricate/clm: set {} in {}: {} must be a finite decimal "
                       "number, got '{}'",
                       set, file, VALUE_NAMES[m], word);
        }
        if (set != name) continue;
        buf[0] = 1.0;
        for (int m = 0; m < 4; m++) buf[m + 1] = set_values[m];
      } catch (TokenizerException &e) {
        error->one(FLERR, "Pair coeff lubricate/clm: bad line in {}: {}", file, e.what());
      }
    }
  }
  MPI_Bcast(buf, 5, MPI_DOUBLE, 0, world);
  if (buf[0] == 0.0) {
    std::string list;    // only rank 0 has it, and only rank 0 prints
    for (const auto &k : known) list += " " + k;
    error->all(FLERR, "Pair coeff lubricate/clm: no parameter set {} in {} (it has:{})", name, file,
               list);
  }
  return {buf[1], buf[2], buf[3], buf[4]};
}
