#!/usr/bin/env bash
# A strip of frames of an animated scene side by side (for the docs): renders
# FRAMES (default 1,9,17,25,33,41) with limner and joins them with
# OpenImageIO's oiiotool (package openimageio-tools), 2 pixels apart.
# Usage: scripts/frame-strip.sh LIMNER SCENE OUT.png [--frames SPEC] [limner render options...]
set -euo pipefail
limner="$1"; scene="$2"; out="$3"; shift 3
frames="1,9,17,25,33,41"
if [ "${1:-}" = "--frames" ]; then frames="$2"; shift 2; fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$limner" render "$scene" --frames "$frames" -o "$work/f.####.png" --progress none --quiet "$@"
count=$(ls "$work"/f.*.png | wc -l)
oiiotool "$work"/f.*.png --mosaic:pad=2 "${count}x1" -o "$out"
