#!/usr/bin/env bash
# Installs every Debian 12 package that Cicerone's build, tests and app need.
# Does nothing when they are all present already.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build ccache pkg-config git
  qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev libqt6svg6-dev
  qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools qt6-translations-l10n
  libqt6sql6-sqlite qt6-serialport-dev
  libvtk9-dev libopencv-dev libeigen3-dev libpcl-dev libceres-dev libassimp-dev
  libgtest-dev libgmock-dev libsqlite3-dev zlib1g-dev libbz2-dev
  xvfb xauth libgl1-mesa-dri mesa-utils imagemagick x11-utils
  python3 python3-numpy nlohmann-json3-dev libbz2-dev
  libsqlitecpp-dev
  chromium fonts-dejavu-core
)
# node and npm (the exhibition viewer and the export tests' readers come from npm at build
# time): Debian's packages only where no npm is installed, so a NodeSource build is kept.
if ! command -v npm >/dev/null 2>&1; then
  PACKAGES+=(nodejs npm)
fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "setup: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup: done"
