/* ----------------------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only
------------------------------------------------------------------------- */

#include "pair_lubricate_clm.h"
#include "pair_lubricate_clm_eval.h"
#include "clm_parameter_file.h"
#include "finite_check.h"
#include "stokes_drag.h"
#include "input_args.h"

#include "atom.h"
#include "citeme.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "math_const.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"
#include "utils.h"

#include <cmath>
#include <cstring>
#include <sstream>

using namespace LAMMPS_NS;
using namespace LubeCLM;
using MathConst::MY_PI;

static constexpr double BIG = 1.0e300;
// in the third flag of the restart settings: the dashpot time follows them; the gap is shifted
static constexpr int DASHPOT_FLAG = 1 << 8, GAP_SHIFT_FLAG = 1 << 9, DRAG_FLAG = 1 << 10;
static const char STYLE_NAME[] = "Pair style lubricate/clm";
static const char STYLE_USAGE[] =
    "pair_style lubricate/clm eta_f [hmin f] [hmax f] [resistance jo|normal|seed|poly] [pump kk|seed] "
    "[friction clm|lfdem] [dashpot t_r] [gap floor|shift] [drag yes|no] [kernel batched|scalar]";
static const char COEFF_NAME[] = "Pair coeff lubricate/clm";
static const char COEFF_USAGE[] = "pair_coeff I J kn kt mu F_CL";
// the four coefficients of a type pair, in the order of pair_coeff and of the arrays kn kt mu fcl
static const char *const COEFF_NAMES[4] = {"kn", "kt", "mu", "F_CL"};

static const char cite_ness_sun[] =
    "pair lubricate/clm: Critical Load Model of dense suspensions\n\n"
    "@Article{Ness16,\n"
    " author =  {C. Ness and J. Sun},\n"
    " title =   {Shear thickening regimes of dense non-{B}rownian suspensions},\n"
    " journal = {Soft Matter},\n"
    " year =    2016,\n"
    " volume =  12,\n"
    " pages =   {914--924}\n"
    "}\n\n";
static const char cite_jeffrey_onishi[] =
    "pair lubricate/clm: lubrication resistances of unequal spheres\n\n"
    "@Article{Jeffrey84,\n"
    " author =  {D. J. Jeffrey and Y. Onishi},\n"
    " title =   {Calculation of the resistance and mobility functions for two unequal rigid\n"
    "            spheres in low-{R}eynolds-number flow},\n"
    " journal = {J.~Fluid Mech.},\n"
    " year =    1984,\n"
    " volume =  139,\n"
    " pages =   {261--290}\n"
    "}\n\n";

/* ---------------------------------------------------------------------- */

PairLubricateCLM::PairLubricateCLM(LAMMPS *lmp) :
    Pair(lmp), vatom_part(nullptr), eta(0.0), hmin_factor(0.001), hmax_factor(0.05),
    dashpot_time(0.0), dashpot_length(0.0), gap_shift(false),
    resistance_set(ResistanceSet::JeffreyOnishi), pump_form(PumpForm::KimKarrila),
    friction_rule(FrictionRule::CLM), kn(nullptr), kt(nullptr), mu(nullptr), fcl(nullptr),
    atom_ntypes(0), dt(0.0), nmax_part(0), maxrad(nullptr), fix_history(nullptr), history_newton(-1), neighprev(0), overlap_seen(false),
    overlap_warned(false), stable_dt_contact(0.0), stable_dt_lube(0.0), pairs_wanted(false)
{
  if (lmp->citeme) {
    lmp->citeme->add(cite_ness_sun);
    lmp->citeme->add(cite_jeffrey_onishi);
  }
  single_enable = 1;
  writedata = 1;    // write_data / write_coeff write the coefficients
  no_virial_fdotr_compute = 1;    // forces depend on history and velocities
  centroidstressflag = CENTROID_SAME;
  finitecutflag = 1;
  beyond_contact = 0;             // history is kept for touching pairs only
  nondefault_history_transfer = 0;    // the spring is odd under i <-> j
  single_extra = NSINGLE;
  svector = new double[NSINGLE];

  // placeholder fix, replaced by the history fix in init_style() so that
  // it keeps its place in the fix list (pair before fix deform)
  // The history fix ID must be the same when a restart file is read back:
  // number it by the instances alive now, not by all ever created (an input
  // that replaced an earlier lubricate/clm would otherwise lose its history).
  history_id = "NEIGH_HISTORY_LUBECLM";
  for (int n = 1; modify->get_fix_by_id(history_id) || modify->get_fix_by_id(history_id + "_DUMMY");
       n++)
    history_id = "NEIGH_HISTORY_LUBECLM" + std::to_string(n);
  modify->add_fix(history_id + "_DUMMY all DUMMY");
}

/* ---------------------------------------------------------------------- */

PairLubricateCLM::~PairLubricateCLM()
{
  if (copymode) return;
  delete[] svector;
  memory->destroy(vatom_part);

  // the history fix (or its placeholder) is gone if the input unfixed it: deleting it again
  // would throw from this destructor, ending the program instead of reporting the error
  const std::string id = fix_history ? history_id : history_id + "_DUMMY";
  if (modify->get_fix_by_id(id)) modify->delete_fix(id);

  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(kn);
    memory->destroy(kt);
    memory->destroy(mu);
    memory->destroy(fcl);
    delete[] maxrad;
  }
}

/* ---------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   the serial style: forces into atom->f and atom->torque, tallies into
   the pair's own accumulators
------------------------------------------------------------------------- */

namespace {

struct SerialSink : ForceTorqueSink {
  PairLubricateCLM *pair;

  void tally(int i, int j, int nlocal, int newton_pair, double evdwl, const double fp[3],
             const double del[3])
  {
    pair->ev_tally_xyz(i, j, nlocal, newton_pair, evdwl, 0.0, fp[0], fp[1], fp[2], del[0], del[1],
                       del[2]);
  }
  void part(PairLubricateCLM::VirialPart p, int i, int j, int nlocal, int newton_pair,
            const double fp[3], const double del[3])
  {
    pair->tally_part(p, i, j, nlocal, newton_pair, fp, del);
  }
};

}    // namespace

