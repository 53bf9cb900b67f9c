/* ----------------------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only
------------------------------------------------------------------------- */

#include "compute_vcorr_clm.h"

#include "fix_nonaffine_clm.h"
#include "input_args.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "pair.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

ComputeVcorrCLM::ComputeVcorrCLM(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), source(nullptr), list(nullptr), vbar(nullptr), nmax(0),
    local_sums(nullptr), total_sums(nullptr)
{
  if (narg != 6)
    error->all(FLERR,
               "Illegal compute vcorr/clm command: expected 'compute ID group vcorr/clm fix-ID "
               "rmax nbins', got {} arguments after the style",
               narg - 3);
  source_id = arg[3];
  const char *usage = "compute ID group vcorr/clm fix-ID rmax nbins";
  rmax = LubeCLM::number_arg(lmp, "Compute vcorr/clm", "rmax", arg[4], usage);
  if (rmax <= 0.0) error->all(FLERR, "Compute vcorr/clm: rmax = {} must be > 0", rmax);
  nbins = LubeCLM::integer_arg(lmp, "Compute vcorr/clm", "nbins", arg[5], usage);
  if (nbins < 1) error->all(FLERR, "Compute vcorr/clm: nbins = {} must be >= 1", nbins);
  bin_width = rmax / nbins;

  array_flag = 1;
  size_array_rows = nbins;
  size_array_cols = NCOLUMNS;
  extarray = 0;
  comm_forward = 3;

  memory->create(array, nbins, NCOLUMNS, "vcorr/clm:array");
  memory->create(local_sums, 2 * nbins, "vcorr/clm:local_sums");
  memory->create(total_sums, 2 * nbins, "vcorr/clm:total_sums");
  for (int b = 0; b < nbins; b++) {
    array[b][R_CENTRE] = (b + 0.5) * bin_width;
    array[b][CORRELATION] = array[b][PAIR_COUNT] = 0.0;
  }
}

/* ---------------------------------------------------------------------- */

ComputeVcorrCLM::~ComputeVcorrCLM()
{
  memory->destroy(array);
  memory->destroy(local_sums);
  memory->destroy(total_sums);
  memory->destroy(vbar);
}

/* ---------------------------------------------------------------------- */

void ComputeVcorrCLM::init()
{
  find_source();
  check_ghost_cutoff();

  // the occasional list may be reused until the next reneighboring, while
  // atoms drift by up to half the skin: include the skin, as compute rdf does
#if LAMMPS_VERSION_NUMBER < 20260704
  if ((neighbor->style == Neighbor::MULTI) || (neighbor->style == Neighbor::MULTI_OLD))
#else
  if (neighbor->style == Neighbor::MULTI)    // multi/old is gone in 4 Jul 2026
#endif
    error->all(FLERR, "Compute vcorr/clm requires neighbor style bin or nsq");
  auto request = neighbor->add_request(this, NeighConst::REQ_OCCASIONAL);
  request->set_cutoff(rmax + neighbor->skin);
}

/* ---------------------------------------------------------------------- */

void ComputeVcorrCLM::find_source()
{
  Fix *fix = modify->get_fix_by_id(source_id);
  if (!fix) error->all(FLERR, "Compute vcorr/clm: fix ID {} does not exist", source_id);
  source = dynamic_cast<FixNonaffineCLM *>(fix);
  if (!source)
    error->all(FLERR, "Compute vcorr/clm: fix {} is a fix {}, not a fix nonaffine/clm", source_id,
               fix->style);
  if (source->window_steps() == 0)
    error->all(FLERR,
               "Compute vcorr/clm: fix {} has no averaging window: give it 'window N' "
               "(N steps ~ 0.5/(shear rate * dt))",
               source_id);
}

/* ----------------------------------------------------------------------
   the ghost cutoff as Neighbor and Comm will set it (force->init() has
   already run, neighbor->init() has not)
------------------------------------------------------------------------- */

void ComputeVcorrCLM::check_ghost_cutoff() const
{
  const double skin = neighbor->skin;
  const double pair_ghost = force->pair ? force->pair->cutforce + skin : 0.0;
  const double cutghost = std::fmax(pair_ghost, comm->cutghostuser);
  if (rmax + skin > cutghost)
    error->all(FLERR,
               "Compute vcorr/clm: rmax {} plus the neighbor skin {} exceeds the ghost atom "
               "cutoff {}: use 'comm_modify cutoff {}' (or larger)",
               rmax, skin, cutghost, rmax + skin);
}

/* ---------------------------------------------------------------------- */

void ComputeVcorrCLM::init_list(int /*id*/, NeighList *ptr)
{
  list = ptr;
}

/* ---------------------------------------------------------------------- */

void ComputeVcorrCLM::compute_array()
{
  invoked_array = update->ntimestep;

  copy_owned_vbar();
  comm->forward_comm(this);
  neighbor->build_one(list);
  tally_pairs();

  MPI_Allreduce(local_sums, total_sums, 2 * nbins, MPI_DOUBLE, MPI_SUM, world);
  for (int b = 0; b < nbins; b++) {
    const double pairs = total_sums[nbins + b];
    array[b][CORRELATION] = pairs > 0.0 ? total_sums[b] / pairs : 0.0;
    array[b][PAIR_COUNT] = pairs;
  }
}

/* ---------------------------------------------------------------------- */

void ComputeVcorrCLM::copy_owned_vbar()
{
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(vbar);
    memory->create(vbar, nmax, 3, "vcorr/clm:vbar");
  }
  double **fix_output = source->array_atom;
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = 0; k < 3; k++) vbar[i][k] = fix_output[i][FixNonaffineCLM::VBAR_X + k];
}

/* ----------------------------------------------------------------------
   each pair once over all ranks: a half list holds a pair with a ghost on
   both owners' ranks when newton pair is off, so such pairs count half
------------------------------------------------------------------------- */

void ComputeVcorrCLM::tally_pairs()
{
  for (int k = 0; k < 2 * nbins; k++) local_sums[k] = 0.0;

  double **x = atom->x;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const bool newton_pair = force->newton_pair;

  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    if (!(mask[i] & groupbit)) continue;
    const int *neighbors = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = neighbors[jj] & NEIGHMASK;
      if (!(mask[j] & groupbit)) continue;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const int b = static_cast<int>(std::sqrt(dx * dx + dy * dy + dz * dz) / bin_width);
      if (b >= nbins) continue;
      const double weight = (newton_pair || j < nlocal) ? 1.0 : 0.5;
      local_sums[b] += weight * (vbar[i][0] * vbar[j][0] + vbar[i][1] * vbar[j][1] +
                                 vbar[i][2] * vbar[j][2]);
      local_sums[nbins + b] += weight;
    }
  }
}

/* ---------------------------------------------------------------------- */

int ComputeVcorrCLM::pack_forward_comm(int n, int *sendlist, double *buf, int /*pbc_flag*/,
                                       int * /*pbc*/)
{
  int m = 0;
  for (int s = 0; s < n; s++)
    for (int k = 0; k < 3; k++) buf[m++] = vbar[sendlist[s]][k];
  return m;
}

/* ---------------------------------------------------------------------- */

void ComputeVcorrCLM::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < 3; k++) vbar[i][k] = buf[m++];
}

/* ---------------------------------------------------------------------- */

double ComputeVcorrCLM::memory_usage()
{
  return static_cast<double>(nmax) * 3 * sizeof(double) +
      (static_cast<double>(nbins) * NCOLUMNS + 4.0 * nbins) * sizeof(double);
}
