/* -*- c++ -*- ----------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only

   The pair loop of lubricate/clm over ilist[iifrom..iito), written once
   for the serial style and the OpenMP style: where forces, torques and
   tallies go is the Sink's business.
     sink.add(i, force, torque)
     sink.tally(i, j, nlocal, newton_pair, evdwl, fpair, del)      (ev_tally_xyz)
     sink.part(part, i, j, nlocal, newton_pair, f, del)            (virial split)
     sink.pairs->add(...)             the lubricated pairs for the implicit step (when wanted)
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

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

namespace LAMMPS_NS {

// a row of a per-atom 3-vector array (atom->omega[0] viewed as N rows)
struct Triple {
  double x, y, z;
};

// forces and torques of a pair added to per-atom arrays (the atom's own, or
// a thread's copy), and what the loop noticed
struct ForceTorqueSink {
  Triple *f, *torque;           // rows of the (contiguous) force and torque arrays
  // the lubricated pairs for fix nve/sphere/clm (null: not wanted)
  LubeCLM::LubricatedPairs *pairs = nullptr;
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
};

// The part of a pair's lubrication the implicit step takes (lubrication_operator.h): the
// whole pair resistance of jo and normal, the squeeze mode of seed (its tangential law is not
// a symmetric resistance), nothing of poly (fix nve/sphere/clm refuses it)
template <LubeCLM::ResistanceSet LAW>
inline void record_pair(LubeCLM::LubricatedPairs &pairs, int i, int j,
                        const LubeCLM::Separation &sep, const LubeCLM::ResistanceCoeffs &c,
                        const LubeCLM::Resistance &r, double drag)
{
  const double n[3] = {sep.del[0] * sep.rinv, sep.del[1] * sep.rinv, sep.del[2] * sep.rinv};
  if (LubeCLM::is_pair_resistance(LAW))
    pairs.add(i, j, n, sep.r, c, drag * r.squeeze_i, drag * r.sliding, drag * r.tilt);
  else if (LAW == LubeCLM::ResistanceSet::Seed)
    pairs.add(i, j, n, sep.r, c, drag * r.squeeze_i, 0.0, 0.0);
}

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
  // the floor, or LF_DEM's shift (the floor inside contacts, where its gap is 0)
  const double heff = gap_shift && h > 0.0 ? h + g.hmin : std::max(h, g.hmin);
  LubeCLM::Resistance res = LubeCLM::resistance(g.coeffs, heff);
  // LF_DEM's contact dashpot (the comparison mode) instead of the squeeze held at the floor
  if (h < 0.0 && g.dashpot > 0.0)
    res.squeeze_i = res.squeeze_j = LubeCLM::dashpot_squeeze(g.coeffs, g.dashpot);
  const double n[3] = {sep.del[0] * sep.rinv, sep.del[1] * sep.rinv, sep.del[2] * sep.rinv};
  return {LubeCLM::pair_forces(LAW, g.coeffs, res, n, vij, wi, wj, drag, spin), res};
}

/* ----------------------------------------------------------------------
   the contact of a touching pair in the scalar loop, with its tallies
------------------------------------------------------------------------- */

inline PairLubricateCLM::LoopContext PairLubricateCLM::loop_context(bool split_virial,
                                                                 bool energy) const
{
  return {atom->nlocal,
          force->newton_pair,
          dt,
          friction_rule,
          update->setupflag ? LubeCLM::HistoryMode::Hold : LubeCLM::HistoryMode::Advance,
          split_virial,
          energy};
}

