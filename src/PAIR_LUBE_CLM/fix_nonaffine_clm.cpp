/* ----------------------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only
------------------------------------------------------------------------- */

#include "fix_nonaffine_clm.h"
#include "input_args.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "memory.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {

// values of the global restart record, in this order
enum GlobalRestart { STRAIN, WINDOW_TIME, WINDOW_COUNT, NGLOBAL };

// per-atom values moved with an atom (exchange, restart): output + window sum
constexpr int PERATOM_VALUES = FixNonaffineCLM::NCOLUMNS + 3;

}    // namespace

/* ---------------------------------------------------------------------- */

FixNonaffineCLM::FixNonaffineCLM(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), window(0), strain(0.0), window_time(0.0), window_count(0),
    output(nullptr), window_sum(nullptr)
{
  parse_keywords(narg - 3, arg + 3);

  restart_global = 1;
  restart_peratom = 1;
  peratom_flag = 1;
  size_peratom_cols = NCOLUMNS;
  peratom_freq = 1;
  vector_flag = 1;
  size_vector = 4;
  global_freq = 1;
  extvector = 0;

  FixNonaffineCLM::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);

  create_attribute = 1;    // atoms created later start from zero (set_arrays)
  for (int i = 0; i < atom->nlocal; i++) FixNonaffineCLM::set_arrays(i);
}

/* ---------------------------------------------------------------------- */

FixNonaffineCLM::~FixNonaffineCLM()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(output);
  memory->destroy(window_sum);
}

/* ---------------------------------------------------------------------- */

void FixNonaffineCLM::parse_keywords(int nkeys, char **keys)
{
  for (int k = 0; k < nkeys; k += 2) {
    const std::string key = keys[k];
    if (k + 1 >= nkeys)
      error->all(FLERR, "Illegal fix nonaffine/clm command: keyword {} needs a value", key);
    if (key == "window") {
      window = LubeCLM::integer_arg(lmp, "Fix nonaffine/clm", "window", keys[k + 1],
                                    "fix ID group nonaffine/clm [window N]");
      if (window < 0)
        error->all(FLERR, "Fix nonaffine/clm: window = {} must be >= 0 (steps; 0 = off)", window);
    } else {
      error->all(FLERR, "Unknown fix nonaffine/clm keyword: {}", key);
    }
  }
}

/* ---------------------------------------------------------------------- */

int FixNonaffineCLM::setmask()
{
  return POST_INTEGRATE;
}

void FixNonaffineCLM::init()
{
  // rRESPA calls post_integrate_respa, which would leave the displacements frozen
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix nonaffine/clm does not support run_style respa");
}

/* ----------------------------------------------------------------------
   v_i minus the streaming velocity of the deforming box at the mid-step
   position (x has moved by dt*v in initial_integrate): h_rate . lamda + h_ratelo
------------------------------------------------------------------------- */

void FixNonaffineCLM::fluctuation(int i, double dv[3]) const
{
  const double *v = atom->v[i];
  const double *x = atom->x[i];
  const double half_dt = 0.5 * update->dt;
  double midstep[3] = {x[0] - half_dt * v[0], x[1] - half_dt * v[1], x[2] - half_dt * v[2]};
  double lamda[3];
  domain->x2lamda(midstep, lamda);

  const double *h_rate = domain->h_rate;
  const double *h_ratelo = domain->h_ratelo;
  dv[0] = v[0] - (h_rate[0] * lamda[0] + h_rate[5] * lamda[1] + h_rate[4] * lamda[2] + h_ratelo[0]);
  dv[1] = v[1] - (h_rate[1] * lamda[1] + h_rate[3] * lamda[2] + h_ratelo[1]);
  dv[2] = v[2] - (h_rate[2] * lamda[2] + h_ratelo[2]);
}

/* ---------------------------------------------------------------------- */

void FixNonaffineCLM::group_mean_fluctuation(double mean[3]) const
{
  const int *mask = atom->mask;
  double local[4] = {0.0, 0.0, 0.0, 0.0};    // sum of dv, count
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) {
      double dv[3];
      fluctuation(i, dv);
      for (int k = 0; k < 3; k++) local[k] += dv[k];
      local[3] += 1.0;
    }
  double total[4];
  MPI_Allreduce(local, total, 4, MPI_DOUBLE, MPI_SUM, world);
  for (int k = 0; k < 3; k++) mean[k] = total[3] > 0.0 ? total[k] / total[3] : 0.0;
}

/* ----------------------------------------------------------------------
   after fix nve/sphere moved atoms with the half-step velocity
------------------------------------------------------------------------- */

