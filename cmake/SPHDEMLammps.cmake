# Locate, fetch and build the pinned LAMMPS release that SPHDEM is a plugin for.
#
# Results (cache-free, set in the caller's scope):
#   LAMMPS_SOURCE_DIR   root of the LAMMPS tree (contains cmake/ src/ python/ examples/)
#   LAMMPS_HEADER_DIR   ${LAMMPS_SOURCE_DIR}/src
#   LAMMPS_BINARY_DIR   the LAMMPS build directory (lmp, liblammps.so)
#   LAMMPS_EXECUTABLE   ${LAMMPS_BINARY_DIR}/lmp
#   LAMMPS_LIBRARY      ${LAMMPS_BINARY_DIR}/liblammps.so
#
# The LAMMPS build lives in a cache directory outside any clone, keyed by the LAMMPS version,
# the source tree, the compiler and the options below. A second configure, in this clone or a
# fresh one, finds the finished build and reuses it. A cold build takes about 9 minutes on 2
# cores and runs at configure time, so that everything after it sees a complete LAMMPS.

set(SPHDEM_LAMMPS_VERSION "4 Jul 2026")
set(SPHDEM_LAMMPS_TAG "stable_4Jul2026")
set(SPHDEM_LAMMPS_DEBIAN_VERSION "20260704+dfsg-2")
set(SPHDEM_LAMMPS_SHA256 "cddbc45a047416bd48a4a0b87f24a5b61b3446982b74d18cafe619c22b17eb62")

if(DEFINED ENV{SPHDEM_CACHE_DIR})
  set(_cache_default "$ENV{SPHDEM_CACHE_DIR}")
elseif(DEFINED ENV{XDG_CACHE_HOME})
  set(_cache_default "$ENV{XDG_CACHE_HOME}/sphdem")
else()
  set(_cache_default "$ENV{HOME}/.cache/sphdem")
endif()
set(SPHDEM_CACHE_DIR "${_cache_default}" CACHE PATH "Cache for the LAMMPS tarball, source tree and builds")
set(LAMMPS_SOURCE_DIR "" CACHE PATH "Existing LAMMPS source tree (4 Jul 2026); empty: fetch the pinned release")
option(SPHDEM_WITH_FFTW "Build LAMMPS with KSPACE and FFTW3 (no SPHDEM scene needs KSPACE)" OFF)
set(SPHDEM_LAMMPS_JOBS "" CACHE STRING "Parallel jobs for the LAMMPS build (empty: all cores)")

# --- source tree -----------------------------------------------------------------------------
if(LAMMPS_SOURCE_DIR)
  get_filename_component(_lmp_src "${LAMMPS_SOURCE_DIR}" ABSOLUTE)
  if(NOT EXISTS "${_lmp_src}/cmake/CMakeLists.txt" OR NOT EXISTS "${_lmp_src}/src/version.h")
    message(FATAL_ERROR "LAMMPS_SOURCE_DIR=${_lmp_src} is not a LAMMPS source tree "
                        "(need cmake/CMakeLists.txt and src/version.h)")
  endif()
