#!/usr/bin/env bash
# Builds the Debian package in one command, with Debian's hardening flags, and checks it with
# lintian, desktop-file-validate and appstreamcli:
#   bash packaging/build-deb.sh [BUILD_DIR]      (default build-deb; the .deb is left there)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash packaging/install-deps.sh
build="${1:-build-deb}"
# dpkg-buildflags: -D_FORTIFY_SOURCE, -fstack-protector-strong, -z relro, -z now.
export DEB_BUILD_MAINT_OPTIONS="hardening=+all"
export CXXFLAGS="$(dpkg-buildflags --get CXXFLAGS) $(dpkg-buildflags --get CPPFLAGS)"
export LDFLAGS="$(dpkg-buildflags --get LDFLAGS)"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/usr \
  -DSMARM_BUILD_TESTS=OFF -DSMARM_BUILD_BENCH=OFF
cmake --build "$build"
(cd "$build" && cpack -G DEB)
deb="$(ls "$build"/smarm_*.deb)"
desktop-file-validate packaging/org.smarm.Workbench.desktop
appstreamcli validate --no-net packaging/org.smarm.Workbench.metainfo.xml
# Errors fail the build; warnings are listed (packaging/README.md justifies those left).
if lintian --tag-display-limit 0 "$deb" 2>&1 | grep -v 'root privileges' | tee /dev/stderr | grep -q '^E:'; then
  echo "build-deb: lintian reports errors" >&2
  exit 1
fi
echo "build-deb: $deb"
