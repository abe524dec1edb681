#!/bin/bash
# A frame range as a Slurm array job, one task per chunk of frames: the Slurm form of
# tools/render-farm.sh. Every task renders its chunk with --skip-existing, so resubmitting the
# array after a failed or pre-empted task renders only the missing frames.
#
#   sbatch --array=0-23 tools/render-farm.sbatch FIRST-LAST CHUNK RENDER_ARGS...
# e.g. frames 1..240 in 24 tasks of 10:
#   sbatch --array=0-23 tools/render-farm.sbatch 1-240 10 --model shot.glb --size 1920x1080 \
#       --out frames/shot_####.png
# The array needs ceil((LAST − FIRST + 1) / CHUNK) tasks; a task past LAST does nothing.
# RASTERKIT names the executable (default: rasterkit on PATH).
#SBATCH --job-name=rasterkit
#SBATCH --cpus-per-task=8
#SBATCH --output=rasterkit_%A_%a.log
set -uo pipefail
range=${1:?usage: render-farm.sbatch FIRST-LAST CHUNK RENDER_ARGS...}
chunk=${2:?usage: render-farm.sbatch FIRST-LAST CHUNK RENDER_ARGS...}
shift 2
task=${SLURM_ARRAY_TASK_ID:?not a Slurm array task (sbatch --array=...)}
first=$((10#${range%-*} + task * chunk))
last=$((10#${range#*-}))
[ "$first" -le "$last" ] || exit 0
end=$((first + chunk - 1 < last ? first + chunk - 1 : last))
exec "${RASTERKIT:-rasterkit}" render "$@" --skip-existing --threads "${SLURM_CPUS_PER_TASK:-0}" --frames "$first-$end"
