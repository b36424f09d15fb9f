# Example decks run as tests through build/lmp on 1 and 2 MPI ranks (sphdem_deck_test in
# CMakeLists.txt). Every check compares with an independent reference (MODEL.md sec. 5); the
# tolerances are the issue's targets, and the closing notes give the measured values.
set(_ex ${CMAKE_SOURCE_DIR}/examples)

# Taylor-Green vortex: KE decay rate within 2% of 4 nu k^2 at 64 particles per period
foreach(visc full morris)
  sphdem_deck_test(NAME taylor_green_${visc} DIR examples/taylor_green INPUT in.taylor_green
    VARS N 64 visc ${visc} COMPARE final.dump
    CHECK ${SPHDEM_PYTHON} ${_ex}/taylor_green/check_decay.py ke.dat --nu 1e-6 --L 1e-3 --tol 0.02
    LABELS sph)
endforeach()
# the same with the adaptive step (fix sph/predcorr limits derived adapt 10 0.9): from step 10 at
# 0.9 of the derived limit, 2.3 times the deck's step; the decay rate from the run's own time
# column stays within 2% (time is the sum of the steps), on 1 and 2 ranks alike
sphdem_deck_test(NAME taylor_green_adapt DIR examples/taylor_green INPUT in.taylor_green
  VARS N 64 visc full adapt 0.9 COMPARE final.dump
  CHECK ${SPHDEM_PYTHON} ${_ex}/taylor_green/check_decay.py ke.dat --nu 1e-6 --L 1e-3 --tol 0.02
        --step-change 2.0
  LABELS sph)
# 3D (issue 20): the decaying ABC flow in a periodic cube (in.abc_3d, an exact solution at any Re,
# every velocity component varying along its own axis): KE decay rate against 2 nu k^2. Measured
# 1.69% at N = 16 and 0.70% at N = 24 (second order: 1.69% / 2.25 = 0.75%), 0.35% at N = 32 (not a
# test: 13 s); the bounds are 1.5 and 1.4 times the measured values, 1 and 2 ranks alike
foreach(N 16 24)
  if(N EQUAL 16)
    set(_tol 0.025)
  else()
    set(_tol 0.01)
  endif()
  sphdem_deck_test(NAME abc_3d_N${N} DIR examples/taylor_green INPUT in.abc_3d
    VARS N ${N} COMPARE final.dump
    CHECK ${SPHDEM_PYTHON} ${_ex}/taylor_green/check_decay.py ke.dat --nu 1e-6 --L 1e-3
          --rate-factor 2 --tol ${_tol}
    LABELS sph 3d)
endforeach()
# 3D (issue 20): the fluid's viscous stress in a periodic cube under fix deform (in.deform_3d),
# plane strain (4 mu erate) and axisymmetric extension (3 mu erate), from the virial and from the
# SPH strain rate: within 0.15% with the paper's kernel (the cubic lattice's moment, 1.0e-3, at
# every N; bound 0.5%), within 1.1e-5 with gradient_correction mean (bound 1e-4)
foreach(m plane axi)
  sphdem_deck_test(NAME deform_3d_${m} DIR examples/pure_shear INPUT in.deform_3d
    VARS mode ${m} NPS 1
    CHECK ${SPHDEM_PYTHON} ${_ex}/pure_shear/check_deform_3d.py . --tol 0.005
    LABELS sph 3d)
  sphdem_deck_test(NAME deform_3d_${m}_gc DIR examples/pure_shear INPUT in.deform_3d
    VARS mode ${m} gc mean NPS 1
    CHECK ${SPHDEM_PYTHON} ${_ex}/pure_shear/check_deform_3d.py . --tol 1e-4
    LABELS sph 3d)
endforeach()
# the arrangement metric (arrangement.py): zero on the lattice (its kernel moment is m0 I), growing
# with the deck's disorder f
add_test(NAME deck.taylor_green.arrangement
         COMMAND ${SPHDEM_PYTHON} ${_ex}/taylor_green/arrangement.py --synthetic --n 24 --check)
