/* ----------------------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only
------------------------------------------------------------------------- */

#include "fix_nve_sphere_clm.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "input_args.h"
#include "memory.h"
#include "pair_lubricate_clm.h"
#include "update.h"
#include "utils.h"

#include <mpi.h>

#include <cmath>
#include <cstddef>
#include <string>

using namespace LAMMPS_NS;
using namespace FixConst;
using LubeCLM::BLOCK;
using LubeCLM::ImplicitPart;

static constexpr double INERTIA = 0.4;    // moment of inertia prefactor of a sphere
static const char FIX_NAME[] = "Fix nve/sphere/clm";
static const char FIX_USAGE[] =
    "fix ID group nve/sphere/clm [implicit normal|full] [tol value] [maxiter N]";
static constexpr int KICK = 6;    // per atom: dU of v and omega

/* ---------------------------------------------------------------------- */

FixNVESphereCLM::FixNVESphereCLM(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), pair(nullptr), dtv(0.0), dtf(0.0), part(ImplicitPart::Normal),
    tolerance(1.0e-5),
    max_iterations(200), kick(nullptr), self_resistance(nullptr), nmax_self(0),
    comm_array(nullptr), comm_stride(0), last_iterations(0), most_iterations(0),
    last_residual(0.0), stiffness(0.0), steps_solved(0), iterations_total(0)
{
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Fix nve/sphere/clm requires atom style sphere (radius, rmass, omega, "
                      "torque)");
  std::vector<std::string> seen;
  for (int iarg = 3; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    if (key != "implicit" && key != "tol" && key != "maxiter")
      error->all(FLERR, "Unknown fix nve/sphere/clm keyword: {} (usage: {})", key, FIX_USAGE);
    LubeCLM::require_once(lmp, FIX_NAME, seen, key);
    if (iarg + 1 >= narg)
      error->all(FLERR, "Illegal fix nve/sphere/clm command: keyword {} needs a value", key);
    const std::string value = arg[iarg + 1];
    if (key == "implicit") {
      if (value == "normal")
        part = ImplicitPart::Normal;
      else if (value == "full")
        part = ImplicitPart::Full;
      else
        error->all(FLERR, "Fix nve/sphere/clm: implicit must be normal or full, not {}", value);
    } else if (key == "tol") {
      tolerance = LubeCLM::number_arg(lmp, FIX_NAME, "tol", arg[iarg + 1], FIX_USAGE);
      if (!(tolerance > 0.0 && tolerance < 1.0))
        error->all(FLERR, "Fix nve/sphere/clm: tol = {} must be > 0 and < 1", tolerance);
    } else {
      max_iterations = LubeCLM::integer_arg(lmp, FIX_NAME, "maxiter", arg[iarg + 1], FIX_USAGE);
      if (max_iterations < 1)
        error->all(FLERR, "Fix nve/sphere/clm: maxiter = {} must be >= 1", max_iterations);
    }
  }
  time_integrate = 1;
  dynamic_group_allow = 1;
  create_attribute = 1;
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 5;
  global_freq = 1;
  extscalar = 0;
  extvector = 0;
  peratom_flag = 1;
  size_peratom_cols = 6;
  peratom_freq = 1;
  comm_forward = 6;           // the search direction (v, omega)
  comm_reverse = BLOCK<6>;    // the blocks of the preconditioner

  FixNVESphereCLM::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  for (int i = 0; i < atom->nlocal; i++) FixNVESphereCLM::set_arrays(i);
}

