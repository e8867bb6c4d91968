#!/usr/bin/env bash
# Compiles a handful of sources with a GoogleTest file into one test program
# and runs it, without building the whole tree (for working on one module
# while others are mid-edit). Usage:
#   scripts/quick-test.sh OUTDIR file1.cpp file2.cpp tests/x/y_test.cpp [-- gtest args]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="$1"; shift
sources=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do sources+=("$1"); shift; done
[ "${1:-}" = "--" ] && shift
mkdir -p "$out"
objects=()
for s in "${sources[@]}"; do
  o="$out/$(echo "$s" | tr '/' '_').o"
  if [ ! -f "$o" ] || [ "$s" -nt "$o" ] || [ -n "$(find "$root/src" -name '*.h' -newer "$o" 2>/dev/null | head -1)" ]; then
    g++ -std=c++20 -O1 -g -Wall -Wextra -I"$root/src" -I/usr/include/eigen3 -I/usr/include/OpenEXR -I/usr/include/Imath \
      -DLIMNER_SOURCE_DIR="\"$root\"" -DLIMNER_SHARED_DIR="\"$root/../shared\"" -DLIMNER_BINARY="\"$root/build/limner\"" \
      -c "$s" -o "$o"
  fi
  objects+=("$o")
done
g++ -o "$out/quick_test" "${objects[@]}" -lgtest -lgtest_main -lembree3 -losdCPU -ltinygltf -lassimp \
  -lOpenEXR-3_1 -lIex-3_1 -lImath-3_1 -lpng16 -ljpeg -ltiff -lz -ltbb -lpthread
"$out/quick_test" "$@"
