#!/usr/bin/env bash
# Installs what rc_fdem needs on Debian 12 (idempotent), configures and builds it,
# then runs the main scene. Usage: scripts/setup.sh [--no-run] [scene.prm]
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t packages < scripts/debian-packages.txt   # the one list of what the build needs
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
if [ "${1:-}" != "--no-run" ]; then
  scene="${1:-parameters/ss2a.prm}"
  ./build/rc_fdem "$scene"
fi
