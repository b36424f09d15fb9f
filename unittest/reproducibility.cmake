# Reproducibility across rank counts (issue 17), included from unittest/CMakeLists.txt. Every
# application deck reads its packing as data (examples/packing/packing.lmp), so its initial state
# (after bonding) is the same on 1, 2, 4 and 8 ranks (8 oversubscribed), bit for bit: each deck
# runs to its initial state with -var initdump (id type x y z radius mass, 17 digits, sorted by
# ID) on each rank count, and the comparison asks for identical files, and for the identical bond
# list (the sorted bond log, bonds.dat). Label: reproducibility (and mpi).
set(_rp_work ${CMAKE_BINARY_DIR}/reproducibility)

# sphdem_initial_state(NAME <name> DECK <examples/dir/in.file> [VARS k v ...] [BONDS])
function(sphdem_initial_state)
  cmake_parse_arguments(P "BONDS" "NAME;DECK" "VARS" ${ARGN})
  get_filename_component(srcdir "${CMAKE_SOURCE_DIR}/${P_DECK}" DIRECTORY)
  set(vars)
  list(LENGTH P_VARS nv)
  if(nv GREATER 0)
    math(EXPR last "${nv} - 1")
    foreach(k RANGE 0 ${last} 2)
      math(EXPR kv "${k} + 1")
      list(GET P_VARS ${k} key)
      list(GET P_VARS ${kv} val)
      list(APPEND vars -var ${key} ${val})
    endforeach()
  endif()
  set(fixtures)
  set(files)
  foreach(np 1 2 4 8)
    set(work "${_rp_work}/${P_NAME}_np${np}")
    file(MAKE_DIRECTORY "${work}")
    if(np EQUAL 1)
      set(launch "${CMAKE_BINARY_DIR}/lmp")
    else()
      set(launch ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} ${MPIEXEC_PREFLAGS}
                 "${CMAKE_BINARY_DIR}/lmp")
    endif()
    set(t reproducibility.${P_NAME}.initial_np${np})
    add_test(NAME ${t}
             COMMAND ${launch} -in "${CMAKE_SOURCE_DIR}/${P_DECK}" -log log.lammps -screen none
                     -var srcdir "${srcdir}" -var initdump init.dump ${vars}
             WORKING_DIRECTORY "${work}")
    set_tests_properties(${t} PROPERTIES ENVIRONMENT "${SPHDEM_TEST_ENV}"
      LABELS "reproducibility;mpi" FIXTURES_SETUP ${t} FAIL_REGULAR_EXPRESSION "ERROR"
      PROCESSORS 2 TIMEOUT 300)
    list(APPEND fixtures ${t})
    list(APPEND files "${work}/init.dump")
    if(P_BONDS)
      list(APPEND files "${work}/bonds.dat")
    endif()
  endforeach()
  add_test(NAME reproducibility.${P_NAME}.identical
           COMMAND ${SPHDEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/compare_identical.py
                   --group $<IF:$<BOOL:${P_BONDS}>,2,1> ${files})
  set_tests_properties(reproducibility.${P_NAME}.identical PROPERTIES
    FIXTURES_REQUIRED "${fixtures}" LABELS "reproducibility;mpi")
endfunction()

sphdem_initial_state(NAME hydrofracture DECK examples/hydrofracture/in.hydrofracture BONDS)
sphdem_initial_state(NAME hydrofracture_res2 DECK examples/hydrofracture/in.hydrofracture
  VARS res 2 seed 1 BONDS)
sphdem_initial_state(NAME boudinage DECK examples/boudinage/in.boudinage BONDS)
sphdem_initial_state(NAME boudinage_full DECK examples/boudinage/in.boudinage
  VARS nl 8 seed 2 BONDS)
sphdem_initial_state(NAME pure_shear DECK examples/pure_shear/in.pure_shear VARS N 40)
