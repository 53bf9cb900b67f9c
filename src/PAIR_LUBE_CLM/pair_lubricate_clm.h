/* -*- c++ -*- ----------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only

   pair_style lubricate/clm: pairwise near-field lubrication between
   polydisperse spheres plus Hookean contacts with Critical Load Model
   friction (Ness & Sun). The physics lives in lubrication_law.h and
   contact_law.h; this class does the neighbour loop, the contact history,
   the tallies, restarts and the LAMMPS interface.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_LUBRICATE_CLM_H
#define LMP_PAIR_LUBRICATE_CLM_H

#include "pair.h"

#include <vector>

#include "contact_law.h"
#include "lubeclm_inline.h"
#include "lubrication_law.h"
#include "lubrication_operator.h"

namespace LAMMPS_NS {

class PairLubricateCLM : public Pair {
 public:
  PairLubricateCLM(class LAMMPS *);
  ~PairLubricateCLM() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  void setup() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  void reset_dt() override;
  double single(int, int, int, int, double, double, double, double &) override;
  void *extract(const char *, int &) override;
  double memory_usage() override;
#if LAMMPS_VERSION_NUMBER < 20260704
  // cut-offs for neighbor style multi (LAMMPS 4 Jul 2026 dropped these hooks: there the skin
  // alone covers the lubrication range, which init_style() requires anyway)
  double atom2cut(int) override;
  double radii2cut(double, double) override;
#else
  double radii2cut(double, double);
#endif

  // per-pair quantities of single(), in svector (doc: "Output info")
  enum SingleExtra { GAP, GAP_OVER_DIJ, FN_CONTACT, FT_CONTACT, FRICTIONAL, FN_LUBE, FT_LUBE,
                     NSINGLE };

  // The pair virial split by origin, tallied by compute() on the steps where
  // LAMMPS asks for the virial (read by compute stress/clm):
  //   virial_part[part][0..5]     this rank's sum, components xx yy zz xy xz yz
  //                               (r_x F_y for xy, as LAMMPS tallies it)
  //   virial_part[part][6..8]     its antisymmetric part xy-yx, xz-zx, yz-zy
  //   vatom_part[i][6*part + k]   per owned and ghost atom (vflag_atom steps)
  enum VirialPart { FLUID, CONTACT_NORMAL, CONTACT_TANGENTIAL, NPARTS };
  static constexpr int NVIRIAL = 9;
  double virial_part[NPARTS][NVIRIAL];
  double **vatom_part;

  // kn, kt, mu, F_CL of a type pair (tabulated by init_one())
  LubeCLM::ContactCoeffs contact_coeffs(int itype, int jtype) const
  {
    return contact_table[itype * (atom_ntypes + 1) + jtype];
  }
  double fluid_viscosity() const { return eta; }

  // The lubricated pairs of the last force evaluation, as the implicit step of fix
  // nve/sphere/clm applies them (lubrication_operator.h: the pair resistance, or its squeeze
  // mode for resistance seed). Recorded only once a fix has asked for them (init), on every
  // force evaluation from then on; one list per thread of the pair loop.
  void request_lubricated_pairs() { pairs_wanted = true; }
  const std::vector<LubeCLM::LubricatedPairs> &lubricated_pairs() const
  {
    return recorded_pairs;
  }
  LubeCLM::ResistanceSet law() const { return resistance_set; }

 protected:
  static constexpr int HISTORY_SIZE = 3;    // tangential spring displacement

  // global settings
  double eta;                        // fluid viscosity
  double hmin_factor, hmax_factor;   // gap floor and cut-off, in units of d_ij
  double dashpot_time;               // LF_DEM's contact.relaxation_time (keyword dashpot), 0: off
  double dashpot_length;             // its length unit a: the smallest radius (init_style())
  bool gap_shift;                    // keyword gap shift: h_eff = h + h_min (LF_DEM), else the floor
  bool stokes_drag_on;               // keyword drag yes: one-body Stokes drag (LF_DEM), else none
  LubeCLM::ResistanceSet resistance_set;
  LubeCLM::PumpForm pump_form;
  LubeCLM::FrictionRule friction_rule;

  // per type pair
  double **kn, **kt, **mu, **fcl;

  // gap scales and resistance coefficients of a pair of radii, tabulated per
  // type pair for the radii seen at init and recomputed for any other pair
  struct PairGeometry {
    double ai, aj;          // the radii it was made for
    double hmin, hmax;      // absolute gap floor and lubrication cut-off
    double overlap_warn;    // overlap above which contacts are too soft (warning)
    LubeCLM::ResistanceCoeffs coeffs;
    double dashpot;         // LF_DEM's contact dashpot: dashpot_factor() of the type pair, 0 off
  };
  std::vector<PairGeometry> geometry_table;    // (ntypes+1)^2, filled by init_one()
  std::vector<LubeCLM::ContactCoeffs> contact_table;    // (ntypes+1)^2, by init_one()
  PairGeometry geometry(double ai, double aj) const;
  const PairGeometry &geometry_of(int itype, int jtype, double ai, double aj,
                                  PairGeometry &scratch) const
  {
    const PairGeometry &g = geometry_table[itype * (atom_ntypes + 1) + jtype];
    if (g.ai == ai && g.aj == aj) return g;
    scratch = geometry(ai, aj);
    scratch.dashpot = g.dashpot;
    return scratch;
  }
  int atom_ntypes;

  double dt;
  int nmax_part;                     // rows allocated in vatom_part
  double *maxrad;                    // largest radius of each type (for cut-offs)

  class FixNeighHistory *fix_history;
  std::string history_id;
  int history_newton;                // newton pair when the history fix was made (it keeps it)
  int neighprev;                     // search hint of single()
  bool overlap_seen, overlap_warned; // an overlap above OVERLAP_WARN d_ij (this rank)
  static constexpr double OVERLAP_WARN = 0.1;
  // the explicit step that resolves the squeeze resistance of a dense suspension, as a
  // fraction of the single-pair time m/X(h_min): bench/timestep_scan.py on the main example
  static constexpr double DENSE_LUBE_FRACTION = 0.5;
  void check_timestep();
  void warn_overlaps();
  // init-time summary of the settings in the log (printed when it changes)
  double stable_dt_contact, stable_dt_lube;    // smallest limits of check_timestep()
  std::string last_summary;
  std::string law_name() const;
  void print_settings(const std::string &law);

  // what the pair loop reads of a partner besides omega, in one cache line
  // instead of five arrays; refilled from atom->x, v, radius, type each step
  struct alignas(64) PackedAtom {
    double x[3], radius, v[3];
    int type;
  };
  std::vector<PackedAtom> packed;
  void reserve_packed();                 // room for all owned and ghost atoms
  void pack_atoms(int from, int to);

  bool pairs_wanted;                     // a fix reads lubricated_pairs()
  std::vector<LubeCLM::LubricatedPairs> recorded_pairs;
  void clear_recorded_pairs(int nthreads);
  double recorded_pairs_memory() const;
  // radii are checked against maxrad every step: the cut-offs are set at init
  void check_radii();
  void check_coefficients() const;
  void apply_stokes_drag();
  void check_finite_forces() const;
  // what both computes do before and after their pair loops (one list for both)
  void check_step_inputs();
  void finish_forces();

  void allocate();
  void clear_virial_parts();
  // the pair loop: scalar (every law, and the steps that tally), or batched (the
  // pair resistance on the steps without tallies: the contacts and the lubricated
  // pairs of a block of spheres, each in a loop the compiler vectorises); keyword kernel
  enum class Kernel { Batched, Scalar };
  Kernel kernel = Kernel::Batched;
  template <class Sink> void eval(int iifrom, int iito, Sink &sink);
  template <bool TALLY, LubeCLM::ResistanceSet LAW, class Sink>
  void eval_pairs(int iifrom, int iito, Sink &sink);
  template <class Sink> void eval_batched(int iifrom, int iito, Sink &sink);
  // a partner within reach of a sphere: separation and pair geometry
  struct Partner {
    LubeCLM::Separation sep;    // del, rsq, r, 1/r (1/rsq: contacts only)
    double radj, radsum;
    bool in_contact;
    const PairGeometry *g;
  };
  LUBECLM_ALWAYS_INLINE bool reach(const PackedAtom &ai, const double *cutsqi, int i, int j,
                                   const PackedAtom &aj, int &touch, double *shear,
                                   bool lubricated, PairGeometry &scratch, Partner &p) const;
  // what the per-pair functions of the loops need to know of the step
  struct LoopContext {
    int nlocal, newton_pair;
    double step;                     // the spring integrates over it
    LubeCLM::FrictionRule rule;
    LubeCLM::HistoryMode mode;
    bool split_virial, energy;       // tallies asked for (scalar loop only)
  };
  // this step's context; the spring advances only on real steps, not while setup
  // evaluates forces
  LoopContext loop_context(bool split_virial, bool energy) const;
  template <class Sink>
  static void flush_batches(struct ContactBatch &cb, struct LubricationBatch &lb, int nc, int nl,
                            const LoopContext &ctx, double drag, Sink &sink);
  // the contact of a touching pair (its spring, friction and virial parts): the
  // force on i (on j: minus it), the torques; returns the elastic energy
  template <class Sink>
  LUBECLM_ALWAYS_INLINE double contact(const LoopContext &ctx, int i, int j, int itype, int jtype,
                                       const LubeCLM::Separation &sep, double radi, double radj,
                                       const double vij[3], const double wi[3],
                                       const double wj[3], const PairGeometry &g, double *shear,
                                       Sink &sink, double fi[3], double ti[3], double tj[3]) const;

 public:
  // used by the sinks of eval(): a tally of one part of the virial, and
  // LAMMPS's own tally (protected in Pair)
  using Pair::ev_tally_xyz;
  void tally_part(VirialPart part, int i, int j, int nlocal, int newton_pair, const double f[3],
                  const double del[3]);
  // the virial of a lubrication force f (on i, minus it on j; del = x_i - x_j) that is not the
  // force of the pair loop: the implicit step's part (fix nve/sphere/clm), on a step that
  // tallies, into LAMMPS's virial and the fluid part
  void tally_fluid(int i, int j, const double f[3], const double del[3]);

 protected:
  // 6 pi eta and 8 pi eta in force units (eta may change during a run: fix adapt)
  double drag_factor() const;
  double spin_factor() const;
  // lubrication of one pair: forces and torques on i and on j, and the pair's resistances
  struct PairLubrication {
    LubeCLM::LubricationForces forces;
    LubeCLM::Resistance resistance;
  };
  template <LubeCLM::ResistanceSet LAW>
  LUBECLM_ALWAYS_INLINE PairLubrication
  lubrication(const LubeCLM::Separation &sep, double radi, double radj, const PairGeometry &g,
              const double vij[3], const double wi[3], const double wj[3], double drag,
              double spin) const;
  LubeCLM::LubricationForces lubrication_of_pair(const LubeCLM::Separation &sep, double radi,
                                                 double radj, const PairGeometry &g,
                                                 const double vij[3], const double wi[3],
                                                 const double wj[3]) const;
  const double *history_of(int i, int j);
};

}    // namespace LAMMPS_NS

#endif
