# Included by LAMMPS's own cmake/CMakeLists.txt through CMAKE_PROJECT_INCLUDE (we never patch
# LAMMPS). With PKG_RHEO on, LAMMPS 4 Jul 2026 finds LAPACK and BLAS (LAPACK_LIBRARIES) but
# never links them into liblammps, so lmp fails to link with undefined dgesv_/dgetrf_. The
# deferred call runs after the whole LAMMPS CMakeLists has been read, when the target exists.
function(sphdem_link_lapack_into_lammps)
  if(TARGET lammps AND PKG_RHEO AND LAPACK_LIBRARIES AND NOT USE_INTERNAL_LINALG)
    target_link_libraries(lammps PRIVATE ${LAPACK_LIBRARIES})
    message(STATUS "SPHDEM hook: linking LAPACK into liblammps for RHEO: ${LAPACK_LIBRARIES}")
  endif()
endfunction()
get_property(_sphdem_hooked GLOBAL PROPERTY SPHDEM_LAPACK_HOOK)
if(NOT _sphdem_hooked)
  set_property(GLOBAL PROPERTY SPHDEM_LAPACK_HOOK TRUE)
  cmake_language(DEFER DIRECTORY ${CMAKE_SOURCE_DIR} CALL sphdem_link_lapack_into_lammps)
endif()
