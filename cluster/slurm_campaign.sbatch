#!/bin/bash
# A robustness campaign on a SLURM cluster: one Dask scheduler, one Dask worker per task, the
# campaign itself on the first node; everything runs through ./fwuav exec, so every process imports
# this checkout (the engine refuses a scheduler or worker that does not, before any run).
#
# NOT RUN HERE: written for docs/campaigns.md without access to a batch system. Check the partition,
# time and memory lines against your site, and keep this checkout on a file system every node sees.
#
#   sbatch --ntasks=32 cluster/slurm_campaign.sbatch            # from the checkout
#   RUNS=5000 OUT=runs/c5000 sbatch --ntasks=64 cluster/slurm_campaign.sbatch
#
#SBATCH --job-name=fwuav-campaign
#SBATCH --ntasks=16
#SBATCH --cpus-per-task=1
#SBATCH --mem-per-cpu=1G
#SBATCH --time=02:00:00
#SBATCH --output=fwuav-campaign-%j.log
set -euo pipefail

FWUAV="${SLURM_SUBMIT_DIR:-$PWD}/fwuav"
RUNS="${RUNS:-1000}"
OUT="${OUT:-runs/campaign-$SLURM_JOB_ID}"
SCHED_FILE="${SLURM_SUBMIT_DIR:-$PWD}/runs/dask-scheduler-$SLURM_JOB_ID.json"
mkdir -p "$(dirname "$SCHED_FILE")"

"$FWUAV" build >/dev/null  # set up .venv and the workspace once, before the job steps start

# Scheduler on this (the first) node, in the background.
"$FWUAV" exec -- dask scheduler --scheduler-file "$SCHED_FILE" --no-dashboard &
SCHED_PID=$!
# Ctrl-C-like stop of everything when the job ends or is cancelled (SLURM sends SIGTERM).
trap 'kill ${WORKERS_PID:-} "$SCHED_PID" 2>/dev/null || true; rm -f "$SCHED_FILE"' EXIT
while [ ! -s "$SCHED_FILE" ]; do sleep 1; done

# One single-threaded worker per task (the campaign's runs are single-threaded numba kernels).
srun --ntasks="$SLURM_NTASKS" --cpus-per-task=1 \
  "$FWUAV" exec -- dask worker --scheduler-file "$SCHED_FILE" --nthreads 1 --no-dashboard &
WORKERS_PID=$!

ADDRESS="$("$FWUAV" exec -- python -c 'import json, sys; print(json.load(open(sys.argv[1]))["address"])' "$SCHED_FILE")"
# Every worker connected before the campaign starts: the campaign checks those connected when it
# connects (a worker joining later is not checked).
"$FWUAV" exec -- python -c 'import sys; from distributed import Client
Client(sys.argv[1]).wait_for_workers(int(sys.argv[2]), timeout=900)' "$ADDRESS" "$SLURM_NTASKS"
# Rerunning the same command into the same OUT flies only the missing runs.
"$FWUAV" campaign --scheduler "$ADDRESS" --runs "$RUNS" -o "$OUT"
