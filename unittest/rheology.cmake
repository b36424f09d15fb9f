# Power-law viscosity (issue 19), label rheology. Targets of the issue: the steady power-law
# Poiseuille profile within 1% at N = 40 for n = 0.5 and n = 3 (examples/rheology, against the
# exact solution of the bounded law), and the pure-shear deck recovering n within 3% and K within
# 5%. Measured (README there): n = 3 0.74% (N = 20), 0.23% (N = 40); n = 0.5 0.85%, 0.34%.
set(_ex ${CMAKE_SOURCE_DIR}/examples)
foreach(n 3 0.5)
  # n < 1 runs at twice the step, checked against the derived limit at rest (every particle at
  # mu_max, the stiffest state of that run)
  if(n STREQUAL "0.5")
    set(_dtfac 2)
  else()
    set(_dtfac 1)
  endif()
  sphdem_deck_test(NAME powerlaw_poiseuille_n${n}_N20 DIR examples/rheology
    INPUT in.powerlaw_poiseuille VARS n ${n} N 20 dtfac ${_dtfac} NPS 1 2 COMPARE final.dump
    CHECK ${SPHDEM_PYTHON} ${_ex}/rheology/check_powerlaw.py profile.dat --n ${n} --tol 0.01
          --steady 2e-4
    LABELS rheology)
  sphdem_deck_test(NAME powerlaw_poiseuille_n${n}_N40 DIR examples/rheology
    INPUT in.powerlaw_poiseuille VARS n ${n} N 40 dtfac ${_dtfac} NPS 1
    CHECK ${SPHDEM_PYTHON} ${_ex}/rheology/check_powerlaw.py profile.dat --n ${n} --tol 0.01
          --steady 2e-4
    LABELS rheology)
  # the order between N = 20 and 40 (measured 1.7 and 1.3: the first fluid row's strain rate
  # at the wall, first order, with a second-order bulk)
  add_test(NAME deck.powerlaw_poiseuille_n${n}.order
    COMMAND ${SPHDEM_PYTHON} ${_ex}/rheology/check_powerlaw.py
            ${CMAKE_BINARY_DIR}/decks/powerlaw_poiseuille_n${n}_N40_np1/profile.dat --n ${n}
            --coarse ${CMAKE_BINARY_DIR}/decks/powerlaw_poiseuille_n${n}_N20_np1/profile.dat 20
            --min-order 1.0)
  set_tests_properties(deck.powerlaw_poiseuille_n${n}.order PROPERTIES LABELS "deck;rheology"
    FIXTURES_REQUIRED "powerlaw_poiseuille_n${n}_N20_np1;powerlaw_poiseuille_n${n}_N40_np1")
endforeach()

# The flagship pure-shear deck with a power-law fluid of stress exponent 3 (n = 1/3), three
# differential stresses (rates over a factor 64) at N = 20: n and K from the walls
add_test(NAME deck.rheology.powerlaw_shear
  COMMAND ${SPHDEM_PYTHON} ${_ex}/rheology/powerlaw_shear.py --n 0.3333333333333333 --K 85.5
          --N 20 --jobs 2 --lmp ${CMAKE_BINARY_DIR}/lmp
          --out ${CMAKE_BINARY_DIR}/decks/powerlaw_shear --check)
set_tests_properties(deck.rheology.powerlaw_shear PROPERTIES LABELS "deck;coupled;rheology"
  ENVIRONMENT "${SPHDEM_TEST_ENV}" PROCESSORS 2 TIMEOUT 900)

# Tensile instability (issue 19, item 3): a fluid patch stretched into tension (hex lattice,
# mu 1 Pa s, 5% stretch). Without the correction particles clump (measured 318 pairs closer than
# half the mean spacing, velocity error 92% of the largest affine speed); with Monaghan's
# artificial stress (eps 0.2) none does and the velocity field stays on the affine one
# (measured 0.29%), on 1 and 2 ranks
sphdem_deck_test(NAME tensile_patch_off DIR examples/rheology INPUT in.tensile_patch
  VARS eps 0 NPS 1
  CHECK ${SPHDEM_PYTHON} ${_ex}/rheology/check_tensile.py final.dump --min-pairs 100
  LABELS rheology)
