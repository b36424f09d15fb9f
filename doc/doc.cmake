# The SPHDEM manual (doc/*.rst) as HTML, with Sphinx (Debian: python3-sphinx).
#
#   include(${CMAKE_SOURCE_DIR}/doc/doc.cmake)     (in the top CMakeLists.txt, after enable_testing())
#
#   cmake --build build --target doc               -> build/doc/html/index.html
#   ctest --test-dir build -L doc                  the test doc.html: the same build, -W
#
# The build is warning-free or fails (-W, nitpicky): a broken reference, an unknown lexer or a
# style page whose sections are out of LAMMPS's order (doc/conf.py) is an error. -E rereads every
# page, so that a second run reports the same warnings as the first. When the LAMMPS source tree
# is known, its doc/src lets conf.py check that every ':doc:' link to a LAMMPS page exists.
find_program(SPHINX_BUILD NAMES sphinx-build sphinx-build-3 DOC "Sphinx, for the SPHDEM manual")

set(SPHDEM_DOC_SRC "${CMAKE_CURRENT_LIST_DIR}")
set(SPHDEM_DOC_HTML "${CMAKE_BINARY_DIR}/doc/html")
set(_doc_args -W --keep-going -n -E -q -b html -d "${CMAKE_BINARY_DIR}/doc/doctrees")
if(DEFINED LAMMPS_SOURCE_DIR AND EXISTS "${LAMMPS_SOURCE_DIR}/doc/src/Commands_all.rst")
  list(APPEND _doc_args -D "sphdem_lammps_doc=${LAMMPS_SOURCE_DIR}/doc/src")
endif()

if(SPHINX_BUILD)
  add_custom_target(doc
    COMMAND ${SPHINX_BUILD} ${_doc_args} "${SPHDEM_DOC_SRC}" "${SPHDEM_DOC_HTML}"
    COMMENT "SPHDEM manual: ${SPHDEM_DOC_HTML}/index.html"
    VERBATIM)
  add_test(NAME doc.html
    COMMAND ${SPHINX_BUILD} ${_doc_args} "${SPHDEM_DOC_SRC}" "${SPHDEM_DOC_HTML}")
  message(STATUS "SPHDEM: manual with ${SPHINX_BUILD} ('cmake --build . --target doc')")
else()
  # no Sphinx: say so now, and register a test that fails with the same message (never a pass)
  set(_doc_msg "sphinx-build not found: the SPHDEM manual cannot be built; install python3-sphinx (apt-get install python3-sphinx) and re-run cmake")
  message(WARNING "SPHDEM: ${_doc_msg}")
  add_custom_target(doc
    COMMAND ${CMAKE_COMMAND} -E echo "${_doc_msg}"
    COMMAND ${CMAKE_COMMAND} -E false
    VERBATIM)
  add_test(NAME doc.html COMMAND ${CMAKE_COMMAND} -E echo "${_doc_msg}")
  set_tests_properties(doc.html PROPERTIES FAIL_REGULAR_EXPRESSION "sphinx-build not found")
endif()
set_tests_properties(doc.html PROPERTIES LABELS "doc")
