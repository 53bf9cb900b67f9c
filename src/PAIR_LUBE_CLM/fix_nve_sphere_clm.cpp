/* ----------------------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only
------------------------------------------------------------------------- */

#include "fix_nve_sphere_clm.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "pair_lubricate_clm.h"
#include "update.h"

#include <mpi.h>

using namespace LAMMPS_NS;
using namespace FixConst;

static constexpr double INERTIA = 0.4;    // moment of inertia prefactor of a sphere

/* ---------------------------------------------------------------------- */

FixNVESphereCLM::FixNVESphereCLM(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), pair(nullptr), dtv(0.0), dtf(0.0)
{
  if (narg != 3)
    error->all(FLERR, "Illegal fix nve/sphere/clm command: it takes no arguments (fix ID group "
                      "nve/sphere/clm)");
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Fix nve/sphere/clm requires atom style sphere (radius, rmass, omega, "
                      "torque)");
  time_integrate = 1;
  dynamic_group_allow = 1;
  scalar_flag = 1;
  global_freq = 1;
  extscalar = 0;
  peratom_flag = 1;
  size_peratom_cols = 6;
  peratom_freq = 1;
}

int FixNVESphereCLM::setmask()
{
  return INITIAL_INTEGRATE | FINAL_INTEGRATE;
}

void FixNVESphereCLM::init()
{
  pair = dynamic_cast<PairLubricateCLM *>(force->pair_match("^lubricate/clm", 0));
  if (!pair)
    error->all(FLERR, "Fix nve/sphere/clm requires pair_style lubricate/clm (or /omp): its "
                      "squeeze resistance is what the fix integrates implicitly");
  if (force->pair != pair)
    error->all(FLERR, "Fix nve/sphere/clm does not support pair_style hybrid: use pair_style "
                      "lubricate/clm alone");
  pair->request_self_squeeze();
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && atom->radius[i] == 0.0)
      error->one(FLERR, "Fix nve/sphere/clm requires finite-size spheres (atom {} has radius 0)",
                 atom->tag[i]);
  reset_dt();
}

void FixNVESphereCLM::setup(int)
{
  array_atom = pair->self_squeeze();
}

void FixNVESphereCLM::reset_dt()
{
  dtv = update->dt;
  dtf = 0.5 * update->dt * force->ftm2v;
}

/* ----------------------------------------------------------------------
   v += (m I + dt S)^-1 dt/2 F (S from the last force evaluation), omega as
   fix nve/sphere. The inverse is the adjugate of the 3x3 matrix, which is
   symmetric positive definite (S is a sum of positive rank-one terms).
------------------------------------------------------------------------- */

void FixNVESphereCLM::kick(double **squeeze)
{
  double **v = atom->v, **f = atom->f, **omega = atom->omega, **torque = atom->torque;
  double *radius = atom->radius, *rmass = atom->rmass;
  int *mask = atom->mask;
  int nlocal = atom->nlocal;
  if (igroup == atom->firstgroup) nlocal = atom->nfirst;
  // dt S in mass units: S is force per velocity, dt ftm2v (= 2 dtf) turns it into a mass
  const double a = 2.0 * dtf;
  const double dtfrotate = dtf / INERTIA;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double m = rmass[i];
    const double *s = squeeze[i];
    const double xx = m + a * s[0], yy = m + a * s[1], zz = m + a * s[2];
    const double xy = a * s[3], xz = a * s[4], yz = a * s[5];
    const double cxx = yy * zz - yz * yz, cyy = xx * zz - xz * xz, czz = xx * yy - xy * xy;
    const double cxy = xz * yz - xy * zz, cxz = xy * yz - xz * yy, cyz = xy * xz - xx * yz;
    const double scale = dtf / (xx * cxx + xy * cxy + xz * cxz);
    const double fx = f[i][0], fy = f[i][1], fz = f[i][2];
    v[i][0] += scale * (cxx * fx + cxy * fy + cxz * fz);
    v[i][1] += scale * (cxy * fx + cyy * fy + cyz * fz);
    v[i][2] += scale * (cxz * fx + cyz * fy + czz * fz);

    const double dtirotate = dtfrotate / (radius[i] * radius[i] * m);
    omega[i][0] += dtirotate * torque[i][0];
    omega[i][1] += dtirotate * torque[i][1];
    omega[i][2] += dtirotate * torque[i][2];
  }
}

void FixNVESphereCLM::initial_integrate(int)
{
  kick(pair->self_squeeze());
  double **x = atom->x, **v = atom->v;
  int *mask = atom->mask;
  int nlocal = atom->nlocal;
  if (igroup == atom->firstgroup) nlocal = atom->nfirst;
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) {
      x[i][0] += dtv * v[i][0];
      x[i][1] += dtv * v[i][1];
      x[i][2] += dtv * v[i][2];
    }
}

void FixNVESphereCLM::final_integrate()
{
  array_atom = pair->self_squeeze();    // reallocated when the atom arrays grow
  kick(array_atom);
}

/* ----------------------------------------------------------------------
   how far beyond the explicit limit the step is: the largest
   dt trace(S_i) / m_i over the group (explicit velocity Verlet needs it
   below ~1 for an isolated pair and below ~1/Z for Z touching partners)
------------------------------------------------------------------------- */

double FixNVESphereCLM::compute_scalar()
{
  double **squeeze = pair ? pair->self_squeeze() : nullptr;
  double local = 0.0;
  if (squeeze) {
    const double a = update->dt * force->ftm2v;
    for (int i = 0; i < atom->nlocal; i++)
      if (atom->mask[i] & groupbit) {
        const double ratio = a * (squeeze[i][0] + squeeze[i][1] + squeeze[i][2]) / atom->rmass[i];
        if (ratio > local) local = ratio;
      }
  }
  double all = 0.0;
  MPI_Allreduce(&local, &all, 1, MPI_DOUBLE, MPI_MAX, world);
  return all;
}