set_tests_properties(deck.taylor_green.arrangement PROPERTIES LABELS "python;sph")

# Poiseuille and Couette from rest against their series solutions: with the extrapolated
# (Adami) walls the L2 error stays within 1% at all output times at N = 20 and N = 40.
foreach(flow poiseuille couette)
  foreach(visc full morris)
    foreach(N 20 40)
      sphdem_deck_test(NAME ${flow}_adami_${visc}_N${N} DIR examples/${flow} INPUT in.${flow}
        VARS N ${N} visc ${visc} bnd adami
        NPS 1 2 COMPARE final.dump
        CHECK ${SPHDEM_PYTHON} ${_ex}/poiseuille/check_profile.py profile.dat --flow ${flow}
              --dt "$<IF:$<EQUAL:${N},20>,2.5e-4,6.25e-5>" --V0 2.5e-5 --tol 0.01
        LABELS sph)
    endforeach()
    # second order or better with the extrapolated walls
    add_test(NAME deck.${flow}_adami_${visc}.order
      COMMAND ${SPHDEM_PYTHON} ${_ex}/poiseuille/convergence.py
              ${CMAKE_BINARY_DIR}/decks/${flow}_adami_${visc}_N20_np1/profile.dat 20
              ${CMAKE_BINARY_DIR}/decks/${flow}_adami_${visc}_N40_np1/profile.dat 40
              --flow ${flow} --min-order 1.0)
    set_tests_properties(deck.${flow}_adami_${visc}.order PROPERTIES LABELS "deck;sph"
      FIXTURES_REQUIRED "${flow}_adami_${visc}_N20_np1;${flow}_adami_${visc}_N40_np1")
  endforeach()
  # the paper's walls (plain virtual particles at rest) converge at first order only
  # (MODEL.md sec. 1: error ~ 5/N); the test asserts that order, not an error level
  foreach(N 20 40)
    sphdem_deck_test(NAME ${flow}_paper_N${N} DIR examples/${flow} INPUT in.${flow}
      VARS N ${N} visc full bnd paper NPS 1 LABELS sph)
  endforeach()
  add_test(NAME deck.${flow}_paper.order
    COMMAND ${SPHDEM_PYTHON} ${_ex}/poiseuille/convergence.py
            ${CMAKE_BINARY_DIR}/decks/${flow}_paper_N20_np1/profile.dat 20
            ${CMAKE_BINARY_DIR}/decks/${flow}_paper_N40_np1/profile.dat 40
            --flow ${flow} --min-order 0.7 --max-order 1.4)
  set_tests_properties(deck.${flow}_paper.order PROPERTIES LABELS "deck;sph"
    FIXTURES_REQUIRED "${flow}_paper_N20_np1;${flow}_paper_N40_np1")
endforeach()

# The kernel's lattice-sum error (pair_style gradient_correction, issue 21): at the derived step
# (dtfac 2.3, t = 0.1 s, Morris viscosity, Adami walls) the paper's kernel gradient floors
# between N = 80 and 160 (error 2.8e-4 -> 2.5e-4, order 0.15: the viscosity of the square lattice
# is 8e-4 high at h = dx); with gradient_correction mean the error keeps converging (order 1.5)
# to 1.33e-4 at N = 160, below RHEO interface/reconstruct's 1.6e-4 at N = 80
foreach(gc none mean)
  foreach(N 80 160)
    if(gc STREQUAL "mean" AND N EQUAL 80)
      set(_nps 1 2)
      set(_cmp COMPARE final.dump COMPARE_COLS x,y,vx,c_pa)
    else()
      set(_nps 1)
      set(_cmp)
    endif()
    sphdem_deck_test(NAME poiseuille_gc_${gc}_N${N} DIR examples/poiseuille INPUT in.poiseuille
      VARS N ${N} visc morris bnd adami dtfac 2.3 tend 0.1 gc ${gc} NPS ${_nps} ${_cmp}
      LABELS sph)
  endforeach()
