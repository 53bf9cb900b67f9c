/* ----------------------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only
------------------------------------------------------------------------- */

#include "compute_contacts_clm.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "neigh_list.h"
#include "pair_lubricate_clm.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;

namespace {

// running sums of one class of contacts (frictionless or frictional)
struct ContactSums {
  double count = 0.0;
  double nn[6] = {0, 0, 0, 0, 0, 0};    // sum of n n: xx yy zz xy xz yz

  void add(double weight, const double n[3])
  {
    count += weight;
    nn[0] += weight * n[0] * n[0];
    nn[1] += weight * n[1] * n[1];
    nn[2] += weight * n[2] * n[2];
    nn[3] += weight * n[0] * n[1];
    nn[4] += weight * n[0] * n[2];
    nn[5] += weight * n[1] * n[2];
  }
};

// A = (1/N_c) sum n n - I/dims (traceless); in 2d the normals lie in the xy plane, so
// I/2 there and A_zz = 0; zero for no contacts
void fabric(const double count, const double *nn, const int dims, double *out)
{
  for (int k = 0; k < 6; k++) out[k] = 0.0;
  if (count <= 0.0) return;
  for (int k = 0; k < 6; k++) {
    const bool in_plane_diagonal = k < dims;
    out[k] = nn[k] / count - (in_plane_diagonal ? 1.0 / dims : 0.0);
  }
}

}    // namespace

/* ---------------------------------------------------------------------- */

ComputeContactsCLM::ComputeContactsCLM(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pair(nullptr)
{
  if (narg != 3) error->all(FLERR, "Illegal compute contacts/clm command: takes no arguments");
  vector_flag = 1;
  size_vector = NENTRIES;
  extvector = 0;
  vector = new double[NENTRIES];
}

ComputeContactsCLM::~ComputeContactsCLM()
{
  delete[] vector;
}

void ComputeContactsCLM::init()
{
  pair = dynamic_cast<PairLubricateCLM *>(force->pair_match("^lubricate/clm", 0, 0));
  if (!pair) error->all(FLERR, "Compute contacts/clm requires pair_style lubricate/clm");
}

/* ----------------------------------------------------------------------
   contacts (overlapping pairs, both atoms in the group) from the pair's
   own neighbour list at the current positions
------------------------------------------------------------------------- */

void ComputeContactsCLM::compute_vector()
{
  invoked_vector = update->ntimestep;
  if (!pair->list) error->all(FLERR, "Compute contacts/clm: the pair has no neighbor list yet (run first)");

  double **x = atom->x;
  double *radius = atom->radius;
  int *type = atom->type;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const bool newton_pair = force->newton_pair;
  NeighList *list = pair->list;

  ContactSums frictionless, frictional;
  double overlap_sum = 0.0, overlap_max = 0.0;

  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    if (!(mask[i] & groupbit)) continue;
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (!(mask[j] & groupbit)) continue;
      const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
      const double rsq = del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
      const double radsum = radius[i] + radius[j];
      if (rsq >= radsum * radsum || rsq == 0.0) continue;

      // a pair with a ghost is seen by both owners when newton is off
      const double weight = (newton_pair || j < nlocal) ? 1.0 : 0.5;
      const double r = std::sqrt(rsq);
      const double n[3] = {del[0] / r, del[1] / r, del[2] / r};
      const LubeCLM::ContactCoeffs c = pair->contact_coeffs(type[i], type[j]);
      const double overlap = radsum - r;
      if (c.kn * overlap > c.fcl)
        frictional.add(weight, n);
      else
        frictionless.add(weight, n);
      const double relative = overlap / LubeCLM::pair_diameter(radius[i], radius[j]);
      overlap_sum += weight * relative;
      overlap_max = std::fmax(overlap_max, relative);
    }
  }

  // reduce: counts, n n sums and the overlap sum; the maximum separately
  double local[15], total[15];
  local[0] = frictionless.count;
  local[1] = frictional.count;
  local[2] = overlap_sum;
  for (int k = 0; k < 6; k++) {
    local[3 + k] = frictionless.nn[k];
    local[9 + k] = frictional.nn[k];
  }
  MPI_Allreduce(local, total, 15, MPI_DOUBLE, MPI_SUM, world);
  double max_all = 0.0;
  MPI_Allreduce(&overlap_max, &max_all, 1, MPI_DOUBLE, MPI_MAX, world);

  const double natoms = static_cast<double>(group->count(igroup));
  const double ncontacts = total[0] + total[1];
  vector[Z_FRICTIONLESS] = natoms > 0 ? 2.0 * total[0] / natoms : 0.0;
  vector[Z_FRICTIONAL] = natoms > 0 ? 2.0 * total[1] / natoms : 0.0;
  vector[FRICTIONAL_FRACTION] = ncontacts > 0 ? total[1] / ncontacts : 0.0;
  vector[MEAN_OVERLAP] = ncontacts > 0 ? total[2] / ncontacts : 0.0;
  vector[MAX_OVERLAP] = max_all;
  const int dims = domain->dimension;
  fabric(total[0], &total[3], dims, &vector[FABRIC_FRICTIONLESS]);
  fabric(total[1], &total[9], dims, &vector[FABRIC_FRICTIONAL]);
  double nn_all[6];
  for (int k = 0; k < 6; k++) nn_all[k] = total[3 + k] + total[9 + k];
  fabric(ncontacts, nn_all, dims, &vector[FABRIC_ALL]);
}