FixNVESphereCLM::~FixNVESphereCLM()
{
  if (copymode) return;
  atom->delete_callback(id, Atom::GROW);
  memory->destroy(kick);
  memory->destroy(self_resistance);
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
                      "lubrication is what the fix integrates implicitly");
  if (force->pair != pair)
    error->all(FLERR, "Fix nve/sphere/clm does not support pair_style hybrid: use pair_style "
                      "lubricate/clm alone");
  if (pair->law() == LubeCLM::ResistanceSet::StockPoly)
    error->all(FLERR, "Fix nve/sphere/clm does not support pair_style lubricate/clm resistance "
                      "poly: stock's law is not equal and opposite, so it has no symmetric "
                      "resistance to take implicitly; integrate it with fix nve/sphere below "
                      "the squeeze limit");
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix nve/sphere/clm does not support run_style respa");
  pair->request_lubricated_pairs();
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && atom->radius[i] == 0.0)
      error->one(FLERR, "Fix nve/sphere/clm requires finite-size spheres (atom {} has radius 0)",
                 atom->tag[i]);
  reset_dt();
}

void FixNVESphereCLM::reset_dt()
{
  dtv = update->dt;
  dtf = 0.5 * update->dt * force->ftm2v;
}

/* ----------------------------------------------------------------------
   the forces of the setup give the kick of the first half step (the solve
   starts from zero, so a restarted run repeats the uninterrupted one)
------------------------------------------------------------------------- */

void FixNVESphereCLM::setup(int)
{
  last_iterations = most_iterations = 0;
  steps_solved = iterations_total = 0;
  solve(false);
}

void FixNVESphereCLM::solve(bool warm)
{
  if (part == ImplicitPart::Full)
    solve_system<6>(warm);
  else
    solve_system<3>(warm);
}

void FixNVESphereCLM::initial_integrate(int)
{
  half_kick();
  double **x = atom->x, **v = atom->v;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) {
      x[i][0] += dtv * v[i][0];
      x[i][1] += dtv * v[i][1];
      x[i][2] += dtv * v[i][2];
    }
}

void FixNVESphereCLM::final_integrate()
{
  solve(true);
  steps_solved++;
  iterations_total += last_iterations;
  if (last_iterations > most_iterations) most_iterations = last_iterations;
  half_kick();
}

// half of the step's dU: U(n+1/2) -> U(n+1) here, U(n+1) -> U(n+3/2) at the next step
void FixNVESphereCLM::half_kick()
{
  double **v = atom->v, **omega = atom->omega;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit)
      for (int k = 0; k < 3; k++) {
        v[i][k] += 0.5 * kick[i][k];
        omega[i][k] += 0.5 * kick[i][3 + k];
      }
}

/* ----------------------------------------------------------------------
   the linear system of a step for LubeCLM::conjugate_gradient():
   A = M + a R, a = dt ftm2v, over the owned spheres of the group (the
   others have dU = 0), DOF unknowns per sphere (3: v, with R's squeeze
   mode; 6: v and omega, with all of R); R p needs the ghosts' p (forward
   communication) and sums the ghosts' shares into their owners (reverse
   communication, newton on)
------------------------------------------------------------------------- */

namespace LAMMPS_NS {
template <int DOF> struct ImplicitStep {
  FixNVESphereCLM *fix;
  double a;    // dt ftm2v: (M + a R) dU = a F

  std::size_t size() const { return static_cast<std::size_t>(DOF) * fix->atom->nlocal; }
  static double inertia(double m, double radius) { return INERTIA * m * radius * radius; }

  // the sum over all ranks of this rank's part of a dot product
  double global(double local) const
  {
    double all = 0.0;
    MPI_Allreduce(&local, &all, 1, MPI_DOUBLE, MPI_SUM, fix->world);
    return all;
  }

  double apply(double *p, double *q)
  {
    Atom *atom = fix->atom;
    const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
    const bool newton = fix->force->newton_pair;
    fix->comm_array = p;
    fix->comm_stride = DOF;
    fix->comm->forward_comm(fix, DOF);
    for (int k = 0; k < DOF * (newton ? nall : nlocal); k++) q[k] = 0.0;
    auto to_j = [=](int j) { return newton || j < nlocal; };
    for (const auto &pairs : fix->pair->lubricated_pairs())
      LubeCLM::add_resistance_product<DOF>(pairs, p, q, to_j);
    if (newton) {
      fix->comm_array = q;
      fix->comm->reverse_comm(fix, DOF);
    }
    const int *mask = atom->mask;
    const double *rmass = atom->rmass, *radius = atom->radius;
    double pq = 0.0;
    for (int i = 0; i < nlocal; i++) {
      double *qi = q + DOF * i;
      const double *pi = p + DOF * i;
      if (!(mask[i] & fix->groupbit)) {
        for (int k = 0; k < DOF; k++) qi[k] = 0.0;
        continue;
      }
      const double m = rmass[i], spin = inertia(m, radius[i]);
      for (int k = 0; k < DOF; k++) {
        qi[k] = (k < 3 ? m : spin) * pi[k] + a * qi[k];
        pq += pi[k] * qi[k];
      }
    }
    return global(pq);
  }

  double precondition(const double *r, double *z)
  {
    const int *mask = fix->atom->mask;
    const double *blocks = fix->blocks.data();
    double rz = 0.0;
    for (int i = 0; i < fix->atom->nlocal; i++) {
      double *zi = z + DOF * i;
      const double *ri = r + DOF * i;
      if (mask[i] & fix->groupbit) {
        LubeCLM::block_product<DOF>(blocks + BLOCK<DOF> * i, ri, zi);
        for (int k = 0; k < DOF; k++) rz += ri[k] * zi[k];
      } else {
        for (int k = 0; k < DOF; k++) zi[k] = 0.0;
      }
    }
    return global(rz);
  }
};
}    // namespace LAMMPS_NS

