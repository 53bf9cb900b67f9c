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
inline double coulomb_limit(const ContactCoeffs &c, FrictionRule rule, double fn)
{
  if (fn <= c.fcl) return 0.0;
  return rule == FrictionRule::CLM ? c.mu * fn : c.mu * (fn - c.fcl);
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
inline ContactForce contact_force(const ContactCoeffs &c, FrictionRule rule, const Separation &sep,
                                  double radsum, const double vt_surface[3], double dt,
                                  double shear[3], HistoryMode mode)
{
  ContactForce out;
  const double *del = sep.del;
  out.fn_over_r = c.kn * (radsum - sep.r) * sep.rinv;
  out.fn = std::fabs(out.fn_over_r * sep.r);
  out.frictional = out.fn > c.fcl;

  const bool advance = mode == HistoryMode::Advance;
  if (advance) {
    shear[0] += vt_surface[0] * dt;
    shear[1] += vt_surface[1] * dt;
    shear[2] += vt_surface[2] * dt;
  }
  // |u|^2 != 0 exactly when |u| != 0: no sqrt needed for the test below
  const double shrmag2 = shear[0] * shear[0] + shear[1] * shear[1] + shear[2] * shear[2];
  if (advance) {
    // keep the spring in the current tangent plane
    const double rsht = (shear[0] * del[0] + shear[1] * del[1] + shear[2] * del[2]) * sep.rsqinv;
    shear[0] -= rsht * del[0];
    shear[1] -= rsht * del[1];
    shear[2] -= rsht * del[2];
  }

  out.ft[0] = -(c.kt * shear[0]);
  out.ft[1] = -(c.kt * shear[1]);
  out.ft[2] = -(c.kt * shear[2]);

  const double fs = std::sqrt(out.ft[0] * out.ft[0] + out.ft[1] * out.ft[1] + out.ft[2] * out.ft[2]);
  const double limit = coulomb_limit(c, rule, out.fn);
  if (fs > limit) {
    if (shrmag2 != 0.0) {
      // slide: shorten the spring to the Coulomb limit (to zero when frictionless)
      const double scale = limit / fs;
      if (mode != HistoryMode::ReadOnly) {
        shear[0] *= scale;
        shear[1] *= scale;
        shear[2] *= scale;
      }
      out.ft[0] *= scale;
      out.ft[1] *= scale;
      out.ft[2] *= scale;
    } else {
      out.ft[0] = out.ft[1] = out.ft[2] = 0.0;
    }
  }
  return out;
}

}    // namespace LubeCLM

#endif
