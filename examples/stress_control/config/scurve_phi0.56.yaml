# The S-curve at phi = 0.56 (README.md, "The S-curve at N = 1000"): as scurve_phi0.57.yaml,
# near the onset of DST (the N = 300 sweep of README.md). The etar0 guesses (they set
# F_CL, hence the rate) take the frictional branch eta_r ~ 1000 of results_fit.csv (phi 0.56,
# rate 0.03-1), 3x lower than at 0.57.
#   snakemake -s examples/stress_control/Snakefile -d examples/stress_control -j 2 \
#             --rerun-triggers mtime --configfile examples/stress_control/config/scurve_phi0.56.yaml
name: scurve_phi0.56
output: scurve_phi0.56.csv
hard_particle: false       # scurve_phi0.56.csv was made with kn 1e5 at every point (README.md, "Hard particles")
gain: 320                  # the stiff controller of scurve_phi0.57_k320.yaml (the default 20 let
average: 0.00078125        # the branch states oscillate); gamma_a = 1/(4k), critically damped
N: 1000
phi: 0.56
seeds: [1, 2, 3]
kn: 1.0e5
min_strain: 10
dt: 2.0e-4                 # fix nve/sphere/clm: both limits unchanged from explicit 2e-5 (bench/timestep_scan.py)
strain: 40                 # caps the steps (4e6): strain 40 at rate0 = 0.05, so that gdot down to rate0/4 reaches strain 10 (30 left sigma_xy/P* = 3, seed 1, at phi 0.57 at 9.7)
stress:                    # etar0: expected eta_r, sets F_CL so that gdot ~ rate0 (St ~ 0.05)
  - {value: 0.03, etar0: 25}
  - {value: 0.1, etar0: 27}
  - {value: 0.3, etar0: 60}
  - {value: 1, etar0: 200}
  - {value: 3, etar0: 450}
  - {value: 10, etar0: 800}
  - {value: 30, etar0: 1000}
rate: []
ranks: 1
flowcurve: ../flowcurve/results_fit.csv
params: ../model/dem_fit.params
