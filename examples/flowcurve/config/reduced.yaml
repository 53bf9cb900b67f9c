# The reduced study (examples/flowcurve/README.md): N = 400, one packing seed, strain 3
# (averages over strain 1-3), regimes (a)(b)(c), the h_max sensitivity, the 2D constraint.
# 53 points: 0.58 core-hours measured (20 minutes on 2 idle cores) with the explicit step 1e-4;
# now regime (a) at 2e-4 (fix nve/sphere/clm) and constraint2d at 2e-5: 0.52 at 3.4 Matom-step/s.
#   examples/flowcurve/make_study.sh reduced
study: reduced
N: 400
strain: 3.0
discard: 1.0
seeds: [1]
rates:                                   # gdot/gdot_0 of each regime
  a: [0.01, 0.03, 0.1, 0.3, 1.0]         # through F_CL at St = 0.05
  b: [0.01, 0.03, 0.1, 0.3, 1.0]         # St 0.1-10
  c: [3.0e-6, 1.0e-5, 3.0e-5, 1.0e-4]    # St 30-1000 (YAML needs the ".0" to read a number)
phis:
  a: [0.50, 0.53, 0.55, 0.57]
  b: [0.50, 0.55, 0.57]
  c: [0.50, 0.55, 0.57]
limit_phis: [0.59]        # regime (a) at the two limits only
hmax: [0.5]               # phi 0.55, regime (a), both limits
only: [a, b, c, hmax, constraint2d]
hard_particle: false      # results_reduced.csv was made with each set's kn and the regime's dt
ranks: 1                  # MPI ranks per point
speed: 3.0                # Matom-step/s of one core: the cost model (Slurm time limits, --dry-run)
figures: "."              # where the PNGs go (relative to the study folder)
constraint2d_figure: ../constraint2d/stress_vs_time.png
