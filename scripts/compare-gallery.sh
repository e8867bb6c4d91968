#!/usr/bin/env bash
# Renders every example scene (examples/*/*.json) small with two limner
# binaries and compares them pixel by pixel: the golden-image check for a
# refactor that must not change pictures (issue 10). A scene passes when no
# channel of any pixel differs by more than 1/255 (8-bit PNGs compared by
# ImageMagick's peak absolute error); both binaries must also agree on which
# scenes fail to load.
# Usage: scripts/compare-gallery.sh BEFORE_LIMNER AFTER_LIMNER [SIZE] [OUTDIR]
# SIZE: WxH (default 160x90), or "scene" for each scene's own size.
set -uo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
before="${1:?usage: compare-gallery.sh BEFORE_LIMNER AFTER_LIMNER [SIZE] [OUTDIR]}"
after="${2:?usage: compare-gallery.sh BEFORE_LIMNER AFTER_LIMNER [SIZE] [OUTDIR]}"
size="${3:-160x90}"
size_option=(--size "$size")
[ "$size" = scene ] && size_option=()
out="${4:-$(mktemp -d)}"
mkdir -p "$out/before" "$out/after"
scenes=0 differ=0
for scene in "$root"/examples/*/*.json; do
  gallery="$(basename "$(dirname "$scene")")" name="$(basename "$scene" .json)"
  case "$gallery" in python|blender|serve) continue ;; esac  # not scenes for `limner render`, or interactive
  key="$gallery-$name"
  "$before" render "$scene" "${size_option[@]}" -o "$out/before/$key.png" --progress none --quiet 2>"$out/before/$key.err"
  b=$?
  "$after" render "$scene" "${size_option[@]}" -o "$out/after/$key.png" --progress none --quiet 2>"$out/after/$key.err"
  a=$?
  scenes=$((scenes + 1))
  if [ $a -ne $b ]; then
    echo "DIFFERENT $key: exit $b before, $a after"; differ=$((differ + 1)); continue
  fi
  [ $a -ne 0 ] && { echo "same     $key (both exit $a)"; continue; }
  peak=$(compare -metric PAE "$out/before/$key.png" "$out/after/$key.png" null: 2>&1 | sed 's/.*(\(.*\)).*/\1/')
  if awk -v p="$peak" 'BEGIN { exit !(p <= 1.0 / 255 + 1e-9) }'; then
    echo "same     $key (peak difference $peak)"
  else
    echo "DIFFERENT $key: peak difference $peak"; differ=$((differ + 1))
  fi
done
echo "$scenes scenes, $differ different; renders in $out"
[ $differ -eq 0 ]