double PairLubricateCLM::drag_factor() const
{
  return 6.0 * MY_PI * eta * force->vxmu2f;
}

double PairLubricateCLM::spin_factor() const
{
  return 8.0 * MY_PI * eta * force->vxmu2f;
}

void PairLubricateCLM::reserve_packed()
{
  const int nall = atom->nlocal + atom->nghost;
  if (static_cast<int>(packed.size()) < nall) packed.resize(atom->nmax > nall ? atom->nmax : nall);
}

void PairLubricateCLM::pack_atoms(int from, int to)
{
  double **x = atom->x, **v = atom->v, *radius = atom->radius;
  int *type = atom->type;
  for (int i = from; i < to; i++) {
    PackedAtom &p = packed[i];
    p.x[0] = x[i][0];
    p.x[1] = x[i][1];
    p.x[2] = x[i][2];
    p.radius = radius[i];
    p.v[0] = v[i][0];
    p.v[1] = v[i][1];
    p.v[2] = v[i][2];
    p.type = type[i];
  }
}

double PairLubricateCLM::memory_usage()
{
  return Pair::memory_usage() + packed.capacity() * sizeof(PackedAtom) +
      (vatom_part ? static_cast<double>(nmax_part) * 6 * NPARTS * sizeof(double) : 0.0) +
      recorded_pairs_memory();
}

void PairLubricateCLM::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  clear_virial_parts();
  clear_recorded_pairs(1);
  reserve_packed();
  pack_atoms(0, atom->nlocal + atom->nghost);
  check_step_inputs();
  SerialSink sink;
  sink.set_arrays(atom->f, atom->torque);
  sink.pairs = pairs_wanted ? &recorded_pairs[0] : nullptr;
  sink.pair = this;
  eval(0, list->inum, sink);
  if (sink.deep_overlap) overlap_seen = true;
  finish_forces();
}

/* ----------------------------------------------------------------------
   the work around the pair loop that both computes (serial, /omp) do:
   before it, the radii and the coefficients fix adapt may have changed;
   after it (the forces reduced), the overlap warning, the one-body drag
   and the check that every force is finite
------------------------------------------------------------------------- */

void PairLubricateCLM::check_step_inputs()
{
  check_radii();
  check_coefficients();
}

void PairLubricateCLM::finish_forces()
{
  warn_overlaps();
  if (stokes_drag_on) apply_stokes_drag();
  check_finite_forces();
}

/* ----------------------------------------------------------------------
   the lubricated pairs for fix nve/sphere/clm, one list per thread
------------------------------------------------------------------------- */

void PairLubricateCLM::clear_recorded_pairs(int nthreads)
{
  if (!pairs_wanted) {
    recorded_pairs.clear();
    return;
  }
  recorded_pairs.resize(nthreads);
  for (auto &list_of_thread : recorded_pairs) list_of_thread.clear();
}

double PairLubricateCLM::recorded_pairs_memory() const
{
  double bytes = 0.0;
  for (const auto &list_of_thread : recorded_pairs) bytes += list_of_thread.memory();
  return bytes;
}

/* ----------------------------------------------------------------------
   the cut-offs (init_one()) and the neighbour skin check (init_style()) are
   those of the largest radius of each type at init: a sphere that grew since
   (fix adapt ... diameter) would lose its lubrication beyond them, silently
------------------------------------------------------------------------- */

void PairLubricateCLM::check_radii()
{
  const double *radius = atom->radius;
  const int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++) {
    // a point particle has no gap floor (h_min = 0): its lubrication would divide by zero
    if (!(radius[i] > 0.0))
      error->one(FLERR,
                 "Pair style lubricate/clm: atom {} has radius {}: every atom needs a radius > 0 "
                 "(set its diameter, or leave it out of the pair with a separate atom type and "
                 "pair_style hybrid/overlay)",
                 atom->tag[i], radius[i]);
    if (radius[i] > maxrad[type[i]])
      error->one(FLERR,
                 "Pair style lubricate/clm: atom {} has radius {}, larger than the largest "
                 "radius {} of type {} when the run started (fix adapt ... diameter?): the "
                 "lubrication cut-offs are set at the start of a run; grow spheres between "
                 "runs (run N, then run again)",
                 atom->tag[i], radius[i], maxrad[type[i]], type[i]);
  }
}

/* ----------------------------------------------------------------------
   keyword drag yes: the one-body Stokes drag of each owned sphere in the
   box's affine flow (stokes_drag.h), on top of the pair forces; it has no
   stresslet, so no virial
------------------------------------------------------------------------- */

void PairLubricateCLM::apply_stokes_drag()
{
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  double **f = atom->f, **torque = atom->torque;
  const double *radius = atom->radius;
  double spin_inf[3];
  affine_spin(domain->h_rate, domain->h_inv, spin_inf);
  const double drag6 = drag_factor(), spin8 = spin_factor();
  for (int i = 0; i < atom->nlocal; i++) {
    double lamda[3], u_inf[3], fi[3], ti[3];
    domain->x2lamda(x[i], lamda);
    affine_velocity(domain->h_rate, domain->h_ratelo, lamda, u_inf);
    stokes_drag(drag6, spin8, radius[i], v[i], omega[i], u_inf, spin_inf, fi, ti);
    for (int k = 0; k < 3; k++) {
      f[i][k] += fi[k];
      torque[i][k] += ti[k];
    }
  }
}

/* ----------------------------------------------------------------------
   fix adapt changes eta_f and the coefficients through extract() after
   pair_coeff checked them: checked again each step (ntypes^2 numbers), so
   that kn = -1000 (an attracting contact) or eta_f = -1 stops the run
------------------------------------------------------------------------- */

void PairLubricateCLM::check_coefficients() const
{
  if (!(eta >= 0.0 && std::isfinite(eta)))
    error->all(FLERR, "Pair style lubricate/clm: eta_f = {} at step {} must be finite and >= 0 "
               "(fix adapt?)", eta, update->ntimestep);
  const int ntypes = atom->ntypes;
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++) {
      if (!setflag[i][j]) continue;
      const double value[4] = {kn[i][j], kt[i][j], mu[i][j], fcl[i][j]};
      for (int m = 0; m < 4; m++) {
        const bool in_range = (m == 0 ? value[m] > 0.0 : value[m] >= 0.0) && std::isfinite(value[m]);
        if (!in_range)
          error->all(FLERR,
                     "Pair style lubricate/clm: {} = {} of type pair {} {} at step {} must be "
                     "finite and {} (fix adapt?)",
                     COEFF_NAMES[m], value[m], i, j, update->ntimestep, m == 0 ? "> 0" : ">= 0");
      }
    }
}

