/* ----------------------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only
------------------------------------------------------------------------- */

#include "compute_stress_clm.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "input_args.h"
#include "pair_lubricate_clm.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;

static constexpr int NPER = 6 * PairLubricateCLM::NPARTS;    // per-atom columns
static const char USAGE[] = "compute ID group stress/clm [ke temp-ID] [rate gdot]";

/* ---------------------------------------------------------------------- */

ComputeStressCLM::ComputeStressCLM(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pair(nullptr), peratom(false), id_temp(nullptr), temperature(nullptr), rate(-1.0),
    rows(nullptr), nmax(0), stress(nullptr)
{
  // stress/clm: global rows; stress/clm/atom: per-atom parts. Two styles, so
  // that global averages do not make LAMMPS tally the per-atom virial.
  peratom = utils::strmatch(style, "/atom$");
  if (peratom) {
    peratom_flag = 1;
    size_peratom_cols = NPER;
    pressatomflag = 1;
    comm_reverse = NPER;
  } else {
    array_flag = 1;
    size_array_rows = NROWS;
    size_array_cols = NCOLS;
    extarray = 0;
    vector_flag = 1;
    size_vector = 3;
    extvector = 0;
    pressflag = 1;
  }
  timeflag = 1;
  // the global rows come from the pair's global virial, which has no groups
  if (!peratom && igroup != 0)
    error->all(FLERR,
               "Compute stress/clm: the global stress is the whole system's: use group all (or "
               "compute stress/clm/atom, summed over a group, for a part of it), not group {}",
               arg[1]);

  std::vector<std::string> seen;
  int iarg = 3;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (peratom)
      error->all(FLERR, "Compute stress/clm/atom takes no keywords, got {}", key);
    // an unknown word first: a stray number is an extra argument, not a keyword without value
    if (key != "ke" && key != "rate")
      error->all(FLERR, "Unknown compute stress/clm keyword: {} (usage: {})", key, USAGE);
    LubeCLM::require_once(lmp, "Compute stress/clm", seen, key);
    if (iarg + 1 >= narg)
      error->all(FLERR, "Illegal compute {} command: keyword {} needs a value", style, key);
    if (key == "ke") {
      delete[] id_temp;
      id_temp = utils::strdup(arg[iarg + 1]);
    } else if (key == "rate") {
      rate = LubeCLM::number_arg(lmp, "Compute stress/clm", "rate", arg[iarg + 1], USAGE);
      if (rate <= 0.0) error->all(FLERR, "Compute stress/clm: rate = {} must be > 0", rate);
    }
    iarg += 2;
  }

  if (!peratom) {
    memory->create(rows, NROWS, NCOLS, "stress/clm:rows");
    array = rows;
    vector = new double[size_vector];
  }
}

ComputeStressCLM::~ComputeStressCLM()
{
  delete[] id_temp;
  delete[] vector;
  memory->destroy(rows);
  memory->destroy(stress);
}

/* ---------------------------------------------------------------------- */

void ComputeStressCLM::init()
{
  pair = dynamic_cast<PairLubricateCLM *>(force->pair_match("^lubricate/clm", 0, 0));
  if (!pair) error->all(FLERR, "Compute {} requires pair_style lubricate/clm", style);

  temperature = nullptr;
  if (id_temp) {
    temperature = modify->get_compute_by_id(id_temp);
    if (!temperature)
      error->all(FLERR, "Compute stress/clm: could not find temperature compute ID {}", id_temp);
    if (!temperature->tempflag)
      error->all(FLERR, "Compute stress/clm: compute {} does not compute temperature", id_temp);
  }
}

/* ----------------------------------------------------------------------
   rows in pressure units with LAMMPS's sign (P > 0 for repulsion)
------------------------------------------------------------------------- */

