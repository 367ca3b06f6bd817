#!/usr/bin/env bash
# Installs the Debian packages corridor-sim needs, only those missing. Sourced by test.sh and
# demo.sh; safe to run alone. apt is skipped entirely when everything is present.
set -euo pipefail

CORRIDOR_PACKAGES=(
  cmake g++ make ccache pkg-config
  libbullet-dev libeigen3-dev libpcl-dev libosmesa6-dev libyaml-cpp-dev
  libgtest-dev libgmock-dev libbenchmark-dev libpng-dev libcli11-dev nlohmann-json3-dev
  libembree-dev
)

# corridor_install_missing_packages [PACKAGE...]: those given (default: CORRIDOR_PACKAGES).
corridor_install_missing_packages() {
  local wanted=("$@")
  if [ ${#wanted[@]} -eq 0 ]; then wanted=("${CORRIDOR_PACKAGES[@]}"); fi
  local missing=()
  local package
  for package in "${wanted[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$package")
    fi
  done
  if [ ${#missing[@]} -eq 0 ]; then
    return 0
  fi
  echo "corridor-sim: installing ${missing[*]}"
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then sudo=(sudo); fi
  "${sudo[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
}

if [ "${BASH_SOURCE[0]}" = "$0" ]; then
  corridor_install_missing_packages
fi