/* ----------------------------------------------------------------------
   LAMMPS integrates a NaN or infinite force without complaint, to the end
   of the run: stop at the first one, naming the atom. One pass over the
   forces per step (with newton on, the ghosts' parts too)
------------------------------------------------------------------------- */

void PairLubricateCLM::check_finite_forces() const
{
  const int n = atom->nlocal + (force->newton_pair ? atom->nghost : 0);
  const double *const *f = atom->f;
  const double *const *torque = atom->torque;
  // LAMMPS stores per-atom arrays in one block: a pass over 3n values (1.2 us for 1300
  // atoms, 0.3 % of a step of N 1000), and the slow search only when it fails
  if (n == 0 || all_finite(f[0], torque[0], 3L * n)) return;
  for (int i = 0; i < n; i++)
    for (int k = 0; k < 3; k++)
      if (!std::isfinite(f[i][k]) || !std::isfinite(torque[i][k]))
        error->one(FLERR,
                   "Pair style lubricate/clm: atom {} has a non-finite force or torque at step {} "
                   "(force {} {} {}, torque {} {} {}): check the velocities and coefficients",
                   atom->tag[i], update->ntimestep, f[i][0], f[i][1], f[i][2], torque[i][0],
                   torque[i][1], torque[i][2]);
}

/* ----------------------------------------------------------------------
   once per run and rank: contacts deeper than OVERLAP_WARN d_ij
------------------------------------------------------------------------- */

void PairLubricateCLM::warn_overlaps()
{
  if (!overlap_seen || overlap_warned) return;
  overlap_warned = true;
  error->warning(FLERR,
                 "Pair style lubricate/clm: overlaps above {} d_ij at step {}: the contacts are "
                 "too soft for this stress (raise kn, and check the timestep)",
                 OVERLAP_WARN, update->ntimestep);
}

/* ----------------------------------------------------------------------
   virial split by origin: the same weights as Pair::ev_tally_xyz(), so the
   parts add up to the pair virial LAMMPS reports
------------------------------------------------------------------------- */

void PairLubricateCLM::clear_virial_parts()
{
  for (auto &part : virial_part)
    for (double &v : part) v = 0.0;
  if (!vflag_atom) return;
  if (atom->nmax > nmax_part) {
    memory->destroy(vatom_part);
    nmax_part = atom->nmax;
    memory->create(vatom_part, nmax_part, 6 * NPARTS, "pair:vatom_part");
  }
  const int nall = atom->nlocal + (force->newton_pair ? atom->nghost : 0);
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < 6 * NPARTS; k++) vatom_part[i][k] = 0.0;
}

void PairLubricateCLM::tally_part(VirialPart part, int i, int j, int nlocal, int newton_pair,
                                  const double f[3], const double del[3])
{
  double v[NVIRIAL];
  pair_virial(f, del, v);
  if (vflag_global) {
    const double w = global_virial_weight(i, j, nlocal, newton_pair);
    for (int k = 0; k < NVIRIAL; k++) virial_part[part][k] += w * v[k];
  }
  if (vflag_atom) {
    for (int k = 0; k < 6; k++) vatom_part[i][6 * part + k] += 0.5 * v[k];
    if (newton_pair || j < nlocal)
      for (int k = 0; k < 6; k++) vatom_part[j][6 * part + k] += 0.5 * v[k];
  }
}

void PairLubricateCLM::tally_fluid(int i, int j, const double f[3], const double del[3])
{
  const int nlocal = atom->nlocal, newton_pair = force->newton_pair;
  ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, f[0], f[1], f[2], del[0], del[1], del[2]);
  tally_part(FLUID, i, j, nlocal, newton_pair, f, del);
}

/* ---------------------------------------------------------------------- */

PairLubricateCLM::PairGeometry PairLubricateCLM::geometry(double ai, double aj) const
{
  const double dij = pair_diameter(ai, aj);
  return {ai, aj, hmin_factor * dij, hmax_factor * dij, OVERLAP_WARN * dij,
          resistance_coeffs(ai, aj, resistance_set, pump_form), 0.0};
}

/* ---------------------------------------------------------------------- */

void PairLubricateCLM::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) setflag[i][j] = 0;
  memory->create(cutsq, n, n, "pair:cutsq");
  memory->create(kn, n, n, "pair:kn");
  memory->create(kt, n, n, "pair:kt");
  memory->create(mu, n, n, "pair:mu");
  memory->create(fcl, n, n, "pair:fcl");
  maxrad = new double[n];
  for (int i = 0; i < n; i++) maxrad[i] = 0.0;
}

/* ----------------------------------------------------------------------
   pair_style lubricate/clm eta_f keyword value ...
------------------------------------------------------------------------- */

