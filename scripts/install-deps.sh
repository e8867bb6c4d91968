#!/usr/bin/env bash
# Installs the Debian 12 packages limner needs to build, test and benchmark (clang
# and its sanitizer and libFuzzer runtimes for `make test-sanitize` and `make fuzz`), and the
# npm package of the browser test (playwright-core, driving Debian's chromium; it
# downloads no browser of its own).
# Idempotent: only missing packages are installed, and npm runs only when
# tests/e2e/node_modules lacks playwright-core.
set -euo pipefail
cd "$(dirname "$0")/.."
packages=(
  build-essential cmake pkg-config git
  libembree-dev libosd-dev libtinygltf-dev libassimp-dev
  libopenexr-dev libpng-dev libjpeg62-turbo-dev libtiff-dev
  openimageio-tools  # oiiotool, for scripts/frame-strip.sh only: limner does not link OpenImageIO
  libtbb-dev libeigen3-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev
  ffmpeg libcpp-httplib-dev libmurmurhash-dev libopencolorio-dev
  slurm-wlm munge
  chromium
  clang-14 libclang-rt-14-dev
  python3-dev pybind11-dev python3-numpy python3-pytest  # the Python module and its tests (docs/python.md)
  blender  # the render engine add-on's headless test (docs/blender.md); it runs the system python3
)
# Node.js may come from elsewhere than Debian (then the commands exist, the packages don't).
command -v node >/dev/null 2>&1 || packages+=(nodejs)
command -v npm >/dev/null 2>&1 || packages+=(npm)

if [ "$(id -u)" -ne 0 ]; then
  SUDO=sudo
else
  SUDO=
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "limner: installing missing Debian packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# The end-to-end test's playwright-core, at the version pinned in tests/e2e/package-lock.json.
if [ ! -f tests/e2e/node_modules/playwright-core/package.json ]; then
  echo "limner: installing tests/e2e's npm packages (playwright-core)"
  npm ci --prefix tests/e2e --no-audit --no-fund
fi