void ComputeStressCLM::compute_array()
{
  invoked_array = update->ntimestep;
  if (update->vflag_global != invoked_array)
    error->all(FLERR, "Virial was not tallied on needed timestep (compute stress/clm)");

  constexpr int NV = PairLubricateCLM::NVIRIAL;
  static_assert(NV == NCOLS, "one column per virial component");
  double local[PairLubricateCLM::NPARTS * NV], parts[PairLubricateCLM::NPARTS * NV];
  for (int p = 0; p < PairLubricateCLM::NPARTS; p++)
    for (int k = 0; k < NV; k++) local[NV * p + k] = pair->virial_part[p][k];
  MPI_Allreduce(local, parts, PairLubricateCLM::NPARTS * NV, MPI_DOUBLE, MPI_SUM, world);

  const bool two_d = domain->dimension == 2;
  const double volume = domain->xprd * domain->yprd * (two_d ? 1.0 : domain->zprd);
  const double scale = force->nktv2p / volume;

  double *ke = nullptr;
  if (temperature) {
    if (temperature->invoked_vector != update->ntimestep) temperature->compute_vector();
    ke = temperature->vector;
  }

  for (int k = 0; k < NCOLS; k++) {
    const double fluid = parts[NV * PairLubricateCLM::FLUID + k];
    const double normal = parts[NV * PairLubricateCLM::CONTACT_NORMAL + k];
    const double tangential = parts[NV * PairLubricateCLM::CONTACT_TANGENTIAL + k];
    // the kinetic tensor is symmetric: no antisymmetric columns
    const double kinetic = (ke && k < 6) ? ke[k] : 0.0;
    rows[FLUID][k] = fluid * scale;
    rows[CONTACT_NORMAL][k] = normal * scale;
    rows[CONTACT_TANGENTIAL][k] = tangential * scale;
    rows[CONTACT][k] = (normal + tangential) * scale;
    rows[KINETIC][k] = kinetic * scale;
    rows[TOTAL][k] = (fluid + normal + tangential + kinetic) * scale;
  }
  if (two_d)
    for (auto &row : {TOTAL, FLUID, CONTACT, CONTACT_NORMAL, CONTACT_TANGENTIAL, KINETIC})
      rows[row][2] = rows[row][4] = rows[row][5] = rows[row][7] = rows[row][8] = 0.0;
}

/* ----------------------------------------------------------------------
   P, sigma_xy = -P_xy, eta_r = sigma_xy / (eta_f gdot), with eta_f gdot
   converted to pressure units (vxmu2f: viscosity x velocity x length ->
   force; nktv2p: force / area -> pressure)
------------------------------------------------------------------------- */

void ComputeStressCLM::compute_vector()
{
  invoked_vector = update->ntimestep;
  if (invoked_array != update->ntimestep) compute_array();
  const int dims = domain->dimension;
  double trace = 0.0;
  for (int k = 0; k < dims; k++) trace += rows[TOTAL][k];
  vector[0] = trace / dims;
  vector[1] = -rows[TOTAL][3];
  const double gdot = rate > 0.0 ? rate : domain->h_rate[5] / domain->yprd;
  const double eta = pair->fluid_viscosity();
  const double viscous_stress = eta * gdot * force->vxmu2f * force->nktv2p;
  vector[2] = (gdot != 0.0 && eta > 0.0) ? vector[1] / viscous_stress : 0.0;
}

/* ----------------------------------------------------------------------
   per-atom: fluid, contact normal, contact tangential (6 each), in
   pressure*volume units with the sign of compute stress/atom
------------------------------------------------------------------------- */

void ComputeStressCLM::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (update->vflag_atom != invoked_peratom)
    error->all(FLERR, "Per-atom virial was not tallied on needed timestep (compute stress/clm/atom)");

  if (atom->nmax > nmax) {
    memory->destroy(stress);
    nmax = atom->nmax;
    memory->create(stress, nmax, NPER, "stress/clm:stress");
    array_atom = stress;
  }
  const int nlocal = atom->nlocal;
  const int nall = nlocal + (force->newton_pair ? atom->nghost : 0);
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < NPER; k++) stress[i][k] = pair->vatom_part[i][k];
  if (force->newton_pair) comm->reverse_comm(this);

  const double nktv2p = -force->nktv2p;
  int *mask = atom->mask;
  for (int i = 0; i < nlocal; i++)
    for (int k = 0; k < NPER; k++) stress[i][k] = (mask[i] & groupbit) ? stress[i][k] * nktv2p : 0.0;
}

int ComputeStressCLM::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < NPER; k++) buf[m++] = stress[i][k];
  return m;
}

void ComputeStressCLM::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int i = 0; i < n; i++)
    for (int k = 0; k < NPER; k++) stress[list[i]][k] += buf[m++];
}

double ComputeStressCLM::memory_usage()
{
  return (double) nmax * NPER * sizeof(double);
}
