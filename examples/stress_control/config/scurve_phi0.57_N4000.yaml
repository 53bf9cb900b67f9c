# The S-curve at phi = 0.57 at N = 4000 (issue 28, item 4): the three branch stresses
# sigma_xy/P* = 0.1, 0.3 and 1, one packing, strain >= 10, gain k = 320 (gamma_a = 1/(4k)), hard
# particles (the rule's kn from the imposed stress), and slab profiles (vx across y for
# gradient banding, sigma_xy along z for vorticity banding; profiles.py): README.md, "Finite size".
#   snakemake -s examples/stress_control/Snakefile -d examples/stress_control -j 2 \
#             --rerun-triggers mtime --configfile examples/stress_control/config/scurve_phi0.57_N4000.yaml
name: scurve_phi0.57_N4000
output: scurve_phi0.57_N4000.csv
gain: 320
average: 0.00078125
N: 4000
phi: 0.57
seeds: [1]
kn: 1.0e5
min_strain: 10
dt: 2.0e-4
strain: 40                 # caps the steps: strain 40 at rate0 = 0.05
profile_strain: 0.5        # a profile block every strain 0.5 at rate0
stress:                    # etar0: expected eta_r (scurve_phi0.57_k320.csv), so that gdot ~ rate0
  - {value: 0.1, etar0: 30}
  - {value: 0.3, etar0: 100}
  - {value: 1, etar0: 560}
rate: []
ranks: 1
flowcurve: ../flowcurve/results_fit.csv
params: ../model/dem_fit.params
