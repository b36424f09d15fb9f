# SPHDEM built into LAMMPS as a regular package (cmake/SPHDEMPackage.cmake): a fresh LAMMPS
# build directory, build/intree, configured from the cached LAMMPS source with PKG_SPH and our
# include only; checks the generated style headers and compiles our objects plus LAMMPS's
# force/modify/lammps (about 1 to 2 minutes on 2 cores), not the whole of LAMMPS.
# Included from unittest/CMakeLists.txt.
set(SPHDEM_INTREE_JOBS 2 CACHE STRING "Parallel compiles of the intree.configure test")
add_test(NAME intree.configure
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/test_intree.sh ${CMAKE_COMMAND}
                 "${LAMMPS_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/intree" "${CMAKE_SOURCE_DIR}"
                 "${CMAKE_CXX_COMPILER}" "${CMAKE_C_COMPILER}" ${SPHDEM_INTREE_JOBS})
set_tests_properties(intree.configure PROPERTIES LABELS "install;intree" TIMEOUT 900
                     PASS_REGULAR_EXPRESSION "1 passed, 0 failed")
