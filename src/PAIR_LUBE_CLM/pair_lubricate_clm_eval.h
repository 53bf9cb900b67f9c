/* -*- c++ -*- ----------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only

   The pair loop of lubricate/clm over ilist[iifrom..iito), written once
   for the serial style and the OpenMP style: where forces, torques and
   tallies go is the Sink's business.
     sink.add(i, force, torque)
     sink.tally(i, j, nlocal, newton_pair, evdwl, fpair, del)      (ev_tally_xyz)
     sink.part(part, i, j, nlocal, newton_pair, f, del)            (virial split)
     sink.add_squeeze(i, c, n)        c n n^T into the self resistance (when sink.squeeze)
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_LUBRICATE_CLM_EVAL_H
#define LMP_PAIR_LUBRICATE_CLM_EVAL_H

#include "atom.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "neigh_list.h"
#include "pair_lubricate_clm.h"
#include "update.h"

#include <cmath>

namespace LAMMPS_NS {

// a row of a per-atom 3-vector array (atom->omega[0] viewed as N rows)
struct Triple {
  double x, y, z;
};

// forces and torques of a pair added to per-atom arrays (the atom's own, or
// a thread's copy), and what the loop noticed
struct ForceTorqueSink {
  Triple *f, *torque;           // rows of the (contiguous) force and torque arrays
  double **squeeze = nullptr;   // self resistance xx yy zz xy xz yz (null: not wanted)
  bool deep_overlap = false;    // a contact deeper than OVERLAP_WARN d_ij was seen
  void set_arrays(double **force, double **tq)
  {
    f = reinterpret_cast<Triple *>(force[0]);
    torque = reinterpret_cast<Triple *>(tq[0]);
  }
  void add(int i, const double fi[3], const double ti[3])
  {
    f[i].x += fi[0];
    f[i].y += fi[1];
    f[i].z += fi[2];
    torque[i].x += ti[0];
    torque[i].y += ti[1];
    torque[i].z += ti[2];
  }
  void add_squeeze(int i, double c, const double n[3])
  {
    double v[6];
    squeeze_tensor(c, n, v);
    for (int k = 0; k < 6; k++) squeeze[i][k] += v[k];
  }
  // c n n^T as xx yy zz xy xz yz
  static void squeeze_tensor(double c, const double n[3], double v[6])
  {
    v[0] = c * n[0] * n[0];
    v[1] = c * n[1] * n[1];
    v[2] = c * n[2] * n[2];
    v[3] = c * n[0] * n[1];
    v[4] = c * n[0] * n[2];
    v[5] = c * n[1] * n[2];
  }
};

// v = del (x) f as xx yy zz xy xz yz (as in Pair::ev_tally_xyz()), then its
// antisymmetric part xy-yx xz-zx yz-zy (zero for central forces; summed over
// pairs, minus the total pair torque)
inline void pair_virial(const double f[3], const double del[3], double v[9])
{
  v[0] = del[0] * f[0];
  v[1] = del[1] * f[1];
  v[2] = del[2] * f[2];
  v[3] = del[0] * f[1];
  v[4] = del[0] * f[2];
  v[5] = del[1] * f[2];
  v[6] = v[3] - del[1] * f[0];
  v[7] = v[4] - del[2] * f[0];
  v[8] = v[5] - del[2] * f[1];
}

// the weight of a pair in a rank's global sum, as in Pair::ev_tally_xyz()
inline double global_virial_weight(int i, int j, int nlocal, int newton_pair)
{
  if (newton_pair) return 1.0;
  return 0.5 * ((i < nlocal ? 1 : 0) + (j < nlocal ? 1 : 0));
}

/* ----------------------------------------------------------------------
   lubrication of one pair (returned by value: no output pointers that the
   compiler must assume to alias the atom arrays); LAW is known at compile
   time in the pair loop
------------------------------------------------------------------------- */

template <LubeCLM::ResistanceSet LAW>
LUBECLM_ALWAYS_INLINE PairLubricateCLM::PairLubrication
PairLubricateCLM::lubrication(const LubeCLM::Separation &sep, double radi, double radj,
                              const PairGeometry &g, const double vij[3], const double wi[3],
                              const double wj[3], double drag, double spin) const
{
  const double h = sep.r - radi - radj;
  const double heff = std::max(h, g.hmin);
  const LubeCLM::Resistance res = LubeCLM::resistance(g.coeffs, heff);
  const double n[3] = {sep.del[0] * sep.rinv, sep.del[1] * sep.rinv, sep.del[2] * sep.rinv};
  return {LubeCLM::pair_forces(LAW, g.coeffs, res, n, vij, wi, wj, drag, spin),
          drag * res.squeeze_i, drag * res.squeeze_j};
}

