# Snakemake 7 profile for a Slurm cluster (Debian's snakemake 7.21: the generic cluster
# executor, jobs submitted with sbatch, their state read with squeue/scontrol/sacct by
# status.py, so a cluster without accounting works too). Use it on a login node:
#   snakemake --profile examples/workflow/slurm -s examples/flowcurve/Snakefile \
#             -d examples/flowcurve --configfile examples/flowcurve/config/full.yaml
# or examples/flowcurve/make_study.sh full --profile examples/workflow/slurm
# Only the LAMMPS runs (rule point) are submitted, one Slurm job each: --ntasks = the
# point's MPI ranks (config "ranks"), --time from the cost model of the Snakefile (3x the
# point's atom-steps at config "speed" Matom-step/s per rank, at least 10 min). The
# summaries, the CSV and the figures run on the login node (seconds).
# Change the partition (and memory) here or on the command line:
#   --default-resources partition=long mem_mb_per_cpu=4000 ranks=1 runtime=10
cluster: >-
  mkdir -p slurm_logs &&
  sbatch --parsable
  --job-name=clm.{rule}.{wildcards.point}
  --partition={resources.partition}
  --ntasks={resources.ranks}
  --cpus-per-task=1
  --time={resources.runtime}
  --mem-per-cpu={resources.mem_mb_per_cpu}
  --output=slurm_logs/%x.%j.out
cluster-status: status.py
cluster-cancel: scancel
default-resources:
  - "partition='compute'"
  - mem_mb_per_cpu=2000
  - ranks=1
  - runtime=10
jobs: 200                      # Slurm jobs queued or running at once
local-cores: 1                 # the rules run on the login node
max-jobs-per-second: 5
max-status-checks-per-second: 2
latency-wait: 60               # shared file system delay
rerun-triggers: mtime          # finished points are never rerun
rerun-incomplete: true
keep-going: true
