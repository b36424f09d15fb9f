# SPHDEM as a regular LAMMPS package, compiled into a user's own LAMMPS (liblammps and lmp),
# without patching LAMMPS and without the plugin. Pass this file to LAMMPS's own CMake:
#
#   cmake -S lammps/cmake -B build-lammps -D PKG_SPH=on \
#         -D CMAKE_PROJECT_INCLUDE=/path/to/sphdem/cmake/SPHDEMPackage.cmake [other options]
#   cmake --build build-lammps --parallel 4
#
# (-D CMAKE_PROJECT_lammps_INCLUDE=... works the same and leaves CMAKE_PROJECT_INCLUDE free.)
#
# CMake includes it at the end of LAMMPS's project() call, before LAMMPS scans its own and its
# packages' headers for styles. It then
#   - registers our style headers (PairStyle/FixStyle blocks) with LAMMPS's own
#     StyleHeaderUtils, exactly as LAMMPS does for a package in src/<PKG>: they go into the
#     generated style_pair.h/style_fix.h (and packages_*.h, so error messages name SPHDEM);
#   - at the end of LAMMPS's CMakeLists (cmake_language(DEFER)), when the lammps target exists,
#     adds our sources (every src/SPHDEM/*.cpp except the plugin entry point sphdem_plugin.cpp)
#     and include directories to it, lists SPHDEM among the installed packages (lmp -h,
#     info config, Python's lammps.installed_packages; build-dir/sphdem_styles/
#     lmpinstalledpkgs.h), and links LAPACK for RHEO if needed (cmake/LammpsLinkLapack.cmake).
# Our styles need atom_style sph (SPH package; PKG_SPH is turned on here when not given, and
# PKG_SPH=off is an error) and atom_style sphere (core LAMMPS).
#
# Variables (cache): SPHDEM_SOURCE_DIR, the directory with our style sources (default: the
# src/SPHDEM next to this file).

if(NOT PROJECT_NAME STREQUAL "lammps")
  return()    # included for some other project() (CMAKE_PROJECT_INCLUDE applies to all)
endif()
get_property(_sphdem_pkg_done GLOBAL PROPERTY SPHDEM_PACKAGE_INCLUDED)
if(_sphdem_pkg_done)
  return()
endif()
set_property(GLOBAL PROPERTY SPHDEM_PACKAGE_INCLUDED TRUE)
if(CMAKE_VERSION VERSION_LESS 3.19)
  message(FATAL_ERROR "SPHDEM: building SPHDEM into LAMMPS needs CMake >= 3.19 (cmake_language(DEFER))")
endif()

get_filename_component(_sphdem_default_src "${CMAKE_CURRENT_LIST_DIR}/../src/SPHDEM" ABSOLUTE)
set(SPHDEM_SOURCE_DIR "${_sphdem_default_src}" CACHE PATH "SPHDEM style sources (src/SPHDEM of SPHDEM)")
if(NOT EXISTS "${SPHDEM_SOURCE_DIR}/pair_sph_quintic_viscous.h")
  message(FATAL_ERROR "SPHDEM: SPHDEM_SOURCE_DIR=${SPHDEM_SOURCE_DIR} holds no SPHDEM sources")
endif()

