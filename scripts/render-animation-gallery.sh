#!/usr/bin/env bash
# Renders every animated example (examples/animation/*.json) to
# OUTDIR/<name>.mp4 and a strip of six of its frames to OUTDIR/<name>-strip.png.
# Usage: scripts/render-animation-gallery.sh [LIMNER] [OUTDIR] [limner render options...]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
limner="${1:-$root/build/limner}"
out="${2:-$root/out/gallery/animation}"
shift $(( $# > 2 ? 2 : $# ))
mkdir -p "$out"
for scene in "$root/examples/animation"/*.json; do
  name="$(basename "$scene" .json)"
  echo "gallery-anim: $name"
  "$limner" render "$scene" -o "$out/$name.mp4" --progress none --quiet "$@"
  bash "$root/scripts/frame-strip.sh" "$limner" "$scene" "$out/$name-strip.png" --size 320x240 "$@"
done
echo "animations written to $out"
