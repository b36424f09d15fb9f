#!/usr/bin/env bash
# Fetch the pinned LAMMPS release tarball into a cache directory and verify its SHA256.
#
# usage: fetch_lammps.sh <cache-dir> <version-tag> <debian-version> <sha256>
#
# Prints the path of the verified tarball on the last line of stdout.
#
# Sources tried, in order:
#   1. a tarball already in the cache (verified again);
#   2. $SPHDEM_LAMMPS_TARBALL, a local file the user points at;
#   3. Debian's source archive, through a temporary deb-src list that is built from the
#      Debian URIs the system's own apt sources already name (suite sid), kept in a private
#      state directory so that the system's apt configuration is never touched;
#   4. the LAMMPS release on GitHub.
# No mirror host name is written here: the Debian URIs come from the machine's apt sources.
set -euo pipefail

cache=$1
tag=$2        # e.g. stable_4Jul2026 / patch_4Jul2026 (GitHub tag)
debver=$3     # e.g. 20260704+dfsg-2
sha=$4

mkdir -p "$cache"
upstream=${debver%-*}                     # 20260704+dfsg
deb_tar="$cache/lammps_${upstream}.orig.tar.gz"

verify() { [ -f "$1" ] && echo "$sha  $1" | sha256sum -c --status; }

if verify "$deb_tar"; then echo "$deb_tar"; exit 0; fi

if [ -n "${SPHDEM_LAMMPS_TARBALL:-}" ] && [ -f "$SPHDEM_LAMMPS_TARBALL" ]; then
  cp "$SPHDEM_LAMMPS_TARBALL" "$deb_tar.part" && mv "$deb_tar.part" "$deb_tar"
  if verify "$deb_tar"; then echo "$deb_tar"; exit 0; fi
  echo "fetch_lammps: $SPHDEM_LAMMPS_TARBALL does not match SHA256 $sha" >&2
  rm -f "$deb_tar"; exit 1
fi

download() { # url dest
  if command -v curl >/dev/null 2>&1; then
    curl -fsSL --retry 3 -o "$2" "$1"
  elif command -v wget >/dev/null 2>&1; then
    wget -q -O "$2" "$1"
  else
    return 1
  fi
}

# --- Debian source archive ---------------------------------------------------------------
if command -v apt-get >/dev/null 2>&1; then
  state=$(mktemp -d "${TMPDIR:-/tmp}/sphdem-apt.XXXXXX")
  trap 'rm -rf "$state"' EXIT
  mkdir -p "$state/lists/partial" "$state/etc"
  # Debian archive URIs named by the system's sources (deb822 and one-line formats);
  # security and update suites have no sid, so only plain archive URIs are kept.
  uris=$( { cat /etc/apt/sources.list.d/*.sources 2>/dev/null | sed -n 's/^URIs:[[:space:]]*//p' | tr ' ' '\n';
            grep -hE '^[[:space:]]*deb[[:space:]]' /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null |
              sed -E 's/\[[^]]*\]//' | awk '{print $2}'; } |
          grep -E '/debian/?$' | sort -u || true)
  for u in $uris; do
    echo "deb-src [trusted=yes] $u sid main" >> "$state/etc/sources.list"
  done
  if [ -s "$state/etc/sources.list" ]; then
    aptopts=(-o "Dir::Etc::sourcelist=$state/etc/sources.list" -o "Dir::Etc::sourceparts=-"
             -o "Dir::State::Lists=$state/lists" -o "Dir::Cache=$state/cache"
             -o "APT::Get::List-Cleanup=0" -o "Debug::NoLocking=1")
    echo "fetch_lammps: reading Debian source index (suite sid)" >&2
    if apt-get "${aptopts[@]}" update >&2; then
      url=$(apt-get "${aptopts[@]}" --print-uris source "lammps=$debver" 2>/dev/null |
            awk -v f="lammps_${upstream}.orig.tar.gz" '$2 == f {gsub("\047", "", $1); print $1; exit}' || true)
      if [ -n "$url" ]; then
        echo "fetch_lammps: downloading ${url##*/} from the Debian archive" >&2
        if download "$url" "$deb_tar.part"; then mv "$deb_tar.part" "$deb_tar"; fi
        if verify "$deb_tar"; then echo "$deb_tar"; exit 0; fi
        echo "fetch_lammps: Debian tarball failed its SHA256 check" >&2; rm -f "$deb_tar"
      fi
    fi
  fi
fi

# --- GitHub release ------------------------------------------------------------------------
# The GitHub archive is not byte-identical to Debian's +dfsg tarball, so it is verified
# against SPHDEM_LAMMPS_GITHUB_SHA256 when that is given, and accepted otherwise.
gh_tar="$cache/lammps-${tag}.tar.gz"
gh_url="https://github.com/lammps/lammps/archive/refs/tags/${tag}.tar.gz"
if [ -f "$gh_tar" ] || { echo "fetch_lammps: trying $gh_url" >&2; download "$gh_url" "$gh_tar.part" && mv "$gh_tar.part" "$gh_tar"; }; then
  if [ -z "${SPHDEM_LAMMPS_GITHUB_SHA256:-}" ] || echo "$SPHDEM_LAMMPS_GITHUB_SHA256  $gh_tar" | sha256sum -c --status; then
    echo "$gh_tar"; exit 0
  fi
  echo "fetch_lammps: $gh_tar failed its SHA256 check" >&2; rm -f "$gh_tar"
fi

echo "fetch_lammps: could not obtain LAMMPS $debver. Download it by hand and pass" >&2
echo "  -DLAMMPS_SOURCE_DIR=/path/to/lammps  or  SPHDEM_LAMMPS_TARBALL=/path/to/tarball" >&2
exit 1