/* ----------------------------------------------------------------------
   one step's solve: the right-hand side a F, the preconditioner (the
   inverses of the blocks of M + a R of each sphere), conjugate gradients
   from the last step's dU (warm) or from 0; dU into kick. With the squeeze
   mode alone (DOF 3) the spin's kick is the explicit a T / I.
------------------------------------------------------------------------- */

template <int DOF> void FixNVESphereCLM::solve_system(bool warm)
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const bool newton = force->newton_pair;
  const int *mask = atom->mask;
  double **f = atom->f, **torque = atom->torque;
  const double *rmass = atom->rmass, *radius = atom->radius;
  ImplicitStep<DOF> step{this, 2.0 * dtf};

  const std::size_t n = static_cast<std::size_t>(DOF) * nlocal;
  const std::size_t n_all = static_cast<std::size_t>(DOF) * nall;
  rhs.resize(n);
  solution.resize(n);
  work.r.resize(n);
  work.z.resize(n);
  work.p.resize(n_all);
  work.q.resize(n_all);
  blocks.assign(static_cast<std::size_t>(BLOCK<DOF>) * (newton ? nall : nlocal), 0.0);
  if (atom->nmax > nmax_self) {
    memory->destroy(self_resistance);
    nmax_self = atom->nmax;
    memory->create(self_resistance, nmax_self, 6, "nve/sphere/clm:self_resistance");
  }
  array_atom = self_resistance;

  auto to_j = [=](int j) { return newton || j < nlocal; };
  for (const auto &pairs : pair->lubricated_pairs())
    LubeCLM::add_self_blocks<DOF>(pairs, step.a, blocks.data(), to_j);
  if (newton) {
    comm_array = blocks.data();
    comm_stride = BLOCK<DOF>;
    comm->reverse_comm(this, BLOCK<DOF>);
  }

  double stiffest = 0.0;
  for (int i = 0; i < nlocal; i++) {
    double *b = rhs.data() + DOF * i, *x = solution.data() + DOF * i;
    double *block = blocks.data() + BLOCK<DOF> * i;
    // R_ii's velocity block: the first six entries of the packed lower triangle are
    // xx, xy, yy, xz, yz, zz
    const double *vv = block;
    const double out[6] = {vv[0], vv[2], vv[5], vv[1], vv[3], vv[4]};
    for (int k = 0; k < 6; k++) self_resistance[i][k] = out[k] / step.a;
    if (!(mask[i] & groupbit)) {
      for (int k = 0; k < DOF; k++) b[k] = x[k] = 0.0;
      for (int k = 0; k < KICK; k++) kick[i][k] = 0.0;
      continue;
    }
    const double m = rmass[i], spin = ImplicitStep<DOF>::inertia(m, radius[i]);
    stiffest = MAX(stiffest, (vv[0] + vv[2] + vv[5]) / m);
    for (int k = 0; k < 3; k++) {
      b[k] = step.a * f[i][k];
      x[k] = warm ? kick[i][k] : 0.0;
      if (DOF == 6) {
        b[3 + k] = step.a * torque[i][k];
        x[3 + k] = warm ? kick[i][3 + k] : 0.0;
      } else {
        kick[i][3 + k] = step.a * torque[i][k] / spin;
      }
    }
    LubeCLM::add_mass_block<DOF>(m, spin, block);
    if (!LubeCLM::invert_block<DOF>(block))
      error->one(FLERR,
                 "Fix nve/sphere/clm: the implicit step's block of atom {} is not positive "
                 "definite at step {} (non-finite forces or radii?)",
                 atom->tag[i], update->ntimestep);
  }
  MPI_Allreduce(&stiffest, &stiffness, 1, MPI_DOUBLE, MPI_MAX, world);

  const LubeCLM::SolveResult result =
      LubeCLM::conjugate_gradient(step, rhs, solution, warm, tolerance, max_iterations, work);
  last_iterations = result.iterations;
  last_residual = result.residual;
  if (std::isnan(result.residual))
    error->all(FLERR,
               "Fix nve/sphere/clm: non-finite forces or velocities at step {} (the implicit "
               "lubrication solve met NaN or Inf): check the timestep, kn and the radii",
               update->ntimestep);
  if (!result.converged)
    error->all(FLERR,
               "Fix nve/sphere/clm: the implicit lubrication solve did not converge at step {}: "
               "relative residual {:.3g} after {} iterations (tol {}); lower the timestep, or "
               "raise maxiter",
               update->ntimestep, result.residual, result.iterations, tolerance);
  if (igroup == 0) conserve_momentum(DOF);
  for (int i = 0; i < nlocal; i++)
    for (int k = 0; k < DOF; k++) kick[i][k] = solution[DOF * i + k];
  if (pair->vflag_either) tally_implicit_virial<DOF>();
}