sphdem_deck_test(NAME tensile_patch_monaghan DIR examples/rheology INPUT in.tensile_patch
  VARS eps 0.2 NPS 1 2
  CHECK ${SPHDEM_PYTHON} ${_ex}/rheology/check_tensile.py final.dump --max-pairs 0 --max-verr 0.01
  LABELS rheology)
# where the pressure stays positive (or near zero) the two tensile remedies change nothing
# measurable: the Poiseuille deck with either ends within 1e-6 of the run without it in v_x
# (artificial_stress 0.2: measured 3.6e-7 of the largest speed at N = 20, Couette 7.9e-9,
# Taylor-Green N = 64 the same decay rate to 3 digits; tensile_control yes: measured 1.5e-8)
foreach(_rem artificial_stress tensile_control)
  if(_rem STREQUAL "artificial_stress")
    set(_rv art 0.2)
  else()
    set(_rv tic yes)
  endif()
  sphdem_deck_test(NAME poiseuille_${_rem} DIR examples/poiseuille INPUT in.poiseuille
    VARS N 20 visc full bnd adami ${_rv} NPS 1
    CHECK ${SPHDEM_PYTHON} ${_ex}/poiseuille/check_profile.py profile.dat --flow poiseuille
          --dt 2.5e-4 --tol 0.01
    LABELS rheology)
  add_test(NAME deck.poiseuille_${_rem}.unchanged
    COMMAND ${SPHDEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/compare_dumps.py --rtol 1e-6 --cols vx
            ${CMAKE_BINARY_DIR}/decks/poiseuille_adami_full_N20_np1/final.dump
            ${CMAKE_BINARY_DIR}/decks/poiseuille_${_rem}_np1/final.dump)
  set_tests_properties(deck.poiseuille_${_rem}.unchanged PROPERTIES LABELS "deck;rheology"
    FIXTURES_REQUIRED "poiseuille_adami_full_N20_np1;poiseuille_${_rem}_np1")
endforeach()

# Bingham (powerlaw 1 with yield tau_y m; Herschel-Bulkley for n != 1): tau_y = 0.3 of the wall
# stress, Papanastasiou m = 2000 s, mu_max = 10 mu_ref (the unyielded core, 30% of the channel,
# at the bound), twice the step (checked against the derived limit at rest, where every particle
# is at mu_max). Measured 1.39% (N = 20) and 0.42% (N = 40), order 1.72; the power law's 1% at
# N = 40 is asserted, and the order
sphdem_deck_test(NAME bingham_poiseuille_N20 DIR examples/rheology INPUT in.powerlaw_poiseuille
  VARS n 1 tauy 0.3 mumax 10 N 20 dtfac 2 NPS 1 2 COMPARE final.dump
  CHECK ${SPHDEM_PYTHON} ${_ex}/rheology/check_powerlaw.py profile.dat --n 1 --tauy 0.3
        --mumax 10 --steady 2e-4
  LABELS rheology)
sphdem_deck_test(NAME bingham_poiseuille_N40 DIR examples/rheology INPUT in.powerlaw_poiseuille
  VARS n 1 tauy 0.3 mumax 10 N 40 dtfac 2 NPS 1
  CHECK ${SPHDEM_PYTHON} ${_ex}/rheology/check_powerlaw.py profile.dat --n 1 --tauy 0.3
        --mumax 10 --tol 0.01 --steady 2e-4
        --coarse ${CMAKE_BINARY_DIR}/decks/bingham_poiseuille_N20_np1/profile.dat 20
        --min-order 1.0
  LABELS rheology)
set_tests_properties(deck.bingham_poiseuille_N40.np1.check PROPERTIES
  FIXTURES_REQUIRED "bingham_poiseuille_N20_np1;bingham_poiseuille_N40_np1")

# Tensile control (tensile_control yes, the difference form of the pressure gradient in tension,
# with density_diffusion 0.1, as delta+-SPH combines them): robust where the artificial stress is
# not, a square lattice with a 0.15 dx disordered start (measured 0 pairs, velocity error 0.81%;
# the artificial stress 26-32% there, nothing 170 pairs), on 1 and 2 ranks
sphdem_deck_test(NAME tensile_patch_control DIR examples/rheology INPUT in.tensile_patch
  VARS eps 0 tic yes ddiff 0.1 lat sq disorder 0.15 NPS 1 2
  CHECK ${SPHDEM_PYTHON} ${_ex}/rheology/check_tensile.py final.dump --max-pairs 0 --max-verr 0.02
  LABELS rheology)
