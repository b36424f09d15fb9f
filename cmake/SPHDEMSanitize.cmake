# -DSPHDEM_SANITIZE=ON: build the plugin and the test programs with AddressSanitizer and
# UndefinedBehaviorSanitizer (GCC; Clang with its shared ASan runtime). Included by
# src/SPHDEM/CMakeLists.txt and unittest/CMakeLists.txt; without the option it sets nothing.
#
# LAMMPS itself (the cached build) stays uninstrumented. A program that dlopens the plugin
# (lmp, python) must have the ASan runtime loaded first: SPHDEM_SANITIZE_ENV preloads it
# (LD_PRELOAD) for every test that runs LAMMPS, and sets the sanitizer options: stop at the first
# report; no leak check (Open MPI unloads its components before exit, so what they keep shows as
# "<unknown module>" and cannot be suppressed). The gtest programs link the runtime themselves,
# with the same options compiled in (unittest/sanitize_options.cpp: ctest lists their tests
# without the test environment). sphdem_sanitize_directory() instruments every target defined
# after it in the calling directory.
# Heap errors are caught wherever our code touches memory (ASan replaces malloc for the whole
# process, LAMMPS's arrays included); undefined behaviour only in our own code.
option(SPHDEM_SANITIZE "Build the plugin and the tests with AddressSanitizer + UBSan" OFF)
set(SPHDEM_SANITIZE_FLAGS)
set(SPHDEM_SANITIZE_ENV)
if(SPHDEM_SANITIZE)
  set(SPHDEM_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined
                            -fno-omit-frame-pointer -g)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    list(APPEND SPHDEM_SANITIZE_FLAGS -shared-libasan)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libclang_rt.asan-x86_64.so
                    OUTPUT_VARIABLE SPHDEM_ASAN_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
  else()
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                    OUTPUT_VARIABLE SPHDEM_ASAN_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
  endif()
  get_filename_component(SPHDEM_ASAN_RUNTIME "${SPHDEM_ASAN_RUNTIME}" REALPATH)
  if(NOT EXISTS "${SPHDEM_ASAN_RUNTIME}")
    message(FATAL_ERROR "SPHDEM_SANITIZE: no ASan runtime found for ${CMAKE_CXX_COMPILER} "
                        "(${SPHDEM_ASAN_RUNTIME}); install libasan")
  endif()
  set(SPHDEM_SANITIZE_ENV
    "LD_PRELOAD=${SPHDEM_ASAN_RUNTIME}"
    "ASAN_OPTIONS=detect_leaks=0:halt_on_error=1:detect_stack_use_after_return=1:strict_string_checks=1:check_initialization_order=1"
    "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endif()

# add the sanitizer flags and the compiled-in options to every target defined after this call in
# the calling directory (unittest/CMakeLists.txt)
macro(sphdem_sanitize_directory)
  if(SPHDEM_SANITIZE)
    add_library(sphdem_sanitize_options OBJECT ${CMAKE_SOURCE_DIR}/unittest/sanitize_options.cpp)
    target_compile_options(sphdem_sanitize_options PRIVATE ${SPHDEM_SANITIZE_FLAGS})
    add_compile_options(${SPHDEM_SANITIZE_FLAGS})
    add_link_options(${SPHDEM_SANITIZE_FLAGS})
    link_libraries(sphdem_sanitize_options)
  endif()
endmacro()