else()
  set(_lmp_src "${SPHDEM_CACHE_DIR}/src/lammps-${SPHDEM_LAMMPS_TAG}")
  if(NOT EXISTS "${_lmp_src}/.sphdem-unpacked")
    file(LOCK "${SPHDEM_CACHE_DIR}/src.lock" GUARD FILE TIMEOUT 3600)
    if(NOT EXISTS "${_lmp_src}/.sphdem-unpacked")
      message(STATUS "SPHDEM: fetching LAMMPS ${SPHDEM_LAMMPS_VERSION} into ${SPHDEM_CACHE_DIR}")
      execute_process(
        COMMAND bash "${CMAKE_CURRENT_LIST_DIR}/fetch_lammps.sh" "${SPHDEM_CACHE_DIR}/downloads"
                "${SPHDEM_LAMMPS_TAG}" "${SPHDEM_LAMMPS_DEBIAN_VERSION}" "${SPHDEM_LAMMPS_SHA256}"
        OUTPUT_VARIABLE _fetch_out RESULT_VARIABLE _fetch_rc)
      if(NOT _fetch_rc EQUAL 0)
        message(FATAL_ERROR "SPHDEM: could not fetch LAMMPS ${SPHDEM_LAMMPS_VERSION}. "
                            "Pass -DLAMMPS_SOURCE_DIR=/path/to/lammps instead.")
      endif()
      string(STRIP "${_fetch_out}" _fetch_out)
      string(REGEX REPLACE ".*\n" "" _tarball "${_fetch_out}")
      set(_unpack "${SPHDEM_CACHE_DIR}/src/unpack-tmp")
      file(REMOVE_RECURSE "${_unpack}" "${_lmp_src}")
      file(MAKE_DIRECTORY "${_unpack}")
      execute_process(COMMAND ${CMAKE_COMMAND} -E tar xzf "${_tarball}"
                      WORKING_DIRECTORY "${_unpack}" RESULT_VARIABLE _tar_rc)
      if(NOT _tar_rc EQUAL 0)
        message(FATAL_ERROR "SPHDEM: could not unpack ${_tarball}")
      endif()
      # Debian's tarball unpacks flat, GitHub's into one top directory
      if(EXISTS "${_unpack}/src/version.h")
        file(RENAME "${_unpack}" "${_lmp_src}")
      else()
        file(GLOB _top LIST_DIRECTORIES true "${_unpack}/*")
        file(RENAME "${_top}" "${_lmp_src}")
        file(REMOVE_RECURSE "${_unpack}")
      endif()
      file(WRITE "${_lmp_src}/.sphdem-unpacked" "${_tarball}\n")
    endif()
    file(LOCK "${SPHDEM_CACHE_DIR}/src.lock" RELEASE)
  endif()
endif()
file(STRINGS "${_lmp_src}/src/version.h" _verline REGEX "LAMMPS_VERSION")
if(NOT _verline MATCHES "\"${SPHDEM_LAMMPS_VERSION}\"")
  message(WARNING "SPHDEM is pinned to LAMMPS ${SPHDEM_LAMMPS_VERSION}; ${_lmp_src} has: ${_verline}")
endif()

# --- options of the LAMMPS build, and the cache key ---------------------------------------
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(OpenMP REQUIRED COMPONENTS CXX)
file(SHA1 "${CMAKE_CURRENT_LIST_DIR}/LammpsLinkLapack.cmake" _hook_sha)
string(SUBSTRING "${_hook_sha}" 0 12 _hook_sha)
set(_hook_cached "${SPHDEM_CACHE_DIR}/hooks/LammpsLinkLapack-${_hook_sha}.cmake")
if(NOT EXISTS "${_hook_cached}")
  configure_file("${CMAKE_CURRENT_LIST_DIR}/LammpsLinkLapack.cmake" "${_hook_cached}" COPYONLY)
endif()
set(_lmp_opts
  -DCMAKE_BUILD_TYPE=Release
  -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
  -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}
  -DBUILD_SHARED_LIBS=ON
  -DBUILD_MPI=ON
  -DBUILD_OMP=ON
  -DLAMMPS_SIZES=smallbig
  -DLAMMPS_EXCEPTIONS=ON
  -DWITH_JPEG=OFF -DWITH_PNG=OFF -DWITH_FFMPEG=OFF -DWITH_CURL=OFF
  -DPKG_PLUGIN=ON -DPKG_OPENMP=ON -DPKG_SPH=ON -DPKG_RHEO=ON -DPKG_BPM=ON -DPKG_RIGID=ON
  # RHEO calls LAPACK but LAMMPS 4 Jul 2026 does not link it into liblammps; this hook,
  # run after LAMMPS's own CMakeLists, adds the LAPACK libraries LAMMPS found. It is copied
  # into the cache under its content hash, so the key (and the cached build) does not depend
  # on where this clone lives.
  -DCMAKE_PROJECT_INCLUDE=${_hook_cached})
