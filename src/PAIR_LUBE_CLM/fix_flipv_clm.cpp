/* ----------------------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only

   Between two reneighborings LAMMPS leaves atoms that crossed a periodic
   face outside the box; the next Domain::pbc() wraps them and, with fix
   deform ... remap v, shifts their velocity by the box deformation rate.
   A box flip instead wraps them in Domain::remap_all(), without the shift.
   This fix snapshots the y and z image flags after each reneighboring and,
   when the next pre_exchange finds them changed (only a flip changes them
   in between), applies the shift pbc() would have applied.
------------------------------------------------------------------------- */

#include "fix_flipv_clm.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "memory.h"
#include "modify.h"

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {

int y_image(imageint image)
{
  return static_cast<int>((image >> IMGBITS) & IMGMASK) - IMGMAX;
}

int z_image(imageint image)
{
  return static_cast<int>(image >> IMG2BITS) - IMGMAX;
}

}    // namespace

/* ---------------------------------------------------------------------- */

FixFlipVCLM::FixFlipVCLM(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), image_y(nullptr), image_z(nullptr), corrected(0)
{
  if (narg != 3) error->all(FLERR, "Illegal fix flipv/clm command: takes no arguments");
  scalar_flag = 1;
  extscalar = 1;
  FixFlipVCLM::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  for (int i = 0; i < atom->nlocal; i++) image_y[i] = image_z[i] = 0;
}

FixFlipVCLM::~FixFlipVCLM()
{
  atom->delete_callback(id, Atom::GROW);
  memory->destroy(image_y);
  memory->destroy(image_z);
}

int FixFlipVCLM::setmask()
{
#if LAMMPS_VERSION_NUMBER >= 20260704
  return 0;    // LAMMPS 4 Jul 2026 shifts the velocities at flips itself (see init())
#else
  return PRE_EXCHANGE | POST_NEIGHBOR;
#endif
}

/* ----------------------------------------------------------------------
   must see the flip: after fix deform in the list of fixes
------------------------------------------------------------------------- */

void FixFlipVCLM::init()
{
  const auto deforms = modify->get_fix_by_style("^deform");
  if (deforms.empty())
    error->all(FLERR, "Fix flipv/clm requires fix deform ... remap v");
  if (!domain->deform_vremap)
    error->all(FLERR, "Fix flipv/clm requires fix deform with remap v");
  int me = -1, last_deform = -1;
  for (int m = 0; m < modify->nfix; m++) {
    if (modify->fix[m] == this) me = m;
    for (auto *d : deforms)
      if (modify->fix[m] == d) last_deform = m;
  }
  if (me < last_deform)
    error->all(FLERR, "Fix flipv/clm must be defined after fix {} (it corrects what its flips do)",
               modify->fix[last_deform]->id);
  if (domain->h_rate[3] != 0.0)
    error->all(FLERR, "Fix flipv/clm does not support a deforming yz tilt");
#if LAMMPS_VERSION_NUMBER >= 20260704
  if (comm->me == 0)
    error->warning(FLERR, "Fix flipv/clm does nothing with LAMMPS 4 Jul 2026 or later, which "
                          "applies the remap v velocity shift at box flips itself");
#endif
}

/* ---------------------------------------------------------------------- */

void FixFlipVCLM::setup_post_neighbor()
{
  post_neighbor();
}

void FixFlipVCLM::post_neighbor()
{
  imageint *image = atom->image;
  for (int i = 0; i < atom->nlocal; i++) {
    image_y[i] = y_image(image[i]);
    image_z[i] = z_image(image[i]);
  }
}

/* ----------------------------------------------------------------------
   a change since post_neighbor: an atom re-imaged by the flip. Crossing
   up in y (image + 1) pbc() would subtract h_rate[5] from v_x, etc.
------------------------------------------------------------------------- */

void FixFlipVCLM::pre_exchange()
{
  imageint *image = atom->image;
  double **v = atom->v;
  int *mask = atom->mask;
  const double *h_rate = domain->h_rate;
  const int groupbit_deform = domain->deform_groupbit;
  for (int i = 0; i < atom->nlocal; i++) {
    const int dy = y_image(image[i]) - image_y[i];
    const int dz = z_image(image[i]) - image_z[i];
    if ((dy == 0 && dz == 0) || !(mask[i] & groupbit_deform)) continue;
    v[i][0] -= dy * h_rate[5] + dz * h_rate[4];
    v[i][1] -= dy * h_rate[1] + dz * h_rate[3];
    v[i][2] -= dz * h_rate[2];
    image_y[i] += dy;
    image_z[i] += dz;
    corrected++;
  }
}

double FixFlipVCLM::compute_scalar()
{
  bigint all = 0;
  MPI_Allreduce(&corrected, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  return static_cast<double>(all);
}

/* ---------------------------------------------------------------------- */

void FixFlipVCLM::grow_arrays(int nmax)
{
  memory->grow(image_y, nmax, "flipv/clm:image_y");
  memory->grow(image_z, nmax, "flipv/clm:image_z");
}

void FixFlipVCLM::copy_arrays(int i, int j, int /*delflag*/)
{
  image_y[j] = image_y[i];
  image_z[j] = image_z[i];
}

int FixFlipVCLM::pack_exchange(int i, double *buf)
{
  buf[0] = image_y[i];
  buf[1] = image_z[i];
  return 2;
}

int FixFlipVCLM::unpack_exchange(int nlocal, double *buf)
{
  image_y[nlocal] = static_cast<int>(buf[0]);
  image_z[nlocal] = static_cast<int>(buf[1]);
  return 2;
}

double FixFlipVCLM::memory_usage()
{
  return 2.0 * atom->nmax * sizeof(int);
}
