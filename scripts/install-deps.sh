#!/usr/bin/env bash
# Installs the Debian packages silclip needs, and only those that are absent:
# a second run touches no network and returns in well under a second.
#   scripts/install-deps.sh [--hostile]
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config
  libglfw3-dev libglm-dev libopenmesh-dev libembree-dev libopenimageio-dev
  libtinygltf-dev nlohmann-json3-dev libstb-dev libtinyobjloader-dev
  libepoxy-dev libcgal-dev libgmp-dev libmpfr-dev libgtest-dev libgmock-dev libbenchmark-dev
  libpng-dev libxxhash-dev
  fonts-dejavu-core xvfb xauth xdotool libgl1-mesa-dri libglx-mesa0 libegl-mesa0
)

# --hostile: also clang and libFuzzer's runtime, for the sanitizer and fuzz job (scripts/ci-hostile.sh).
if [ "${1:-}" = "--hostile" ]; then PACKAGES+=(clang libclang-rt-14-dev); fi

# The Khronos glTF validator, for test_export's check of the exported files (skipped without
# it): when npm is there and the validator is not, into ~/.cache/silclip/gltf-validator
# (SILCLIP_GLTF_VALIDATOR names another node_modules folder to the test). Quiet, and never a
# failure of the install: without the registry the test is skipped.
validator_dir="${XDG_CACHE_HOME:-$HOME/.cache}/silclip/gltf-validator"
# Installed into a fresh folder and moved into place whole, so an install cut short (no registry,
# the timeout) never leaves a half package for the test to find.
if command -v npm >/dev/null 2>&1 && [ ! -f "$validator_dir/node_modules/gltf-validator/package.json" ]; then
  staging="$validator_dir.staging.$$"
  rm -rf "$staging"
  if mkdir -p "$staging" && timeout 180 npm install --silent --no-audit --no-fund --prefix "$staging" \
       gltf-validator@2.0.0-dev.3.10 >/dev/null 2>&1 &&
     [ -f "$staging/node_modules/gltf-validator/package.json" ] &&
     rm -rf "$validator_dir" && mv "$staging" "$validator_dir"; then
    echo "install-deps: glTF validator in $validator_dir" >&2
  else
    rm -rf "$staging"
    echo "install-deps: note: npm could not install gltf-validator; test_export skips its check" >&2
  fi
fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present" >&2
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done" >&2
