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
  libpng-dev
  fonts-dejavu-core xvfb xauth xdotool libgl1-mesa-dri libglx-mesa0 libegl-mesa0
)

# --hostile: also clang and libFuzzer's runtime, for the sanitizer and fuzz job (scripts/ci-hostile.sh).
if [ "${1:-}" = "--hostile" ]; then PACKAGES+=(clang libclang-rt-14-dev); fi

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
