# SPHDEM: coupled SPH-DEM for brittle-viscous deformation, as a LAMMPS plugin.
#
#   cmake -S . -B build && cmake --build build && ctest --test-dir build
#
# Configuring fetches and builds the pinned LAMMPS (cmake/SPHDEMLammps.cmake, cached outside
# the build tree), then builds our plugin against it, a wrapper build/lmp that loads the
# plugin, LAMMPS's Python module and an environment script build/env.sh.
cmake_minimum_required(VERSION 3.20)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "In-source builds are not allowed: use 'cmake -S . -B build'")
endif()
project(SPHDEM VERSION 0.1.0 DESCRIPTION "Coupled SPH-DEM LAMMPS plugin" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(SPHDEM_BUILD_TESTS "Build the GoogleTest/ctest suite" ON)

# --- LAMMPS: pinned source, cached build -----------------------------------------------------
include(cmake/SPHDEMLammps.cmake)

# LAMMPS's own description of its C++ interface for plugins (examples/plugins), read from the
# LAMMPS tree: MPI, OpenMP and LAMMPS_SIZES exactly as the LAMMPS build above used them.
set(BUILD_MPI ON)
set(BUILD_OMP ON)
set(LAMMPS_SIZES smallbig CACHE STRING "LAMMPS integer sizes (must match the LAMMPS build)")
list(APPEND CMAKE_MODULE_PATH "${LAMMPS_SOURCE_DIR}/examples/plugins")
include(CheckIncludeFileCXX)
include(LAMMPSInterfaceCXX)

# the shared LAMMPS library, for programs (tests) that create a LAMMPS instance
add_library(lammps_shared SHARED IMPORTED GLOBAL)
set_target_properties(lammps_shared PROPERTIES IMPORTED_LOCATION "${LAMMPS_LIBRARY}")

# --- the plugin -------------------------------------------------------------------------------
add_subdirectory(src/SPHDEM)

# --- run-time environment: build/env.sh, build/lmp, build/python -----------------------------
set(SPHDEM_PLUGIN_DIR "${CMAKE_BINARY_DIR}/plugins")
set(SPHDEM_PYTHON_DIR "${CMAKE_BINARY_DIR}/python")
file(REMOVE_RECURSE "${SPHDEM_PYTHON_DIR}/lammps")
file(COPY "${LAMMPS_SOURCE_DIR}/python/lammps" DESTINATION "${SPHDEM_PYTHON_DIR}")
file(CREATE_LINK "${LAMMPS_LIBRARY}" "${SPHDEM_PYTHON_DIR}/lammps/liblammps.so" SYMBOLIC)
configure_file(cmake/env.sh.in "${CMAKE_BINARY_DIR}/env.sh" @ONLY)
configure_file(cmake/lmp.in "${CMAKE_BINARY_DIR}/lmp" @ONLY
               FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                                WORLD_READ WORLD_EXECUTE)
find_program(SPHDEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SPHDEM_PYTHON)
  find_program(SPHDEM_PYTHON NAMES python3)
endif()

# --- tests ------------------------------------------------------------------------------------
if(SPHDEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(unittest)
endif()

# --- documentation: the HTML manual (target doc, ctest doc.html) -------------------------------
include(${CMAKE_SOURCE_DIR}/doc/doc.cmake)

message(STATUS "SPHDEM: LAMMPS ${SPHDEM_LAMMPS_VERSION} from ${LAMMPS_SOURCE_DIR}")
message(STATUS "SPHDEM: run LAMMPS with the plugin as ${CMAKE_BINARY_DIR}/lmp, "
               "or 'source ${CMAKE_BINARY_DIR}/env.sh' for Python and mpirun")

# format our sources with LAMMPS's style file (read from the LAMMPS tree)
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  file(GLOB_RECURSE _fmt_files ${CMAKE_SOURCE_DIR}/src/*.cpp ${CMAKE_SOURCE_DIR}/src/*.h
                               ${CMAKE_SOURCE_DIR}/unittest/*.cpp ${CMAKE_SOURCE_DIR}/unittest/*.h)
  add_custom_target(format
    COMMAND ${CLANG_FORMAT} -i --style=file:${LAMMPS_SOURCE_DIR}/src/.clang-format ${_fmt_files}
    COMMENT "clang-format with LAMMPS's .clang-format")
endif()

# --- install: cmake --install build --prefix PREFIX ------------------------------------------
# PREFIX/bin/lmp-sphdem (LAMMPS with the plugin autoloaded), PREFIX/lib (liblammps, the plugin
# in lib/sphdem/plugins), PREFIX/share/sphdem/{doc,potentials,examples}, PREFIX/bin/sphdem-env.sh
include(GNUInstallDirs)
install(TARGETS sphdemplugin LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/sphdem/plugins)
file(GLOB _lammps_libs "${LAMMPS_BINARY_DIR}/liblammps.so*")
install(FILES ${_lammps_libs} DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(PROGRAMS "${LAMMPS_EXECUTABLE}" DESTINATION ${CMAKE_INSTALL_LIBDIR}/sphdem RENAME lmp)
install(DIRECTORY doc/ DESTINATION ${CMAKE_INSTALL_DATADIR}/sphdem/doc)
install(DIRECTORY potentials/ DESTINATION ${CMAKE_INSTALL_DATADIR}/sphdem/potentials)
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/sphdem/examples)
install(DIRECTORY "${SPHDEM_PYTHON_DIR}/lammps" DESTINATION ${CMAKE_INSTALL_LIBDIR}/sphdem/python
        PATTERN "liblammps.so" EXCLUDE)
install(CODE "
  set(p \"\${CMAKE_INSTALL_PREFIX}\")
  file(WRITE \"\${p}/${CMAKE_INSTALL_BINDIR}/sphdem-env.sh\"
\"# SPHDEM run-time environment (installed). Source it: . \${p}/${CMAKE_INSTALL_BINDIR}/sphdem-env.sh
export LAMMPS_PLUGIN_PATH=\\\"\${p}/${CMAKE_INSTALL_LIBDIR}/sphdem/plugins\\\${LAMMPS_PLUGIN_PATH:+:\\\$LAMMPS_PLUGIN_PATH}\\\"
export LD_LIBRARY_PATH=\\\"\${p}/${CMAKE_INSTALL_LIBDIR}\\\${LD_LIBRARY_PATH:+:\\\$LD_LIBRARY_PATH}\\\"
export PYTHONPATH=\\\"\${p}/${CMAKE_INSTALL_LIBDIR}/sphdem/python\\\${PYTHONPATH:+:\\\$PYTHONPATH}\\\"
export LAMMPS_POTENTIALS=\\\"\${p}/${CMAKE_INSTALL_DATADIR}/sphdem/potentials\\\"
\")
  file(WRITE \"\${p}/${CMAKE_INSTALL_BINDIR}/lmp-sphdem\"
\"#!/bin/sh
. \${p}/${CMAKE_INSTALL_BINDIR}/sphdem-env.sh
exec \${p}/${CMAKE_INSTALL_LIBDIR}/sphdem/lmp \\\"\\\$@\\\"
\")
  file(CHMOD \"\${p}/${CMAKE_INSTALL_BINDIR}/lmp-sphdem\" PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
")