void PairLubricateCLM::settings(int narg, char **arg)
{
  if (narg < 1)
    error->all(FLERR, "Illegal pair_style lubricate/clm command: missing fluid viscosity eta_f");

  eta = number_arg(lmp, STYLE_NAME, "eta_f (the first argument)", arg[0], STYLE_USAGE);
  if (eta < 0.0) error->all(FLERR, "Pair style lubricate/clm: eta_f = {} must be >= 0", eta);

  hmin_factor = 0.001;
  hmax_factor = 0.05;
  resistance_set = ResistanceSet::JeffreyOnishi;
  pump_form = PumpForm::KimKarrila;
  friction_rule = FrictionRule::CLM;
  kernel = Kernel::Batched;
  dashpot_time = 0.0;
  gap_shift = false;
  stokes_drag_on = false;

  bool pump_given = false;
  std::vector<std::string> seen;
  int iarg = 1;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    // an unknown word first: a stray number is an extra argument, not a keyword without value
    if (key != "hmin" && key != "hmax" && key != "pump" && key != "friction" && key != "resistance" &&
        key != "kernel" && key != "dashpot" && key != "gap" && key != "drag")
      error->all(FLERR, "Unknown pair_style lubricate/clm keyword: {} (usage: {})", key,
                 STYLE_USAGE);
    require_once(lmp, STYLE_NAME, seen, key);
    if (iarg + 1 >= narg)
      error->all(FLERR, "Illegal pair_style lubricate/clm command: keyword {} needs a value", key);
    const std::string val = arg[iarg + 1];
    if (key == "hmin") {
      hmin_factor = number_arg(lmp, STYLE_NAME, "hmin", val, STYLE_USAGE);
    } else if (key == "hmax") {
      hmax_factor = number_arg(lmp, STYLE_NAME, "hmax", val, STYLE_USAGE);
    } else if (key == "pump") {
      pump_given = true;
      if (val == "kk")
        pump_form = PumpForm::KimKarrila;
      else if (val == "seed")
        pump_form = PumpForm::Seed;
      else
        error->all(FLERR, "Pair style lubricate/clm: pump must be kk or seed, not {}", val);
    } else if (key == "friction") {
      if (val == "clm")
        friction_rule = FrictionRule::CLM;
      else if (val == "lfdem")
        friction_rule = FrictionRule::LFDEM;
      else
        error->all(FLERR, "Pair style lubricate/clm: friction must be clm or lfdem, not {}", val);
    } else if (key == "resistance") {
      if (val == "jo")
        resistance_set = ResistanceSet::JeffreyOnishi;
      else if (val == "normal")
        resistance_set = ResistanceSet::Normal;
      else if (val == "seed")
        resistance_set = ResistanceSet::Seed;
      else if (val == "poly")
        resistance_set = ResistanceSet::StockPoly;
      else
        error->all(FLERR,
                   "Pair style lubricate/clm: resistance must be jo, normal, seed or poly, not {}",
                   val);
    } else if (key == "gap") {
      if (val == "floor")
        gap_shift = false;
      else if (val == "shift")
        gap_shift = true;
      else
        error->all(FLERR, "Pair style lubricate/clm: gap must be floor or shift, not {}", val);
    } else if (key == "drag") {
      if (val == "yes")
        stokes_drag_on = true;
      else if (val == "no")
        stokes_drag_on = false;
      else
        error->all(FLERR, "Pair style lubricate/clm: drag must be yes or no, not {}", val);
    } else if (key == "dashpot") {
      dashpot_time = number_arg(lmp, STYLE_NAME, "dashpot", val, STYLE_USAGE);
      if (dashpot_time <= 0.0)
        error->all(FLERR, "Pair style lubricate/clm: dashpot = {} must be > 0 (LF_DEM's "
                   "contact.relaxation_time, a time)", dashpot_time);
    } else if (key == "kernel") {
      if (val == "batched")
        kernel = Kernel::Batched;
      else if (val == "scalar")
        kernel = Kernel::Scalar;
      else
        error->all(FLERR, "Pair style lubricate/clm: kernel must be batched or scalar, not {}", val);
    }
    iarg += 2;
  }
  // the pump coefficient is a choice of the typeset law only: the pair
  // resistance (jo) and stock's law (poly) fix their rotational resistances
  if (pump_given && resistance_set != ResistanceSet::Seed)
    error->all(FLERR,
               "Pair style lubricate/clm: keyword pump applies to 'resistance seed' only (resistance "
               "{} takes its rotational resistances from its own law)",
               resistance_set == ResistanceSet::JeffreyOnishi ? "jo"
                   : resistance_set == ResistanceSet::Normal ? "normal"
                                                              : "poly");

  // the dashpot replaces the leading 1/xi term of a squeeze that shares one gap for both spheres
  if (dashpot_time > 0.0 && resistance_set == ResistanceSet::StockPoly)
    error->all(FLERR, "Pair style lubricate/clm: keyword dashpot needs resistance jo, normal or "
               "seed (not poly, whose squeeze has a gap per sphere)");
  if (hmin_factor <= 0.0)
    error->all(FLERR, "Pair style lubricate/clm: hmin = {} must be > 0", hmin_factor);
  if (hmax_factor <= hmin_factor)
    error->all(FLERR, "Pair style lubricate/clm: hmax = {} must be larger than hmin = {}",
               hmax_factor, hmin_factor);
  // beyond this the near-field forms change sign (ln(1/xi) < 0)
  if (hmax_factor >= 1.0)
    error->all(FLERR, "Pair style lubricate/clm: hmax = {} must be < 1 (units of d_ij)",
               hmax_factor);
}

/* ----------------------------------------------------------------------
   pair_coeff I J kn kt mu F_CL
   pair_coeff I J file set [kn|kt|mu|fcl value ...]   (a named set, optionally overridden)
------------------------------------------------------------------------- */

