# fix stability/guard's speed and Mach bounds and its local checks on every step
# (examples/stability, finding 3): LAMMPS-in-the-loop gtest. Included from unittest/CMakeLists.txt, after SPHDEM_TEST_ENV is defined.
add_executable(test_lammps_guard ${CMAKE_CURRENT_LIST_DIR}/test_lammps_guard.cpp
                                 ${CMAKE_CURRENT_LIST_DIR}/lammps_test_main.cpp)
target_link_libraries(test_lammps_guard PRIVATE lammps lammps_shared sphdem_physics GTest::gtest)
target_include_directories(test_lammps_guard PRIVATE "${CMAKE_SOURCE_DIR}/src/SPHDEM")
add_dependencies(test_lammps_guard sphdemplugin)
# one label only: PROPERTIES is a flat list, so a second label would eat the ENVIRONMENT key
gtest_discover_tests(test_lammps_guard TEST_PREFIX "lammps." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS "lammps" ENVIRONMENT "${SPHDEM_TEST_ENV}"
                     DISCOVERY_MODE PRE_TEST)
