#!/usr/bin/env bash
# Fetches Debian's own source package of SUNDIALS (the release this machine runs: bookworm's
# 6.4.1+dfsg1) and unpacks it, Debian's patches applied, into a cache the build finds, so that
# CMake can build CVODE from it optimised (SMARM_CVODE=bundled, docs/performance.md): Debian 12
# builds its libsundials without optimisation. Idempotent: an unpacked source is kept.
#   bash packaging/fetch-cvode-source.sh          # into ${SMARM_SOURCE_CACHE:-~/.cache/smarm/sources}
# The system's apt sources are not touched: a deb-src entry of the system's own Debian mirror
# and suite is written into a private apt state inside the cache, for this download only. apt
# checks the files against the suite's signed index, as for any package.
set -euo pipefail

cache="${SMARM_SOURCE_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/smarm/sources}"
package=sundials
unpacked="$cache/sundials-6.4"  # the release of libsundials-dev: the same API and numbers
if [ -f "$unpacked/.smarm-unpacked" ]; then
  echo "fetch-cvode-source: $package $(cat "$unpacked/.smarm-unpacked") already in $unpacked"
  exit 0
fi
command -v dpkg-source > /dev/null || { echo "fetch-cvode-source: dpkg-source (dpkg-dev) is missing" >&2; exit 1; }

# The mirror and suite of the system's own Debian sources (deb822 or one-line format).
mirror="" suite=""
if [ -f /etc/apt/sources.list.d/debian.sources ]; then
  mirror="$(awk '/^URIs:/ {print $2; exit}' /etc/apt/sources.list.d/debian.sources)"
  suite="$(awk '/^Suites:/ {print $2; exit}' /etc/apt/sources.list.d/debian.sources)"
fi
if [ -z "$mirror" ] && [ -f /etc/apt/sources.list ]; then
  read -r mirror suite < <(awk '$1 == "deb" && $0 !~ /security/ {print $2, $3; exit}' /etc/apt/sources.list) || true
fi
mirror="${mirror:-http://deb.debian.org/debian}"
suite="${suite:-bookworm}"

state="$cache/apt"
mkdir -p "$state/lists/partial" "$state/parts" "$cache/download"
cat > "$state/parts/debian-src.sources" <<SOURCES
Types: deb-src
URIs: $mirror
Suites: $suite
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SOURCES
apt_private=(-o "Dir::Etc::SourceList=/dev/null" -o "Dir::Etc::SourceParts=$state/parts"
             -o "Dir::State::Lists=$state/lists" -o "APT::Sandbox::User=root" -qq)
echo "fetch-cvode-source: $package from $mirror $suite (deb-src) into $cache"
apt-get "${apt_private[@]}" update
rm -rf "$cache/download" && mkdir -p "$cache/download"
(cd "$cache/download" && apt-get "${apt_private[@]}" source --download-only "$package")
dsc="$(ls "$cache/download/${package}"_*.dsc)"
version="$(awk '/^Version:/ {print $2; exit}' "$dsc")"
case "$version" in
  6.4.*) ;;
  *) echo "fetch-cvode-source: $suite has $package $version, not the 6.4 this project builds on" >&2
     exit 1 ;;
esac
rm -rf "$unpacked.partial"
# --no-check: the .dsc's own signature needs debian-keyring; apt has already checked every
# file's hash against the suite's signed index.
dpkg-source --no-check -x "$dsc" "$unpacked.partial" > /dev/null
# A source unpacked whole or not at all: the build takes only a finished folder.
rm -rf "$unpacked"
mv "$unpacked.partial" "$unpacked"
echo "$version" > "$unpacked/.smarm-unpacked"
echo "fetch-cvode-source: $package $version unpacked in $unpacked"