template <class Sink>
LUBECLM_ALWAYS_INLINE double
PairLubricateCLM::contact(const LoopContext &ctx, int i, int j, int itype, int jtype,
                          const LubeCLM::Separation &sep, double radi, double radj,
                          const double vij[3], const double wi[3], const double wj[3],
                          const PairGeometry &g, double *shear, Sink &sink, double fi[3],
                          double ti[3], double tj[3]) const
{
  const double radsum = radi + radj, r = sep.r;
  if (radsum - r > g.overlap_warn) sink.deep_overlap = true;
  const LubeCLM::ContactCoeffs cc = contact_coeffs(itype, jtype);
  const LubeCLM::ContactPair cp =
      LubeCLM::contact_pair(cc, ctx.rule, sep, radi, radj, vij, wi, wj, ctx.step, shear, ctx.mode);
  for (int k = 0; k < 3; k++) {
    fi[k] = cp.fi[k];
    ti[k] = cp.ti[k];
    tj[k] = cp.tj[k];
  }
  if (ctx.split_virial) {
    const double *del = sep.del;
    const double fnormal[3] = {del[0] * cp.c.fn_over_r, del[1] * cp.c.fn_over_r,
                               del[2] * cp.c.fn_over_r};
    sink.part(CONTACT_NORMAL, i, j, ctx.nlocal, ctx.newton_pair, fnormal, del);
    sink.part(CONTACT_TANGENTIAL, i, j, ctx.nlocal, ctx.newton_pair, cp.c.ft, del);
  }
  if (!ctx.energy) return 0.0;
  const double delta = radsum - r;
  return 0.5 * cc.kn * delta * delta + 0.5 * cc.kt * LubeCLM::dot3(shear, shear);
}

/* ----------------------------------------------------------------------
   whether partner j of sphere i is one the laws act on (in contact, or within
   the lubrication cut-off), and its separation and pair geometry if so; an
   opened contact forgets its spring on the way
------------------------------------------------------------------------- */

