#!/usr/bin/env bash
# Renders a frame range in chunks spread over local jobs or machines with GNU parallel: the
# recipe of docs/command-line.md ("Splitting a range across machines") as a script.
#
#   tools/render-farm.sh [OPTIONS] FIRST-LAST -- RENDER_ARGS...
#
#   --chunk N          frames per job (default 10): one rasterkit process loads the model once
#                      and renders its chunk's frames in turn
#   --jobs N           jobs at once on each host (default: one per core, parallel's default)
#   --sshlogin HOSTS   GNU parallel's --sshlogin: comma-separated hosts ("host", "user@host",
#                      "4/host" for 4 jobs there, ":" for this machine); the hosts run the
#                      command in this folder (--workdir .), which they must share, with the
#                      same rasterkit (--rasterkit) and model paths
#   --skip-existing    passed to every rasterkit: a frame whose outputs all exist is not
#                      rendered again, so a rerun after a failed or killed job renders only
#                      what is missing (every frame is written whole or not at all)
#   --rasterkit PATH   the executable (default: rasterkit on PATH, else build/rasterkit
#                      beside this script's folder)
#   --joblog FILE      GNU parallel's log of every job: host, time, exit status, command
#
# RENDER_ARGS are `rasterkit render`'s, without --frames; every --out needs a '#' pattern.
# e.g. tools/render-farm.sh --chunk 10 --sshlogin :,hostA,hostB --skip-existing 1-240 -- \
#        --model shot.glb --stage --size 1920x1080 --out frames/shot_####.png
# Exit status: 0 when every job succeeded, 1 when any failed (rerun with --skip-existing), 2
# for a usage error. A Slurm array job does the same per task: tools/render-farm.sbatch.
set -uo pipefail

usage() {
  echo "render-farm.sh: $1 (usage: tools/render-farm.sh [--chunk N] [--jobs N] [--sshlogin HOSTS]" \
    "[--skip-existing] [--rasterkit PATH] [--joblog FILE] FIRST-LAST -- RENDER_ARGS...)" >&2
  exit 2
}

chunk=10 jobs=() hosts=() skip=() joblog=() rasterkit="" range=""
while [ $# -gt 0 ]; do
  case $1 in
    --chunk) chunk=${2:-}; shift 2 || usage "--chunk needs a number" ;;
    --jobs) jobs=(-j "${2:-}"); shift 2 || usage "--jobs needs a number" ;;
    --sshlogin) hosts=(--sshlogin "${2:-}" --workdir .); shift 2 || usage "--sshlogin needs hosts" ;;
    --skip-existing) skip=(--skip-existing); shift ;;
    --rasterkit) rasterkit=${2:-}; shift 2 || usage "--rasterkit needs a path" ;;
    --joblog) joblog=(--joblog "${2:-}"); shift 2 || usage "--joblog needs a file" ;;
    --) shift; break ;;
    -*) usage "unknown option $1" ;;
    *) [ -z "$range" ] || usage "one FIRST-LAST range, then -- and render's flags"; range=$1; shift ;;
  esac
done
[[ $range =~ ^([0-9]+)-([0-9]+)$ ]] || usage "expected the frame range FIRST-LAST, e.g. 1-240"
first=$((10#${BASH_REMATCH[1]})) last=$((10#${BASH_REMATCH[2]}))
[ "$first" -le "$last" ] || usage "FIRST must not exceed LAST in $range"
[[ $chunk =~ ^[1-9][0-9]*$ ]] || usage "--chunk must be a whole number >= 1"
[ $# -gt 0 ] || usage "no render flags after --"
for a in "$@"; do [ "$a" != --frames ] || usage "--frames is set per job; give FIRST-LAST instead"; done
command -v parallel >/dev/null || { echo "render-farm.sh: GNU parallel is not installed (apt-get install parallel)" >&2; exit 1; }
if [ -z "$rasterkit" ]; then
  rasterkit=$(command -v rasterkit || echo "$(cd "$(dirname "$0")/.." && pwd)/build/rasterkit")
fi

# One line per job: its frames "A-B". parallel -q quotes the command's words (paths with
# spaces survive the remote shell); --halt never lets the other jobs finish when one fails.
for ((f = first; f <= last; f += chunk)); do
  echo "$f-$((f + chunk - 1 < last ? f + chunk - 1 : last))"
done | parallel -q --will-cite --halt never "${jobs[@]}" "${hosts[@]}" "${joblog[@]}" \
  "$rasterkit" render "$@" "${skip[@]}" --frames {}
status=$?
[ "$status" -eq 0 ] || { echo "render-farm.sh: $status job(s) failed; rerun with --skip-existing to render what is missing" >&2; exit 1; }
