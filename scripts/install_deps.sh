#!/usr/bin/env bash
# Installs every Debian 12 package the project uses. Idempotent: it asks dpkg what is missing,
# runs `apt-get update` only when something is missing and the package lists are stale or absent,
# and installs only the missing packages.
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake ninja-build ccache pkg-config git
  # ROS 1 (Debian's own packages): roscpp, rostest, roslaunch, message packages, tf2
  ros-core-dev ros-core libroscpp-dev librostest-dev python3-rostest python3-rosmaster python3-roslaunch
  rosout catkin python3-sensor-msgs python3-nav-msgs python3-tf2-msgs python3-rostopic libsensor-msgs-dev libgeometry-msgs-dev libnav-msgs-dev libstd-msgs-dev
  libros-rosgraph-msgs-dev libtf2-ros-dev libtf2-msgs-dev libtf2-dev
  # inter-robot bus
  liblcm-dev liblcm-bin libglib2.0-dev
  # authenticated messages (libsodium crypto_auth; common/include/iq/net/auth.hpp)
  libsodium-dev
  # maths, vision, point clouds, physics, rendering
  libeigen3-dev libopencv-dev libapriltag-dev libpcl-dev libode-dev libosmesa6-dev
  # optimisation
  coinor-libcbc-dev coinor-libcgl-dev coinor-libosi-dev coinor-libclp-dev coinor-libcoinutils-dev
  # config, json, cli, logging
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libspdlog-dev libfmt-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  # fuzzing and sanitizer builds (test/fuzz, build-fuzz)
  clang-14 libfuzzer-14-dev
  # tools the tests and scenario runner use
  procps psmisc iproute2 python3-yaml
  # Debian packages of the stack (cpack -G DEB, dpkg-shlibdeps; scripts/package_check.sh)
  dpkg-dev file
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "install_deps: installing ${#missing[@]} missing packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
# Update the package lists only if they are absent or older than a day; if an install still
# fails (lists too old for the mirror), update once and try again.
lists=/var/lib/apt/lists
updated=0
if [ -z "$(find "$lists" -maxdepth 1 -name '*_Packages*' -mmin -1440 2>/dev/null | head -n 1)" ]; then
  $SUDO apt-get update -qq
  updated=1
fi
export DEBIAN_FRONTEND=noninteractive
if ! $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"; then
  if [ "$updated" -eq 1 ]; then
    echo "install_deps: apt-get install failed" >&2
    exit 1
  fi
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
echo "install_deps: done"