/* ----------------------------------------------------------------------
   The lubrication that acts over the step is the implicit one, F_lub at
   U + dU = F_lub(U) - R dU; the pair tallied F_lub(U). On the steps that
   tally the virial, the stress of the difference (the law's force on dU,
   pair by pair) goes into the pair's virial and its fluid part, so that
   every stress compute reports the forces the spheres felt.
------------------------------------------------------------------------- */

template <int DOF> void FixNVESphereCLM::tally_implicit_virial()
{
  double *du = work.p.data();    // dU of owned and ghost spheres
  for (std::size_t k = 0; k < solution.size(); k++) du[k] = solution[k];
  comm_array = du;
  comm_stride = DOF;
  comm->forward_comm(this, DOF);
  for (const auto &pairs : pair->lubricated_pairs())
    for (std::size_t k = 0; k < pairs.size(); k++) {
      const LubeCLM::PairSqueeze &p = pairs.normal[k];
      const LubeCLM::PairLubricationOf f =
          LubeCLM::lubrication_of<DOF>(pairs, k, du + DOF * p.i, du + DOF * p.j);
      const double r = pairs.tangential[k].r;
      const double del[3] = {r * p.n[0], r * p.n[1], r * p.n[2]};
      pair->tally_fluid(p.i, p.j, f.fi, del);
    }
}

/* ----------------------------------------------------------------------
   The exact dU conserves momentum: R is zero on a uniform translation, so
   sum M dU = sum b = dt sum F. The iterate of conjugate gradients does so
   only to its residual; the uniform velocity that restores the balance is
   in the null space of R, so it changes no lubrication force (and no
   residual but its momentum part). Done when the group is all: otherwise
   the group's momentum is not conserved anyway (its pairs with atoms
   outside it).
------------------------------------------------------------------------- */

