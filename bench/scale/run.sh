#!/bin/sh
# Issue 9, item 5: the sizes of docs/performance.md ("Event graphs and
# constraint systems at scale"), each in its own process so that each peak
# memory is its own; the load average before each run is printed with it.
#
# Usage: bench/scale/run.sh BUILD_DIR [ocepp]
#   BUILD_DIR    the build folder (oce_scale_bench and ocepp in it)
#   ocepp        also time ocepp, g++ -O0 -c and g++ -O2 -c on the lowered
#                rings of 1,000, 2,000, 4,000 and 10,000 units (another
#                list in OCE_RING_SIZES; the 10,000-unit -O2 compile takes
#                some minutes of CPU)
set -eu
build=$1
bench=$build/bench/oce_scale_bench
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
load() { cut -d' ' -f1-3 /proc/loadavg; }

for n in 100 1000 10000 100000; do
  echo "load $(load)"; "$bench" eventgraph $n 1
done
# 1,000, 10,000 and 100,000 rows (3 rows a box).
for n in 334 3334 33334; do
  echo "load $(load)"; "$bench" chain $n
done

if [ "${2:-}" = ocepp ]; then
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  inc="-I$src/test/unit/scale -I$src/runtime/include -I$build/runtime/include -I/usr/include/eigen3"
  # A graph of more than 256 items is lowered in chunks (docs/eventgraphs.md,
  # "Big graphs"); the ring of N units has 2 N + 2.
  for n in ${OCE_RING_SIZES:-1000 2000 4000 10000}; do
    python3 "$src/test/unit/scale/generate_ring.py" $n 1 "$tmp/ring$n.oce"
    echo "load $(load)"
    /usr/bin/time -f "ocepp ring of $n units: %e s wall, %U s user, %S s sys, peak %M KB" \
      "$build/ocepp/ocepp" "$tmp/ring$n.oce" -o "$tmp/ring$n.cpp" -std=c++17 $inc
    for opt in -O0 -O2; do
      echo "load $(load)"
      /usr/bin/time -f "g++ $opt -c ring of $n units: %e s wall, %U s user, %S s sys, peak %M KB" \
        g++ -std=c++17 $opt -c $inc "$tmp/ring$n.cpp" -o "$tmp/ring$n.o"
    done
  done
fi
