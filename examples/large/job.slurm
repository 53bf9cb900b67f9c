#!/bin/bash
# One large sheared suspension over several nodes (in.large, README.md of this folder).
# Submit from examples/large after scripts/build.sh:   sbatch job.slurm
# (the job runs in the folder it was submitted from, or sbatch -D DIR; REPO = ../.. of it)
# Change the size with   sbatch --export=ALL,N=1000000,STRAIN=2 job.slurm  (STEPS=500: a
# fixed number of steps instead, e.g. for a scaling test)
# and the shape of the allocation on the command line (sbatch -N 16 ...) or below.
#SBATCH --job-name=clm-large
#SBATCH --partition=compute
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=32         # MPI ranks per node
#SBATCH --cpus-per-task=2            # OpenMP threads per rank (lubricate/clm/omp)
#SBATCH --time=04:00:00
#SBATCH --output=large.%j.out
set -euo pipefail
repo=${REPO:-$(cd "${SLURM_SUBMIT_DIR:-.}/../.." && pwd)}
N=${N:-1000000}                      # spheres; ~20000-30000 per rank keeps Comm small
STRAIN=${STRAIN:-1}
STEPS=${STEPS:-0}
DATA=${DATA:-none}                   # start from this data file (in.large -var save) instead of packing
PX=${PX:-*} PY=${PY:-*} PZ=${PZ:-*}  # processors grid (* = LAMMPS chooses)
export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1} OMP_PROC_BIND=close OMP_PLACES=cores
threads=(-sf omp -pk omp "$OMP_NUM_THREADS")
[ "$OMP_NUM_THREADS" -gt 1 ] || threads=()
echo "clm-large: N = $N on $SLURM_NTASKS ranks x $OMP_NUM_THREADS threads, grid $PX $PY $PZ"
# Open MPI from the distribution: srun with PMIx (or PMI2). Where srun cannot start the
# ranks, use:  mpirun -np "$SLURM_NTASKS" --map-by "ppr:$SLURM_NTASKS_PER_NODE:node:pe=$OMP_NUM_THREADS" ...
srun --mpi="${SRUN_MPI:-pmix}" --cpus-per-task="$OMP_NUM_THREADS" --cpu-bind=cores \
  "${LMP:-$repo/build/lmp}" -in "$repo/examples/large/in.large" -log "log.large.${SLURM_JOB_ID:-0}" -screen none \
  -var plugin "${PLUGIN:-$repo/build/lubricateclmplugin.so}" -var packing "$repo/examples/shear/in.packing" \
  -var N "$N" -var strain "$STRAIN" -var steps "$STEPS" -var data "$DATA" -var px "$PX" -var py "$PY" -var pz "$PZ" "${threads[@]}"