void PairLubricateCLM::coeff(int narg, char **arg)
{
  double value[4];
  // the file form has a file name and a set name (words) where the numeric
  // form has kn and kt: a mistyped number still gets the numeric form's error
  const bool file_form = narg >= 3 && !utils::is_double(arg[2]) && (narg < 4 || !utils::is_double(arg[3]));
  if (!file_form) {
    if (narg != 6)
      error->all(FLERR,
                 "Incorrect args for pair coefficients: pair_coeff I J kn kt mu F_CL for "
                 "lubricate/clm takes 6 arguments, got {}",
                 narg);
    for (int m = 0; m < 4; m++)
      value[m] = number_arg(lmp, COEFF_NAME, COEFF_NAMES[m], arg[2 + m], COEFF_USAGE);
  } else {
    if (narg < 4 || narg % 2)
      error->all(FLERR,
                 "Incorrect args for pair coefficients: pair_coeff I J file set [keyword value ...] "
                 "for lubricate/clm, got {} arguments",
                 narg);
    // "pair_coeff * * stiff soft 1 1" is a mistyped numeric form more often than a file
    if (utils::get_potential_file_path(arg[2]).empty())
      error->all(FLERR,
                 "Pair coeff lubricate/clm: '{}' is neither a number (kn of pair_coeff I J kn kt "
                 "mu F_CL) nor a parameter file found as given or in $LAMMPS_POTENTIALS",
                 arg[2]);
    const ClmParameterSet set = ClmParameterFile(lmp).read(arg[2], arg[3]);
    value[0] = set.kn;
    value[1] = set.kt;
    value[2] = set.mu;
    value[3] = set.fcl;
    const char *keys[4] = {"kn", "kt", "mu", "fcl"};
    std::vector<std::string> seen;
    for (int iarg = 4; iarg < narg; iarg += 2) {
      int m = 0;
      while (m < 4 && strcmp(arg[iarg], keys[m]) != 0) m++;
      if (m == 4)
        error->all(FLERR, "Unknown pair_coeff lubricate/clm keyword {} (kn, kt, mu or fcl)",
                   arg[iarg]);
      require_once(lmp, COEFF_NAME, seen, arg[iarg]);
      value[m] = number_arg(lmp, COEFF_NAME, keys[m], arg[iarg + 1],
                            "pair_coeff I J file set [kn|kt|mu|fcl value ...]");
    }
  }
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  for (int m = 0; m < 4; m++)
    if (value[m] < 0.0)
      error->all(FLERR, "Pair coeff lubricate/clm: {} = {} must be >= 0", COEFF_NAMES[m], value[m]);
  if (value[0] == 0.0) error->all(FLERR, "Pair coeff lubricate/clm: kn must be > 0");

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      kn[i][j] = value[0];
      kt[i][j] = value[1];
      mu[i][j] = value[2];
      fcl[i][j] = value[3];
      setflag[i][j] = 1;
      count++;
    }
  }
  if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients: no type pair selected");
}

/* ---------------------------------------------------------------------- */

void PairLubricateCLM::init_style()
{
  // asked for again by fix nve/sphere/clm's init() (after this one) as long as it exists
  pairs_wanted = false;
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR,
               "Pair style lubricate/clm requires per-atom radius, rmass, omega and torque "
               "(use atom_style sphere)");
  if (comm->ghost_velocity == 0)
    error->all(FLERR,
               "Pair style lubricate/clm requires ghost atoms to store velocity: add "
               "'comm_modify vel yes'");
  if (!atom->tag_enable)
    error->all(FLERR,
               "Pair style lubricate/clm requires atom IDs for its contact history: remove "
               "'atom_modify id no'");

  neighbor->add_request(this, NeighConst::REQ_SIZE | NeighConst::REQ_HISTORY);
  dt = update->dt;

  // replace the placeholder by the history fix, keeping its place in the fix list.
  // Always the plain NEIGH_HISTORY style, never a suffixed one (trysuffix 0): LAMMPS restores
  // a fix's per-atom restart data only into a fix of the same ID *and* style, so with the
  // suffix a restart file written by lubricate/clm and read by lubricate/clm/omp (suffix omp,
  // -sf omp), or the reverse, silently lost every spring (tests/test_invariants.cpp
  // RestartIntoOpenMPKeepsSprings).
  if (!fix_history) {
    fix_history = dynamic_cast<FixNeighHistory *>(modify->replace_fix(
        history_id + "_DUMMY", fmt::format("{} all NEIGH_HISTORY {}", history_id, HISTORY_SIZE), 0));
    fix_history->pair = this;
    history_newton = force->newton_pair;
  } else {
    fix_history = dynamic_cast<FixNeighHistory *>(modify->get_fix_by_id(history_id));
    if (!fix_history) error->all(FLERR, "Pair lubricate/clm could not find its history fix");
  }
  // the history fix stores and exchanges contacts for the newton setting it was made with
  if (history_newton >= 0 && force->newton_pair != history_newton)
    error->all(FLERR,
               "Pair style lubricate/clm: newton pair changed to {} after the first run, but the "
               "contact history is kept for newton pair {}: set newton before the first run (or "
               "write_restart, then read_restart with the new setting)",
               force->newton_pair ? "on" : "off", history_newton ? "on" : "off");

  // largest radius per type sets the cut-offs of init_one()
  const int ntypes = atom->ntypes;
  std::vector<double> local(ntypes + 1, 0.0);
  for (int i = 0; i < atom->nlocal; i++)
    local[atom->type[i]] = MAX(local[atom->type[i]], atom->radius[i]);
  MPI_Allreduce(local.data(), maxrad, ntypes + 1, MPI_DOUBLE, MPI_MAX, world);
  // LF_DEM's length unit, in which its dashpot is set: the smallest radius
  if (dashpot_time > 0.0) {
    double smallest = BIG;
    for (int i = 0; i < atom->nlocal; i++)
      if (atom->radius[i] > 0.0) smallest = MIN(smallest, atom->radius[i]);
    MPI_Allreduce(&smallest, &dashpot_length, 1, MPI_DOUBLE, MPI_MIN, world);
  }

  overlap_seen = overlap_warned = false;
  check_timestep();
  print_settings(law_name());

  // size neighbour lists reach radsum + skin: the skin must cover the lubrication range
  if (eta > 0.0) {
    double reach = 0.0;
    for (int i = 1; i <= ntypes; i++)
      for (int j = i; j <= ntypes; j++)
        if (maxrad[i] > 0.0 && maxrad[j] > 0.0)
          reach = MAX(reach, hmax_factor * pair_diameter(maxrad[i], maxrad[j]));
    if (neighbor->skin <= reach)
      error->all(FLERR,
                 "Pair style lubricate/clm: the neighbor skin {} must exceed the lubrication "
                 "range hmax*d_ij = {} (plus the drift between rebuilds): use e.g. 'neighbor {} bin'",
                 neighbor->skin, reach, 3.0 * reach);
    // pairs enter the list within radsum + skin, and LAMMPS rebuilds when an
    // atom moved skin/2: what is left for relative drift is skin - reach
    if (neighbor->skin < 2.0 * reach && comm->me == 0)
      error->warning(FLERR,
                     "Pair style lubricate/clm: neighbor skin {} leaves less than hmax*d_ij = {} "
                     "for relative drift between rebuilds; a skin of {} or more is safer",
                     neighbor->skin, reach, 2.0 * reach);
  }
}

