# Controller-gain convergence at phi = 0.57 (issue 28, item 4): the S-curve's two upper branch
# stresses sigma_xy/P* = 0.3 and 1 at gain k = 1280, gamma_a = 1/(4k) (critically damped), with
# hard particles (the rule's kn from the imposed stress), N = 1000, three packings, strain >= 10;
# gain_phi0.57_k80.yaml, _k320.yaml and _k1280.yaml together: README.md, "Controller gain".
#   snakemake -s examples/stress_control/Snakefile -d examples/stress_control -j 2 \
#             --rerun-triggers mtime --configfile examples/stress_control/config/gain_phi0.57_k1280.yaml
name: gain_phi0.57_k1280
output: gain_phi0.57_k1280.csv
gain: 1280
average: 0.0001953125
N: 1000
phi: 0.57
seeds: [1, 2, 3]
kn: 1.0e5
min_strain: 10
dt: 2.0e-4
strain: 40                 # caps the steps: strain 40 at rate0 = 0.05
stress:                    # etar0: expected eta_r (scurve_phi0.57_k320.csv), so that gdot ~ rate0
  - {value: 0.3, etar0: 100}
  - {value: 1, etar0: 560}
rate: []
ranks: 1
flowcurve: ../flowcurve/results_fit.csv
params: ../model/dem_fit.params