endforeach()
add_test(NAME deck.poiseuille_gc_mean.order
  COMMAND ${SPHDEM_PYTHON} ${_ex}/poiseuille/convergence.py
          ${CMAKE_BINARY_DIR}/decks/poiseuille_gc_mean_N80_np1/final.dump 80
          ${CMAKE_BINARY_DIR}/decks/poiseuille_gc_mean_N160_np1/final.dump 160
          --flow poiseuille --dtfac 2.3 --min-order 1.2 --max-fine-error 1.6e-4)
add_test(NAME deck.poiseuille_gc_none.floor
  COMMAND ${SPHDEM_PYTHON} ${_ex}/poiseuille/convergence.py
          ${CMAKE_BINARY_DIR}/decks/poiseuille_gc_none_N80_np1/final.dump 80
          ${CMAKE_BINARY_DIR}/decks/poiseuille_gc_none_N160_np1/final.dump 160
          --flow poiseuille --dtfac 2.3 --max-order 0.5)
foreach(gc none mean)
  set(_t deck.poiseuille_gc_mean.order)
  if(gc STREQUAL "none")
    set(_t deck.poiseuille_gc_none.floor)
  endif()
  set_tests_properties(${_t} PROPERTIES LABELS "deck;sph"
    FIXTURES_REQUIRED "poiseuille_gc_${gc}_N80_np1;poiseuille_gc_${gc}_N160_np1")
endforeach()

# 3D (issue 20): Hagen-Poiseuille start-up in a round pipe with Adami walls on the curved boundary
# (in.pipe_3d, fluid and walls on concentric rings) against the Bessel series: L2 error of the
# axial velocity 1.07% at N = 16 and 0.49% at N = 24 (order 1.95; 2.07 up to N = 48, README); the
# bounds are 1.5 times the measured errors and order 1.7
foreach(N 16 24)
  if(N EQUAL 16)
    set(_nps 1 2)
    set(_cmp COMPARE final.dump COMPARE_COLS x,y,z,vz)
    set(_chk --tol 0.016)
  else()
    set(_nps 1)
    set(_cmp)
    set(_chk --tol 0.0075 --coarse ${CMAKE_BINARY_DIR}/decks/pipe_3d_N16_np1/final.dump 16
             --min-order 1.7)
  endif()
  sphdem_deck_test(NAME pipe_3d_N${N} DIR examples/poiseuille INPUT in.pipe_3d VARS N ${N}
    NPS ${_nps} ${_cmp}
    CHECK ${SPHDEM_PYTHON} ${_ex}/poiseuille/check_pipe.py final.dump ${N} ${_chk}
    LABELS sph 3d)
endforeach()
set_tests_properties(deck.pipe_3d_N24.np1.check PROPERTIES FIXTURES_REQUIRED
  "pipe_3d_N24_np1;pipe_3d_N16_np1")

# Hydrostatic column: interior -dp/dy, wall pressure and extrapolated bottom pressure each
# within 2% of rho0 g (H), with extrapolated walls. (The paper's walls with repulsion hold the
# column too, but their near-wall motion is chaotic: 1 and 2 ranks differ by 3% in the
# time-averaged pressures; see the issue notes.)
foreach(bnd adami)
  sphdem_deck_test(NAME hydrostatic_${bnd} DIR examples/hydrostatic INPUT in.hydrostatic
    VARS N 20 bnd ${bnd} COMPARE pressure.dump
    CHECK ${SPHDEM_PYTHON} ${_ex}/hydrostatic/check_hydrostatic.py pressure.dump pwall.dat
          --H 1e-3 --N 20 --tol 0.02
    LABELS sph)
endforeach()

# fix sph/predcorr beside fix nve in one run: the Couette lid integrated by fix nve
sphdem_deck_test(NAME couette_lid_nve DIR examples/couette INPUT in.couette
  VARS N 20 lid nve NPS 1
  CHECK ${SPHDEM_PYTHON} ${_ex}/poiseuille/check_profile.py profile.dat --flow couette
        --dt 2.5e-4 --V0 2.5e-5 --tol 0.01
  LABELS sph)

