/* ----------------------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only

   Timing within a step n -> n+1 (velocity Verlet):
     initial_integrate  x(n+1) = x(n) + dt v(n+1/2)
     post_integrate     xy += dt h_rate[5]          (this fix)
     comm / neighbor    ghosts at x + xy, v + h_rate[5] (remap v)
     force, final_integrate
     end_of_step        sigma measured, controller -> h_rate[5] of step n+2
   The images of an atom then move by dt (v + h_rate[5]), exactly the
   velocity they carry, also when the rate changes every step. (Stock fix
   deform advances the tilt at end_of_step, so its ghosts trail the atoms
   by one step of tilt.)
------------------------------------------------------------------------- */

#include "fix_deform_stress_clm.h"
#include "input_args.h"

#include "comm.h"
#include "compute.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "pair.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {

// what fix deform is given: an xy tilt (its rate is ours), remap v, flips.
// The box is checked here, before fix deform's constructor runs: an error
// thrown from inside that constructor would leak what it has allocated.
std::vector<char *> deform_arguments(LAMMPS *lmp, char **arg)
{
  if (!lmp->domain->triclinic)
    lmp->error->all(FLERR, "Fix deform/stress/clm: tilt factors require triclinic box (create it "
                           "with a prism region or change_box all triclinic)");
  static const char *fixed[] = {"1", "xy", "erate", "0.0", "remap", "v", "flip", "yes"};
  std::vector<char *> args{arg[0], arg[1], arg[2]};
  for (const char *word : fixed) args.push_back(const_cast<char *>(word));
  return args;
}

constexpr int NSTATE = 4;    // restart: rate, sigma_avg, sigma_now, strain

}    // namespace

/* ---------------------------------------------------------------------- */

FixDeformStressCLM::FixDeformStressCLM(LAMMPS *lmp, int narg, char **arg) :
    FixDeformStressCLM(lmp, narg, arg, deform_arguments(lmp, arg))
{
}

FixDeformStressCLM::FixDeformStressCLM(LAMMPS *lmp, int narg, char **arg,
                                       std::vector<char *> deform_args) :
    FixDeform(lmp, static_cast<int>(deform_args.size()), deform_args.data()),
    controller({1.0, 1.0, 1.0, 0.0, 1.0}, 1.0), kinetic(false), sigma_now(0.0), strain(0.0),
    stress(nullptr)
{
  if (narg < 4) error->all(FLERR, "Illegal fix deform/stress/clm command: missing target sigma_xy");
  static const char NAME[] = "Fix deform/stress/clm";
  static const char USAGE[] =
      "fix ID group deform/stress/clm sigma_xy rate gdot0 [gain k] [average gamma_a] "
      "[kinetic yes|no] [rate/min g] [rate/max g]";
  LubeCLM::StressControlSettings s{};
  s.target = LubeCLM::number_arg(lmp, NAME, "sigma_xy (the first argument)", arg[3], USAGE);
  if (s.target == 0.0 || !std::isfinite(s.target))
    error->all(FLERR, "Fix deform/stress/clm: target sigma_xy = {} must be nonzero", arg[3]);
  s.gain = 20.0;
  s.average = 0.0125;
  s.rate_min = 0.0;
  s.rate_max = std::numeric_limits<double>::max();
  double rate0 = 0.0;

  std::vector<std::string> seen;
  int iarg = 4;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 1 >= narg)
      error->all(FLERR, "Illegal fix deform/stress/clm command: keyword {} needs a value", key);
    LubeCLM::require_once(lmp, NAME, seen, key);
    const char *value = arg[iarg + 1];
    auto positive = [&](const char *what) {
      const double v = LubeCLM::number_arg(lmp, NAME, what, value, USAGE);
      if (!(v > 0.0) || !std::isfinite(v))
        error->all(FLERR, "Fix deform/stress/clm: {} = {} must be > 0", what, value);
      return v;
    };
    if (key == "rate") {
      rate0 = LubeCLM::number_arg(lmp, NAME, "rate", value, USAGE);
      if (rate0 == 0.0 || !std::isfinite(rate0) || std::signbit(rate0) != std::signbit(s.target))
        error->all(FLERR,
                   "Fix deform/stress/clm: rate = {} must be nonzero with the sign of sigma_xy",
                   value);
    } else if (key == "gain") {
      s.gain = positive("gain");
    } else if (key == "average") {
      s.average = positive("average");
    } else if (key == "rate/min") {
      s.rate_min = positive("rate/min");
    } else if (key == "rate/max") {
      s.rate_max = positive("rate/max");
    } else if (key == "kinetic") {
      const std::string word = value;
      if (word == "yes" || word == "on" || word == "true" || word == "1")
        kinetic = true;
      else if (word == "no" || word == "off" || word == "false" || word == "0")
        kinetic = false;
      else
        error->all(FLERR, "Fix deform/stress/clm: kinetic must be yes or no, got '{}' (usage: {})",
                   word, USAGE);
    } else {
      error->all(FLERR, "Unknown fix deform/stress/clm keyword: {}", key);
    }
    iarg += 2;
  }
  if (rate0 == 0.0) error->all(FLERR, "Fix deform/stress/clm needs the keyword rate (initial gdot)");
  if (s.rate_min > s.rate_max)
    error->all(FLERR, "Fix deform/stress/clm: rate/min = {} is above rate/max = {}", s.rate_min,
               s.rate_max);
  if (std::fabs(rate0) < s.rate_min || std::fabs(rate0) > s.rate_max)
    error->all(FLERR, "Fix deform/stress/clm: |rate| = {} is outside rate/min, rate/max",
               std::fabs(rate0));
  controller = LubeCLM::StressController(s, rate0);

  vector_flag = 1;
  size_vector = 4;
  global_freq = 1;
  extvector = 0;

  id_stress = std::string(id) + "_stress";
  id_temp = kinetic ? std::string(id) + "_temp" : std::string();
  id_flipv = std::string(id) + "_flipv";
}

