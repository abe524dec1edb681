# tools/render-farm.sh (GNU parallel) and tools/render-farm.sbatch (Slurm) with local workers:
# one worker is killed mid-sequence, the rerun with --skip-existing renders what is missing, and
# every frame then exists, is whole, and is bit-identical to a single-process render.
source "$(dirname "$0")/common.bash"

FARM=$TESTS/../tools/render-farm.sh
SBATCH=$TESTS/../tools/render-farm.sbatch
if ! command -v parallel >/dev/null; then
  echo "note: GNU parallel is not installed (tools/setup.sh installs it): the farm checks are skipped"
  finish
fi
M=$MODELS/spheres.glb
# EXR too, so that their bytes are compared as well: fixed capDate.
export SOURCE_DATE_EPOCH=1700000000
flags=(--model "$M" --size 96x96 --samples 4)
frames=1-16

# The reference: one process, the whole range.
mkdir -p "$SCRATCH/ref"
"$RK" render "${flags[@]}" --frames $frames --out "$SCRATCH/ref/f_####.png" --out "$SCRATCH/ref/f_####.exr" ||
  fail "the single-process render"

# expect_frames DIR CONTEXT: every frame of the range, whole, identical to the reference, and no
# temporary left.
expect_frames() {
  local dir=$1 context=$2 n
  for n in $(seq 1 16); do
    for ext in png exr; do
      local f
      f=$(printf '%s/f_%04d.%s' "$dir" "$n" "$ext")
      checks=$((checks + 1))
      cmp -s "$f" "$(printf '%s/f_%04d.%s' "$SCRATCH/ref" "$n" "$ext")" || fail "$context: $f is missing or differs"
    done
  done
  checks=$((checks + 1))
  [ -z "$(find "$dir" -name '.*.rk-*')" ] || fail "$context: temporaries left in $dir"
}

# descendant_rasterkit PID: the pid of a rasterkit process started (at any depth) by PID, or nothing.
descendant_rasterkit() {
  ps -e -o pid=,ppid=,comm= | awk -v root="$1" '
    { parent[$1] = $2; name[$1] = $3 }
    END { for (p in name) if (name[p] == "rasterkit") { q = p; while (q > 1) { q = parent[q]; if (q == root) { print p; exit } } } }'
}

# ---- GNU parallel: 2 local jobs, chunks of 4 frames, one worker killed mid-sequence ---------
mkdir -p "$SCRATCH/farm"
"$FARM" --jobs 2 --chunk 4 --rasterkit "$RK" --joblog "$SCRATCH/joblog" $frames -- "${flags[@]}" \
  --out "$SCRATCH/farm/f_####.png" --out "$SCRATCH/farm/f_####.exr" 2>"$SCRATCH/farm.err" &
farm=$!
killed=""
for _ in $(seq 1 400); do  # up to 20 s for a worker to appear
  worker=$(descendant_rasterkit $farm)
  if [ -n "$worker" ] && kill -TERM "$worker" 2>/dev/null; then
    killed=$worker
    break
  fi
  sleep 0.05
done
wait $farm
status=$?
check "a worker was found and killed" test -n "$killed"
check "the farm reports the killed job (exit $status)" test "$status" -eq 1
check "the farm's message says to rerun" grep -q "rerun with --skip-existing" "$SCRATCH/farm.err"
missing=$(for n in $(seq 1 16); do [ -e "$(printf '%s/f_%04d.png' "$SCRATCH/farm" "$n")" ] || echo "$n"; done | wc -l)
check "the killed chunk left frames missing ($missing)" test "$missing" -gt 0
check "the killed chunk left no temporary" test -z "$(find "$SCRATCH/farm" -name '.*.rk-*')"
# The rerun renders only what is missing.
"$FARM" --jobs 2 --chunk 4 --rasterkit "$RK" --skip-existing $frames -- "${flags[@]}" \
  --out "$SCRATCH/farm/f_####.png" --out "$SCRATCH/farm/f_####.exr" 2>"$SCRATCH/rerun.err"
check "the rerun succeeds" test $? -eq 0
expect_frames "$SCRATCH/farm" "parallel, after the rerun"

# ---- the script's usage errors -------------------------------------------------------------------
"$FARM" 5-1 -- --out x_#.png 2>"$SCRATCH/usage.err"
check "a reversed range is a usage error" test $? -eq 2
"$FARM" 1-5 -- --frames 1-5 --out x_#.png 2>"$SCRATCH/usage.err"
check "--frames among render's flags is a usage error" test $? -eq 2

# ---- Slurm: the array job file, its tasks run here as Slurm would (chunks of 5: 4 tasks) ------
mkdir -p "$SCRATCH/slurm"
for task in 0 1 2 3 4; do  # task 4 lies past the range: nothing to do
  SLURM_ARRAY_TASK_ID=$task SLURM_CPUS_PER_TASK=1 RASTERKIT=$RK bash "$SBATCH" $frames 5 "${flags[@]}" \
    --out "$SCRATCH/slurm/f_####.png" --out "$SCRATCH/slurm/f_####.exr" || fail "Slurm task $task"
done
expect_frames "$SCRATCH/slurm" "Slurm array"

finish