void FixNonaffineCLM::post_integrate()
{
  const double dt = update->dt;
  double mean[3];
  group_mean_fluctuation(mean);

  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) {
      double dv[3];
      fluctuation(i, dv);
      for (int k = 0; k < 3; k++) {
        const double step = dt * (dv[k] - mean[k]);
        output[i][DX + k] += step;
        window_sum[i][k] += step;
      }
    }

  strain += domain->h_rate[5] / domain->yprd * dt;

  if (window > 0) {
    window_time += dt;
    window_count++;
    if (update->ntimestep % window == 0) close_window();
  }
}

/* ----------------------------------------------------------------------
   windows end on multiples of the window length, so that output every
   window length sees fresh averages; a shorter first window (fix defined
   between multiples) is discarded
------------------------------------------------------------------------- */

void FixNonaffineCLM::close_window()
{
  const bool complete = window_count == window;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    for (int k = 0; k < 3; k++) {
      if (complete && (mask[i] & groupbit)) output[i][VBAR_X + k] = window_sum[i][k] / window_time;
      window_sum[i][k] = 0.0;
    }
  }
  window_time = 0.0;
  window_count = 0;
}

/* ----------------------------------------------------------------------
   0-2: <dx^2>, <dy^2>, <dz^2> over the group; 3: accumulated strain
------------------------------------------------------------------------- */

double FixNonaffineCLM::compute_vector(int n)
{
  if (n == 3) return strain;

  const int *mask = atom->mask;
  double local = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) local += output[i][DX + n] * output[i][DX + n];
  double total = 0.0;
  MPI_Allreduce(&local, &total, 1, MPI_DOUBLE, MPI_SUM, world);
  const bigint count = group->count(igroup);
  return count > 0 ? total / static_cast<double>(count) : 0.0;
}

/* ---------------------------------------------------------------------- */

void FixNonaffineCLM::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  double list[NGLOBAL];
  list[STRAIN] = strain;
  list[WINDOW_TIME] = window_time;
  list[WINDOW_COUNT] = static_cast<double>(window_count);
  const int size = NGLOBAL * sizeof(double);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list, sizeof(double), NGLOBAL, fp);
}

/* ---------------------------------------------------------------------- */

void FixNonaffineCLM::restart(char *buf)
{
  double list[NGLOBAL];
  std::memcpy(list, buf, sizeof(list));
  strain = list[STRAIN];
  window_time = list[WINDOW_TIME];
  window_count = static_cast<bigint>(list[WINDOW_COUNT]);
}

/* ----------------------------------------------------------------------
   per-atom restart record: its length, then the PERATOM_VALUES values
------------------------------------------------------------------------- */

int FixNonaffineCLM::pack_restart(int i, double *buf)
{
  buf[0] = PERATOM_VALUES + 1;
  return pack_exchange(i, buf + 1) + 1;
}

/* ---------------------------------------------------------------------- */

void FixNonaffineCLM::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  unpack_exchange(nlocal, &extra[nlocal][m + 1]);
}

/* ---------------------------------------------------------------------- */

int FixNonaffineCLM::size_restart(int /*nlocal*/)
{
  return PERATOM_VALUES + 1;
}

/* ---------------------------------------------------------------------- */

int FixNonaffineCLM::maxsize_restart()
{
  return PERATOM_VALUES + 1;
}

/* ---------------------------------------------------------------------- */

void FixNonaffineCLM::grow_arrays(int nmax)
{
  memory->grow(output, nmax, NCOLUMNS, "nonaffine/clm:output");
  memory->grow(window_sum, nmax, 3, "nonaffine/clm:window_sum");
  array_atom = output;
}

/* ---------------------------------------------------------------------- */

void FixNonaffineCLM::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int k = 0; k < NCOLUMNS; k++) output[j][k] = output[i][k];
  for (int k = 0; k < 3; k++) window_sum[j][k] = window_sum[i][k];
}

/* ---------------------------------------------------------------------- */

void FixNonaffineCLM::set_arrays(int i)
{
  for (int k = 0; k < NCOLUMNS; k++) output[i][k] = 0.0;
  for (int k = 0; k < 3; k++) window_sum[i][k] = 0.0;
}

/* ---------------------------------------------------------------------- */

int FixNonaffineCLM::pack_exchange(int i, double *buf)
{
  int m = 0;
  for (int k = 0; k < NCOLUMNS; k++) buf[m++] = output[i][k];
  for (int k = 0; k < 3; k++) buf[m++] = window_sum[i][k];
  return m;
}

/* ---------------------------------------------------------------------- */

int FixNonaffineCLM::unpack_exchange(int nlocal, double *buf)
{
  int m = 0;
  for (int k = 0; k < NCOLUMNS; k++) output[nlocal][k] = buf[m++];
  for (int k = 0; k < 3; k++) window_sum[nlocal][k] = buf[m++];
  return m;
}

/* ---------------------------------------------------------------------- */

double FixNonaffineCLM::memory_usage()
{
  return static_cast<double>(atom->nmax) * PERATOM_VALUES * sizeof(double);
}
