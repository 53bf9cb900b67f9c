/* -*- c++ -*- ----------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only

   compute contacts/clm: contact numbers, frictional fraction, overlaps and
   fabric of the contacts of pair lubricate/clm, split by friction state.
------------------------------------------------------------------------- */

#ifndef LMP_COMPUTE_CONTACTS_CLM_H
#define LMP_COMPUTE_CONTACTS_CLM_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeContactsCLM : public Compute {
 public:
  ComputeContactsCLM(class LAMMPS *, int, char **);
  ~ComputeContactsCLM() override;
  void init() override;
  void compute_vector() override;

  // entries of the global vector (doc/compute_contacts_clm.rst)
  enum Entry {
    Z_FRICTIONLESS, Z_FRICTIONAL, FRICTIONAL_FRACTION, MEAN_OVERLAP, MAX_OVERLAP,
    FABRIC_FRICTIONLESS, FABRIC_FRICTIONAL = FABRIC_FRICTIONLESS + 6,
    FABRIC_ALL = FABRIC_FRICTIONAL + 6, NENTRIES = FABRIC_ALL + 6
  };

 private:
  class PairLubricateCLM *pair;
};

}    // namespace LAMMPS_NS

#endif
