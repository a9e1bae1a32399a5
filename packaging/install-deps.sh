#!/usr/bin/env bash
# Installs every Debian 12 package SMArm Workbench needs to build, test and run.
# Idempotent: packages already present are left as they are. Needs root (or sudo).
set -euo pipefail

packages=(
  build-essential dpkg-dev cmake ninja-build pkg-config clang-format
  libeigen3-dev libsundials-dev nlohmann-json3-dev libcli11-dev zlib1g-dev
  libgtest-dev libbenchmark-dev libmd4c-html0-dev libceres-dev
  qtbase5-dev libqt5svg5-dev libqt5opengl5-dev libqwt-qt5-dev libopenscenegraph-dev
  libqt5serialport5-dev
  libavcodec-dev libavformat-dev libswscale-dev libavutil-dev ffmpeg
  xvfb xauth libgl1-mesa-dri fonts-dejavu-core imagemagick
  clang-14 libclang-rt-14-dev
  lintian appstream desktop-file-utils
  slurm-wlm munge
  gcc-avr binutils-avr avr-libc
  python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest python3-matplotlib
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
else
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# Debian's SUNDIALS source, for the optimised CVODE the build makes of it (cmake/Cvode.cmake).
# Without it the build links Debian's own library, slower but the same numbers' code.
if ! bash "$(dirname "${BASH_SOURCE[0]}")/fetch-cvode-source.sh"; then
  echo "install-deps: warning: no SUNDIALS source; the build will link Debian's libsundials" >&2
fi
