#!/usr/bin/env bash
# README.md's "Getting started", as a user would run it: the commands of the section's ```sh
# block, in the order written, from an empty directory, in one bash -e shell, starting with a
# fresh git clone. ctest: install.getting_started (unittest/getting_started.cmake).
#
#   test_getting_started.sh [--worktree] REPO
#
# REPO is cloned as it is committed: the test sees HEAD, never uncommitted edits (the README is
# read from HEAD too). --worktree clones a snapshot of REPO's working tree instead (tracked and
# untracked files that git does not ignore, as they are now), to try an edit before committing.
#
# Two substitutions, printed before the run:
#   git clone SPHDEM_URL ...   -> git clone REPO ...   (the README's placeholder address)
#   cmake/bootstrap.sh test    -> cmake/bootstrap.sh build   (the test suite would run this test
#                                 again; 'build' is the same configure and build, without ctest)
# Environment: SPHDEM_CACHE_DIR (the LAMMPS cache to reuse; the ctest passes the calling
# build's), SPHDEM_LAMMPS_SOURCE_DIR (the LAMMPS tree of the calling build: passed on as
# -DLAMMPS_SOURCE_DIR only when it is not the cache's own tree, so that LAMMPS is not built
# again), KEEP=1 keeps the temporary directory.
set -euo pipefail
worktree=0
if [ "${1:-}" = "--worktree" ]; then worktree=1; shift; fi
repo=$(git -C "${1:?usage: test_getting_started.sh [--worktree] REPO}" rev-parse --show-toplevel)
t0=$(date +%s)
fail() { echo "FAIL: $*"; echo "0 passed, 1 failed"; exit 1; }

tmp=$(mktemp -d "${TMPDIR:-/tmp}/sphdem-getting-started.XXXXXX")
if [ "${KEEP:-0}" = 1 ]; then
  echo "keeping $tmp"
else
  trap 'rm -rf "$tmp"' EXIT
fi

# --- what is cloned: HEAD of REPO, or a one-commit snapshot of its working tree ----------------
if [ $worktree = 1 ]; then
  src=$tmp/snapshot
  mkdir -p "$src"
  (cd "$repo" && git ls-files -co --exclude-standard -z \
     | while IFS= read -r -d '' f; do [ -e "$f" ] && printf '%s\0' "$f"; done \
     | tar --null -T - -cf -) | tar -xf - -C "$src"
  git -C "$src" init -q
  git -C "$src" add -A
  git -C "$src" -c user.name=test -c user.email=test@localhost commit -q -m snapshot
  echo "cloning a snapshot of the working tree of $repo"
else
  src=$repo
  echo "cloning $repo at HEAD $(git -C "$repo" rev-parse --short HEAD)"
  if [ -n "$(git -C "$repo" status --porcelain --untracked-files=no)" ]; then
    echo "note: $repo has uncommitted changes; this test does not see them (--worktree does)"
  fi
fi

# --- the section's commands ------------------------------------------------------------------
readme=$(git -C "$src" show HEAD:README.md) || fail "no README.md in HEAD"
block=$(printf '%s\n' "$readme" | awk '
  /^## / { insec = ($0 ~ /^## Getting started[[:space:]]*$/); if (done) exit; next }
  insec && !inblk && /^```sh[[:space:]]*$/ { inblk = 1; next }
  inblk && /^```[[:space:]]*$/ { inblk = 0; done = 1; exit }
  inblk { print }')
[ -n "$block" ] || fail "README.md has no \`\`\`sh block under '## Getting started'"
printf '%s\n' "$block" | grep -q 'git clone SPHDEM_URL' \
  || fail "the block does not start from 'git clone SPHDEM_URL ...'"
printf '%s\n' "$block" | grep -q 'cmake/bootstrap.sh test' \
  || fail "the block has no 'cmake/bootstrap.sh test'"
q=$(printf '%q' "$src")
script=$(printf '%s\n' "$block" \
  | sed -e "s#git clone SPHDEM_URL#git clone $q#" -e 's#cmake/bootstrap.sh test#cmake/bootstrap.sh build#')
echo "substituted: git clone SPHDEM_URL -> git clone $src; cmake/bootstrap.sh test -> build"
echo "--- the commands, run in $tmp/home ---"
printf '%s\n' "$script"
echo "---"

# --- the environment: this build's LAMMPS cache; nothing of the caller's build ---------------
unset BUILD_DIR CMAKE_ARGS CTEST_ARGS
cache=${SPHDEM_CACHE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/sphdem}
export SPHDEM_CACHE_DIR=$cache
lmp_src=${SPHDEM_LAMMPS_SOURCE_DIR:-}
if [ -n "$lmp_src" ] && [ "$(realpath -m "$lmp_src")" != "$(realpath -m "$cache/src/lammps-stable_4Jul2026")" ]; then
  export CMAKE_ARGS="-DLAMMPS_SOURCE_DIR=$lmp_src"
  echo "the calling build's LAMMPS tree is not the cache's own: CMAKE_ARGS=$CMAKE_ARGS"
fi

mkdir -p "$tmp/home"
printf 'set -euo pipefail\nset -x\n%s\n' "$script" > "$tmp/getting_started.sh"
rc=0
(cd "$tmp/home" && PS4='+ [getting started] ' bash "$tmp/getting_started.sh") \
  > "$tmp/log" 2>&1 || rc=$?
t1=$(date +%s)
# the commands and what they printed, less the build's progress lines
{ grep -v -E '^\[ *[0-9]+%\]|^(-- |Consolidate compiler|Scanning dependencies)' "$tmp/log" || true; } | tail -n 120
if grep -q "SPHDEM: building LAMMPS" "$tmp/log"; then
  echo "note: the clone built LAMMPS (no usable cache in $cache): slow, but what a user sees"
fi
echo "--- getting started: exit status $rc after $((t1 - t0)) s"
if [ $rc -ne 0 ]; then
  echo "full log: $tmp/log (KEEP=1 keeps it)"
  fail "a command of README.md's Getting started failed"
fi
echo "1 passed, 0 failed"
