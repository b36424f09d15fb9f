# Example decks run as tests through build/lmp on 1 and 2 MPI ranks (sphdem_deck_test in
# CMakeLists.txt). Each check compares with an independent reference (MODEL.md sec. 5).

# Taylor-Green vortex: KE decay rate within 2% of 4 nu k^2 at 64 particles per period
foreach(visc full morris)
  sphdem_deck_test(NAME taylor_green_${visc} DIR examples/taylor_green INPUT in.taylor_green
    VARS N 64 visc ${visc}
    CHECK ${SPHDEM_PYTHON} ${CMAKE_SOURCE_DIR}/examples/taylor_green/check_decay.py ke.dat
          --nu 1e-6 --L 1e-3 --tol 0.02
    LABELS sph)
endforeach()
