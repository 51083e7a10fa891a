#!/usr/bin/env bash
# Benchmark of the README's main job: wall and CPU time of the default
# `salient survey` (bundled home map, 29-minute simulated run, 10 seeds of
# verification) into a fresh folder, REPS times; prints every time, the
# medians and the stage times of the last repetition, and checks that every
# repetition wrote an identical report.json.
#
#   tools/bench_survey.sh [SALIENT_BINARY] [REPS] [extra survey args...]
#
# Defaults: build/salient, 5 repetitions. Needs two otherwise idle cores to be
# meaningful (the issue's budget is 10 s on this 2-core machine); the load
# average is printed before and after.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
salient=${1:-$here/build/salient}
reps=${2:-5}
shift $(($# < 2 ? $# : 2))
work=$(mktemp -d /tmp/salient_bench_survey.XXXXXX)
trap 'rm -rf "$work"' EXIT

echo "bench_survey: $salient survey $*, $reps repetitions"
echo "bench_survey: load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
walls=() cpus=()
TIMEFORMAT='%R %U %S'
for r in $(seq 1 "$reps"); do
  rm -rf "$work/out"
  { time "$salient" survey "$@" --out "$work/out" >"$work/stdout" 2>"$work/stderr"; } 2>"$work/time"
  read -r t user sys <"$work/time"
  cpu=$(awk -v a="$user" -v b="$sys" 'BEGIN {print a + b}')
  printf 'bench_survey: rep %d: %.2f s wall, %.2f s cpu\n' "$r" "$t" "$cpu"
  walls+=("$t") cpus+=("$cpu")
  sha256sum <"$work/out/report.json" >>"$work/hashes"
done
median() { printf '%s\n' "$@" | sort -g | awk '{v[NR]=$1} END {print (NR%2) ? v[(NR+1)/2] : (v[NR/2]+v[NR/2+1])/2}'; }
echo "bench_survey: load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "bench_survey: stages of the last repetition:"
tr '\r' '\n' <"$work/stderr" | grep ' done in ' | sed 's/#* *100 %  //; s/^/  /'
[ "$(sort -u "$work/hashes" | wc -l)" = 1 ] || { echo "bench_survey: report.json differs between repetitions" >&2; exit 1; }
printf 'bench_survey: median %.2f s wall, %.2f s cpu over %d repetitions (report.json identical)\n' \
  "$(median "${walls[@]}")" "$(median "${cpus[@]}")" "$reps"
echo "bench_survey: $(cat "$work/stdout")"
