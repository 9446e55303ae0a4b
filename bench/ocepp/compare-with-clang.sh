#!/usr/bin/env bash
# ocepp's whole run (pre-pass, Clang parse and Sema, analyses, emission) on a
# file that includes <vector>, <cmath> and Eigen, against clang++-16
# -fsyntax-only on the same file with the same flags. Uses hyperfine.
#
#   bench/ocepp/compare-with-clang.sh <ocepp> <clang++-16> <eigen-include> [out.md]
set -euo pipefail
ocepp=$1 clangxx=$2 eigen=$3 out=${4:-}
here=$(cd "$(dirname "$0")" && pwd)
input=$here/eigen_vector_cmath.oce
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
flags="-std=c++17 -I$eigen"

"$ocepp" "$input" -o "$tmp/out.cpp" $flags # it must succeed first
args=(--warmup 3 --runs 20 -N
      -n "ocepp" "$ocepp $input -o $tmp/out.cpp $flags"
      -n "clang++-16 -fsyntax-only" "$clangxx -fsyntax-only -x c++ $flags $input")
if [ -n "$out" ]; then
  args+=(--export-markdown "$out")
fi
hyperfine "${args[@]}"
