#!/usr/bin/env bash
# Instructions executed by one run of each chain kernel (2000 steps, 64
# nodes), counted by callgrind: unlike time on this noisy VM, the count is
# the same on every run.
#   bench/dimensions/count-instructions.sh <oce_dimensions_bench>
set -euo pipefail
bench=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for kernel in runChainDouble runChainQuantities; do
  valgrind --tool=callgrind --callgrind-out-file="$tmp/$kernel" \
    --toggle-collect="$kernel*" "$bench" --benchmark_filter=NONE >/dev/null 2>&1
  count=$(callgrind_annotate "$tmp/$kernel" | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}')
  printf '%-20s %12s instructions\n' "$kernel" "$count"
done