LUBECLM_ALWAYS_INLINE bool PairLubricateCLM::reach(const PackedAtom &ai, const double *cutsqi,
                                                   int i, int j, const PackedAtom &aj,
                                                   int &touch, double *shear, bool lubricated,
                                                   PairGeometry &scratch, Partner &p) const
{
  double *del = p.sep.del;
  for (int k = 0; k < 3; k++) del[k] = ai.x[k] - aj.x[k];
  const double rsq = LubeCLM::dot3(del, del);
  p.radj = aj.radius;
  p.radsum = ai.radius + aj.radius;
  p.in_contact = rsq < p.radsum * p.radsum;
  if (!p.in_contact) {
    if (touch) {    // the contact opened: forget its spring
      touch = 0;
      shear[0] = shear[1] = shear[2] = 0.0;
    }
    // beyond the cut-off of the largest radii of the two types: done
    if (!lubricated || rsq >= cutsqi[aj.type]) return false;
  }
  p.g = &geometry_of(ai.type, aj.type, ai.radius, aj.radius, scratch);
  const double rlub = p.radsum + p.g->hmax;
  if (!p.in_contact && rsq >= rlub * rlub) return false;
  if (rsq == 0.0)
    error->one(FLERR, "Pair lubricate/clm: atoms {} and {} are at the same position",
               atom->tag[i], atom->tag[j]);
  // 1/rsq is needed (and computed) only for contacts
  p.sep.rsq = rsq;
  p.sep.r = std::sqrt(rsq);
  p.sep.rinv = 1.0 / p.sep.r;
  return true;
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
    case ResistanceSet::Normal:    // the same loops: its tangential coefficients are zero
      if (evflag) return eval_pairs<true, ResistanceSet::JeffreyOnishi>(iifrom, iito, sink);
      // the batched loop has neither the dashpot nor the shift: the comparison mode takes the scalar one
      if (kernel == Kernel::Batched && dashpot_time <= 0.0 && !gap_shift)
        return eval_batched(iifrom, iito, sink);
      return eval_pairs<false, ResistanceSet::JeffreyOnishi>(iifrom, iito, sink);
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
  const PackedAtom *atoms = packed.data();
  // LAMMPS stores per-atom vectors contiguously: one load per partner, not two
  const Triple *omega = reinterpret_cast<const Triple *>(atom->omega[0]);
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const bool lubricated = eta > 0.0;
  constexpr bool symmetric = LAW != LubeCLM::ResistanceSet::StockPoly;
  const LoopContext ctx = loop_context(TALLY && vflag_either, TALLY && eflag_either);
  const double drag = drag_factor(), spin = spin_factor();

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
      PairGeometry scratch;
      Partner p;
      if (!reach(ai, cutsqi, i, j, aj, touch[jj], &allshear[3 * jj], lubricated, scratch, p))
        continue;
      const PairGeometry &g = *p.g;
      const double radj = p.radj, radsum = p.radsum;
      const bool in_contact = p.in_contact;
      const int jtype = aj.type;
      LubeCLM::Separation &sep = p.sep;
      const double *del = sep.del;
      const double r = sep.r;
      const double vij[3] = {vi[0] - aj.v[0], vi[1] - aj.v[1], vi[2] - aj.v[2]};
      const double wj[3] = {omega[j].x, omega[j].y, omega[j].z};

      double fi[3] = {0.0, 0.0, 0.0};     // force on i
      double fj[3] = {0.0, 0.0, 0.0};     // force on j
      double ti[3] = {0.0, 0.0, 0.0};     // torque on i
      double tj[3] = {0.0, 0.0, 0.0};     // torque on j
      double evdwl = 0.0;

      if (in_contact) {
        touch[jj] = 1;
        sep.rsqinv = 1.0 / sep.rsq;
        evdwl = contact(ctx, i, j, itype, jtype, sep, radi, radj, vij, wi, wj, g,
                        &allshear[3 * jj], sink, fi, ti, tj);
        for (int k = 0; k < 3; k++) fj[k] = -fi[k];
      }

      if (lubricated && r - radsum < g.hmax) {
        const PairLubrication lp = lubrication<LAW>(sep, radi, radj, g, vij, wi, wj, drag, spin);
        const LubeCLM::LubricationForces &l = lp.forces;
        if (sink.pairs) record_pair<LAW>(*sink.pairs, i, j, sep, g.coeffs, lp.resistance, drag);
        for (int k = 0; k < 3; k++) {
          fi[k] += l.fi[k];
          fj[k] += l.fj[k];
          ti[k] += l.ti[k];
          tj[k] += l.tj[k];
        }
        if (ctx.split_virial) {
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

/* ----------------------------------------------------------------------
   the batched loop of the pair resistance (no tallies), over blocks of
   spheres i:
   1. their partners in turn, sorted: a contact goes into the contact batch (its
      spring copied in), every lubricated pair (contacts included) into the
      lubrication batch; an opened contact forgets its spring; a full batch is
      flushed (2. and 3.);
   2. each batch in loops without branches that the compiler vectorises, with
      the same inline laws as the scalar loop: contact_pair() on the contacts,
      resistance_shared_gap() and pair_forces_jo() on the lubricated pairs
      (ln(1/xi) in a loop of its own, through libmvec's SIMD log);
   3. the springs written back, the forces and torques of both spheres added
      to their atoms (and the pairs recorded for the implicit step).
   A lubricated pair whose radii are not tabulated (radii varying within a
   type) is done in step 1 by the scalar law.
------------------------------------------------------------------------- */

// the pairs of a batch as arrays of their inputs and results, coefficients
// included: the compiler vectorises a loop over them without gathers (fixed
// size: the loops address them without loading pointers)
constexpr int BATCH_PAIRS = 128;

struct ContactBatch {
  int i[BATCH_PAIRS], j[BATCH_PAIRS];    // the spheres
  double *shear[BATCH_PAIRS];            // the stored spring
  double dx[BATCH_PAIRS], dy[BATCH_PAIRS], dz[BATCH_PAIRS], r[BATCH_PAIRS];
  double vx[BATCH_PAIRS], vy[BATCH_PAIRS], vz[BATCH_PAIRS];
  double wix[BATCH_PAIRS], wiy[BATCH_PAIRS], wiz[BATCH_PAIRS];
  double wjx[BATCH_PAIRS], wjy[BATCH_PAIRS], wjz[BATCH_PAIRS];
  double radi[BATCH_PAIRS], radj[BATCH_PAIRS];
  double s0[BATCH_PAIRS], s1[BATCH_PAIRS], s2[BATCH_PAIRS];    // the spring, copied
  double kn[BATCH_PAIRS], kt[BATCH_PAIRS], mu[BATCH_PAIRS], fcl[BATCH_PAIRS];
  double fx[BATCH_PAIRS], fy[BATCH_PAIRS], fz[BATCH_PAIRS];
  double tix[BATCH_PAIRS], tiy[BATCH_PAIRS], tiz[BATCH_PAIRS];
  double tjx[BATCH_PAIRS], tjy[BATCH_PAIRS], tjz[BATCH_PAIRS];
};

struct LubricationBatch {
  int i[BATCH_PAIRS], j[BATCH_PAIRS];
  double dx[BATCH_PAIRS], dy[BATCH_PAIRS], dz[BATCH_PAIRS], rinv[BATCH_PAIRS];
  double vx[BATCH_PAIRS], vy[BATCH_PAIRS], vz[BATCH_PAIRS];
  double wix[BATCH_PAIRS], wiy[BATCH_PAIRS], wiz[BATCH_PAIRS];
  double wjx[BATCH_PAIRS], wjy[BATCH_PAIRS], wjz[BATCH_PAIRS];
  double x[BATCH_PAIRS], logx[BATCH_PAIRS];    // scaled gap xi, ln(1/xi)
  // the pair's coefficients (those the pair resistance reads)
  double squeeze_inv[BATCH_PAIRS], squeeze_log[BATCH_PAIRS], squeeze_xlog[BATCH_PAIRS];
  double sliding_inv[BATCH_PAIRS], sliding_log[BATCH_PAIRS], sliding_xlog[BATCH_PAIRS];
  double tilt_inv[BATCH_PAIRS], tilt_log[BATCH_PAIRS], tilt_xlog[BATCH_PAIRS];
  double ai[BATCH_PAIRS], aj[BATCH_PAIRS], tilt_t[BATCH_PAIRS], kappa[BATCH_PAIRS];
  double fx[BATCH_PAIRS], fy[BATCH_PAIRS], fz[BATCH_PAIRS];
  double tix[BATCH_PAIRS], tiy[BATCH_PAIRS], tiz[BATCH_PAIRS];
  double tjx[BATCH_PAIRS], tjy[BATCH_PAIRS], tjz[BATCH_PAIRS];
  double squeeze[BATCH_PAIRS], sliding[BATCH_PAIRS], tilt[BATCH_PAIRS];    // with drag
};

// 2. and 3. of eval_batched(): the batches' laws, then the springs and the spheres' shares
template <class Sink>
void PairLubricateCLM::flush_batches(ContactBatch &cb, LubricationBatch &lb, int nc, int nl,
                                     const LoopContext &ctx, double drag, Sink &sink)
{
  const int nlocal = ctx.nlocal, newton_pair = ctx.newton_pair;
  for (int k = 0; k < nc; k++) {
    LubeCLM::Separation sep;
    sep.del[0] = cb.dx[k];
    sep.del[1] = cb.dy[k];
    sep.del[2] = cb.dz[k];
    sep.rsq = LubeCLM::dot3(sep.del, sep.del);
    sep.r = cb.r[k];
    sep.rinv = 1.0 / sep.r;
    sep.rsqinv = 1.0 / sep.rsq;
    const double vij[3] = {cb.vx[k], cb.vy[k], cb.vz[k]};
    const double wi[3] = {cb.wix[k], cb.wiy[k], cb.wiz[k]};
    const double wj[3] = {cb.wjx[k], cb.wjy[k], cb.wjz[k]};
    double shear[3] = {cb.s0[k], cb.s1[k], cb.s2[k]};
    const LubeCLM::ContactPair cp =
        LubeCLM::contact_pair(LubeCLM::ContactCoeffs{cb.kn[k], cb.kt[k], cb.mu[k], cb.fcl[k]}, ctx.rule,
                              sep, cb.radi[k], cb.radj[k], vij, wi, wj, ctx.step, shear, ctx.mode);
    cb.s0[k] = shear[0];
    cb.s1[k] = shear[1];
    cb.s2[k] = shear[2];
    cb.fx[k] = cp.fi[0];
    cb.fy[k] = cp.fi[1];
    cb.fz[k] = cp.fi[2];
    cb.tix[k] = cp.ti[0];
    cb.tiy[k] = cp.ti[1];
    cb.tiz[k] = cp.ti[2];
    cb.tjx[k] = cp.tj[0];
    cb.tjy[k] = cp.tj[1];
    cb.tjz[k] = cp.tj[2];
  }
  for (int k = 0; k < nl; k++) lb.logx[k] = -std::log(lb.x[k]);
  for (int k = 0; k < nl; k++) {
    LubeCLM::ResistanceCoeffs coeffs{};
    coeffs.squeeze_i = {lb.squeeze_inv[k], lb.squeeze_log[k], lb.squeeze_xlog[k]};
    coeffs.sliding = {lb.sliding_inv[k], lb.sliding_log[k], lb.sliding_xlog[k]};
    coeffs.tilt = {lb.tilt_inv[k], lb.tilt_log[k], lb.tilt_xlog[k]};
    coeffs.ai = lb.ai[k];
    coeffs.aj = lb.aj[k];
    coeffs.tilt_t = lb.tilt_t[k];
    coeffs.kappa = lb.kappa[k];
    const double x = lb.x[k];
    const LubeCLM::Resistance res = LubeCLM::resistance_shared_gap(coeffs, x, 1.0 / x, lb.logx[k]);
    const double rinv = lb.rinv[k];
    const double n[3] = {lb.dx[k] * rinv, lb.dy[k] * rinv, lb.dz[k] * rinv};
    const double vij[3] = {lb.vx[k], lb.vy[k], lb.vz[k]};
    const double wi[3] = {lb.wix[k], lb.wiy[k], lb.wiz[k]};
    const double wj[3] = {lb.wjx[k], lb.wjy[k], lb.wjz[k]};
    const LubeCLM::LubricationForces f = LubeCLM::pair_forces_jo(coeffs, res, n, vij, wi, wj, drag);
    lb.fx[k] = f.fi[0];
    lb.fy[k] = f.fi[1];
    lb.fz[k] = f.fi[2];
    lb.tix[k] = f.ti[0];
    lb.tiy[k] = f.ti[1];
    lb.tiz[k] = f.ti[2];
    lb.tjx[k] = f.tj[0];
    lb.tjy[k] = f.tj[1];
    lb.tjz[k] = f.tj[2];
    lb.squeeze[k] = drag * res.squeeze_i;
    lb.sliding[k] = drag * res.sliding;
    lb.tilt[k] = drag * res.tilt;
  }

  // f_j = -f_i: both laws are equal and opposite
  for (int k = 0; k < nc; k++) {
    double *shear = cb.shear[k];
    shear[0] = cb.s0[k];
    shear[1] = cb.s1[k];
    shear[2] = cb.s2[k];
    const int j = cb.j[k];
    const double fi[3] = {cb.fx[k], cb.fy[k], cb.fz[k]};
    const double ti[3] = {cb.tix[k], cb.tiy[k], cb.tiz[k]};
    sink.add(cb.i[k], fi, ti);
    if (newton_pair || j < nlocal) {
      const double fj[3] = {-fi[0], -fi[1], -fi[2]};
      const double tj[3] = {cb.tjx[k], cb.tjy[k], cb.tjz[k]};
      sink.add(j, fj, tj);
    }
  }
  for (int k = 0; k < nl; k++) {
    const int i = lb.i[k], j = lb.j[k];
    const bool to_j = newton_pair || j < nlocal;
    if (sink.pairs) {
      const double rinv = lb.rinv[k];
      sink.pairs->normal.push_back(
          {i, j, {lb.dx[k] * rinv, lb.dy[k] * rinv, lb.dz[k] * rinv}, lb.squeeze[k]});
      sink.pairs->tangential.push_back({1.0 / rinv, lb.sliding[k], lb.tilt[k], lb.ai[k],
                                        lb.aj[k], lb.tilt_t[k], lb.kappa[k]});
    }
    const double fi[3] = {lb.fx[k], lb.fy[k], lb.fz[k]};
    const double ti[3] = {lb.tix[k], lb.tiy[k], lb.tiz[k]};
    sink.add(i, fi, ti);
    if (to_j) {
      const double fj[3] = {-fi[0], -fi[1], -fi[2]};
      const double tj[3] = {lb.tjx[k], lb.tjy[k], lb.tjz[k]};
      sink.add(j, fj, tj);
    }
  }
}

template <class Sink> void PairLubricateCLM::eval_batched(int iifrom, int iito, Sink &sink)
{
  using LubeCLM::ResistanceSet;
  const PackedAtom *atoms = packed.data();
  const Triple *omega = reinterpret_cast<const Triple *>(atom->omega[0]);
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const bool lubricated = eta > 0.0;
  const LoopContext ctx = loop_context(false, false);    // no tallies on this loop
  const double drag = drag_factor(), spin = spin_factor();
  const PairGeometry *geometry = geometry_table.data();
  const LubeCLM::ContactCoeffs *contacts = contact_table.data();
  const int ntypes1 = atom_ntypes + 1;

  int *ilist = list->ilist;
  int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  int **firsttouch = fix_history->firstflag;
  double **firstshear = fix_history->firstvalue;

  std::unique_ptr<ContactBatch> contact_batch(new ContactBatch);
  std::unique_ptr<LubricationBatch> lube_batch(new LubricationBatch);
  ContactBatch &cb = *contact_batch;
  LubricationBatch &lb = *lube_batch;
  int nc = 0, nl = 0;

  // 2. and 3.: the batches' laws, then the springs and the spheres' shares
  auto flush = [&]() {
    flush_batches(cb, lb, nc, nl, ctx, drag, sink);
    nc = nl = 0;
  };

  // 1. sort the partners into the batches, flushing them when full
  for (int ii = iifrom; ii < iito; ii++) {
    const int i = ilist[ii];
    const int jnum = numneigh[i];
    const PackedAtom &ai = atoms[i];
    const int itype = ai.type;
    const double radi = ai.radius;
    const double vi[3] = {ai.v[0], ai.v[1], ai.v[2]};
    const double wi[3] = {omega[i].x, omega[i].y, omega[i].z};
    const double *cutsqi = cutsq[itype];
    const int row = itype * ntypes1;
    int *touch = firsttouch[i];
    double *allshear = firstshear[i];
    int *jlist = firstneigh[i];

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const PackedAtom &aj = atoms[j];
      PairGeometry scratch;
      Partner p;
      if (!reach(ai, cutsqi, i, j, aj, touch[jj], &allshear[3 * jj], lubricated, scratch, p))
        continue;
      const PairGeometry &g = *p.g;
      const double radj = p.radj, radsum = p.radsum;
      const bool in_contact = p.in_contact;
      const int jtype = aj.type;
      const double *del = p.sep.del;
      if (nc == BATCH_PAIRS || nl == BATCH_PAIRS) flush();
      const double r = p.sep.r;
      const double vij[3] = {vi[0] - aj.v[0], vi[1] - aj.v[1], vi[2] - aj.v[2]};
      const double wj[3] = {omega[j].x, omega[j].y, omega[j].z};
      if (in_contact) {
        touch[jj] = 1;
        if (radsum - r > g.overlap_warn) sink.deep_overlap = true;
        double *shear = &allshear[3 * jj];
        cb.i[nc] = i;
        cb.j[nc] = j;
        cb.shear[nc] = shear;
        cb.dx[nc] = del[0];
        cb.dy[nc] = del[1];
        cb.dz[nc] = del[2];
        cb.r[nc] = r;
        cb.vx[nc] = vij[0];
        cb.vy[nc] = vij[1];
        cb.vz[nc] = vij[2];
        cb.wix[nc] = wi[0];
        cb.wiy[nc] = wi[1];
        cb.wiz[nc] = wi[2];
        cb.wjx[nc] = wj[0];
        cb.wjy[nc] = wj[1];
        cb.wjz[nc] = wj[2];
        cb.radi[nc] = radi;
        cb.radj[nc] = radj;
        cb.s0[nc] = shear[0];
        cb.s1[nc] = shear[1];
        cb.s2[nc] = shear[2];
        const LubeCLM::ContactCoeffs &cc = contacts[row + jtype];
        cb.kn[nc] = cc.kn;
        cb.kt[nc] = cc.kt;
        cb.mu[nc] = cc.mu;
        cb.fcl[nc] = cc.fcl;
        nc++;
      }
      if (!lubricated || r - radsum >= g.hmax) continue;
      if (&g == &geometry[row + jtype]) {
        lb.i[nl] = i;
        lb.j[nl] = j;
        lb.dx[nl] = del[0];
        lb.dy[nl] = del[1];
        lb.dz[nl] = del[2];
        lb.rinv[nl] = p.sep.rinv;
        lb.vx[nl] = vij[0];
        lb.vy[nl] = vij[1];
        lb.vz[nl] = vij[2];
        lb.wix[nl] = wi[0];
        lb.wiy[nl] = wi[1];
        lb.wiz[nl] = wi[2];
        lb.wjx[nl] = wj[0];
        lb.wjy[nl] = wj[1];
        lb.wjz[nl] = wj[2];
        lb.x[nl] = std::max(r - radsum, g.hmin) * g.coeffs.inv_scale_i;
        const LubeCLM::ResistanceCoeffs &coeffs = g.coeffs;
        lb.squeeze_inv[nl] = coeffs.squeeze_i.c_inv;
        lb.squeeze_log[nl] = coeffs.squeeze_i.c_log;
        lb.squeeze_xlog[nl] = coeffs.squeeze_i.c_xlog;
        lb.sliding_inv[nl] = coeffs.sliding.c_inv;
        lb.sliding_log[nl] = coeffs.sliding.c_log;
        lb.sliding_xlog[nl] = coeffs.sliding.c_xlog;
        lb.tilt_inv[nl] = coeffs.tilt.c_inv;
        lb.tilt_log[nl] = coeffs.tilt.c_log;
        lb.tilt_xlog[nl] = coeffs.tilt.c_xlog;
        lb.ai[nl] = coeffs.ai;
        lb.aj[nl] = coeffs.aj;
        lb.tilt_t[nl] = coeffs.tilt_t;
        lb.kappa[nl] = coeffs.kappa;
        nl++;
      } else {
        // radii not tabulated: the scalar law, now
        const LubeCLM::Separation &sep = p.sep;
        const PairLubrication lp =
            lubrication<ResistanceSet::JeffreyOnishi>(sep, radi, radj, g, vij, wi, wj, drag, spin);
        const bool to_j = newton_pair || j < nlocal;
        if (sink.pairs)
          record_pair<ResistanceSet::JeffreyOnishi>(*sink.pairs, i, j, sep, g.coeffs,
                                                    lp.resistance, drag);
        sink.add(i, lp.forces.fi, lp.forces.ti);
        if (to_j) sink.add(j, lp.forces.fj, lp.forces.tj);
      }
    }
  }
  flush();
}

}    // namespace LAMMPS_NS

#endif
