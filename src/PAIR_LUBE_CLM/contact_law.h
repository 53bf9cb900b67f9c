/* -*- c++ -*- ----------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only

   Hookean normal + tangential contact with the Critical Load Model of
   friction (Seto et al. PRL 2013, Mari et al. JOR 2014).

   No LAMMPS dependency: the unit tests call it directly. The arithmetic
   follows the order of stock pair gran/hooke/history with zero damping,
   so that with F_CL = 0 both give bitwise equal trajectories.
------------------------------------------------------------------------- */

#ifndef LUBECLM_CONTACT_LAW_H
#define LUBECLM_CONTACT_LAW_H

#include <cmath>

#include "lubeclm_inline.h"
#include "vec3.h"

namespace LubeCLM {

// clm:   |F_t| <= mu |F_n|           if |F_n| > F_CL, else 0  (the paper)
// lfdem: |F_t| <= mu (|F_n| - F_CL)  if |F_n| > F_CL, else 0  (LF_DEM)
enum class FrictionRule { CLM, LFDEM };

// The separation of a pair: del = x_i - x_j, its square, length and their
// inverses (computed once per pair, used by the contact and lubrication laws)
struct Separation {
  double del[3];
  double rsq, r, rinv, rsqinv;
};

inline Separation separation(const double del[3])
{
  Separation s;
  s.del[0] = del[0];
  s.del[1] = del[1];
  s.del[2] = del[2];
  s.rsq = del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
  s.r = std::sqrt(s.rsq);
  s.rinv = 1.0 / s.r;
  s.rsqinv = 1.0 / s.rsq;
  return s;
}

// What contact_force() may do to the stored tangential displacement:
//   Advance   integrate it over dt, project it, rescale it at the Coulomb limit (a run step)
//   Hold      only rescale it (setup: forces are evaluated, time does not advance)
//   ReadOnly  leave it alone (single(), diagnostics)
enum class HistoryMode { Advance, Hold, ReadOnly };

struct ContactCoeffs {
  double kn, kt, mu, fcl;
};

// Coulomb limit of the tangential force for a normal load fn (>= 0).
LUBECLM_ALWAYS_INLINE double coulomb_limit(const ContactCoeffs &c, FrictionRule rule, double fn)
{
  const double limit = rule == FrictionRule::CLM ? c.mu * fn : c.mu * (fn - c.fcl);
  return fn <= c.fcl ? 0.0 : limit;
}

struct ContactForce {
  double fn_over_r;    // normal force = del * fn_over_r (repulsive > 0)
  double fn;           // |F_n|
  double ft[3];        // tangential force on i
  bool frictional;     // |F_n| > F_CL
};

/* Contact of spheres i, j (overlap: r < radsum) at separation sep.
   vt_surface = relative tangential velocity of the surfaces at the contact
   point; shear = accumulated tangential displacement (history), changed in
   place as the mode allows. */
LUBECLM_ALWAYS_INLINE ContactForce contact_force(const ContactCoeffs &c, FrictionRule rule, const Separation &sep,
                                  double radsum, const double vt_surface[3], double dt,
                                  double shear[3], HistoryMode mode)
{
  ContactForce out;
  const double *del = sep.del;
  out.fn_over_r = c.kn * (radsum - sep.r) * sep.rinv;
  out.fn = std::fabs(out.fn_over_r * sep.r);
  out.frictional = out.fn > c.fcl;

  // written without branches (selects, multiplications by 1 or 0, which are exact)
  // so that a batched loop vectorises it
  const bool advance = mode == HistoryMode::Advance;
  const double advance_dt = advance ? dt : 0.0;
  shear[0] += vt_surface[0] * advance_dt;
  shear[1] += vt_surface[1] * advance_dt;
  shear[2] += vt_surface[2] * advance_dt;
  // |u|^2 != 0 exactly when |u| != 0: no sqrt needed for the test below
  const double shrmag2 = shear[0] * shear[0] + shear[1] * shear[1] + shear[2] * shear[2];
  // keep the spring in the current tangent plane (when advancing)
  const double rsht = advance
      ? (shear[0] * del[0] + shear[1] * del[1] + shear[2] * del[2]) * sep.rsqinv
      : 0.0;
  shear[0] -= rsht * del[0];
  shear[1] -= rsht * del[1];
  shear[2] -= rsht * del[2];

  out.ft[0] = -(c.kt * shear[0]);
  out.ft[1] = -(c.kt * shear[1]);
  out.ft[2] = -(c.kt * shear[2]);

  const double fs = std::sqrt(out.ft[0] * out.ft[0] + out.ft[1] * out.ft[1] + out.ft[2] * out.ft[2]);
  const double limit = coulomb_limit(c, rule, out.fn);
  // slide: shorten the spring to the Coulomb limit (to zero when frictionless; a
  // zero spring gives no force)
  // (sliding means fs > limit >= 0, so fs_safe = fs there: the division is
  // done unconditionally without ever dividing by zero)
  const bool slide = fs > limit;
  const double fs_safe = fs > 0.0 ? fs : 1.0;
  const double ratio = limit / fs_safe;
  const double scale = slide ? (shrmag2 != 0.0 ? ratio : 0.0) : 1.0;
  const double spring_scale = mode != HistoryMode::ReadOnly ? scale : 1.0;
  shear[0] *= spring_scale;
  shear[1] *= spring_scale;
  shear[2] *= spring_scale;
  out.ft[0] *= scale;
  out.ft[1] *= scale;
  out.ft[2] *= scale;
  return out;
}

// The contact of a touching pair as the pair loops apply it: the sliding
// velocity of the surfaces at the contact point drives contact_force(); the
// force on i (on j: minus it) and the torques of the tangential force.
struct ContactPair {
  ContactForce c;
  double fi[3], ti[3], tj[3];
};

LUBECLM_ALWAYS_INLINE ContactPair contact_pair(const ContactCoeffs &cc, FrictionRule rule,
                                               const Separation &sep, double radi, double radj,
                                               const double vij[3], const double wi[3],
                                               const double wj[3], double dt, double shear[3],
                                               HistoryMode mode)
{
  const double *del = sep.del;
  const double rinv = sep.rinv, rsqinv = sep.rsqinv;
  const double vnnr = dot3(vij, del);
  const double vt[3] = {vij[0] - del[0] * vnnr * rsqinv, vij[1] - del[1] * vnnr * rsqinv,
                        vij[2] - del[2] * vnnr * rsqinv};
  const double wr[3] = {(radi * wi[0] + radj * wj[0]) * rinv, (radi * wi[1] + radj * wj[1]) * rinv,
                        (radi * wi[2] + radj * wj[2]) * rinv};
  const double vtr[3] = {vt[0] - (del[2] * wr[1] - del[1] * wr[2]),
                         vt[1] - (del[0] * wr[2] - del[2] * wr[0]),
                         vt[2] - (del[1] * wr[0] - del[0] * wr[1])};
  ContactPair out;
  out.c = contact_force(cc, rule, sep, radi + radj, vtr, dt, shear, mode);
  for (int k = 0; k < 3; k++) out.fi[k] = del[k] * out.c.fn_over_r + out.c.ft[k];
  double tor[3];
  cross3(del, out.c.ft, tor);
  for (int k = 0; k < 3; k++) {
    out.ti[k] = -radi * (rinv * tor[k]);
    out.tj[k] = -radj * (rinv * tor[k]);
  }
  return out;
}

}    // namespace LubeCLM

#endif
