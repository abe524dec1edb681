#!/bin/bash
# Runs the OpenGL reference benchmark (glbench, on Mesa llvmpipe) and `rasterkit bench`
# alternately, A B A B, and prints the ratio table: ratio = llvmpipe ms / rasterkit ms (above 1 =
# rasterkit faster), from the median over the rounds of each side's per-run median.
#   tools/bench_vs_glbench.sh GLBENCH RASTERKIT [ROUNDS] [THREADS] [ONLY] [FRAMES]
#   e.g. tools/bench_vs_glbench.sh build/bench/glbench build/rasterkit 5 2 W1,W1_8,W2,W3,W4,W5,W6 30
# THREADS is both LP_NUM_THREADS (llvmpipe's rasterizer threads) and rasterkit's --threads;
# THREADS=0 runs llvmpipe entirely on one core, and rasterkit then gets --threads 1.
set -euo pipefail
if [ $# -lt 2 ]; then
    echo "usage: $0 GLBENCH RASTERKIT [ROUNDS=5] [THREADS=2] [ONLY=W0,W1,W1_8,W2,W3,W4,W5,W6] [FRAMES=30]" >&2
    exit 2
fi
glbench=$1 rasterkit=$2 rounds=${3:-5} threads=${4:-2} only=${5:-W0,W1,W1_8,W2,W3,W4,W5,W6} frames=${6:-30}
for exe in "$glbench" "$rasterkit"; do
    [ -x "$exe" ] || { echo "$0: $exe: not an executable" >&2; exit 2; }
done
rk_threads=$threads
[ "$threads" = 0 ] && rk_threads=1
log=$(mktemp -d)
trap 'rm -rf "$log"' EXIT
for r in $(seq 1 "$rounds"); do
    LP_NUM_THREADS=$threads "$glbench" --only "$only" --frames "$frames" | grep '^RESULT,' > "$log/gl.$r"
    "$rasterkit" bench --threads "$rk_threads" --only "$only" --frames "$frames" | grep '^RESULT,' > "$log/rk.$r"
    echo "round $r of $rounds done" >&2
done
# Median of the per-run medians, per id and side; then the table.
cat "$log"/gl.* | awk -F, '{print "gl", $2, $4, $7}' > "$log/all"
cat "$log"/rk.* | awk -F, '{print "rk", $2, $4, $7}' >> "$log/all"
# On a shared machine the wall times depend on the other load; the CPU-time ratio is the steadier one.
med() { sort -g | awk '{a[NR]=$1} END{if(NR==0)print "";else print (NR%2)?a[(NR+1)/2]:(a[NR/2]+a[NR/2+1])/2}'; }
printf "| workload | rasterkit ms | llvmpipe ms | ratio (lp/rk) | rasterkit CPU ms | llvmpipe CPU ms | CPU ratio |\n"
printf "|---|---|---|---|---|---|---|\n"
for id in $(awk '$1=="gl"{print $2}' "$log/all" | awk '!seen[$0]++'); do
    gl=$(awk -v id="$id" '$1=="gl" && $2==id {print $3}' "$log/all" | med)
    glcpu=$(awk -v id="$id" '$1=="gl" && $2==id {print $4}' "$log/all" | med)
    rk=$(awk -v id="$id" '$1=="rk" && $2==id {print $3}' "$log/all" | med)
    rkcpu=$(awk -v id="$id" '$1=="rk" && $2==id {print $4}' "$log/all" | med)
    if [ -z "$rk" ]; then printf "| %s | - | %.1f | - | - | %.1f | - |\n" "$id" "$gl" "$glcpu"; continue; fi
    printf "| %s | %.1f | %.1f | %.2f | %.1f | %.1f | %.2f |\n" "$id" "$rk" "$gl" \
        "$(awk -v a="$gl" -v b="$rk" 'BEGIN{print a / b}')" "$rkcpu" "$glcpu" \
        "$(awk -v a="$glcpu" -v b="$rkcpu" 'BEGIN{print a / b}')"
done
# What the machine's two CPUs gave each other during the run (tools/bench/cpu_pairing.h): the
# two-thread throughput over the one-thread one, 2.00 for separate cores, about 1 for two
# hyperthreads of one core.
if [ "$rk_threads" -ge 2 ]; then
    "$rasterkit" bench --only CPU --frames 10 | grep '^RESULT,CPU_' > "$log/cpu"
    for loop in l1 fma; do
        one=$(awk -F, -v id="CPU_${loop}_1" '$2==id {print $8}' "$log/cpu")
        two=$(awk -F, -v id="CPU_${loop}_2" '$2==id {print $8}' "$log/cpu")
        [ -n "$one" ] && [ -n "$two" ] && printf "CPU pairing, %s loop: two threads give %.2f× one thread's throughput\n" \
            "$loop" "$(awk -v a="$two" -v b="$one" 'BEGIN{print a / b}')"
    done
fi