/* ----------------------------------------------------------------------
   fix deform computes its rate as (change over the run) / (length of the
   run), so in a run of 0 steps it sets domain->h_rate to zero (LAMMPS
   4 Feb 2025: every style; 4 Jul 2026: final, delta, vel); with remap v
   the ghost atoms across the sheared boundary then carry no shear velocity
   and every lubricated pair across it sees a relative velocity wrong by the
   shear rate times the box height: the forces and stresses of that run 0
   are not those of the sheared flow (run 1 gives them)
------------------------------------------------------------------------- */

void PairLubricateCLM::setup()
{
  if (eta <= 0.0 || update->whichflag != 1 || update->beginstep != update->endstep ||
      !domain->deform_vremap || comm->me != 0)
    return;
  for (int k = 0; k < 6; k++)
    if (domain->h_rate[k] != 0.0) return;
  error->warning(FLERR,
                 "Pair style lubricate/clm: in a run of 0 steps fix deform sets the deformation "
                 "rate to zero, so ghost atoms across the sheared boundary carry no shear "
                 "velocity (remap v) and the lubrication forces and stresses of this run are "
                 "not those of the sheared flow: use run 1, or thermo output on the last step "
                 "of the previous run");
}

/* ----------------------------------------------------------------------
   warn when dt is above what explicit integration of the stiffest pair
   allows, for the lightest atoms and largest radii of each type pair:
   contact spring  dt > 0.2 sqrt(m/kn)        (~30 steps per period)
   lubrication     dt > m / (6 pi eta a_sq(h_min))  (half the two-body limit)
   with m the reduced mass, in LAMMPS units (force / mass = ftm2v acceleration);
   the squeeze at h_min is the stiffest lubrication mode (the tangential
   ones grow like ln(1/xi), not 1/xi)
------------------------------------------------------------------------- */

void PairLubricateCLM::check_timestep()
{
  const int ntypes = atom->ntypes;
  std::vector<double> local(ntypes + 1, BIG), minmass(ntypes + 1, BIG);
  for (int i = 0; i < atom->nlocal; i++)
    local[atom->type[i]] = MIN(local[atom->type[i]], atom->rmass[i]);
  MPI_Allreduce(local.data(), minmass.data(), ntypes + 1, MPI_DOUBLE, MPI_MIN, world);

  const double dt_now = update->dt;
  const bool implicit = !modify->get_fix_by_style("^nve/sphere/clm").empty();
  stable_dt_contact = stable_dt_lube = BIG;
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++) {
      if (!setflag[i][j] || minmass[i] >= BIG || minmass[j] >= BIG) continue;
      const double m = minmass[i] * minmass[j] / (minmass[i] + minmass[j]);
      const double contact_dt = 0.2 * std::sqrt(m / (force->ftm2v * kn[i][j]));
      if (dt_now > contact_dt && comm->me == 0)
        error->warning(FLERR,
                       "Pair style lubricate/clm: timestep {} is above 0.2 sqrt(m/kn) = {} for "
                       "type pair {} {}: the contact spring is under-resolved",
                       dt_now, contact_dt, i, j);
      stable_dt_contact = MIN(stable_dt_contact, contact_dt);
      if (eta <= 0.0) continue;
      const PairGeometry g = geometry(maxrad[i], maxrad[j]);
      // the stiffest squeeze of the pair: at the floor, or LF_DEM's dashpot inside contacts
      const double drag =
          drag_factor() *
          MAX(resistance(g.coeffs, g.hmin).squeeze_i,
              dashpot_time > 0.0
                  ? dashpot_squeeze(g.coeffs, dashpot_factor(kn[i][j], dashpot_time, eta, dashpot_length))
                  : 0.0);
      // eta_f 1e308 passes as a number, but 6 pi eta_f a^2/h_min overflows
      if (!std::isfinite(drag))
        error->all(FLERR,
                   "Pair style lubricate/clm: the squeeze resistance at h_min of type pair {} {} "
                   "is not a finite number (eta_f = {}): use a viscosity in range",
                   i, j, eta);
      const double lube_dt = m / (force->ftm2v * drag);
      // fix nve/sphere/clm takes the squeeze resistance implicitly: no limit then
      if (dt_now > DENSE_LUBE_FRACTION * lube_dt && !implicit && comm->me == 0)
        error->warning(FLERR,
                       "Pair style lubricate/clm: timestep {} is above {} m/(6 pi eta a_sq(h_min)) "
                       "= {} for type pair {} {}: the squeeze resistance of touching pairs is "
                       "integrated unstably (the fluid stress oscillates from step to step); use "
                       "fix nve/sphere/clm, or a smaller timestep",
                       dt_now, DENSE_LUBE_FRACTION, DENSE_LUBE_FRACTION * lube_dt, i, j);
      stable_dt_lube = MIN(stable_dt_lube, lube_dt);
    }
}

/* ---------------------------------------------------------------------- */

double PairLubricateCLM::init_one(int i, int j)
{
  if (!allocated) allocate();
  if (setflag[i][j] == 0)
    error->all(FLERR,
               "Pair lubricate/clm: coefficients for type pair {} {} are not set (no mixing "
               "rule): give 'pair_coeff {} {} kn kt mu F_CL'",
               i, j, i, j);

  kn[j][i] = kn[i][j];
  kt[j][i] = kt[i][j];
  mu[j][i] = mu[i][j];
  fcl[j][i] = fcl[i][j];

  // tabulate the pair geometry for the largest radius of each type (in the
  // usual case, the one radius of each type)
  const int n = atom->ntypes + 1;
  if (atom_ntypes != atom->ntypes || static_cast<int>(geometry_table.size()) != n * n) {
    atom_ntypes = atom->ntypes;
    geometry_table.assign(n * n, PairGeometry{-1.0, -1.0, 0.0, 0.0, 0.0, {}, 0.0});
    contact_table.assign(n * n, LubeCLM::ContactCoeffs{0.0, 0.0, 0.0, 0.0});
  }
  contact_table[i * n + j] = contact_table[j * n + i] = {kn[i][j], kt[i][j], mu[i][j], fcl[i][j]};
  if (maxrad[i] > 0.0 && maxrad[j] > 0.0) {
    geometry_table[i * n + j] = geometry(maxrad[i], maxrad[j]);
    geometry_table[j * n + i] = geometry(maxrad[j], maxrad[i]);
    if (dashpot_time > 0.0 && eta > 0.0)
      geometry_table[i * n + j].dashpot = geometry_table[j * n + i].dashpot =
          dashpot_factor(kn[i][j], dashpot_time, eta, dashpot_length);
  }
  return radii2cut(maxrad[i], maxrad[j]);
}

