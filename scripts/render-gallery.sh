#!/usr/bin/env bash
# Renders every scene of the example galleries (examples/watercolor,
# examples/painterly, examples/basics, examples/lines) to OUTDIR/<gallery>/<name>.png.
# Usage: scripts/render-gallery.sh [LIMNER] [OUTDIR] [GALLERY...]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
limner="${1:-$root/build/limner}"
out="${2:-$root/out/gallery}"
shift $(( $# > 2 ? 2 : $# ))
galleries=("$@")
[ ${#galleries[@]} -eq 0 ] && galleries=(basics watercolor painterly lines)
for gallery in "${galleries[@]}"; do
  [ -d "$root/examples/$gallery" ] || continue
  mkdir -p "$out/$gallery"
  for scene in "$root/examples/$gallery"/*.json; do
    name="$(basename "$scene" .json)"
    echo "gallery: $gallery/$name"
    "$limner" render "$scene" -o "$out/$gallery/$name.png" --progress none --quiet
  done
done
echo "gallery written to $out"
