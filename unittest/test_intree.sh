#!/usr/bin/env bash
# SPHDEM built into LAMMPS as a regular package (cmake/SPHDEMPackage.cmake, doc/Install.rst):
# configure a fresh LAMMPS build directory with only PKG_SPH and our include, check that the
# generated style headers register every SPHDEM style, then compile our object files and the
# three LAMMPS files that include the style headers (force, modify, lammps); not all of LAMMPS.
# Also checks that PKG_SPH=off is refused with a clear message, and that with PKG_OPENMP the
# /omp variants are registered and compile (and without it, are not there).
#
#   test_intree.sh CMAKE LAMMPS_SOURCE_DIR BUILD_DIR SPHDEM_SOURCE_DIR CXX CC [JOBS]
set -euo pipefail
cmake=$1 lmp_src=$2 dir=$3 sphdem=$4 cxx=$5 cc=$6 jobs=${7:-2}
t0=$(date +%s)
fail() { echo "FAIL: $*"; echo "0 passed, 1 failed"; exit 1; }

common=(-G "Unix Makefiles" -DCMAKE_BUILD_TYPE=Release
        -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_C_COMPILER="$cc"
        -DBUILD_MPI=ON -DBUILD_OMP=OFF -DLAMMPS_SIZES=smallbig
        -DWITH_JPEG=OFF -DWITH_PNG=OFF -DWITH_FFMPEG=OFF -DWITH_CURL=OFF -DWITH_GZIP=OFF
        -DDOWNLOAD_POTENTIALS=OFF
        -DCMAKE_PROJECT_INCLUDE="$sphdem/cmake/SPHDEMPackage.cmake")

# --- 1. PKG_SPH=off must be refused ---------------------------------------------------------
rm -rf "$dir" "$dir-nosph"
if "$cmake" -S "$lmp_src/cmake" -B "$dir-nosph" "${common[@]}" -DPKG_SPH=off \
     > "$dir-nosph.log" 2>&1; then
  fail "configure with PKG_SPH=off succeeded (log: $dir-nosph.log)"
fi
grep -q "SPHDEM needs the SPH package" "$dir-nosph.log" \
  || fail "PKG_SPH=off failed without the SPHDEM message (log: $dir-nosph.log)"
rm -rf "$dir-nosph"
echo "ok: PKG_SPH=off refused"

# --- 2. configure with PKG_SPH on, nothing else ------------------------------------------------
"$cmake" -S "$lmp_src/cmake" -B "$dir" "${common[@]}" -DPKG_SPH=on > "$dir.configure.log" 2>&1 \
  || fail "configure failed (log: $dir.configure.log)"
grep -q "Enabled packages: SPH$" "$dir.configure.log" \
  || fail "expected exactly the SPH package: $(grep 'Enabled packages' "$dir.configure.log")"
grep -q "SPHDEM: added [0-9]* sources to liblammps" "$dir.configure.log" \
  || fail "the deferred SPHDEM hook did not run (log: $dir.configure.log)"
t1=$(date +%s)
echo "ok: configured in $((t1 - t0)) s"

# --- 3. generated headers: every style of ours, the package name --------------------------
styles=$dir/styles
for h in pair_sph_quintic_viscous pair_dem_latticebond pair_sph_dem_coupled; do
  grep -qx "#include \"$h.h\"" "$styles/style_pair.h" || fail "style_pair.h lacks $h.h"
  grep -qx "#include \"SPHDEM/$h.h\"" "$styles/packages_pair.h" || fail "packages_pair.h lacks SPHDEM/$h.h"
done
for h in fix_sph_predcorr fix_wall_dem fix_stability_guard fix_dem_bondstore; do
  grep -qx "#include \"$h.h\"" "$styles/style_fix.h" || fail "style_fix.h lacks $h.h"
  grep -qx "#include \"SPHDEM/$h.h\"" "$styles/packages_fix.h" || fail "packages_fix.h lacks SPHDEM/$h.h"
done
grep -q '"SPHDEM",' "$dir/sphdem_styles/lmpinstalledpkgs.h" || fail "sphdem_styles/lmpinstalledpkgs.h lacks SPHDEM"
grep -q -- "-I$dir/sphdem_styles .*-I$styles " "$dir/CMakeFiles/lammps.dir/flags.make" \
  || fail "sphdem_styles/ must come before styles/ on the include path of liblammps"
# every style name the plugin registers has a PairStyle/FixStyle block in a registered header
for name in sph/quintic/viscous dem/latticebond sph-dem/coupled; do
  grep -q "^PairStyle($name," "$sphdem"/src/SPHDEM/pair_*.h || fail "no PairStyle($name,...)"
