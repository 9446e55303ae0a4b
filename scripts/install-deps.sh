#!/usr/bin/env bash
# Installs, from Debian's packages, whatever OCE needs that this machine lacks,
# and the HTML viewer's npm packages (viewer/) from the npm registry.
# Idempotent: it asks dpkg first and installs only the missing packages, and it
# prints every command it runs. It needs root (or sudo) only when something is
# missing.
set -euo pipefail

packages=(
  # build tools
  cmake ninja-build g++ make ccache python3
  # ocepp: Clang/LLVM 16 LibTooling, lit and FileCheck, clang++-16 for comparisons
  clang-16 libclang-16-dev libclang-common-16-dev libclang-cpp16-dev llvm-16-dev
  llvm-16-tools
  # the sanitized build (OCE_SANITIZE, the `sanitize` preset): Clang 16's
  # ASan/UBSan/libFuzzer runtimes, and its OpenMP, which SUNDIALS' CMake
  # package asks for when the compiler is Clang
  libclang-rt-16-dev libomp-16-dev
  # runtime numerics
  libeigen3-dev libsundials-dev libceres-dev libnlopt-cxx-dev libboost-dev
  liblapack-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev googletest libbenchmark-dev util-linux clang-format
  # Graphviz reads what ocepp --emit=dot writes (a lit test)
  graphviz
  # pictures of a run: POV-Ray renders the frames, ffmpeg makes the video,
  # tinygltf writes glTF, Chromium plays the HTML viewer in its test
  povray ffmpeg libtinygltf-dev chromium
  # Blender opens a run's glTF in a test (its importer needs numpy)
  blender python3-numpy
)

# The HTML viewer's npm packages (below) need npm; Debian's if there is none.
if ! command -v npm >/dev/null 2>&1; then
  packages+=(npm)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

run() {
  echo "+ $*"
  "$@"
}

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed; nothing to do."
else
  sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1; then
      sudo=(sudo)
    else
      echo "install-deps: missing packages: ${missing[*]}" >&2
      echo "install-deps: run this script as root, or install them with apt-get." >&2
      exit 1
    fi
  fi
  echo "install-deps: missing packages: ${missing[*]}"
  run "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update
  run "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y \
    --no-install-recommends "${missing[@]}"
fi

# The HTML viewer's npm packages (three.js, esbuild, playwright-core), as
# viewer/package-lock.json pins them, from the npm registry: when they are
# missing, or package-lock.json changed since npm last installed them (npm ci
# records that in node_modules/.package-lock.json). The build downloads
# nothing; it only checks that this was done.
viewer="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/viewer"
if [ ! -d "$viewer/node_modules" ] ||
   [ "$viewer/package-lock.json" -nt "$viewer/node_modules/.package-lock.json" ]; then
  (cd "$viewer" && run npm ci --no-audit --no-fund)
else
  echo "install-deps: viewer/node_modules is up to date with package-lock.json."
fi
echo "install-deps: done."
