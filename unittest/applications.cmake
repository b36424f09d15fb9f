# The application decks of issue 6 (KAU13 sec. 4-5) as reduced sweeps that assert the trends.
# Included from unittest/CMakeLists.txt. Each runs three viscosities, two LAMMPS processes at a
# time, and takes about 1-2 minutes on 2 cores (measured in the example READMEs).
set(_ex ${CMAKE_SOURCE_DIR}/examples)

# boudinage: the boudin count does not decrease with the matrix viscosity (0.5, 2, 10 Pa s) and
# grows from the smallest to the largest; d ln n / d ln mu is printed
add_test(NAME deck.boudinage.reduced
  COMMAND ${SPHDEM_PYTHON} ${_ex}/boudinage/sweep.py --mus 0.5,2,10 --nl 5 --aspect 8 --jobs 2
          --lmp ${CMAKE_BINARY_DIR}/lmp --out ${CMAKE_BINARY_DIR}/decks/boudinage_reduced --check)
set_tests_properties(deck.boudinage.reduced PROPERTIES LABELS "deck;coupled;boudinage"
  ENVIRONMENT "${SPHDEM_TEST_ENV}" PROCESSORS 2 TIMEOUT 900)

# the limit derived again during the run (fix sph/predcorr limits derived rederive 100, issue 21)
# stops a step 1.4 times the deck's (mu 2, nl 5) before any atom is lost: the matrix compacts at
# the layer, and at step 15800 the derived limit falls below the step, as one fluid particle
# there starts to grow (without the check the run loses atoms at about step 15850)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/decks/boudinage_rederive)
add_test(NAME deck.boudinage.rederive_catches
  COMMAND ${CMAKE_BINARY_DIR}/lmp -in ${_ex}/boudinage/in.boudinage -var srcdir ${_ex}/boudinage
          -var mu 2 -var dtfac 1.4 -var pccheck error -log log.lammps
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/decks/boudinage_rederive)
set_tests_properties(deck.boudinage.rederive_catches PROPERTIES LABELS "deck;coupled;boudinage;stability"
  ENVIRONMENT "${SPHDEM_TEST_ENV}"
  PASS_REGULAR_EXPRESSION "at step [0-9]+ the timestep [^ ]+ exceeds the derived viscous limit"
  FAIL_REGULAR_EXPRESSION "Lost atoms")

# hydraulic fracturing, three packings (seeds 2013, 1, 2) x mu = 1e-3, 0.1, 5 Pa s: every run
# starts its crack at the notch after the pump started, the notch pressure exceeds the confining
# stress and the crack breaks through (--check-physics); with the packing's offset removed, the
# pooled d ln t_break / d ln mu lies in [0, 0.25] and exceeds 2 standard errors, and no decrease
# between neighbouring mu exceeds 2 standard errors; the crack aspect ratio at a common time
# does not rise with mu: neither the pooled d AR / d ln mu nor any step between neighbouring mu
# exceeds 2 standard errors (--check-trend). The full sweep also shows a significant fall
# (examples/hydrofracture/README.md)
add_test(NAME deck.hydrofracture.reduced
  COMMAND ${SPHDEM_PYTHON} ${_ex}/hydrofracture/sweep.py --mus ci --seeds 2013,1,2 --jobs 2
          --lmp ${CMAKE_BINARY_DIR}/lmp --out ${CMAKE_BINARY_DIR}/decks/hydrofracture_reduced
          --check-physics --check-trend)
set_tests_properties(deck.hydrofracture.reduced PROPERTIES LABELS "deck;coupled;hydrofracture"
  ENVIRONMENT "${SPHDEM_TEST_ENV}" PROCESSORS 2 TIMEOUT 900)

# the seal's corner guard (-var tipcut, issue 21): the one run of the adaptive sweep that a fluid
# particle left through a reflex corner of the seal's union (fix wall/region ERROR without the
# guard) breaks through with it, the crack starting at the notch after the pump
add_test(NAME deck.hydrofracture.corner_guard
  COMMAND ${SPHDEM_PYTHON} ${_ex}/hydrofracture/sweep.py --mus 0.01 --seeds 1 --jobs 1
          --var adapt 0.8 --var tipcut 0.1
          --lmp ${CMAKE_BINARY_DIR}/lmp --out ${CMAKE_BINARY_DIR}/decks/hydrofracture_corner_guard
          --check-physics)
set_tests_properties(deck.hydrofracture.corner_guard PROPERTIES
  LABELS "deck;coupled;hydrofracture" ENVIRONMENT "${SPHDEM_TEST_ENV}" TIMEOUT 300
  FAIL_REGULAR_EXPRESSION "stopped with an ERROR")

# the hydrofracture analysis on a synthetic run (no LAMMPS): crack length, opening and aspect
# ratio of a known straight crack, measured from the pump start (not from step 0, which would
# count the confinement stage's lateral compression as crack closure)
add_test(NAME deck.hydrofracture.analyse
  COMMAND ${SPHDEM_PYTHON} ${_ex}/hydrofracture/test_analyse.py)
set_tests_properties(deck.hydrofracture.analyse PROPERTIES LABELS "python;hydrofracture"
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg" TIMEOUT 120)

# the rock of the hydrofracture deck, calibrated (issue 16; examples/calibration/README.md): one
# packing (seed 2013), its uniaxial and biaxial pulls and a centre cut of half-length 2.5 mm. 2D
# isotropic elasticity holds (M (1 - nu^2) / E and nu_b against nu within 10%), and the cut's E'
# from its opening profile and from the compliance it adds agree within a factor 1.5 (--check)
add_test(NAME deck.calibration.reduced
  COMMAND ${SPHDEM_PYTHON} ${_ex}/calibration/run_calibration.py --seeds 2013 --cracks 2.5 --jobs 2
          --lmp ${CMAKE_BINARY_DIR}/lmp --out ${CMAKE_BINARY_DIR}/decks/calibration_reduced --check)
set_tests_properties(deck.calibration.reduced PROPERTIES LABELS "deck;dem;calibration"
  ENVIRONMENT "${SPHDEM_TEST_ENV}" PROCESSORS 2 TIMEOUT 600)

# the KGD references (examples/kgd/REFERENCES.md, no LAMMPS): the vertex prefactors from the
# volume balance, the self-similar solver against both vertices, the tip asymptotes, published
# expansions and Dontsov's (2017) closed form
add_test(NAME deck.kgd.reference COMMAND ${SPHDEM_PYTHON} ${_ex}/kgd/test_kgd_reference.py)
set_tests_properties(deck.kgd.reference PROPERTIES LABELS "python;kgd")

# the lubrication check of crack flow (examples/slot_flow, issue 16): plane Poiseuille flow in a
# slot between walls of DEM disks with SPH-type coupling, w = 6 h and 4 h: steady, momentum
# balance at the walls, and, from the velocity profile inside the fluid, the viscosity and the
# cubic law on the profile's own aperture within 5%
add_test(NAME deck.slot_flow.sph
  COMMAND ${SPHDEM_PYTHON} ${_ex}/slot_flow/slot_flow.py --cpl sph --wh 6,4 --jobs 2
          --lmp ${CMAKE_BINARY_DIR}/lmp --out ${CMAKE_BINARY_DIR}/decks/slot_flow_sph --check)
set_tests_properties(deck.slot_flow.sph PROPERTIES LABELS "deck;coupled;slot_flow"
  ENVIRONMENT "${SPHDEM_TEST_ENV}" PROCESSORS 2 TIMEOUT 300)