# --- the LAMMPS tree: this must be LAMMPS's cmake/CMakeLists.txt -------------------------------
get_filename_component(_sphdem_lmp_dir "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)
if(NOT EXISTS "${_sphdem_lmp_dir}/src/version.h"
   OR NOT EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/Modules/StyleHeaderUtils.cmake")
  message(FATAL_ERROR "SPHDEM: SPHDEMPackage.cmake must be included by LAMMPS's "
                      "cmake/CMakeLists.txt (cmake -S lammps/cmake ...), not from ${CMAKE_CURRENT_SOURCE_DIR}")
endif()
file(STRINGS "${_sphdem_lmp_dir}/src/version.h" _sphdem_lmp_ver REGEX "LAMMPS_VERSION")
if(NOT _sphdem_lmp_ver MATCHES "\"4 Jul 2026\"")
  message(WARNING "SPHDEM is developed and tested against LAMMPS 4 Jul 2026; "
                  "this LAMMPS has: ${_sphdem_lmp_ver}")
endif()
# SPHDEM files copied into lammps/src by the legacy 'make yes-sphdem' would be compiled twice
foreach(_f pair_sph_quintic_viscous.h pair_dem_latticebond.h fix_sph_predcorr.h)
  if(EXISTS "${_sphdem_lmp_dir}/src/${_f}")
    message(FATAL_ERROR "SPHDEM: ${_sphdem_lmp_dir}/src/${_f} exists: SPHDEM is installed there "
                        "for the legacy make build. Run 'make -C ${_sphdem_lmp_dir}/src no-sphdem' first.")
  endif()
endforeach()

# --- SPH package: atom_style sph -----------------------------------------------------------
if(NOT DEFINED PKG_SPH)
  set(PKG_SPH ON CACHE BOOL "Build SPH Package" FORCE)
  message(STATUS "SPHDEM: turning on PKG_SPH (SPHDEM needs atom_style sph)")
elseif(NOT PKG_SPH)
  message(FATAL_ERROR "SPHDEM: PKG_SPH=${PKG_SPH}, but SPHDEM needs the SPH package "
                      "(atom_style sph). Configure with -D PKG_SPH=on.")
endif()

# --- styles: registered now, before LAMMPS generates style_*.h from the global lists -----------
# LAMMPS's RegisterStyles() appends to global properties (PAIR, FIX, ...) and
# GenerateStyleHeaders() writes them out later in the same configure. Including
# StyleHeaderUtils here only defines functions; LAMMPS includes it again itself.
include("${CMAKE_CURRENT_SOURCE_DIR}/Modules/StyleHeaderUtils.cmake")
RegisterStyles("${SPHDEM_SOURCE_DIR}")
RegisterPackages("${SPHDEM_SOURCE_DIR}")
# ... and not their style headers (style_*.h and packages_*.h)
if(NOT PKG_OPENMP)
  foreach(_kind PAIR FIX PKGPAIR PKGFIX)
    get_property(_hl GLOBAL PROPERTY ${_kind})
    list(FILTER _hl EXCLUDE REGEX "^${SPHDEM_SOURCE_DIR}/.*_omp\\.h$")
    set_property(GLOBAL PROPERTY ${_kind} "${_hl}")
  endforeach()
endif()
set(_sphdem_counts)
foreach(_kind PAIR FIX)
  get_property(_hl GLOBAL PROPERTY ${_kind})
  set(_n 0)
  foreach(_h ${_hl})
    string(FIND "${_h}" "${SPHDEM_SOURCE_DIR}/" _pos)
    if(_pos EQUAL 0)
      math(EXPR _n "${_n} + 1")
    endif()
  endforeach()
  list(APPEND _sphdem_counts "${_n} ${_kind}")
endforeach()
string(REPLACE ";" ", " _sphdem_counts "${_sphdem_counts}")
message(STATUS "SPHDEM: in-tree package from ${SPHDEM_SOURCE_DIR} (style headers: ${_sphdem_counts})")

file(GLOB SPHDEM_SOURCES CONFIGURE_DEPENDS "${SPHDEM_SOURCE_DIR}/[^.]*.cpp")
list(FILTER SPHDEM_SOURCES EXCLUDE REGEX "/sphdem_plugin\\.cpp$")
# the /omp variants need LAMMPS's OPENMP package (-D PKG_OPENMP=on): without it, not their sources
if(NOT PKG_OPENMP)
  list(FILTER SPHDEM_SOURCES EXCLUDE REGEX "_omp\\.cpp$")
endif()

function(sphdem_add_package_to_lammps)
  if(NOT TARGET lammps)
    message(FATAL_ERROR "SPHDEM: LAMMPS's CMakeLists defined no 'lammps' target")
  endif()
  target_sources(lammps PRIVATE ${SPHDEM_SOURCES})
  # our directory for style_*.h and physics/; its parent for packages_*.h ("SPHDEM/<file>.h")
  get_filename_component(_parent "${SPHDEM_SOURCE_DIR}/.." ABSOLUTE)
  target_include_directories(lammps PRIVATE "${SPHDEM_SOURCE_DIR}" "${_parent}")
  # list SPHDEM among the installed packages: LAMMPS has just written styles/lmpinstalledpkgs.h
  # from its fixed package list; our copy with SPHDEM added, in a directory searched before
  # styles/, shadows it (written only when it changes, so reconfiguring rebuilds nothing)
  set(_h "${LAMMPS_STYLE_HEADERS_DIR}/lmpinstalledpkgs.h")
  set(_dir "${CMAKE_BINARY_DIR}/sphdem_styles")
  if(EXISTS "${_h}")
    file(READ "${_h}" _pk)
    string(REPLACE "  NULL\n" "  \"SPHDEM\",\n  NULL\n" _pk "${_pk}")
    file(WRITE "${_dir}/lmpinstalledpkgs.h.tmp" "${_pk}")
    execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different
                    "${_dir}/lmpinstalledpkgs.h.tmp" "${_dir}/lmpinstalledpkgs.h")
    target_include_directories(lammps BEFORE PRIVATE "${_dir}")
  endif()
  list(LENGTH SPHDEM_SOURCES _n)
  message(STATUS "SPHDEM: added ${_n} sources to liblammps")
endfunction()
cmake_language(DEFER DIRECTORY "${CMAKE_SOURCE_DIR}" CALL sphdem_add_package_to_lammps)

# RHEO needs LAPACK linked into liblammps with LAMMPS 4 Jul 2026 (no-op without PKG_RHEO)
include("${CMAKE_CURRENT_LIST_DIR}/LammpsLinkLapack.cmake")