# --- DEM -------------------------------------------------------------------------------------
# triangular lattice in uniaxial stress between walls: E_2D = 2K/sqrt(3) and nu = 1/3 within 1%
sphdem_deck_test(NAME lattice_elastic DIR examples/lattice_elastic INPUT in.lattice_elastic
  CHECK ${SPHDEM_PYTHON} ${_ex}/lattice_elastic/check_elastic.py elastic.dat --tol 0.01
  LABELS dem)
# 3D (issue 20): the bonded fcc lattice under homogeneous strain (in.fcc_3d): C11, C12, C44 on the
# cubic axes and C'11, C'12, C'66 on [111] axes against 2K/a, K/a and their rotations, each from
# the virial and from the bond energy; measured within 1.6e-10, bound 1e-6 (the strain is 1e-5, so
# the nonlinear terms are 1e-10); 1 and 2 ranks
foreach(o 100 111)
  foreach(m uniaxial shear)
    sphdem_deck_test(NAME fcc_3d_${o}_${m} DIR examples/lattice_elastic INPUT in.fcc_3d
      VARS orient ${o} mode ${m}
      CHECK ${SPHDEM_PYTHON} ${_ex}/lattice_elastic/check_fcc.py . --tol 1e-6
      LABELS dem 3d)
  endforeach()
endforeach()
# P-wave speed of the lattice within 3%
sphdem_deck_test(NAME lattice_pwave DIR examples/lattice_pwave INPUT in.lattice_pwave NPS 1
  CHECK ${SPHDEM_PYTHON} ${_ex}/lattice_pwave/check_pwave.py mode.dat pwave_theory.dat --tol 0.03
  LABELS dem)
# force-controlled walls: constant and variable targets reached within 1% and held
# (compared on positions: at the held equilibrium the velocities are round-off noise)
sphdem_deck_test(NAME wall_servo DIR examples/wall_servo INPUT in.wall_servo COMPARE final.dump
  COMPARE_COLS x,y
  CHECK ${SPHDEM_PYTHON} ${_ex}/wall_servo/check_servo.py servo.dat --F0 5.0 --tol 0.01
  LABELS dem)
# a packing pulled to failure breaks the same bonds at the same steps on 1, 2 and 4 ranks,
# with newton on and off
set(_tension_vars nx 20 ny 10 v 5e-3 tramp 2e-3 tend 0.016)
sphdem_deck_test(NAME tension_newton_on DIR examples/lattice_tension INPUT in.lattice_tension
  VARS ${_tension_vars} newton on NPS 1 2 4 LABELS "dem;mpi")
sphdem_deck_test(NAME tension_newton_off DIR examples/lattice_tension INPUT in.lattice_tension
  VARS ${_tension_vars} newton off NPS 1 2 4 LABELS "dem;mpi")
set(_bf)
set(_fx)
foreach(nw on off)
  foreach(np 1 2 4)
    list(APPEND _bf ${CMAKE_BINARY_DIR}/decks/tension_newton_${nw}_np${np}/breaks.dat)
    list(APPEND _fx tension_newton_${nw}_np${np})
  endforeach()