/* ----------------------------------------------------------------------
   the stress compute and the flip correction (defined after this fix, as
   fix flipv/clm must be)
------------------------------------------------------------------------- */

void FixDeformStressCLM::post_constructor()
{
  std::string ke;
  if (kinetic) {
    modify->add_compute(fmt::format("{} {} temp/deform", id_temp, group->names[igroup]));
    ke = " ke " + id_temp;
  }
  modify->add_compute(fmt::format("{} all stress/clm{}", id_stress, ke));
  modify->add_fix(fmt::format("{} all flipv/clm", id_flipv));
}

FixDeformStressCLM::~FixDeformStressCLM()
{
  if (modify->nfix && modify->get_fix_by_id(id_flipv)) modify->delete_fix(id_flipv);
  if (modify->get_compute_by_id(id_stress)) modify->delete_compute(id_stress);
  if (kinetic && modify->get_compute_by_id(id_temp)) modify->delete_compute(id_temp);
}

int FixDeformStressCLM::setmask()
{
  return FixDeform::setmask() | POST_INTEGRATE;
}

/* ---------------------------------------------------------------------- */

void FixDeformStressCLM::init()
{
  FixDeform::init();    // zeroes h_rate: set ours below, before setup's ghost exchange

  if (!force->pair_match("^lubricate/clm", 0, 0))
    error->all(FLERR, "Fix deform/stress/clm requires pair_style lubricate/clm");
  if (modify->get_fix_by_style("^flipv/clm$").size() != 1)
    error->all(FLERR, "Fix deform/stress/clm defines fix {}: remove the other fix flipv/clm",
               id_flipv);
  stress = modify->get_compute_by_id(id_stress);
  if (!stress) error->all(FLERR, "Fix deform/stress/clm: its compute {} was deleted", id_stress);

  check_step_strain();
  domain->h_rate[5] = controller.rate * domain->yprd;
}

/* ----------------------------------------------------------------------
   a target the flow cannot reach (spheres that never touch, a huge gain)
   makes the multiplicative controller grow the rate without bound, and fix
   deform then loops forever re-wrapping the tilt: stop with an error once a
   step would shear the box by more than MAX_STEP_STRAIN, long before that
------------------------------------------------------------------------- */

void FixDeformStressCLM::check_step_strain()
{
  const double step_strain = std::fabs(controller.rate) * update->dt;
  if (!(step_strain <= MAX_STEP_STRAIN))
    error->all(FLERR,
               "Fix deform/stress/clm: the shear rate ran away to {} at step {} (a strain of {} "
               "per step, above {}): sigma_xy = {} is not reached (averaged {}); check that the "
               "particles interact and the gain, or bound the rate with rate/max",
               controller.rate, update->ntimestep, step_strain, MAX_STEP_STRAIN,
               controller.settings.target, controller.sigma_avg);
}

void FixDeformStressCLM::setup(int /*vflag*/)
{
  stress->addstep(update->ntimestep + 1);
}

/* ----------------------------------------------------------------------
   advance the tilt with the rate the ghosts carry in this step; fix
   deform's update_domain() also detects a flip, done now (not next step)
   so that the flip sees the tilt of this step
------------------------------------------------------------------------- */

void FixDeformStressCLM::post_integrate()
{
  for (int i = 0; i < 3; i++) {
    set[i].lo_target = domain->boxlo[i];
    set[i].hi_target = domain->boxhi[i];
  }
  set[3].tilt_target = domain->yz;
  set[4].tilt_target = domain->xz;
  set[5].tilt_target = domain->xy + update->dt * domain->h_rate[5];
  strain += update->dt * domain->h_rate[5] / domain->yprd;
  update_domain();
  if (flip) next_reneighbor = update->ntimestep;
}

/* ----------------------------------------------------------------------
   measured sigma_xy = -P_xy -> rate of the next step
------------------------------------------------------------------------- */

void FixDeformStressCLM::end_of_step()
{
  stress->compute_vector();
  sigma_now = stress->vector[1];
  controller.step(sigma_now, update->dt);
  check_step_strain();
  domain->h_rate[5] = controller.rate * domain->yprd;
  stress->addstep(update->ntimestep + 1);
}

/* ---------------------------------------------------------------------- */

double FixDeformStressCLM::compute_vector(int i)
{
  switch (i) {
    case 0:
      return controller.rate;
    case 1:
      return sigma_now;
    case 2:
      return controller.sigma_avg;
    default:
      return strain;
  }
}

/* ----------------------------------------------------------------------
   controller state; the target and settings come from the input script
------------------------------------------------------------------------- */

void FixDeformStressCLM::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  const double state[NSTATE] = {controller.rate, controller.sigma_avg, sigma_now, strain};
  const int size = sizeof(state);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(state, sizeof(double), NSTATE, fp);
}

void FixDeformStressCLM::restart(char *buf)
{
  double state[NSTATE];
  memcpy(state, buf, sizeof(state));
  if (std::signbit(state[0]) != std::signbit(controller.settings.target))
    error->all(FLERR, "Fix deform/stress/clm: the restart's rate has the other sign than sigma_xy");
  controller.rate = std::copysign(
      std::clamp(std::fabs(state[0]), controller.settings.rate_min, controller.settings.rate_max),
      state[0]);
  controller.sigma_avg = state[1];
  sigma_now = state[2];
  strain = state[3];
}
