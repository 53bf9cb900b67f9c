# The data set the constitutive model is fitted to (examples/model/README.md, "Fit"):
# N = 1000, three packings (seeds) per point, strain 5 with the steady-state window 1-5,
# regime (a) at phi 0.45-0.58 over three decades of gdot/gdot_0 (its ends are the two
# limits: f < 0.01 and f > 0.99), regimes (b) and (c) at three phi for the inertial and
# soft constants, and the contact forces of every regime-(a) point for the force PDF.
#   examples/flowcurve/make_study.sh fit
study: fit
N: 1000
strain: 5.0
discard: 1.0
seeds: [1, 2, 3]
rates:
  a: [0.001, 0.01, 0.03, 0.1, 0.3, 1.0]
  b: [0.01, 0.03, 0.1, 0.3, 1.0]
  c: [3.0e-6, 1.0e-5, 3.0e-5, 1.0e-4]
phis:
  a: [0.45, 0.50, 0.53, 0.55, 0.56, 0.57, 0.575, 0.58]
  b: [0.50, 0.55, 0.57]
  c: [0.50, 0.55, 0.57]
limit_phis: []
hmax: []
only: [a, b, c]
hard_particle: false      # results_fit.csv was made with each set's kn and the regime's dt
force_pdf: true           # contact_forces.dump of every regime-(a) point: pdf_b, pdf_c
ranks: 1
speed: 3.4
figures: figures_fit
model_fit: true            # ../model/fit_dem.py on the CSV: the fitted constants (dem_fit.params)
