/* -*- c++ -*- ----------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only

   The one-body Stokes drag of a sphere in the imposed affine flow, the
   diagonal of the far-field resistance that LF_DEM adds to its pairwise
   lubrication (its sd_coeff 1; pair keyword drag, a comparison mode: the
   model of Ness & Sun has lubrication between neighbours only):
     F = 6 pi eta_f a (U_inf(x) - v),   T = 8 pi eta_f a^3 (Omega_inf - omega)
   The affine flow is the box deformation's, as compute temp/deform takes
   it: U_inf = H_rate lamda + h_ratelo (lamda the fractional position), its
   gradient G = H_rate H^-1 and Omega_inf half its curl. A translating or
   rotating sphere has no stresslet, so the drag adds no stress.
------------------------------------------------------------------------- */

#ifndef LUBECLM_STOKES_DRAG_H
#define LUBECLM_STOKES_DRAG_H

namespace LubeCLM {

// Voigt order of LAMMPS's h, h_rate, h_inv: xx yy zz yz xz xy (upper triangular)
inline void affine_velocity(const double h_rate[6], const double h_ratelo[3], const double lamda[3],
                            double u[3])
{
  u[0] = h_rate[0] * lamda[0] + h_rate[5] * lamda[1] + h_rate[4] * lamda[2] + h_ratelo[0];
  u[1] = h_rate[1] * lamda[1] + h_rate[3] * lamda[2] + h_ratelo[1];
  u[2] = h_rate[2] * lamda[2] + h_ratelo[2];
}

// Omega_inf = curl(U_inf)/2 with G = H_rate H^-1 (both upper triangular, so G_yx = G_zx = G_zy = 0)
inline void affine_spin(const double h_rate[6], const double h_inv[6], double spin[3])
{
  const double g_xy = h_rate[0] * h_inv[5] + h_rate[5] * h_inv[1];
  const double g_xz = h_rate[0] * h_inv[4] + h_rate[5] * h_inv[3] + h_rate[4] * h_inv[2];
  const double g_yz = h_rate[1] * h_inv[3] + h_rate[3] * h_inv[2];
  spin[0] = -0.5 * g_yz;
  spin[1] = 0.5 * g_xz;
  spin[2] = -0.5 * g_xy;
}

// drag6 = 6 pi eta_f, spin8 = 8 pi eta_f (in force units per length and velocity)
inline void stokes_drag(double drag6, double spin8, double a, const double v[3], const double omega[3],
                        const double u_inf[3], const double spin_inf[3], double f[3], double t[3])
{
  const double translation = drag6 * a, rotation = spin8 * a * a * a;
  for (int k = 0; k < 3; k++) {
    f[k] = translation * (u_inf[k] - v[k]);
    t[k] = rotation * (spin_inf[k] - omega[k]);
  }
}

}    // namespace LubeCLM

#endif
