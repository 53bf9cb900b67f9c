# The S-curve at phi = 0.58 (README.md, "The S-curve at N = 1000"): as scurve_phi0.57.yaml,
# at the fitted phi_m = 0.580 (the frictional branch diverges here). The etar0 guesses (they
# set F_CL, hence the rate) scale the phi = 0.57 runs, whose eta_r was 0.03, 0.15, 0.5 and 0.7
# of the frictional branch at sigma_xy/P* = 0.3, 1, 3 and 10, to the branch at 0.58:
# eta_r ~ 6600 at imposed rate (results_fit.csv, rate 0.03-1).
#   snakemake -s examples/stress_control/Snakefile -d examples/stress_control -j 2 \
#             --rerun-triggers mtime --configfile examples/stress_control/config/scurve_phi0.58.yaml
name: scurve_phi0.58
output: scurve_phi0.58.csv
hard_particle: false       # scurve_phi0.58.csv was made with kn 1e5 at every point (README.md, "Hard particles")
gain: 320                  # the stiff controller of scurve_phi0.57_k320.yaml (the default 20 let
average: 0.00078125        # the branch states oscillate); gamma_a = 1/(4k), critically damped
N: 1000
phi: 0.58
seeds: [1, 2, 3]
kn: 1.0e5
min_strain: 10
dt: 2.0e-4                 # fix nve/sphere/clm: both limits unchanged from explicit 2e-5 (bench/timestep_scan.py)
strain: 60                 # caps the steps (6e6): strain 60 at rate0 = 0.05, so that gdot down to rate0/6 reaches strain 10 (40 left sigma_xy/P* = 10, seed 3, at 9.3; runs that reach strain 10 stop there, whatever the cap)
# 3-30: guesses above the phi = 0.57 values (0.58 is at the frictional jamming point)
stress:                    # etar0: expected eta_r, sets F_CL so that gdot ~ rate0 (St ~ 0.05)
  - {value: 0.03, etar0: 33}
  - {value: 0.1, etar0: 40}
  - {value: 0.3, etar0: 200}
  - {value: 1, etar0: 1000}
  - {value: 3, etar0: 3200}
  - {value: 10, etar0: 5000}
  - {value: 30, etar0: 6600}
rate: []
ranks: 1
flowcurve: ../flowcurve/results_fit.csv
params: ../model/dem_fit.params