/* ---------------------------------------------------------------------- */

double PairLubricateCLM::radii2cut(double r1, double r2)
{
  if (eta <= 0.0 || r1 <= 0.0 || r2 <= 0.0) return r1 + r2;
  return r1 + r2 + hmax_factor * pair_diameter(r1, r2);
}

#if LAMMPS_VERSION_NUMBER < 20260704
double PairLubricateCLM::atom2cut(int i)
{
  return radii2cut(atom->radius[i], atom->radius[i]);
}
#endif

/* ---------------------------------------------------------------------- */

void PairLubricateCLM::write_restart_settings(FILE *fp)
{
  // the third flag carries DASHPOT_FLAG when the dashpot time follows: files written before
  // the keyword existed read as before
  const int flags[3] = {static_cast<int>(resistance_set), static_cast<int>(pump_form),
                        static_cast<int>(friction_rule) | (dashpot_time > 0.0 ? DASHPOT_FLAG : 0) |
                            (gap_shift ? GAP_SHIFT_FLAG : 0) | (stokes_drag_on ? DRAG_FLAG : 0)};
  fwrite(&eta, sizeof(double), 1, fp);
  fwrite(&hmin_factor, sizeof(double), 1, fp);
  fwrite(&hmax_factor, sizeof(double), 1, fp);
  fwrite(flags, sizeof(int), 3, fp);
  if (dashpot_time > 0.0) fwrite(&dashpot_time, sizeof(double), 1, fp);
}

void PairLubricateCLM::read_restart_settings(FILE *fp)
{
  int flags[3] = {0, 0, 0};
  if (comm->me == 0) {
    utils::sfread(FLERR, &eta, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &hmin_factor, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &hmax_factor, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, flags, sizeof(int), 3, fp, nullptr, error);
    dashpot_time = 0.0;
    if (flags[2] & DASHPOT_FLAG)
      utils::sfread(FLERR, &dashpot_time, sizeof(double), 1, fp, nullptr, error);
  }
  MPI_Bcast(&eta, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&hmin_factor, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&hmax_factor, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&dashpot_time, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(flags, 3, MPI_INT, 0, world);
  resistance_set = static_cast<ResistanceSet>(flags[0]);
  pump_form = static_cast<PumpForm>(flags[1]);
  gap_shift = (flags[2] & GAP_SHIFT_FLAG) != 0;
  stokes_drag_on = (flags[2] & DRAG_FLAG) != 0;
  friction_rule = static_cast<FrictionRule>(flags[2] & ~(DASHPOT_FLAG | GAP_SHIFT_FLAG | DRAG_FLAG));
}

void PairLubricateCLM::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        const double c[4] = {kn[i][j], kt[i][j], mu[i][j], fcl[i][j]};
        fwrite(c, sizeof(double), 4, fp);
      }
    }
}

void PairLubricateCLM::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (setflag[i][j]) {
        double c[4];
        if (me == 0) utils::sfread(FLERR, c, sizeof(double), 4, fp, nullptr, error);
        MPI_Bcast(c, 4, MPI_DOUBLE, 0, world);
        kn[i][j] = c[0];
        kt[i][j] = c[1];
        mu[i][j] = c[2];
        fcl[i][j] = c[3];
      }
    }
}

/* ----------------------------------------------------------------------
   proc 0 writes the coefficients to a data file (write_data; with more than
   one type only 'pair ij' keeps them all: there is no mixing rule), and
   write_coeff: full precision, so that a run from the file is bit-identical
------------------------------------------------------------------------- */

void PairLubricateCLM::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    utils::print(fp, "{} {} {} {} {}\n", i, kn[i][i], kt[i][i], mu[i][i], fcl[i][i]);
}

void PairLubricateCLM::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      utils::print(fp, "{} {} {} {} {} {}\n", i, j, kn[i][j], kt[i][j], mu[i][j], fcl[i][j]);
}

/* ----------------------------------------------------------------------
   one paragraph at init: the law, the gap range, the friction rule and
   the timestep against the stability estimates of check_timestep()
------------------------------------------------------------------------- */

std::string PairLubricateCLM::law_name() const
{
  switch (resistance_set) {
    case ResistanceSet::StockPoly:
      return "poly (stock lubricate/poly's law)";
    case ResistanceSet::Normal:
      return "normal (the squeeze mode of the Jeffrey-Onishi pair resistance alone)";
    case ResistanceSet::Seed:
      return fmt::format("seed (the paper's typeset law, pump {}: not dissipative, for "
                         "comparison only)",
                         pump_form == PumpForm::Seed ? "seed" : "kk");
    default:
      return "jo (Jeffrey-Onishi pair resistance with rotation)";
  }
}

