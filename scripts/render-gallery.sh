#!/usr/bin/env bash
# Renders every scene of the example galleries (examples/watercolor,
# examples/painterly, examples/basics, examples/assets, examples/lines) to
# OUTDIR/<gallery>/<name>.png, and the asset gallery's models (docs/assets.md)
# in each look with default settings at 960x540 to OUTDIR/assets/<model>-<look>.png.
# Usage: scripts/render-gallery.sh [LIMNER] [OUTDIR] [GALLERY...]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
limner="${1:-$root/build/limner}"
out="${2:-$root/out/gallery}"
shift $(( $# > 2 ? 2 : $# ))
galleries=("$@")
[ ${#galleries[@]} -eq 0 ] && galleries=(basics watercolor painterly assets lines)
for gallery in "${galleries[@]}"; do
  [ -d "$root/examples/$gallery" ] || continue
  mkdir -p "$out/$gallery"
  for scene in "$root/examples/$gallery"/*.json; do
    name="$(basename "$scene" .json)"
    echo "gallery: $gallery/$name"
    "$limner" render "$scene" -o "$out/$gallery/$name.png" --progress none --quiet
  done
  if [ "$gallery" = assets ]; then
    for model in helmet.gltf scan.ply bracket.obj; do
      for look in phong watercolor painterly; do
        echo "gallery: assets/${model%.*}-$look"
        "$limner" render "$root/examples/assets/$model" --look "$look" --size 960x540 \
          -o "$out/assets/${model%.*}-$look.png" --progress none --quiet
      done
    done
  fi
done
echo "gallery written to $out"
