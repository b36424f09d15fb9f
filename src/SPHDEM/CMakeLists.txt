# The SPHDEM plugin. Its file name ends in 'plugin.so', so LAMMPS autoloads it from any
# directory in LAMMPS_PLUGIN_PATH.
set(SPHDEM_STYLE_SOURCES
  pair_sph_quintic_viscous.cpp
  fix_sph_predcorr.cpp
  pair_dem_latticebond.cpp
  fix_dem_bondstore.cpp
  fix_wall_dem.cpp
  pair_sph_dem_coupled.cpp
  fix_stability_guard.cpp)
# /omp variants (LAMMPS OPENMP package conventions), when LAMMPS has the OPENMP package; our
# pinned LAMMPS build always does (cmake/SPHDEMLammps.cmake)
set(SPHDEM_OMP_SOURCES pair_sph_quintic_viscous_omp.cpp pair_sph_dem_coupled_omp.cpp
                       pair_dem_latticebond_omp.cpp)
option(SPHDEM_OMP "Build the /omp variants of the SPHDEM styles (needs LAMMPS with OPENMP)" ON)
if(SPHDEM_OMP)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
  list(APPEND SPHDEM_STYLE_SOURCES ${SPHDEM_OMP_SOURCES})
endif()

add_library(sphdemplugin MODULE sphdem_plugin.cpp ${SPHDEM_STYLE_SOURCES})
target_include_directories(sphdemplugin PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}"
                                                "${LAMMPS_HEADER_DIR}/OPENMP")
target_link_libraries(sphdemplugin PRIVATE lammps)
if(SPHDEM_OMP)
  target_compile_definitions(sphdemplugin PRIVATE SPHDEM_OMP LMP_OPENMP)
  target_link_libraries(sphdemplugin PRIVATE OpenMP::OpenMP_CXX)
endif()
target_compile_options(sphdemplugin PRIVATE -Wall -Wextra)
# -DSPHDEM_SANITIZE=ON: AddressSanitizer + UBSan (cmake/SPHDEMSanitize.cmake)
include(${CMAKE_SOURCE_DIR}/cmake/SPHDEMSanitize.cmake)
if(SPHDEM_SANITIZE)
  target_compile_options(sphdemplugin PRIVATE ${SPHDEM_SANITIZE_FLAGS})
  target_link_options(sphdemplugin PRIVATE ${SPHDEM_SANITIZE_FLAGS})
  message(STATUS "SPHDEM: plugin and tests with ASan + UBSan (runtime ${SPHDEM_ASAN_RUNTIME})")
endif()
set_target_properties(sphdemplugin PROPERTIES
  PREFIX "" SUFFIX ".so"
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/plugins"
  LINK_FLAGS "-rdynamic"
  # one RPATH for the build and the installed copy (the MPI library directory)
  BUILD_WITH_INSTALL_RPATH TRUE
  INSTALL_RPATH_USE_LINK_PATH TRUE)

# header-only physics, for unit tests that need no LAMMPS
add_library(sphdem_physics INTERFACE)
target_include_directories(sphdem_physics INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