void PairLubricateCLM::print_settings(const std::string &law)
{
  if (comm->me != 0) return;
  std::string text = fmt::format(
      "pair lubricate/clm: lubrication law {}, eta_f = {}, gap floor hmin = {} d_ij, cut-off "
      "hmax = {} d_ij; friction {} ({}); timestep {}",
      law, eta, hmin_factor, hmax_factor, friction_rule == FrictionRule::CLM ? "clm" : "lfdem",
      friction_rule == FrictionRule::CLM ? "Coulomb limit mu |F_n| above F_CL"
                                         : "Coulomb limit mu (|F_n| - F_CL) above F_CL",
      update->dt);
  if (stable_dt_contact < BIG) text += fmt::format(", limits 0.2 sqrt(m/kn) = {:.4g}", stable_dt_contact);
  if (eta > 0.0 && stable_dt_lube < BIG)
    text += fmt::format(" and m/(6 pi eta a_sq(h_min)) = {:.4g}", stable_dt_lube);
  if (gap_shift) text += "; gap shifted by hmin (h_eff = h + hmin, LF_DEM's regularisation)";
  if (stokes_drag_on)
    text += "; comparison mode: one-body Stokes drag 6 pi eta_f a (U_inf - v), 8 pi eta_f a^3 "
            "(Omega_inf - omega) on every sphere (LF_DEM's sd_coeff 1)";
  if (dashpot_time > 0.0)
    text += fmt::format("; comparison mode: LF_DEM's contact dashpot inside contacts, relaxation "
                        "time {} with length unit a = {} (the smallest radius)",
                        dashpot_time, dashpot_length);
  if (text == last_summary) return;
  last_summary = text;
  // one paragraph, wrapped at 80 columns
  std::string wrapped, line;
  // split at blanks only (utils::split_words would treat quotes and apostrophes as quoting)
  std::istringstream words(text);
  for (std::string word; words >> word;) {
    if (!line.empty() && line.size() + 1 + word.size() > 80) {
      wrapped += line + "\n";
      line = "  ";
    }
    line += (line.empty() || line == "  " ? "" : " ") + word;
  }
  utils::logmesg(lmp, wrapped + line + "\n");
}

/* ---------------------------------------------------------------------- */

void PairLubricateCLM::reset_dt()
{
  dt = update->dt;
}

/* ----------------------------------------------------------------------
   stored tangential displacement of pair (i,j), from the side that holds it
   (i's list, else j's when j is owned); only its magnitude is used
------------------------------------------------------------------------- */

const double *PairLubricateCLM::history_of(int i, int j)
{
  for (int side = 0; side < 2; side++) {
    const int owner = side == 0 ? i : j, partner = side == 0 ? j : i;
    if (owner >= atom->nlocal) break;
    const int jnum = list->numneigh[owner];
    int *jlist = list->firstneigh[owner];
    for (int jj = 0; jj < jnum; jj++) {
      neighprev++;
      if (neighprev >= jnum) neighprev = 0;
      if ((jlist[neighprev] & NEIGHMASK) == partner)
        return &fix_history->firstvalue[owner][3 * neighprev];
    }
  }
  return nullptr;
}

/* ----------------------------------------------------------------------
   one pair for compute pair/local: returns the elastic energy; fforce is
   the normal force (contact + lubrication) divided by r
------------------------------------------------------------------------- */

double PairLubricateCLM::single(int i, int j, int itype, int jtype, double rsq,
                                double /*factor_coul*/, double /*factor_lj*/, double &fforce)
{
  for (int m = 0; m < NSINGLE; m++) svector[m] = 0.0;
  fforce = 0.0;

  double **x = atom->x;
  double **v = atom->v;
  double **omega = atom->omega;
  const double radi = atom->radius[i], radj = atom->radius[j];
  const double radsum = radi + radj;
  if (rsq == 0.0) return 0.0;
  PairGeometry scratch;
  const PairGeometry &g = geometry_of(itype, jtype, radi, radj, scratch);
  const double dij = pair_diameter(radi, radj);
  const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
  const Separation sep = separation(del);
  const double r = sep.r, rinv = sep.rinv;
  const double vij[3] = {v[i][0] - v[j][0], v[i][1] - v[j][1], v[i][2] - v[j][2]};
  const double h = r - radsum;
  svector[GAP] = h;
  svector[GAP_OVER_DIJ] = h / dij;

  double energy = 0.0;
  if (h < 0.0) {
    double shear[3] = {0.0, 0.0, 0.0};
    const double *stored = history_of(i, j);
    if (stored) {
      shear[0] = stored[0];
      shear[1] = stored[1];
      shear[2] = stored[2];
    }
    const double zero[3] = {0.0, 0.0, 0.0};
    const ContactCoeffs cc = contact_coeffs(itype, jtype);
    const ContactForce c =
        contact_force(cc, friction_rule, sep, radsum, zero, dt, shear, HistoryMode::ReadOnly);
    fforce += c.fn_over_r;
    svector[FN_CONTACT] = c.fn;
    svector[FT_CONTACT] = std::sqrt(dot3(c.ft, c.ft));
    svector[FRICTIONAL] = c.frictional ? 1.0 : 0.0;
    energy = 0.5 * cc.kn * h * h + 0.5 * cc.kt * dot3(shear, shear);
  }

  if (eta > 0.0 && h < g.hmax) {
    const LubricationForces l = lubrication_of_pair(sep, radi, radj, g, vij, omega[i], omega[j]);
    const double fn_lube = dot3(l.fi, del) * rinv;
    fforce += fn_lube * rinv;
    svector[FN_LUBE] = fn_lube;
    svector[FT_LUBE] = std::sqrt(dot3(l.ftan_i, l.ftan_i));
  }
  return energy;
}

/* ----------------------------------------------------------------------
   the lubrication of one pair with the law chosen at run time (single())
------------------------------------------------------------------------- */

LubricationForces PairLubricateCLM::lubrication_of_pair(const Separation &sep, double radi,
                                                        double radj, const PairGeometry &g,
                                                        const double vij[3], const double wi[3],
                                                        const double wj[3]) const
{
  const double drag = drag_factor(), spin = spin_factor();
  switch (resistance_set) {
    case ResistanceSet::Seed:
      return lubrication<ResistanceSet::Seed>(sep, radi, radj, g, vij, wi, wj, drag, spin).forces;
    case ResistanceSet::StockPoly:
      return lubrication<ResistanceSet::StockPoly>(sep, radi, radj, g, vij, wi, wj, drag, spin).forces;
    default:
      return lubrication<ResistanceSet::JeffreyOnishi>(sep, radi, radj, g, vij, wi, wj, drag, spin)
          .forces;
  }
}

/* ---------------------------------------------------------------------- */

void *PairLubricateCLM::extract(const char *str, int &dim)
{
  dim = 0;
  if (strcmp(str, "eta") == 0) return (void *) &eta;
  dim = 2;
  if (strcmp(str, "kn") == 0) return (void *) kn;
  if (strcmp(str, "kt") == 0) return (void *) kt;
  if (strcmp(str, "mu") == 0) return (void *) mu;
  if (strcmp(str, "fcl") == 0) return (void *) fcl;
  return nullptr;
}