void FixNVESphereCLM::conserve_momentum(int dof)
{
  const int nlocal = atom->nlocal;
  const double *rmass = atom->rmass;
  double local[7] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, all[7];
  for (int i = 0; i < nlocal; i++) {
    const double *b = rhs.data() + dof * i, *x = solution.data() + dof * i;
    for (int k = 0; k < 3; k++) {
      local[k] += b[k];
      local[3 + k] += rmass[i] * x[k];
    }
    local[6] += rmass[i];
  }
  MPI_Allreduce(local, all, 7, MPI_DOUBLE, MPI_SUM, world);
  if (all[6] <= 0.0) return;
  const double shift[3] = {(all[0] - all[3]) / all[6], (all[1] - all[4]) / all[6],
                           (all[2] - all[5]) / all[6]};
  for (int i = 0; i < nlocal; i++)
    for (int k = 0; k < 3; k++) solution[dof * i + k] += shift[k];
}

/* ----------------------------------------------------------------------
   output: scalar = the largest dt tr(R_ii^vv)/m_i (explicit velocity Verlet
   needs it below about 1); vector = iterations of the last step, its
   relative residual, mean and most iterations per step of this run, the
   scalar
------------------------------------------------------------------------- */

double FixNVESphereCLM::compute_scalar()
{
  return stiffness;
}

double FixNVESphereCLM::compute_vector(int n)
{
  switch (n) {
    case 0:
      return last_iterations;
    case 1:
      return last_residual;
    case 2:
      return steps_solved ? static_cast<double>(iterations_total) / steps_solved : 0.0;
    case 3:
      return most_iterations;
    default:
      return stiffness;
  }
}

double FixNVESphereCLM::memory_usage()
{
  const double per_atom = static_cast<double>(atom->nmax) * KICK * sizeof(double) +
      static_cast<double>(nmax_self) * 6 * sizeof(double);
  const double system = (rhs.capacity() + solution.capacity() + blocks.capacity() +
                         work.r.capacity() + work.z.capacity() + work.p.capacity() +
                         work.q.capacity()) *
      sizeof(double);
  return per_atom + system;
}

/* ----------------------------------------------------------------------
   kick follows its atom (the next step's warm start)
------------------------------------------------------------------------- */

void FixNVESphereCLM::grow_arrays(int nmax)
{
  memory->grow(kick, nmax, KICK, "nve/sphere/clm:kick");
}

void FixNVESphereCLM::copy_arrays(int i, int j, int)
{
  for (int k = 0; k < KICK; k++) kick[j][k] = kick[i][k];
}

void FixNVESphereCLM::set_arrays(int i)
{
  for (int k = 0; k < KICK; k++) kick[i][k] = 0.0;
}

int FixNVESphereCLM::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < KICK; k++) buf[k] = kick[i][k];
  return KICK;
}

int FixNVESphereCLM::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < KICK; k++) kick[nlocal][k] = buf[k];
  return KICK;
}

/* ----------------------------------------------------------------------
   communication of comm_array (comm_stride values per atom): the search
   direction to the ghosts, the ghosts' shares of R p and of the blocks to
   their owners. Velocity increments: no Lees-Edwards shift (it is the same
   at both ends of the step)
------------------------------------------------------------------------- */

int FixNVESphereCLM::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  int m = 0;
  for (int i = 0; i < n; i++) {
    const double *row = comm_array + comm_stride * list[i];
    for (int k = 0; k < comm_stride; k++) buf[m++] = row[k];
  }
  return m;
}

void FixNVESphereCLM::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    double *row = comm_array + comm_stride * i;
    for (int k = 0; k < comm_stride; k++) row[k] = buf[m++];
  }
}

int FixNVESphereCLM::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    const double *row = comm_array + comm_stride * i;
    for (int k = 0; k < comm_stride; k++) buf[m++] = row[k];
  }
  return m;
}

void FixNVESphereCLM::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int i = 0; i < n; i++) {
    double *row = comm_array + comm_stride * list[i];
    for (int k = 0; k < comm_stride; k++) row[k] += buf[m++];
  }
}
