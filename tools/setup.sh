#!/usr/bin/env bash
# Installs every Debian 12 package that lrodom's build, tests and tools need.
# Idempotent: when everything is present it prints nothing and touches nothing.
set -euo pipefail

packages=(
  cmake g++ ninja-build ccache pkg-config
  libeigen3-dev libyaml-cpp-dev libspdlog-dev libnanoflann-dev
  libgtest-dev libgmock-dev libbenchmark-dev libboost-dev
  cyclonedds-dev cyclonedds-tools libsystemd-dev libpcap-dev
  libfastrtps-dev fastddsgen
  can-utils tcpreplay iproute2
  clang libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  # dpkg-query prints "install ok installed" only for a fully installed package.
  if [[ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null)" != "install ok installed" ]]; then
    missing+=("$p")
  fi
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

if [[ $(id -u) -ne 0 ]]; then
  echo "setup: missing packages (${missing[*]}); run this script as root to install them" >&2
  exit 1
fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
