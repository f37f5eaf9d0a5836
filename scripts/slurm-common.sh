# shellcheck shell=bash
# Shared by scripts/slurm-submit and scripts/slurm-collect (sourced, not run):
# the repository's folder, the claim's executable, its output folder, and what
# Slurm says of an array's tasks. docs/cluster.md describes the whole scheme.

plural() {  # plural N WORD: "1 task", "3 tasks"
  if [ "$1" -eq 1 ]; then echo "$1 $2"; else echo "$1 ${2}s"; fi
}

slurm_die() {
  echo "$(basename "$0"): $*" >&2
  exit 2
}

# Sets repo (and cds there), exe, out. Paths given relative (BUILD, --root) are
# relative to the repository's folder, as in the Makefile.
slurm_setup() {
  local claim=$1 preset=$2 root=$3
  repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
  cd "$repo" || exit 2
  exe="${BUILD:-build}/experiments/$claim"
  [ -x "$exe" ] || slurm_die "no executable $exe: build it first (make, or cmake --build ${BUILD:-build} --target $claim)"
  # The claim's outputs: ROOT/CLAIM for the paper preset, ROOT/PRESET/CLAIM otherwise (model/run/sweep.cpp).
  if [ "$preset" = paper ]; then out="$root/$claim"; else out="$root/$preset/$claim"; fi
}

# The array jobs submitted for this sweep, oldest first: lines "JOBID STAMP TASKS DATE".
slurm_jobs() {
  [ -f "$out/slurm/jobs" ] && grep -v '^#' "$out/slurm/jobs" || true
}

# The tasks of array JOBID still queued or running, one line "TASK STATE" each
# (nothing once all have ended, or when Slurm no longer knows the job).
slurm_active_tasks() {
  squeue -h -r -j "$1" -o '%K %T' 2>/dev/null || true
}

# The final state of each task of array JOBID that has ended: lines
# "TASK STATE EXITCODE", from sacct where accounting is on, else from
# scontrol (which knows a job for MinJobAge seconds after it ends).
slurm_task_states() {
  local job=$1 lines
  if lines=$(sacct -n -P -X -j "$job" -o JobID,State,ExitCode 2>/dev/null) && [ -n "$lines" ]; then
    # 12_3|COMPLETED|0:0 ; a range not yet started reads 12_[4-7]
    echo "$lines" | awk -F'|' '{ split($1, id, "_"); if (id[2] ~ /^[0-9]+$/) { split($2, s, " "); print id[2], s[1], $3 } }'
    return
  fi
  scontrol -o show job "$job" 2>/dev/null | awk '{
    task = ""; state = ""; code = "";
    for (i = 1; i <= NF; i++) {
      if ($i ~ /^ArrayTaskId=/) task = substr($i, 13);
      else if ($i ~ /^JobState=/) state = substr($i, 10);
      else if ($i ~ /^ExitCode=/) code = substr($i, 10);
    }
    if (task ~ /^[0-9]+$/) print task, state, code
  }' || true
}