endforeach()
add_test(NAME deck.tension.breaks_agree COMMAND ${SPHDEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/compare_breaks.py --min-breaks 20 ${_bf})
set_tests_properties(deck.tension.breaks_agree PROPERTIES FIXTURES_REQUIRED "${_fx}" LABELS "deck;dem;mpi")

# --- SPH-DEM coupling --------------------------------------------------------------------------
# Couette flow between walls of DEM particles (SPH-type coupling): within 2% at N = 20 at all
# output times (start-up included), on 1 and 2 ranks, and with newton off
foreach(nw on off)
  sphdem_deck_test(NAME couette_dem_newton_${nw} DIR examples/couette_dem INPUT in.couette_dem
    VARS N 20 bnd adami newton ${nw} COMPARE final.dump ALLOW_WARNINGS
    CHECK ${SPHDEM_PYTHON} ${_ex}/poiseuille/check_profile.py profile.dat --flow couette
          --dt 2.5e-4 --V0 2.5e-5 --tol 0.02
    LABELS coupled)
endforeach()
add_test(NAME deck.couette_dem.newton_agree COMMAND ${SPHDEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/compare_dumps.py --rtol 1e-10
  ${CMAKE_BINARY_DIR}/decks/couette_dem_newton_on_np1/final.dump ${CMAKE_BINARY_DIR}/decks/couette_dem_newton_off_np1/final.dump)
set_tests_properties(deck.couette_dem.newton_agree PROPERTIES LABELS "deck;coupled"
  FIXTURES_REQUIRED "couette_dem_newton_on_np1;couette_dem_newton_off_np1")

# Pure shear (KAU13 sec. 3): the CI subset, 2 viscosities x 3 differential stresses at N = 20;
# recovered viscosity within 5%, slope/mu spread < 3% across mu, R^2 > 0.99 (sweep.py --check)
add_test(NAME deck.pure_shear.ci_grid
  COMMAND ${SPHDEM_PYTHON} ${_ex}/pure_shear/sweep.py --grid ci --N 20 --jobs 2
          --lmp ${CMAKE_BINARY_DIR}/lmp --out ${CMAKE_BINARY_DIR}/decks/pure_shear_ci --check)
set_tests_properties(deck.pure_shear.ci_grid PROPERTIES LABELS "deck;coupled;pure_shear"
  ENVIRONMENT "${SPHDEM_TEST_ENV}" PROCESSORS 2 TIMEOUT 900)

# Pure shear measured inside the fluid (issue 22): N = 40, mu 750, sigma_diff 150, the default
# (rows) frame. The walls' mu_rec, the walls' stress over the interior velocity gradient and the
# interior virial stress over the interior gradient all within 1% of mu, on 1 and 2 ranks
# (measured -0.70%, 0.00%, +0.12%; KAU13's frame gives +9.9% for the second at N = 24)
sphdem_deck_test(NAME pure_shear_interior DIR examples/pure_shear INPUT in.pure_shear
  VARS mu 750 sdiff 150 N 40 fields 10 ALLOW_WARNINGS
  CHECK ${SPHDEM_PYTHON} ${_ex}/pure_shear/analyse.py ps_history.dat --mu 750 --fields --tol 0.01
  LABELS "coupled;pure_shear;interface")

# Viscous circular inclusion in pure shear (issue 22; Schmid & Podladchikov 2003): the analytic
# solution verified numerically, a disk 10 times stiffer than its matrix (R = 10 dx, interface
# onesided) and a soft one (0.1, the paper's form), each on 1 and 2 ranks: strain rate inside
# within 3% of 2 mu_m/(mu_m+mu_i) e, L2 errors of velocity and pressure within 5% and 15%
add_test(NAME deck.inclusion.analytic COMMAND ${SPHDEM_PYTHON} ${_ex}/inclusion/analytic.py --check)
set_tests_properties(deck.inclusion.analytic PROPERTIES LABELS "deck;interface")
sphdem_deck_test(NAME inclusion_viscous DIR examples/inclusion INPUT in.viscous_inclusion
  VARS Rdx 10 ratio 10 iface onesided
  CHECK ${SPHDEM_PYTHON} ${_ex}/inclusion/check_inclusion.py . --tol-rate 0.03 --tol-v 0.05 --tol-p 0.15
  LABELS "sph;interface")
sphdem_deck_test(NAME inclusion_soft_plain DIR examples/inclusion INPUT in.viscous_inclusion
  VARS Rdx 10 ratio 0.1 iface plain
  CHECK ${SPHDEM_PYTHON} ${_ex}/inclusion/check_inclusion.py . --tol-rate 0.03 --tol-v 0.05 --tol-p 0.15
  LABELS "sph;interface")

# Rigid inclusion (issue 22): a bonded DEM disk, R = 10 dx. Pure shear (SPH-type, extrapolated
# boundary): the disk does not deform (below 1% of e), the matrix fields within 5% (v) and 15% (p),
# the surface pressure amplitude within 10% of 4 mu_m e. Simple shear: the free disk rotates at
# Jeffery's gdot/2 within 2% with SPH-type coupling and the mirror about the disk's own motion
# (motion linear; measured 0.25%) and with DEM-type coupling and the ESyS dashpot A = 3 mu_m
# (measured 0.06%; its fields within 5% and 15%, measured 4.1% and 8.9%)
sphdem_deck_test(NAME inclusion_rigid_pure DIR examples/inclusion INPUT in.rigid_inclusion
  VARS Rdx 10 flow pure coupling sph bnd adami ALLOW_WARNINGS
  CHECK ${SPHDEM_PYTHON} ${_ex}/inclusion/check_inclusion.py . --tol-rigid 0.01 --tol-v 0.05 --tol-p 0.15 --tol-amp 0.1
  LABELS "coupled;interface")
sphdem_deck_test(NAME inclusion_rigid_rotation DIR examples/inclusion INPUT in.rigid_inclusion
  VARS Rdx 10 flow simple coupling sph bnd linear ALLOW_WARNINGS
  CHECK ${SPHDEM_PYTHON} ${_ex}/inclusion/check_inclusion.py . --tol-rate 0.02 --tol-v 0.05 --tol-p 0.15 --tol-amp 0.1
  LABELS "coupled;interface")
sphdem_deck_test(NAME inclusion_rigid_rotation_dem DIR examples/inclusion INPUT in.rigid_inclusion
  VARS Rdx 10 flow simple coupling dem cdamp damp cdval 3000 ALLOW_WARNINGS
  CHECK ${SPHDEM_PYTHON} ${_ex}/inclusion/check_inclusion.py . --tol-rate 0.02 --tol-v 0.05 --tol-p 0.15 --tol-amp 0.1
  LABELS "coupled;interface")
# the disk as one LAMMPS rigid body (fix rigid, no bonds; pure shear, SPH-type, motion linear): the
# forces on its particles are the fluid's alone, and their cos 2theta / sin 2theta modes are the
# traction sigma.n = 4 mu_m e (cos 2theta, -sin 2theta) within 10% (measured 5.8% and 4.1% low and
# high); the disk stays rigid and the fields as with bonds
sphdem_deck_test(NAME inclusion_rigid_body DIR examples/inclusion INPUT in.rigid_inclusion
  VARS Rdx 10 flow pure coupling sph bnd linear body rigid ALLOW_WARNINGS
  CHECK ${SPHDEM_PYTHON} ${_ex}/inclusion/check_inclusion.py . --tol-rigid 0.01 --tol-v 0.05 --tol-p 0.15 --tol-amp 0.1 --tol-traction 0.1
  LABELS "coupled;interface")

# A bonded DEM disk settling through the fluid (issue 22): periodic square array, R = 4 dx, the
# extrapolated boundary with density diffusion 0.1, Re 0.005 (Stokes), one diffusion time: the
# terminal speed within 5% of the array's with the factor (1 - phi)^-2 of the deck's header
# (measured +1.6%), steady to 1% (0.03%), no fluid particle inside the disk, density error below
# 1% (0.14%). Longer runs drift (README, "The reference"): not covered here
sphdem_deck_test(NAME settling DIR examples/settling INPUT in.settling
  VARS Rdx 4 bnd adami ddiff 0.1 tvisc 1 ALLOW_WARNINGS
  CHECK ${SPHDEM_PYTHON} ${_ex}/settling/check_settling.py . --tol-u 0.05 --tol-steady 0.01 --tol-rho 0.01
  LABELS "coupled;interface")
# the same disk as one LAMMPS rigid body (fix rigid, RIGID package; no bonds): the coupled style's
# forces on its particles move it (measured U/U_ref 1.016, steady to 0.03%, density error 0.14%)
sphdem_deck_test(NAME settling_rigid DIR examples/settling INPUT in.settling
  VARS Rdx 4 bnd adami ddiff 0.1 body rigid tvisc 1 ALLOW_WARNINGS
  CHECK ${SPHDEM_PYTHON} ${_ex}/settling/check_settling.py . --tol-u 0.05 --tol-steady 0.01 --tol-rho 0.01
  LABELS "coupled;interface")
# the reference itself: the same disk in cells of L = 5, 8 and 12 R (area fraction 0.13 to 0.023)
# must give the same U/U_ref (spread within 3%; measured +2.6%, +1.6%, +1.2%). Without the factor
# (1 - phi)^-2 the same runs spread by 30% (+35%, +13%, +6%)
set(_settling_cells)
foreach(lf 5 8 12)
  sphdem_deck_test(NAME settling_L${lf} DIR examples/settling INPUT in.settling
    VARS Rdx 4 bnd adami ddiff 0.1 body rigid tvisc 1 Lfac ${lf} NPS 1 ALLOW_WARNINGS
    LABELS "coupled;interface")
  list(APPEND _settling_cells "${CMAKE_BINARY_DIR}/decks/settling_L${lf}_np1")
endforeach()
add_test(NAME deck.settling.reference_L
  COMMAND ${SPHDEM_PYTHON} ${_ex}/settling/check_settling.py ${_settling_cells} --tol-u 0.05
          --tol-spread 0.03)
set_tests_properties(deck.settling.reference_L PROPERTIES
  FIXTURES_REQUIRED "settling_L5_np1;settling_L8_np1;settling_L12_np1" LABELS "deck;coupled;interface")

# 3D (issue 20): a DEM sphere (one rigid body) settling in a periodic simple cubic array, R = 4 dx,
# L = 5 R, Re 0.005: SPH-type coupling (Adami) within 5% of the array's terminal speed (measured
# +2.7%; +1.1% at R = 5 dx, README), on 1 and 2 ranks; DEM-type coupling at R = 3 dx (measured
# -1.2%)
sphdem_deck_test(NAME settling_3d DIR examples/settling INPUT in.settling_3d
  VARS Rdx 4 ALLOW_WARNINGS
  CHECK ${SPHDEM_PYTHON} ${_ex}/settling/check_settling.py . --tol-u 0.05 --tol-steady 0.01 --tol-rho 0.01
  LABELS "coupled;interface;3d")
sphdem_deck_test(NAME settling_3d_dem DIR examples/settling INPUT in.settling_3d
  VARS Rdx 3 coupling dem NPS 1 ALLOW_WARNINGS
  CHECK ${SPHDEM_PYTHON} ${_ex}/settling/check_settling.py . --tol-u 0.05 --tol-steady 0.01 --tol-rho 0.01
  LABELS "coupled;interface;3d")

# a fluid column on a bonded DEM plate (DEM-type coupling): no penetration, the wall carries
# plate + fluid within 1%, interior pressure gradient within 3% of rho0 g
sphdem_deck_test(NAME column_on_plate DIR examples/column_on_plate INPUT in.column_on_plate
  ALLOW_WARNINGS
  CHECK ${SPHDEM_PYTHON} ${_ex}/column_on_plate/check_column.py column.dat pressure.dump
        --tol-load 0.01 --tol-p 0.03
  LABELS coupled)

# the packing generator for issue 6: jammed and relaxed (isostatic coordination, balanced walls)
sphdem_deck_test(NAME packing DIR examples/packing INPUT in.packing NPS 1
  CHECK ${SPHDEM_PYTHON} ${_ex}/packing/check_packing.py packing_stats.dat
  LABELS dem)

# the 3D packing generator (issue 20): spheres jammed and relaxed, coordination within 10% of the
# isostatic 6 (measured 6.27, seed 2013; 6.43 and 6.49 for seeds 1 and 2), walls balanced
sphdem_deck_test(NAME packing_3d DIR examples/packing INPUT in.packing_3d NPS 1
  CHECK ${SPHDEM_PYTHON} ${_ex}/packing/check_packing.py packing3d_stats.dat --dim 3
  LABELS dem 3d)

# ... and its bonded packing under a static uniaxial stretch (in.calibrate_3d): 0 < E < the affine
# estimate Z phi K/(2 pi d), 0 < nu < 1/2, the held strips in balance (measured E/E_aff 0.437,
# nu 0.385)
sphdem_deck_test(NAME calibrate_3d DIR examples/packing INPUT in.calibrate_3d NPS 1
  VARS data ${CMAKE_BINARY_DIR}/decks/packing_3d_np1/packing3d.data
  CHECK ${SPHDEM_PYTHON} ${_ex}/packing/check_calib3d.py . --check
  LABELS dem 3d)
set_tests_properties(deck.calibrate_3d.np1 PROPERTIES FIXTURES_REQUIRED packing_3d_np1)

# the packings the application decks read as data (issue 17): jammed (z >= 4 among the interior
# non-rattlers), relaxed (net force rms < 5% of the mean contact force), at rest; and the check
# itself on synthetic packings with known verdicts
file(GLOB _packings ${_ex}/packing/data/*.data.gz)
add_test(NAME deck.packing.data COMMAND ${SPHDEM_PYTHON} ${_ex}/packing/check_data.py ${_packings})
set_tests_properties(deck.packing.data PROPERTIES LABELS "deck;dem;reproducibility")
add_test(NAME deck.packing.check_data COMMAND ${SPHDEM_PYTHON} ${_ex}/packing/test_check_data.py)
set_tests_properties(deck.packing.check_data PROPERTIES LABELS "python;dem")

# 3D boudinage (issue 20, in.boudinage3d: a bonded sphere layer in the SPH matrix, six servo
# walls), mu 0.5, to eps_zz 0.15, one rank: the lateral walls follow their servo law, biaxial
# extension stays symmetric and the uniaxial mode's y walls stay put, the column keeps its
# volume within 5%, and the layer's damage lies in bands across x only (uniaxial: one set of
# necks) or across x and y (biaxial: two orthogonal sets), significance > 1 against the damage
# shuffled among the spheres (README); and the band analysis on synthetic layers
foreach(m uniaxial biaxial)
  sphdem_deck_test(NAME boudinage3d_${m} DIR examples/boudinage3d INPUT in.boudinage3d NPS 1
    VARS mode ${m} mu 0.5 strain 0.15 ALLOW_WARNINGS
    CHECK ${SPHDEM_PYTHON} ${_ex}/boudinage3d/check_boudinage3d.py . --mode ${m} --bands
    LABELS coupled 3d)
endforeach()
add_test(NAME deck.boudinage3d.analyse COMMAND ${SPHDEM_PYTHON} ${_ex}/boudinage3d/test_analyse.py)
set_tests_properties(deck.boudinage3d.analyse PROPERTIES LABELS "python;3d")

# 3D pure shear between servo walls (issue 20, in.pure_shear_3d, frame of DEM planes, creep
# loads): mu from the walls (KAU13's method) within the issue's 5%, and from inside the fluid
# (velocity gradient and virial stress of the central block) within 1%, plane strain (4 mu rate)
# and axisymmetric extension (3 mu rate); N = 10; measured -1.2% / +0.02% (plane) and -4.0% /
# -0.13% (axi); the same final state on 1 and 2 ranks (reproducible yes)
foreach(m plane axi)
  sphdem_deck_test(NAME pure_shear_3d_${m} DIR examples/pure_shear INPUT in.pure_shear_3d
    VARS mode ${m} repro yes ALLOW_WARNINGS
    CHECK ${SPHDEM_PYTHON} ${_ex}/pure_shear/check_pure_shear_3d.py . --tol 0.05 --tol-int 0.01
    COMPARE ps3_final.dump
    LABELS coupled 3d)
endforeach()
