#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Fetch the pinned LAMMPS source (Debian source package) into a cache outside the repository,
# verify it by sha256 and unpack it. Prints the unpacked source directory on the last line.
#
#   scripts/fetch-lammps.sh [version] [sha256]
#
# Supported versions (the sha256 of their orig tarballs is recorded here, so the second argument
# is needed only for others): 20250204+dfsg.1-2 ("4 Feb 2025", the default) and 20260704+dfsg-2
# ("4 Jul 2026").
#
# Environment: LUBECLM_CACHE (default ~/.cache/lubricate-clm).
# The archive address is read from this machine's apt configuration; the system's apt state
# is not touched (private sources, lists and cache directories under the cache folder).
set -euo pipefail

version=${1:-20250204+dfsg.1-2}
sha=${2:-}
if [ -z "$sha" ]; then
  case "$version" in
    20250204+dfsg.1-2) sha=3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7 ;;
    20260704+dfsg-2)   sha=cddbc45a047416bd48a4a0b87f24a5b61b3446982b74d18cafe619c22b17eb62 ;;
    *) echo "fetch-lammps: no sha256 recorded for LAMMPS $version: pass it as the second argument" >&2
       exit 1 ;;
  esac
fi
suite=${LUBECLM_SUITE:-}
cache=${LUBECLM_CACHE:-$HOME/.cache/lubricate-clm}
upstream=${version%-*}                      # strip the Debian revision
srcdir="$cache/lammps-${upstream}"

if [ -z "$suite" ]; then
  case "$version" in
    20250204*) suite=trixie ;;
    *) suite=sid ;;
  esac
fi

mkdir -p "$cache"
if [ -f "$srcdir/.unpacked" ]; then
  echo "$srcdir"; exit 0
fi

# the orig tarball is .tar.xz for 20250204, .tar.gz for 20260704: take whichever is present
tarball=""
find_tarball() {
  tarball=""
  for ext in tar.xz tar.gz tar.bz2; do
    [ -f "$cache/lammps_${upstream}.orig.$ext" ] && { tarball="lammps_${upstream}.orig.$ext"; return; }
  done
}
verify() { find_tarball; [ -n "$tarball" ] && echo "$sha  $cache/$tarball" | sha256sum -c --status; }

if ! verify; then
  rm -f "$cache/lammps_${upstream}".orig.tar.*
  uri=""
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    uri=$(awk '/^URIs:/ {print $2; exit}' "$f")
    [ -n "$uri" ] && break
  done
  if [ -z "$uri" ] && [ -f /etc/apt/sources.list ]; then
    uri=$(awk '$1=="deb" || $1=="deb-src" { for (i=2;i<=NF;i++) if ($i ~ /^[a-z]+:\/\//) { print $i; exit } }' /etc/apt/sources.list)
  fi
  [ -n "$uri" ] || { echo "fetch-lammps: no Debian archive URI found in the apt configuration" >&2; exit 1; }

  apt="$cache/apt"
  mkdir -p "$apt/sources" "$apt/lists/partial" "$apt/archives/partial"
  cat > "$apt/sources/lammps-src.sources" <<SRC
Types: deb-src
URIs: $uri
Suites: $suite
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
  opts=(-o "Dir::Etc::sourcelist=/dev/null" -o "Dir::Etc::sourceparts=$apt/sources"
        -o "Dir::State::Lists=$apt/lists" -o "Dir::Cache::Archives=$apt/archives"
        -o "Debug::NoLocking=1" -o "APT::Sandbox::User=root")
  apt-get "${opts[@]}" -qq update
  # the .dsc may answer 404 while the tarball downloads: judge by the tarball checksum
  ( cd "$cache" && apt-get "${opts[@]}" -qq source --download-only "lammps=$version" ) >"$cache/apt-source.log" 2>&1 || true
  verify || { echo "fetch-lammps: $tarball missing or sha256 mismatch (want $sha)" >&2; exit 1; }
fi

rm -rf "$srcdir.tmp"; mkdir -p "$srcdir.tmp"
tar -xf "$cache/$tarball" -C "$srcdir.tmp"
# one top folder (20250204) or the tree itself at the top (20260704)
if [ -d "$srcdir.tmp/cmake" ]; then
  rm -rf "$srcdir"; mv "$srcdir.tmp" "$srcdir"
else
  top=$(find "$srcdir.tmp" -mindepth 1 -maxdepth 1 -type d | head -n 1)
  rm -rf "$srcdir"; mv "$top" "$srcdir"; rm -rf "$srcdir.tmp"
fi
touch "$srcdir/.unpacked"
echo "$srcdir"
