#!/usr/bin/env bash
# Installs the Debian packages corridor-sim needs, only those missing. Sourced by test.sh and
# demo.sh; safe to run alone. apt is skipped entirely when everything is present.
set -euo pipefail

CORRIDOR_PACKAGES=(
  cmake g++ make ccache pkg-config
  libbullet-dev libeigen3-dev libpcl-dev libosmesa6-dev libyaml-cpp-dev
  libgtest-dev libgmock-dev libbenchmark-dev libpng-dev libcli11-dev nlohmann-json3-dev
  libembree-dev libavcodec-dev libavformat-dev libswscale-dev libcairo2-dev fonts-dejavu-core
  libxml2-utils poppler-utils
  librosbag-dev libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev libtf2-msgs-dev
  libvisualization-msgs-dev librcpputils-dev libament-index-cpp-dev python3-rosbag
  pybind11-dev python3-dev python3-numpy python3-pandas python3-pytest python3-pil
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

# The Debian packages of a single-node Slurm, for tests/tools/slurm_study_test.sh and CI. Not in
# CORRIDOR_PACKAGES: a user who never submits to a cluster does not need them.
CORRIDOR_SLURM_PACKAGES=(slurmctld slurmd slurm-client munge)

# Installs the missing Slurm packages without starting their services: the test runs its own
# daemons from a temporary folder, and a machine without systemd cannot start Debian's anyway. A
# policy-rc.d that exits 101 tells invoke-rc.d to start nothing; it is removed afterwards only if
# this function created it. Returns non-zero when the packages cannot be installed.
corridor_install_slurm_packages() {
  local missing=()
  local package
  for package in "${CORRIDOR_SLURM_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$package")
    fi
  done
  if [ ${#missing[@]} -eq 0 ]; then
    return 0
  fi
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    if ! sudo -n true 2>/dev/null; then
      echo "corridor-sim: cannot install ${missing[*]}: not root and no password-less sudo" >&2
      return 1
    fi
    sudo=(sudo -n)
  fi
  echo "corridor-sim: installing ${missing[*]} (services not started)"
  local policy=/usr/sbin/policy-rc.d created_policy=0 status=0
  if [ ! -e "$policy" ]; then
    printf '#!/bin/sh\n# corridor-sim: start no service while installing Slurm.\nexit 101\n' |
      "${sudo[@]}" tee "$policy" >/dev/null
    "${sudo[@]}" chmod 755 "$policy"
    created_policy=1
  fi
  {
    "${sudo[@]}" apt-get update -q &&
      DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -q --no-install-recommends \
        "${missing[@]}"
  } || status=$?
  if [ "$created_policy" -eq 1 ]; then "${sudo[@]}" rm -f "$policy"; fi
  return "$status"
}

if [ "${BASH_SOURCE[0]}" = "$0" ]; then
  corridor_install_missing_packages
fi