if(SPHDEM_WITH_FFTW)
  list(APPEND _lmp_opts -DPKG_KSPACE=ON -DFFT=FFTW3)
else()
  list(APPEND _lmp_opts -DPKG_KSPACE=OFF)
endif()
string(SHA1 _lmp_key "${SPHDEM_LAMMPS_VERSION};${_lmp_src};${CMAKE_CXX_COMPILER_ID};${CMAKE_CXX_COMPILER_VERSION};${MPI_CXX_LIBRARIES};${_lmp_opts}")
string(SUBSTRING "${_lmp_key}" 0 12 _lmp_key)
set(_lmp_bin "${SPHDEM_CACHE_DIR}/build/lammps-${SPHDEM_LAMMPS_TAG}-${_lmp_key}")

if(NOT EXISTS "${_lmp_bin}/.sphdem-complete")
  file(MAKE_DIRECTORY "${SPHDEM_CACHE_DIR}/build")
  file(LOCK "${_lmp_bin}.lock" GUARD FILE TIMEOUT 7200)
  if(NOT EXISTS "${_lmp_bin}/.sphdem-complete")
    if(SPHDEM_LAMMPS_JOBS)
      set(_jobs ${SPHDEM_LAMMPS_JOBS})
    else()
      cmake_host_system_information(RESULT _jobs QUERY NUMBER_OF_LOGICAL_CORES)
    endif()
    message(STATUS "SPHDEM: building LAMMPS ${SPHDEM_LAMMPS_VERSION} in ${_lmp_bin} "
                   "with ${_jobs} jobs (cold build, about 9 minutes on 2 cores); "
                   "log: ${_lmp_bin}.log")
    file(REMOVE_RECURSE "${_lmp_bin}")
    string(TIMESTAMP _t0 "%s")
    execute_process(COMMAND ${CMAKE_COMMAND} -S "${_lmp_src}/cmake" -B "${_lmp_bin}" ${_lmp_opts}
                    OUTPUT_FILE "${_lmp_bin}.log" ERROR_FILE "${_lmp_bin}.log" RESULT_VARIABLE _rc)
    if(_rc EQUAL 0)
      execute_process(COMMAND ${CMAKE_COMMAND} --build "${_lmp_bin}" --parallel ${_jobs}
                      OUTPUT_FILE "${_lmp_bin}.build.log" ERROR_FILE "${_lmp_bin}.build.log"
                      RESULT_VARIABLE _rc)
    endif()
    if(NOT _rc EQUAL 0)
      message(FATAL_ERROR "SPHDEM: the LAMMPS build failed; see ${_lmp_bin}.log and ${_lmp_bin}.build.log")
    endif()
    string(TIMESTAMP _t1 "%s")
    math(EXPR _dt "${_t1} - ${_t0}")
    message(STATUS "SPHDEM: LAMMPS built in ${_dt} s")
    file(WRITE "${_lmp_bin}/.sphdem-complete" "source=${_lmp_src}\nseconds=${_dt}\n")
  endif()
  file(LOCK "${_lmp_bin}.lock" RELEASE)
else()
  message(STATUS "SPHDEM: reusing cached LAMMPS build ${_lmp_bin}")
endif()

set(LAMMPS_SOURCE_DIR "${_lmp_src}" CACHE PATH "LAMMPS source tree" FORCE)
set(LAMMPS_HEADER_DIR "${_lmp_src}/src")
set(LAMMPS_BINARY_DIR "${_lmp_bin}")
set(LAMMPS_EXECUTABLE "${_lmp_bin}/lmp")
set(LAMMPS_LIBRARY "${_lmp_bin}/liblammps.so")
foreach(_f ${LAMMPS_EXECUTABLE} ${LAMMPS_LIBRARY})
  if(NOT EXISTS "${_f}")
    message(FATAL_ERROR "SPHDEM: the cached LAMMPS build ${_lmp_bin} has no ${_f}; remove it and configure again")
  endif()
endforeach()
