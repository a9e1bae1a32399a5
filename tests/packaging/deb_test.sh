#!/usr/bin/env bash
# The Debian package, end to end (ctest label `packaging`):
#   deb_test.sh BUILD_DIR unpack XVFB_RUN   build it, unpack it with dpkg-deb -x, run from there,
#                                           and validate it (lintian, desktop file, metainfo)
#   deb_test.sh BUILD_DIR apt XVFB_RUN      install it with apt-get, run it, purge it, and check
#                                           nothing is left (root only; skipped otherwise)
set -euo pipefail
build="$1"
mode="$2"
xvfb="${3:-xvfb-run}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "deb_test: $*" >&2; exit 1; }

if [ "$mode" = apt ] && [ "$(id -u)" -ne 0 ]; then
  echo "deb_test: installing a package needs root; skipped"
  exit 77
fi

(cd "$build" && cpack -G DEB -B "$work/pkg" > "$work/cpack.log" 2>&1) || { cat "$work/cpack.log"; fail "cpack failed"; }
deb="$(ls "$work"/pkg/smarm_*.deb)"
echo "deb_test: built $(basename "$deb") ($(du -k "$deb" | cut -f1) KiB)"

is_png() { [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "$1 is not a PNG"; }

# The programs, run from where the package put them.
check_programs() {
  local bin="$1"
  "$bin/smarm" --version | grep -q '^smarm [0-9]' || fail "smarm --version"
  # Which CVODE it holds, and a package that depends on Debian's only where it links it.
  local cvode
  cvode="$("$bin/smarm" --version | grep '^CVODE 6\.4')" || fail "smarm --version names no CVODE"
  if [[ "$cvode" == *"(bundled:"* ]]; then
    ! dpkg-deb -f "$deb" Depends | grep -q libsundials ||
      fail "CVODE is bundled, yet the package depends on libsundials"
  else
    dpkg-deb -f "$deb" Depends | grep -q libsundials-cvode ||
      fail "CVODE is Debian's, yet the package does not depend on it"
  fi
  "$bin/smarm" presets | grep -q paper-tracking || fail "smarm presets"
  # smarm fit holds Ceres (linked statically, as Debian's libceres-dev links it): the package
  # depends on what Ceres needs at run time.
  dpkg-deb -f "$deb" Depends | grep -q libgoogle-glog ||
    fail "the package does not depend on glog, which Ceres needs"
  # Rig ▸ Connect… lists ports with QtSerialPort.
  dpkg-deb -f "$deb" Depends | grep -q libqt5serialport5 ||
    fail "the package does not depend on libqt5serialport5, which Rig ▸ Connect… needs"
  "$bin/smarm" run --preset identify-cooling --csv "$work/cooling.csv" > /dev/null ||
    fail "smarm run --preset identify-cooling"
  "$bin/smarm" fit "$work/cooling.csv" --param plant.h0_W_per_m2K --fit-to temperature_C \
    --json > "$work/fit.json" || fail "smarm fit"
  grep -q '"plant.h0_W_per_m2K"' "$work/fit.json" || fail "smarm fit printed no result"
  # smarm fmu finds the FMU's binary where the package installed it (built with SMARM_FMU).
  if [ -f "$build/app/smarm_arm.so" ]; then
    "$bin/smarm" fmu "$work/arm.fmu" --preset step > /dev/null ||
      fail "smarm fmu: the FMU binary was not found beside the installed smarm"
    local listing
    listing="$(python3 -m zipfile -l "$work/arm.fmu")" || fail "the FMU is no zip archive"
    grep -q 'binaries/linux64/smarm_arm.so' <<< "$listing" || fail "the FMU holds no binary"
  fi
  "$bin/smarm" run --preset step --json > "$work/run.json" || fail "smarm run --preset step"
  grep -q '"rms_error_deg"' "$work/run.json" || fail "smarm run printed no summary"
  "$bin/smarm" run --preset step --duration 5 --png "$work/figure.png" > /dev/null ||
    fail "smarm run --png: the figure plug-in was not found beside the installed smarm"
  is_png "$work/figure.png"
  "$xvfb" -a -s "-noreset -screen 0 1600x1000x24" "$bin/smarm-workbench" --preset step \
    --screenshot "$work/window.png" --at 5 2> "$work/workbench.err" ||
    { cat "$work/workbench.err"; fail "smarm-workbench --screenshot"; }
  is_png "$work/window.png"
  [ "$(stat -c %s "$work/window.png")" -gt 30000 ] || fail "the screenshot looks empty"
}

# The Python module, imported by Debian's Python from where the package put it (`$1`: its
# dist-packages folder, given as PYTHONPATH; empty: where /usr/bin/python3 looks by itself).
check_python() {
  dpkg-deb -f "$deb" Depends | grep -q python3-numpy || fail "the package does not depend on python3-numpy"
  PYTHONPATH="$1" /usr/bin/python3 -c '
import os, sys, smarm
where = os.path.dirname(smarm.__file__)
assert where.endswith("dist-packages"), where
r = smarm.run(smarm.Scenario.preset("step"), duration=2)
assert len(r.samples["theta_deg"]) == 201 and r.metrics["rms_error_deg"] > 0
print("deb_test: import smarm from", where)
' || fail "/usr/bin/python3 -c 'import smarm' failed"
}

case "$mode" in
  unpack)
    dpkg-deb -x "$deb" "$work/root"
    check_programs "$work/root/usr/bin"
    check_python "$work/root/usr/lib/python3/dist-packages"
    for f in usr/share/applications/org.smarm.Workbench.desktop \
             usr/share/metainfo/org.smarm.Workbench.metainfo.xml \
             usr/share/icons/hicolor/scalable/apps/org.smarm.Workbench.svg \
             usr/share/icons/hicolor/48x48/apps/org.smarm.Workbench.png \
             usr/share/man/man1/smarm.1.gz usr/share/man/man1/smarm-workbench.1.gz \
             usr/share/doc/smarm/copyright usr/share/doc/smarm/model.md \
             usr/share/doc/smarm/identification.md usr/share/smarm/presets/identify-cooling.json \
             usr/share/smarm/presets/paper-tracking.json usr/share/doc/smarm/python.md \
             usr/lib/python3/dist-packages/smarm.pyi; do
      [ -f "$work/root/$f" ] || fail "the package lacks $f"
    done
    desktop-file-validate "$work/root/usr/share/applications/org.smarm.Workbench.desktop"
    appstreamcli validate --no-net "$work/root/usr/share/metainfo/org.smarm.Workbench.metainfo.xml"
    lintian --tag-display-limit 0 "$deb" > "$work/lintian.txt" 2>&1 || true
    # packaging/README.md promises no errors and no warnings.
    if grep -qE '^(E|W):' "$work/lintian.txt"; then
      cat "$work/lintian.txt"
      fail "lintian reports errors or warnings"
    fi
    echo "deb_test: lintian: no errors, no warnings"
    ;;
  apt)
    export DEBIAN_FRONTEND=noninteractive
    apt-get install -y -qq "$deb" > "$work/apt.log" 2>&1 || { cat "$work/apt.log"; fail "apt-get install"; }
    check_programs /usr/bin
    (cd / && check_python "")
    man -w smarm > /dev/null 2>&1 || echo "deb_test: (man is not installed here; the pages are in the package)"
    apt-get purge -y -qq smarm > "$work/apt.log" 2>&1 || { cat "$work/apt.log"; fail "apt-get purge"; }
    for p in /usr/bin/smarm /usr/bin/smarm-workbench /usr/share/smarm /usr/share/doc/smarm \
             /usr/share/applications/org.smarm.Workbench.desktop /usr/lib/*/smarm \
             /usr/lib/python3/dist-packages/smarm.*; do
      [ ! -e "$p" ] || fail "$p is left after apt-get purge"
    done
    if dpkg -s smarm > /dev/null 2>&1; then fail "dpkg still knows smarm after the purge"; fi
    ;;
  *) fail "unknown mode $mode" ;;
esac
echo "deb_test: $mode ok"