done
for name in sph/predcorr wall/dem stability/guard DEM/BONDSTORE; do
  grep -q "^FixStyle($name," "$sphdem"/src/SPHDEM/fix_*.h || fail "no FixStyle($name,...)"
done
echo "ok: style_pair.h, style_fix.h, packages_*.h and lmpinstalledpkgs.h list SPHDEM"

# --- 4. compile our objects and the style-header users ------------------------------------
# Unix Makefiles has a target <path without leading />.o for every source of liblammps
targets=$(make -C "$dir" help | sed -n 's/^\.\.\. \(.*\.o\)$/\1/p')
ours=$(printf '%s\n' "$targets" | grep "/src/SPHDEM/[^/]*\.o$" || true)
# without OPENMP (this build has only PKG_SPH) the /omp variants are neither compiled nor
# registered
nexpect=$(find "$sphdem/src/SPHDEM" -maxdepth 1 -name '*.cpp' ! -name 'sphdem_plugin.cpp' \
  ! -name '*_omp.cpp' | wc -l)
printf '%s\n' "$ours" | grep -q "_omp\." \
  && fail "an SPHDEM /omp source is in liblammps without the OPENMP package"
grep -q "_omp\.h" "$styles/style_pair.h" && fail "style_pair.h includes an /omp style without OPENMP"
grep -q "SPHDEM/.*_omp\.h" "$styles/packages_pair.h" \
  && fail "packages_pair.h lists an SPHDEM /omp style without OPENMP"
nours=$(printf '%s\n' "$ours" | grep -c . || true)
[ "$nours" -eq "$nexpect" ] || fail "liblammps has $nours SPHDEM sources, expected $nexpect"
printf '%s\n' "$ours" | grep -q sphdem_plugin && fail "sphdem_plugin.cpp must not be in liblammps"
core=$(printf '%s\n' "$targets" | grep -E "/src/(force|modify|lammps)\.o$")
[ "$(printf '%s\n' "$core" | grep -c .)" -eq 3 ] || fail "force.o, modify.o, lammps.o targets not found"
# lammps.cpp includes the generated lmpgitversion.h (target gitversion)
make -C "$dir" --no-print-directory gitversion > "$dir.build.log" 2>&1 \
  || fail "make gitversion failed (log: $dir.build.log)"
# one make call per object: the top-level Makefile of CMake runs its goals one at a time
# shellcheck disable=SC2086
printf '%s\n' $ours $core | xargs -P "$jobs" -n 1 make -C "$dir" --no-print-directory \
  >> "$dir.build.log" 2>&1 || fail "compile failed (log: $dir.build.log)"
nobj=$(find "$dir/CMakeFiles/lammps.dir" -path '*/src/SPHDEM/*.cpp.o' | wc -l)
[ "$nobj" -eq "$nexpect" ] || fail "$nobj SPHDEM objects built, expected $nexpect"
t2=$(date +%s)
echo "ok: compiled $nours SPHDEM objects and force/modify/lammps in $((t2 - t1)) s"

# --- 5. with the OPENMP package: the /omp variants are registered and compile --------------
omp_srcs=$(find "$sphdem/src/SPHDEM" -maxdepth 1 -name '*_omp.cpp' | sort)
rm -rf "$dir-omp"
"$cmake" -S "$lmp_src/cmake" -B "$dir-omp" "${common[@]}" -DPKG_SPH=on -DPKG_OPENMP=on \
  -DBUILD_OMP=ON > "$dir-omp.configure.log" 2>&1 \
  || fail "configure with PKG_OPENMP failed (log: $dir-omp.configure.log)"
otargets=$(make -C "$dir-omp" help | sed -n 's/^\.\.\. \(.*\.o\)$/\1/p')
oours=$(printf '%s\n' "$otargets" | grep "/src/SPHDEM/[^/]*_omp\.o$" || true)
for f in $omp_srcs; do
  h=$(basename "$f" .cpp)
  grep -qx "#include \"$h.h\"" "$dir-omp/styles/style_pair.h" || fail "style_pair.h lacks $h.h with OPENMP"
  printf '%s\n' "$oours" | grep -q "/$h\.o$" || fail "$h.cpp is not in liblammps with OPENMP"
done
# shellcheck disable=SC2086
printf '%s\n' $oours | xargs -P "$jobs" -n 1 make -C "$dir-omp" --no-print-directory \
  > "$dir-omp.build.log" 2>&1 || fail "compile of the /omp variants failed (log: $dir-omp.build.log)"
t3=$(date +%s)
echo "ok: with OPENMP, $(printf '%s\n' "$oours" | grep -c .) /omp variants registered and compiled in $((t3 - t2)) s"
rm -rf "$dir-omp"
echo "in-tree check took $((t3 - t0)) s"
echo "1 passed, 0 failed"
