#!/usr/bin/env bash
# SPHDEM one-command driver.
#
#   cmake/bootstrap.sh example   build what is missing, then run the flagship example
#   cmake/bootstrap.sh test      build what is missing, then run the whole test suite (ctest)
#   cmake/bootstrap.sh build     only configure and build
#   cmake/bootstrap.sh deps      only check (and, as root, install) the Debian packages
#
# Environment: BUILD_DIR (default: <repo>/build), CMAKE_ARGS (extra configure arguments, e.g.
# -DLAMMPS_SOURCE_DIR=/path/to/lammps), SPHDEM_CACHE_DIR (LAMMPS cache, default
# ~/.cache/sphdem), CTEST_ARGS (extra ctest arguments).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${BUILD_DIR:-$here/build}
what=${1:-test}

# Debian packages: the build, MPI, GoogleTest, LAPACK (RHEO), Python analysis, download tools
packages=(cmake g++ make libopenmpi-dev openmpi-bin libgtest-dev liblapack-dev libblas-dev
          python3 python3-numpy python3-matplotlib python3-sphinx curl ca-certificates gzip tar)
case " ${CMAKE_ARGS:-} " in *SPHDEM_WITH_FFTW=ON*|*SPHDEM_WITH_FFTW=on*) packages+=(libfftw3-dev) ;; esac

deps() {
  local missing=()
  for p in "${packages[@]}"; do
    if [ "$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)" != "installed" ]; then
      missing+=("$p")
    fi
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  if [ "$(id -u)" -eq 0 ]; then
    echo "bootstrap: installing Debian packages: ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${missing[@]}"
  else
    echo "bootstrap: missing Debian packages. Install them with:" >&2
    echo "  sudo apt-get install ${missing[*]}" >&2
    exit 1
  fi
}

build() {
  deps
  local jobs
  jobs=$(nproc 2>/dev/null || echo 2)
  # shellcheck disable=SC2086
  cmake -S "$here" -B "$build" ${CMAKE_ARGS:-}
  cmake --build "$build" --parallel "$jobs"
}

case "$what" in
  deps) deps ;;
  build) build ;;
  test)
    build
    # shellcheck disable=SC2086
    ctest --test-dir "$build" --output-on-failure ${CTEST_ARGS:-}
    ;;
  example)
    build
    exec bash "$here/examples/run_flagship.sh" "$build"
    ;;
  *)
    echo "usage: $0 example|test|build|deps" >&2
    exit 2
    ;;
esac
