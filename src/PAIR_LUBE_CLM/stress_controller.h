/* -*- c++ -*- ----------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only

   The shear-stress controller of fix deform/stress/clm, without LAMMPS:
   per unit strain gamma,

     d sigma_avg / d gamma = (sigma - sigma_avg) / gamma_avg
     d ln|gdot|  / d gamma = gain (1 - sigma_avg / sigma_target)

   Integral action on ln|gdot|: for any stress proportional to the rate
   (a viscous material at fixed microstructure) the rate relaxes to the
   one that gives sigma_target, with no offset and a strain constant
   1/gain that does not depend on the viscosity. Working in strain keeps
   the controller at the same pace relative to the microstructure (which
   evolves with strain) over the decades of rate of a flow curve.
------------------------------------------------------------------------- */

#ifndef LUBECLM_STRESS_CONTROLLER_H
#define LUBECLM_STRESS_CONTROLLER_H

#include <algorithm>
#include <cmath>

namespace LubeCLM {

struct StressControlSettings {
  double target;      // sigma_xy to reach (nonzero; its sign is the shear direction)
  double gain;        // per unit strain (> 0)
  double average;     // strain window of the stress average (> 0)
  double rate_min;    // bounds of |gdot| (0 <= rate_min <= rate_max)
  double rate_max;
};

class StressController {
 public:
  StressController(const StressControlSettings &s, double rate0) :
      settings(s), rate(rate0), sigma_avg(s.target)
  {
  }

  // one step dt at the current rate, with the stress measured in it: updates
  // the average and returns the rate of the next step
  double step(double sigma, double dt)
  {
    const double dgamma = std::fabs(rate) * dt;
    sigma_avg += -std::expm1(-dgamma / settings.average) * (sigma - sigma_avg);
    const double magnitude =
        std::fabs(rate) * std::exp(settings.gain * dgamma * (1.0 - sigma_avg / settings.target));
    rate = std::copysign(std::clamp(magnitude, settings.rate_min, settings.rate_max), settings.target);
    return rate;
  }

  StressControlSettings settings;
  double rate;         // gdot of the coming step (sign of the target)
  double sigma_avg;    // strain-averaged measured stress (starts at the target: no information)
};

}    // namespace LubeCLM

#endif
