/* ----------------------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only
------------------------------------------------------------------------- */

#include "pair_lubricate_clm_omp.h"

#include "omp_compat.h"
#include "pair_lubricate_clm_eval.h"

#include "atom.h"
#include "comm.h"
#include "fix_omp.h"
#include "suffix.h"
#include "thr_data.h"
#include "timer.h"

#include <algorithm>
#include <vector>

using namespace LAMMPS_NS;

static constexpr int NPART_VALUES = PairLubricateCLM::NVIRIAL * PairLubricateCLM::NPARTS;

/* ----------------------------------------------------------------------
   forces and torques into the thread's arrays (ThrOMP reduces them), the
   lubricated pairs into the thread's own list; the global
   virial parts into the thread's row, the per-atom parts (shared between
   threads, on tally steps only) with atomic adds
------------------------------------------------------------------------- */

struct PairLubricateCLMOMP::ThreadSink : ForceTorqueSink {
  PairLubricateCLMOMP *pair;
  ThrData *thr;
  double *parts;    // NPARTS x NVIRIAL of this thread

  void tally(int i, int j, int nlocal, int newton_pair, double evdwl, const double fp[3],
             const double del[3])
  {
    pair->ev_tally_xyz_thr(pair, i, j, nlocal, newton_pair, evdwl, 0.0, fp[0], fp[1], fp[2], del[0],
                           del[1], del[2], thr);
  }
  void part(VirialPart p, int i, int j, int nlocal, int newton_pair, const double fp[3],
            const double del[3])
  {
    double v[NVIRIAL];
    pair_virial(fp, del, v);
    if (pair->vflag_global) {
      const double w = global_virial_weight(i, j, nlocal, newton_pair);
      for (int k = 0; k < NVIRIAL; k++) parts[NVIRIAL * p + k] += w * v[k];
    }
    if (pair->vflag_atom) {
      double *vi = pair->vatom_part[i], *vj = pair->vatom_part[j];
      const bool to_j = newton_pair || j < nlocal;
      for (int k = 0; k < 6; k++) {
#if defined(_OPENMP)
#pragma omp atomic
#endif
        vi[6 * p + k] += 0.5 * v[k];
        if (to_j) {
#if defined(_OPENMP)
#pragma omp atomic
#endif
          vj[6 * p + k] += 0.5 * v[k];
        }
      }
    }
  }
};

/* ---------------------------------------------------------------------- */

PairLubricateCLMOMP::PairLubricateCLMOMP(LAMMPS *lmp) :
    PairLubricateCLM(lmp), ThrOMP(lmp, THR_PAIR)
{
  suffix_flag |= Suffix::OMP;
  respa_enable = 0;
}

PairLubricateCLMOMP::~PairLubricateCLMOMP() = default;

void PairLubricateCLMOMP::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  clear_virial_parts();
  clear_recorded_pairs(comm->nthreads);
  reserve_packed();
  check_step_inputs();

  const int nall = atom->nlocal + atom->nghost;
  const int nthreads = comm->nthreads;
  const int inum = list->inum;
  std::vector<double> parts(static_cast<size_t>(nthreads) * NPART_VALUES, 0.0);
  double *all_parts = parts.data();
  std::vector<char> deep(nthreads, 0);
  char *all_deep = deep.data();

#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(eflag, vflag, all_parts, all_deep)
#endif
  {
    int ifrom, ito, tid;
    loop_setup_thr(ifrom, ito, tid, inum, nthreads);
    ThrData *thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, thr);

    // each thread packs its share of the partner data; all of it is read below
    const int chunk = (nall + nthreads - 1) / nthreads;
    pack_atoms(std::min(nall, tid * chunk), std::min(nall, (tid + 1) * chunk));
#if defined(_OPENMP)
#pragma omp barrier
#endif

    ThreadSink sink;
    sink.set_arrays(thr->get_f(), thr->get_torque());
    sink.pairs = pairs_wanted ? &recorded_pairs[tid] : nullptr;
    sink.pair = this;
    sink.thr = thr;
    sink.parts = all_parts + tid * NPART_VALUES;
    eval(ifrom, ito, sink);
    all_deep[tid] = sink.deep_overlap ? 1 : 0;

    thr->timer(Timer::PAIR);
    reduce_thr(this, eflag, vflag, thr);
  }

  for (int t = 0; t < nthreads; t++) {
    for (int p = 0; p < NPARTS; p++)
      for (int k = 0; k < NVIRIAL; k++)
        virial_part[p][k] += parts[t * NPART_VALUES + NVIRIAL * p + k];
    if (deep[t]) overlap_seen = true;
  }
  finish_forces();
}

double PairLubricateCLMOMP::memory_usage()
{
  return PairLubricateCLM::memory_usage() + memory_usage_thr();
}