/* ----------------------------------------------------------------------
   the pair loop; the tallies (energy, virial and its split) are compiled
   in only for the steps that ask for them
------------------------------------------------------------------------- */

template <class Sink> void PairLubricateCLM::eval(int iifrom, int iito, Sink &sink)
{
  using LubeCLM::ResistanceSet;
  switch (resistance_set) {
    case ResistanceSet::JeffreyOnishi:
      return evflag ? eval_pairs<true, ResistanceSet::JeffreyOnishi>(iifrom, iito, sink)
                    : eval_pairs<false, ResistanceSet::JeffreyOnishi>(iifrom, iito, sink);
    case ResistanceSet::Seed:
      return evflag ? eval_pairs<true, ResistanceSet::Seed>(iifrom, iito, sink)
                    : eval_pairs<false, ResistanceSet::Seed>(iifrom, iito, sink);
    case ResistanceSet::StockPoly:
      return evflag ? eval_pairs<true, ResistanceSet::StockPoly>(iifrom, iito, sink)
                    : eval_pairs<false, ResistanceSet::StockPoly>(iifrom, iito, sink);
  }
}

template <bool TALLY, LubeCLM::ResistanceSet LAW, class Sink>
void PairLubricateCLM::eval_pairs(int iifrom, int iito, Sink &sink)
{
  // the spring advances only on real steps, not while setup evaluates forces
  const auto mode = update->setupflag ? LubeCLM::HistoryMode::Hold : LubeCLM::HistoryMode::Advance;

  const PackedAtom *atoms = packed.data();
  // LAMMPS stores per-atom vectors contiguously: one load per partner, not two
  const Triple *omega = reinterpret_cast<const Triple *>(atom->omega[0]);
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const bool lubricated = eta > 0.0;
  constexpr bool symmetric = LAW != LubeCLM::ResistanceSet::StockPoly;
  const bool split_virial = TALLY && vflag_either;
  const bool energy = TALLY && eflag_either;
  const double drag = drag_factor(), spin = spin_factor();
  const double step = dt;
  const LubeCLM::FrictionRule rule = friction_rule;

  int *ilist = list->ilist;
  int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  int **firsttouch = fix_history->firstflag;
  double **firstshear = fix_history->firstvalue;

  for (int ii = iifrom; ii < iito; ii++) {
    const int i = ilist[ii];
    const PackedAtom &ai = atoms[i];
    const int itype = ai.type;
    const double radi = ai.radius;
    const double xi[3] = {ai.x[0], ai.x[1], ai.x[2]};
    const double vi[3] = {ai.v[0], ai.v[1], ai.v[2]};
    const double wi[3] = {omega[i].x, omega[i].y, omega[i].z};
    const double *cutsqi = cutsq[itype];
    int *touch = firsttouch[i];
    double *allshear = firstshear[i];
    int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    // what i receives from all its partners, added once after the loop
    double fsum[3] = {0.0, 0.0, 0.0}, tsum[3] = {0.0, 0.0, 0.0};

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const PackedAtom &aj = atoms[j];
      const double del[3] = {xi[0] - aj.x[0], xi[1] - aj.x[1], xi[2] - aj.x[2]};
      const double rsq = LubeCLM::dot3(del, del);
      const double radj = aj.radius;
      const double radsum = radi + radj;
      const bool in_contact = rsq < radsum * radsum;
      const int jtype = aj.type;

      if (!in_contact) {
        if (touch[jj]) {    // the contact opened: forget its spring
          touch[jj] = 0;
          double *shear = &allshear[3 * jj];
          shear[0] = shear[1] = shear[2] = 0.0;
        }
        // beyond the cut-off of the largest radii of the two types: done
        if (!lubricated || rsq >= cutsqi[jtype]) continue;
      }
      PairGeometry scratch;
      const PairGeometry &g = geometry_of(itype, jtype, radi, radj, scratch);
      const double rlub = radsum + g.hmax;
      if (!in_contact && rsq >= rlub * rlub) continue;
      if (rsq == 0.0)
        error->one(FLERR, "Pair lubricate/clm: atoms {} and {} are at the same position",
                   atom->tag[i], atom->tag[j]);

      // built by hand rather than by separation(): rsq is known, and 1/rsq is
      // needed (and computed) only for contacts
      LubeCLM::Separation sep;
      sep.del[0] = del[0];
      sep.del[1] = del[1];
      sep.del[2] = del[2];
      sep.rsq = rsq;
      sep.r = std::sqrt(rsq);
      sep.rinv = 1.0 / sep.r;
      const double r = sep.r, rinv = sep.rinv;
      const double vij[3] = {vi[0] - aj.v[0], vi[1] - aj.v[1], vi[2] - aj.v[2]};

      double fi[3] = {0.0, 0.0, 0.0};     // force on i
      double fj[3] = {0.0, 0.0, 0.0};     // force on j
      double ti[3] = {0.0, 0.0, 0.0};     // torque on i
      double tj[3] = {0.0, 0.0, 0.0};     // torque on j
      double evdwl = 0.0;

      if (in_contact) {
        touch[jj] = 1;
        double *shear = &allshear[3 * jj];
        if (radsum - r > g.overlap_warn) sink.deep_overlap = true;
        // relative velocity of the surfaces at the contact point
        sep.rsqinv = 1.0 / rsq;
        const double rsqinv = sep.rsqinv;
        const double vnnr = LubeCLM::dot3(vij, del);
        const double vt[3] = {vij[0] - del[0] * vnnr * rsqinv, vij[1] - del[1] * vnnr * rsqinv,
                              vij[2] - del[2] * vnnr * rsqinv};
        const double wr[3] = {(radi * wi[0] + radj * omega[j].x) * rinv,
                              (radi * wi[1] + radj * omega[j].y) * rinv,
                              (radi * wi[2] + radj * omega[j].z) * rinv};
        const double vtr[3] = {vt[0] - (del[2] * wr[1] - del[1] * wr[2]),
                               vt[1] - (del[0] * wr[2] - del[2] * wr[0]),
                               vt[2] - (del[1] * wr[0] - del[0] * wr[1])};
        const LubeCLM::ContactCoeffs cc = contact_coeffs(itype, jtype);
        const LubeCLM::ContactForce c =
            LubeCLM::contact_force(cc, rule, sep, radsum, vtr, step, shear, mode);
        for (int k = 0; k < 3; k++) {
          fi[k] = del[k] * c.fn_over_r + c.ft[k];
          fj[k] = -fi[k];
        }
        if (split_virial) {
          const double fnormal[3] = {del[0] * c.fn_over_r, del[1] * c.fn_over_r, del[2] * c.fn_over_r};
          sink.part(CONTACT_NORMAL, i, j, nlocal, newton_pair, fnormal, del);
          sink.part(CONTACT_TANGENTIAL, i, j, nlocal, newton_pair, c.ft, del);
        }
        double tor[3];
        LubeCLM::cross3(del, c.ft, tor);
        for (int k = 0; k < 3; k++) {
          ti[k] = -radi * (rinv * tor[k]);
          tj[k] = -radj * (rinv * tor[k]);
        }
        if (energy) {
          const double delta = radsum - r;
          evdwl = 0.5 * cc.kn * delta * delta + 0.5 * cc.kt * LubeCLM::dot3(shear, shear);
        }
      }

      if (lubricated && r - radsum < g.hmax) {
        const double wj[3] = {omega[j].x, omega[j].y, omega[j].z};
        const PairLubrication lp = lubrication<LAW>(sep, radi, radj, g, vij, wi, wj, drag, spin);
        const LubeCLM::LubricationForces &l = lp.forces;
        if (sink.squeeze) {
          const double n[3] = {del[0] * rinv, del[1] * rinv, del[2] * rinv};
          sink.add_squeeze(i, lp.squeeze_i, n);
          if (newton_pair || j < nlocal) sink.add_squeeze(j, lp.squeeze_j, n);
        }
        for (int k = 0; k < 3; k++) {
          fi[k] += l.fi[k];
          fj[k] += l.fj[k];
          ti[k] += l.ti[k];
          tj[k] += l.tj[k];
        }
        if (split_virial) {
          const double fpair[3] = {0.5 * (l.fi[0] - l.fj[0]), 0.5 * (l.fi[1] - l.fj[1]),
                                   0.5 * (l.fi[2] - l.fj[2])};
          sink.part(FLUID, i, j, nlocal, newton_pair, fpair, del);
        }
      }

      for (int k = 0; k < 3; k++) {
        fsum[k] += fi[k];
        tsum[k] += ti[k];
      }
      if (newton_pair || j < nlocal) sink.add(j, fj, tj);

      if (TALLY) {
        // the pair force of the virial; the poly set is not equal and
        // opposite, so its two halves are averaged (as a full list would)
        double fpair[3] = {fi[0], fi[1], fi[2]};
        if (!symmetric)
          for (int k = 0; k < 3; k++) fpair[k] = 0.5 * (fi[k] - fj[k]);
        sink.tally(i, j, nlocal, newton_pair, evdwl, fpair, del);
      }
    }
    sink.add(i, fsum, tsum);
  }
}

}    // namespace LAMMPS_NS

#endif
