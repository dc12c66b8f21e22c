# Tests of the application rc_fdem: command line, bad input, output folder
# handling, regression against reference outputs, determinism over thread counts.
# Included from tests/CMakeLists.txt with include(app_tests.cmake); see
# tests/README.md. Every test is a cmake -P driver script in tests/scripts/ that
# runs $<TARGET_FILE:rc_fdem> in its own scratch folder
# <build>/tests/app_tests/<test name>, so the tests can run in parallel (ctest -j).
#
# Labels: cli, io, elastic, determinism, fracture, rebar (ctest -L <label>).

set(RC_APP_SCRIPTS ${CMAKE_CURRENT_LIST_DIR}/scripts)
set(RC_APP_SCENES ${CMAKE_CURRENT_LIST_DIR}/scenes)
set(RC_APP_BAD ${RC_APP_SCENES}/bad_input)
set(RC_APP_WORK ${CMAKE_CURRENT_BINARY_DIR}/app_tests)

find_program(NUMDIFF_EXECUTABLE numdiff)
if(NOT NUMDIFF_EXECUTABLE)
  message(STATUS "numdiff not found: the 'elastic' regression tests will be skipped "
                 "(apt-get install numdiff)")
  set(NUMDIFF_EXECUTABLE "")
endif()

# rc_app_test(NAME LABEL SCRIPT [-Dvar=value ...]): test app.NAME running
# tests/scripts/SCRIPT with RC_FDEM and WORK_DIR set.
function(rc_app_test name label script)
  add_test(NAME app.${name}
           COMMAND ${CMAKE_COMMAND} -DRC_FDEM=$<TARGET_FILE:rc_fdem>
                   -DWORK_DIR=${RC_APP_WORK}/${name} ${ARGN}
                   -P ${RC_APP_SCRIPTS}/${script})
  # PASSIVE: threads that wait for work sleep instead of spinning. Results do not
  # depend on it; without it a multi-threaded run on a busy machine (a parallel
  # build, ctest -j) can take ten times longer.
  set_tests_properties(app.${name} PROPERTIES LABELS "${label}" TIMEOUT 120
                       ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
endfunction()

# Writes `destination` from the scene fragment `source` with every bar line on its own nodes
# ('Bond model = bond-slip'; the embedded bars' strain probes left out), so that a bonded
# test scene is its embedded one and the two cannot drift apart. Rewritten when the source
# changes.
function(rc_write_bonded_bars_scene source destination)
  file(READ ${source} text)
  foreach(line bottom top stirrups)
    string(REPLACE "subsection Bar ${line}\n" "subsection Bar ${line}\n  set Bond model   = bond-slip\n"
           text "${text}")
  endforeach()
  string(REGEX REPLACE "  set Strain probe = [^\n]*\n" "" text "${text}")
  file(WRITE ${destination} "${text}")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${source})
endfunction()

# rc_app_refused(NAME LABEL STATUS SCENE ARGS REGEX [REGEX_2 [REGEX_3]]): the run
# must be refused with exit STATUS, stderr matching every REGEX, and nothing
# written (tests/scripts/expect_failure.cmake). SCENE: a file in
# tests/scenes/bad_input or ""; ARGS: '|'-separated, @SCENE@ = the scene, "" = the
# scene alone.
function(rc_app_refused name label status scene args regex)
  set(extra "")
  if(NOT scene STREQUAL "")
    list(APPEND extra -DSCENE=${RC_APP_BAD}/${scene})
  endif()
  if(NOT args STREQUAL "")
    list(APPEND extra "-DARGS=${args}")
  endif()
  set(n 2)
  foreach(more ${ARGN})
    list(APPEND extra "-DEXPECT_REGEX_${n}=${more}")
    math(EXPR n "${n} + 1")
  endforeach()
  rc_app_test(${name} ${label} expect_failure.cmake -DEXPECT_STATUS=${status}
              "-DEXPECT_REGEX=${regex}" ${extra})
endfunction()

# ------------------------------------------------------------------ cli
rc_app_test(cli.help cli check_cli.cmake -DMODE=help)
rc_app_test(cli.version cli check_cli.cmake -DMODE=version)
rc_app_test(cli.print_parameters cli check_cli.cmake -DMODE=print_parameters)
rc_app_test(cli.validate cli check_cli.cmake -DMODE=validate -DSCENE=${RC_APP_BAD}/valid.prm
            [[-DEXPECT_REGEX=is valid: 16 triangles, 18 joints, dt = 1\.11[0-9]*e-06 s, dt / dt_critical = 0\.5]])
# the shipped Toronto scenes stay valid scenes (bodies on the Gmsh meshes of parameters/meshes, bars, contact)
rc_app_test(cli.validate_ss2a cli check_cli.cmake -DMODE=validate
            -DSCENE=${CMAKE_CURRENT_LIST_DIR}/../parameters/ss2a.prm
            [[-DEXPECT_REGEX=is valid: 8772 triangles, 12897 joints,]])
rc_app_test(cli.validate_ss1a cli check_cli.cmake -DMODE=validate
            -DSCENE=${CMAKE_CURRENT_LIST_DIR}/../parameters/ss1a.prm
            [[-DEXPECT_REGEX=is valid: 8772 triangles, 12897 joints,]])
rc_app_test(cli.validate_ss3a cli check_cli.cmake -DMODE=validate
            -DSCENE=${CMAKE_CURRENT_LIST_DIR}/../parameters/ss3a.prm
            [[-DEXPECT_REGEX=is valid: 8772 triangles, 12897 joints,]])
rc_app_test(cli.validate_touching cli check_cli.cmake -DMODE=validate -DSCENE=${RC_APP_BAD}/valid_touching.prm
            [[-DEXPECT_REGEX=is valid: 24 triangles,]])
rc_app_test(cli.validate_gmsh cli check_cli.cmake -DMODE=validate -DSCENE=${RC_APP_BAD}/valid_gmsh.prm
            [[-DEXPECT_REGEX=is valid: 4 triangles, 4 joints,]])

rc_app_refused(cli.unknown_option cli 2 valid.prm "--frobnicate|@SCENE@"
               [[^rc_fdem: error in command line: unknown option '--frobnicate'
usage: rc_fdem]])
rc_app_refused(cli.threads_zero cli 2 valid.prm "--threads|0|@SCENE@"
               [[^rc_fdem: error in command line, entry '--threads': '0' is not a thread count from 1 to 256
$]])
rc_app_refused(cli.threads_not_a_number cli 2 valid.prm "--threads|two|@SCENE@"
               [[entry '--threads': 'two' is not a thread count from 1 to 256]])
rc_app_refused(cli.threads_missing_value cli 2 valid.prm "@SCENE@|--threads"
               [[^rc_fdem: error in command line[^
]*'--threads']])
rc_app_refused(cli.no_scene_file cli 2 "" "--threads|2"
               [[^rc_fdem: error in command line: no scene file given
usage: rc_fdem]])
rc_app_refused(cli.two_scene_files cli 2 valid.prm "@SCENE@|@SCENE@"
               [[error in command line: more than one scene file given]])
rc_app_refused(cli.validate_bad_scene cli 1 out_of_range.prm "--validate|@SCENE@"
               [[Poisson's ratio]])

# ------------------------------------------------------------------ io: bad input
# One test per class of input error; each checks exit status 1, the one-line
# message (file, entry, what is wrong) and that no output folder was created.
rc_app_refused(io.unknown_entry io 1 unknown_entry.prm ""
               [[Line <19> of file <[^>]*unknown_entry\.prm>]]
               [[No entry with name <Youngs modulus> was declared in the current subsection]])
rc_app_refused(io.wrong_type io 1 wrong_type.prm ""
               [[Line <10> of file <[^>]*wrong_type\.prm>]]
               [[entry value +soon +for the entry named +End time +does not match the given pattern: +\[Double 0\.\.\.MAX_DOUBLE]])
rc_app_refused(io.out_of_range io 1 out_of_range.prm ""
               [[Line <20> of file <[^>]*out_of_range\.prm>]]
               [[entry value +0\.7 +for the entry named +Poisson's ratio +does not match the given pattern: +\[Double 0\.\.\.0\.4999]])
rc_app_refused(io.missing_scene_file io 1 "" "no_such_scene.prm"
               [[^rc_fdem: error in no_such_scene\.prm: cannot open the scene file \(no such readable file\)
$]])
rc_app_refused(io.gmsh_missing_file io 1 gmsh_missing_file.prm ""
               [[entry 'Body block/Mesh file': cannot open '[^']*/meshes/no_such_mesh\.msh'
$]])
rc_app_refused(io.gmsh_corrupt io 1 gmsh_corrupt.prm ""
               [[entry 'Body block/Mesh file': cannot read mesh '[^']*/meshes/corrupt\.msh': .*Gmsh]])
rc_app_refused(io.gmsh_quadrilateral io 1 gmsh_quadrilateral.prm ""
               [[entry 'Body block/Mesh file': mesh '[^']*/meshes/quad\.msh' has a cell that is not a triangle]])
rc_app_refused(io.gmsh_degenerate io 1 gmsh_degenerate.prm ""
               [[entry 'Body block/Mesh[^']*': .*triangle [0-9]+ \(vertices at \(0\.1 0\), \(0\.2 0\), \(0\.3 0\)\) is degenerate: its area is zero]])
rc_app_refused(io.gmsh_inverted io 1 gmsh_inverted.prm ""
               [[entry 'Body block/Mesh file \('[^']*inverted\.msh'\)': triangle [0-9]+ is inverted with respect to its neighbour [0-9]+ \(triangles counted from 0 in the order of the body's mesh; the mesh folds over itself at the edge between \(0 0\) and \(0\.2 0\)\)]])
rc_app_refused(io.empty_selector io 1 empty_selector.prm ""
               [[entry 'Constraint base/Selector': the box from \(5 5\) to \(6 6\) contains no node]])
rc_app_refused(io.unknown_material io 1 unknown_material.prm ""
               [[entry 'Body block/Material': 'steel' is not one of the materials listed in 'Materials']])
rc_app_refused(io.drop_weight_without_mass io 1 drop_weight_without_mass.prm ""
               [[entry 'Body block/Mass': a drop-weight needs its mass \(> 0 kg\)]])
rc_app_refused(io.unknown_body io 1 unknown_body.prm ""
               [[entry 'Constraint base/Body': 'slab' is not one of the bodies listed in 'Bodies']])
rc_app_refused(io.unknown_constraint io 1 unknown_constraint.prm ""
               [[entry 'Probe top/Constraint': 'support' is not one of the constraints listed in 'Constraints']])
rc_app_refused(io.time_step_too_large io 1 time_step_too_large.prm ""
               [[entry 'Time/Time step': dt = 0\.0001 s exceeds the critical time step dt_critical = [0-9.]+(e-[0-9]+)? s]])
rc_app_refused(io.duplicate_name io 1 duplicate_name.prm ""
               [[entry 'Bodies': the name 'block' is listed twice]])
rc_app_refused(io.fracture_energy_too_small io 1 fracture_energy_too_small.prm ""
               [[entry 'Material concrete/Fracture energy mode I': concrete joint: mode-I fracture energy G_f = 0\.5 J/m\^2 does not exceed the energy of the pre-peak branch]])
set_tests_properties(app.io.fracture_energy_too_small PROPERTIES LABELS "io;fracture")
rc_app_refused(io.interlock_without_aggregate_size io 1 interlock_without_aggregate_size.prm ""
               [[entry 'Material concrete/Aggregate size': must be positive when 'Aggregate interlock' is true]])
set_tests_properties(app.io.interlock_without_aggregate_size PROPERTIES LABELS "io;fracture")
rc_app_refused(io.bar_outside io 1 bar_outside.prm ""
               [[entry 'Bar main/Start point, End point': rebar 'main' leaves the concrete at \(0\.2, 0\.03\)]])
set_tests_properties(app.io.bar_outside PROPERTIES LABELS "io;rebar")
rc_app_refused(io.missing_upper_right_corner io 1 missing_upper_right_corner.prm ""
               [[entry 'Body block/Upper right corner': missing: a rectangle body needs its upper right corner]])
rc_app_refused(io.bar_in_plate io 1 bar_in_plate.prm ""
               [[entry 'Bar main/Start point, End point': rebar 'main' runs through body 'plate', which is not a deformable body]])
set_tests_properties(app.io.bar_in_plate PROPERTIES LABELS "io;rebar")
rc_app_refused(io.bar_on_face io 1 bar_on_face.prm ""
               [[entry 'Bar main/Start point, End point': rebar 'main' lies on a face of the concrete or has less cover than its radius \(0\.006 m\)]])
set_tests_properties(app.io.bar_on_face PROPERTIES LABELS "io;rebar")
rc_app_refused(io.bar_copies_coincide io 1 bar_copies_coincide.prm ""
               [[entry 'Bar main/Copy offset': the 3 copies of the line are 0 m apart, less than the bar diameter 0\.012 m]])
set_tests_properties(app.io.bar_copies_coincide PROPERTIES LABELS "io;rebar")
rc_app_refused(io.bar_probe_far io 1 bar_probe_far.prm ""
               [[entry 'Bar main/Strain probe': the point \(0\.1, 0\.08\) is 0\.05[0-9]* m from the nearest element of the bar]])
set_tests_properties(app.io.bar_probe_far PROPERTIES LABELS "io;rebar")
rc_app_refused(io.vtu_every_step io 1 vtu_every_step.prm ""
               [[entry 'Output/VTU interval': a VTU output every 1e-12 s .* writes [0-9]+ sets of files, more than 100000]])

# Values no scene can mean, and malformed expressions and meshes: exit 1 naming the
# entry, no stack trace (expect_failure.cmake: exactly one line on stderr).
rc_app_refused(io.initial_velocity_inf io 1 initial_velocity_inf.prm ""
               [[entry 'Body block/Initial velocity': 'inf; -8' is not two expressions of x, y separated by ';': .*Unexpected token "inf"]])
rc_app_refused(io.initial_velocity_syntax io 1 initial_velocity_syntax.prm ""
               [[entry 'Body block/Initial velocity': '0; -8\*' is not two expressions of x, y separated by ';': .*Unexpected end of expression]])
rc_app_refused(io.initial_velocity_not_finite io 1 initial_velocity_not_finite.prm ""
               [[entry 'Body block/Initial velocity': '1/x; 0' gives \([^)]*\) m/s at \(0 [-0-9.e]+\), which is not finite]])
rc_app_refused(io.initial_velocity_too_fast io 1 initial_velocity_too_fast.prm ""
               [[entry 'Body block/Initial velocity': '0; -8000' gives \(0, -8000\) m/s at \([^)]*\): faster than the dilatational wave of concrete \([0-9]+ m/s\)]])
rc_app_refused(io.absurd_value io 1 absurd_value.prm ""
               [[entry 'Material concrete/Young's modulus': '1e300' is no plausible value]])
rc_app_refused(io.element_size_huge io 1 element_size_huge.prm ""
               [[entry 'Body block/Element size': '1e300' is no plausible value]])
rc_app_refused(io.bar_area_huge io 1 bar_area_huge.prm ""
               [[entry 'Bar main/Bar area': '1e300' is no plausible value: 1e\+300 is beyond any physical quantity of a scene]])
set_tests_properties(app.io.bar_area_huge PROPERTIES LABELS "io;rebar")
rc_app_refused(io.element_size_larger_than_body io 1 element_size_larger_than_body.prm ""
               [[entry 'Body block/Element size': 50 m is larger than the rectangle itself \(0\.2 x 0\.1 m\)]])
rc_app_refused(io.element_size_tiny io 1 element_size_tiny.prm ""
               [[entry 'Body block/Element size': 1e-05 m would make 4e\+08 triangles in this body \(2 x 20000 x 10000\), more than 'Model/Maximum triangles' = 2e\+06]])
rc_app_refused(io.too_many_steps io 1 too_many_steps.prm ""
               [[entry 'Time/End time': t = 2e\+05 s at dt = 1\.112e-06 s takes [0-9.e+]+ steps, more than 1e\+09]])
rc_app_refused(io.gmsh_format41 io 1 gmsh_format41.prm ""
               [[entry 'Body block/Mesh file': cannot read mesh '[^']*/meshes/format41\.msh': line 2: the file is in Gmsh format 4\.1; rc_fdem reads format 2\.2]])
rc_app_refused(io.gmsh_nan_node io 1 gmsh_nan_node.prm ""
               [[entry 'Body block/Mesh file': cannot read mesh '[^']*/meshes/nan_node\.msh': line 8: node 3: 'nan' is not a finite coordinate]])
rc_app_refused(io.gmsh_missing_node io 1 gmsh_missing_node.prm ""
               [[entry 'Body block/Mesh file': cannot read mesh '[^']*/meshes/missing_node\.msh': line 17: element 4 names node 7, which \$Nodes does not list]])

# What --validate can know before the first step (issue 13, item 2).
rc_app_refused(io.overlap io 1 overlap.prm ""
               [[entry 'Body block, Body weight': bodies 'block' and 'weight' overlap, by up to 0\.02 m near \([^)]*\); bodies may touch but not overlap]])
rc_app_refused(io.probe_far io 1 probe_far.prm ""
               [[entry 'Probe top/Point': the vertex nearest to \(100 100\) is at \(0\.2 0\.1\), 141\.[0-9]* m away, farther than the size of the triangle there \(0\.07[0-9]* m\): the point lies outside the bodies]])
rc_app_refused(io.duplicate_subsection io 1 duplicate_subsection.prm ""
               [[entry 'Material concrete': subsection opened again on line 45 \(first on line 17\)]])
rc_app_refused(io.duplicate_entry io 1 duplicate_entry.prm ""
               [[entry 'Material concrete/Density': set again on line 19 \(first on line 18\): the second value would silently replace the first]])
rc_app_refused(io.fixed_fracturing io 1 fixed_fracturing.prm ""
               [[entry 'Body block/Role': a support is fixed in space \(rigid\), but its material 'concrete' fractures]])
set_tests_properties(app.io.fixed_fracturing PROPERTIES LABELS "io;fracture")
# More overlaps (a rigid support reaching into the block, two coinciding bodies) and a
# pin far from the body (issue 13, items 2 and 3).
rc_app_refused(io.overlap_support io 1 overlap_support.prm ""
               [[entry 'Body block, Body support': bodies 'block' and 'support' overlap, by up to 0\.02 m near \([^)]*\); bodies may touch but not overlap]])
rc_app_refused(io.overlap_coinciding io 1 overlap_coinciding.prm ""
               [[entry 'Body block, Body copy': bodies 'block' and 'copy' overlap, by up to 0\.035[0-9]* m near \([^)]*\); bodies may touch but not overlap]])
rc_app_refused(io.pin_far io 1 pin_far.prm ""
               [[entry 'Constraint base/Point': the vertex nearest to \(100 100\) is at \(0\.2 0\.1\), 141\.[0-9]* m away, farther than the size of the triangle there \(0\.07[0-9]* m\): the point lies outside the bodies]])

# Plausible ranges of dimensioned entries, with the likely unit slip (issue 13, item 3).
rc_app_refused(io.implausible_tensile_strength io 1 implausible_tensile_strength.prm ""
               [[entry 'Material concrete/Tensile strength': 6\.2 Pa is outside the plausible range 500000 to 2e\+07 Pa: did you mean 6\.2e\+06 Pa \(MPa given as Pa\)\? \(to run it anyway: 'set Allow implausible values = true' in subsection Model\)]])
rc_app_refused(io.implausible_thickness io 1 implausible_thickness.prm ""
               [[entry 'Model/Thickness': 250 m is outside the plausible range 0\.001 to 10 m: did you mean 0\.25 m \(mm given as m\) or 2\.5 m \(cm given as m\)\?]])
rc_app_refused(io.implausible_gravity io 1 implausible_gravity.prm ""
               [[entry 'Model/Gravitational acceleration': -9810 m/s\^2 is outside the plausible range -100 to 100 m/s\^2: did you mean -9\.81 m/s\^2 \(mm/s\^2 given as m/s\^2\)\?]])
# An error about an entry that an included fragment sets names the fragment and its
# line; a Young's modulus of 200 offers both units that land in the range.
rc_app_refused(io.entry_in_fragment io 1 entry_in_fragment.prm ""
               [[entry_in_fragment\.prm, included fragment [^ ]*fragments/concrete_slip\.prm line 5, entry 'Material concrete/Young's modulus': 200 Pa is outside the plausible range 100000 to 1e\+12 Pa: did you mean 2e\+08 Pa \(MPa given as Pa\) or 2e\+11 Pa \(GPa given as Pa\) or 200000 Pa \(kPa given as Pa\)\?]])
# An entry renamed since an earlier version: its new name and how to convert.
rc_app_refused(io.renamed_entry io 1 renamed_entry.prm ""
               [=[Line <22> of file <[^>]*renamed_entry\.prm>: No entry with name <Maximum strength factor change per step> was declared in the current subsection\. 'Maximum strength factor change per step' was replaced by 'Maximum strength factor rate': a rate per unit time \[1/s\]]=])
rc_app_refused(io.compressive_below_tensile io 1 compressive_below_tensile.prm ""
               [[entry 'Material concrete/Compressive strength': 2e\+06 Pa is below the tensile strength 3e\+06 Pa of the material]])
# The other unit slips and absurd values of issue 13, item 2 (one entry each).
rc_app_refused(io.implausible_compressive_strength io 1 implausible_compressive_strength.prm ""
               [[entry 'Material concrete/Compressive strength': 47 Pa is outside the plausible range 1e\+06 to 3e\+08 Pa: did you mean 4\.7e\+07 Pa \(MPa given as Pa\)\?]])
rc_app_refused(io.implausible_yield_stress io 1 implausible_yield_stress.prm ""
               [[entry 'Steel steel/Yield stress': 464 Pa is outside the plausible range 1e\+08 to 3e\+09 Pa \(or 0\): did you mean 4\.64e\+08 Pa \(MPa given as Pa\)\?]])
rc_app_refused(io.implausible_steel_modulus io 1 implausible_steel_modulus.prm ""
               [[entry 'Steel steel/Elastic modulus': 200 Pa is outside the plausible range 1e\+10 to 5e\+11 Pa: did you mean 2e\+11 Pa \(GPa given as Pa\)\?]])
rc_app_refused(io.implausible_bar_diameter io 1 implausible_bar_diameter.prm ""
               [[entry 'Bar main/Bar diameter': 29\.9 m is outside the plausible range 0\.001 to 0\.1 m \(or 0\): did you mean 0\.0299 m \(mm given as m\)\?]])
foreach(t implausible_yield_stress implausible_steel_modulus implausible_bar_diameter)
  set_tests_properties(app.io.${t} PROPERTIES LABELS "io;rebar")
endforeach()
rc_app_refused(io.implausible_body_mass io 1 implausible_body_mass.prm ""
               [[entry 'Body block/Mass': 211000 kg is outside the plausible range 0\.001 to 100000 kg \(or 0\): did you mean 211 kg \(g given as kg\)\?]])
rc_app_refused(io.implausible_contact_friction io 1 implausible_contact_friction.prm ""
               [[entry 'Contact/Friction coefficient': 100 is outside the plausible range 0 to 2 \(to run it anyway: 'set Allow implausible values = true' in subsection Model\)]])
rc_app_refused(io.implausible_joint_friction io 1 implausible_joint_friction.prm ""
               [[entry 'Material concrete/Friction coefficient': 100 is outside the plausible range 0 to 2 \(to run it anyway: 'set Allow implausible values = true' in subsection Model\)]])
rc_app_test(io.allowed_implausible io check_cli.cmake -DMODE=run -DSCENE=${RC_APP_BAD}/allowed_implausible.prm
            [[-DEXPECT_REGEX=allowed outside its plausible range \('Model/Allow implausible values'\): Model/Thickness: 250 m is outside]])

# ------------------------------------------------------------------ io: output folder
rc_app_test(io.preserve_output io preserve_output.cmake -DSCENE_DIR=${RC_APP_BAD})
# Only folders rc_fdem wrote (marker .rc_fdem-output) are replaced; a lock keeps runs
# apart (tests/scripts/output_folder.cmake describes each case).
foreach(case user_file foreign_folder other_results added_file trailing_slash dot scene_folder
             device virtual_fs parent_is_file lock_held stale_lock rerun)
  rc_app_test(io.output_folder.${case} io output_folder.cmake -DSCENE=${RC_APP_BAD}/valid.prm
              -DCASE=${case})
endforeach()

# What a run prints (version, effects, progress, log.txt), that it never changes the
# results, and that a killed run keeps its log and frees the folder for the next run.
rc_app_test(io.log_and_progress io check_log.cmake -DSCENE_DIR=${RC_APP_SCENES}/contact_determinism
            -DMODE=invariance)
rc_app_test(io.killed_run io check_log.cmake -DSCENE_DIR=${RC_APP_SCENES}/rebar_determinism
            -DMODE=killed)

# Fuzzing (tests/scripts/fuzz_scenes.cmake): generated one-change variants of the small
# valid scene (run) and of the shipped scenes (validated) must end with exit 0, 1 or 3,
# without a signal or a stack trace, and write nothing when refused. 250 variants in 5
# shards, so that ctest -j runs them side by side.
foreach(shard 0 1 2)
  rc_app_test(io.fuzz.valid_${shard} io fuzz_scenes.cmake -DSCENE=${RC_APP_BAD}/valid.prm
              -DSHARD=${shard} -DVARIANTS=50 -DMODE=run)
endforeach()
rc_app_test(io.fuzz.ss2a io fuzz_scenes.cmake
            -DSCENE=${CMAKE_CURRENT_LIST_DIR}/../parameters/ss2a.prm -DSHARD=0 -DVARIANTS=50 -DMODE=validate)
rc_app_test(io.fuzz.elastic_beam io fuzz_scenes.cmake
            -DSCENE=${CMAKE_CURRENT_LIST_DIR}/../parameters/elastic_beam.prm -DSHARD=0 -DVARIANTS=50 -DMODE=validate)
foreach(t valid_0 valid_1 valid_2 ss2a elastic_beam)
  set_tests_properties(app.io.fuzz.${t} PROPERTIES TIMEOUT 900)
endforeach()

# ------------------------------------------------------------------ elastic: regression
# history.csv and the deterministic keys of summary.json against
# tests/scenes/<name>/ with numdiff -r 1e-6 -a 1e-12 (see tests/README.md).
foreach(scene cantilever struck_bar gmsh_bracket)
  rc_app_test(elastic.${scene} elastic run_regression.cmake
              -DNUMDIFF=${NUMDIFF_EXECUTABLE} -DSCENE_DIR=${RC_APP_SCENES}/${scene}
              -DTHREADS=2 -DRELATIVE_TOLERANCE=1e-6 -DABSOLUTE_TOLERANCE=1e-12)
  set_tests_properties(app.elastic.${scene} PROPERTIES
                       PROCESSORS 2 SKIP_REGULAR_EXPRESSION "SKIPPED: numdiff")
endforeach()

# ------------------------------------------------------------------ determinism
# No fused multiply-add in the binary: GCC 12 fused add/sub pairs despite
# -ffp-contract=off, depending on the surrounding code, so an unrelated edit moved
# the last bits of the broken joints' separations (see CMakeLists.txt).
add_test(NAME app.determinism.no_fused_multiply_add
         COMMAND sh ${RC_APP_SCRIPTS}/check_no_fused_multiply_add.sh $<TARGET_FILE:rc_fdem>)
set_tests_properties(app.determinism.no_fused_multiply_add PROPERTIES LABELS determinism
                     SKIP_REGULAR_EXPRESSION "SKIPPED: objdump")
rc_app_test(determinism.threads determinism check_determinism.cmake
            -DSCENE_DIR=${RC_APP_SCENES}/determinism "-DTHREAD_COUNTS=1|2|3")
set_tests_properties(app.determinism.threads PROPERTIES PROCESSORS 2)
# The same with fracture: joints breaking in many blocks, compaction, breaks.csv and
# the joints-*.vtu series must not depend on the thread count either.
rc_app_test(determinism.fracture determinism check_determinism.cmake
            -DSCENE_DIR=${RC_APP_SCENES}/fracture_determinism "-DTHREAD_COUNTS=1|2")
set_tests_properties(app.determinism.fracture PROPERTIES PROCESSORS 2 LABELS "determinism;fracture")
# contact with fracture: pairs evaluated on 2 threads, broken faces joining the search
rc_app_test(determinism.contact determinism check_determinism.cmake
            -DSCENE_DIR=${RC_APP_SCENES}/contact_determinism "-DTHREAD_COUNTS=1|2")
set_tests_properties(app.determinism.contact PROPERTIES PROCESSORS 2 LABELS "determinism;contact")
# The same with reinforcement: bar lines and stirrups in concrete that fragments
# (bar joints open, yield, one breaks); bars-*.vtu and bars.pvd included.
rc_app_test(determinism.rebar determinism check_determinism.cmake
            -DSCENE_DIR=${RC_APP_SCENES}/rebar_determinism "-DTHREAD_COUNTS=1|2")
set_tests_properties(app.determinism.rebar PROPERTIES PROCESSORS 2 LABELS "determinism;rebar")
# Output never changes the state: history every step (the energy variant of every pass
# on every step) and every ~200 steps give the same trajectory. With GCC's default
# floating-point contraction (-ffp-contract=fast) the two differed in breaks.csv.
rc_app_test(determinism.history_interval determinism check_output_invariance.cmake
            -DSCENE_DIR=${RC_APP_SCENES}/fracture_determinism "-DHISTORY_INTERVALS=2e-5|1e-9")
set_tests_properties(app.determinism.history_interval PROPERTIES LABELS "determinism;stability")

# ------------------------------------------------------------------ stability
# The heavy (600 kg, 8.0 m/s) drop-weight of the Toronto second and third impacts on the
# undamaged beams, coarse (50 mm rectangle meshes) to 60 ms: each must run to its end
# with its largest energy residual within 2e-3 and stay a hard case (broken joints).
# The 25 mm runs: benchmarks/hard_cases/heavy_impact.sh; doc/verification_stability.md 3-4.
foreach(beam ss1a ss2a ss3a no_stirrups)
  rc_app_test(stability.600kg_${beam} stability check_hard_case.cmake
              -DSCENE=${RC_APP_SCENES}/hard_600kg_${beam}/scene.prm -DBOUND=2e-3 -DMIN_BROKEN=150)
  set_tests_properties(app.stability.600kg_${beam} PROPERTIES PROCESSORS 2 TIMEOUT 900)
endforeach()

# The same hard case with every bar on its own nodes (bond-slip, doc/theory/bonded_bars.md):
# a stirrup end that pulls 12 mm through its concrete once made the bond's direction follow
# the node (taken from the bar's own nodes) and fluttered (the energy residual past 1e-2 at
# 11 ms); the direction is the host triangle's since. The scene is written here from the
# embedded one.
set(RC_BONDED_HARD_DIR ${RC_APP_WORK}/bonded_bars_hard_case_scene)
rc_write_bonded_bars_scene(${RC_APP_SCENES}/hard_600kg_ss2a/scene.prm ${RC_BONDED_HARD_DIR}/scene.prm)
rc_app_test(stability.600kg_ss2a_bonded_bars "stability;rebar" check_hard_case.cmake
            -DSCENE=${RC_BONDED_HARD_DIR}/scene.prm -DBOUND=2e-3 -DMIN_BROKEN=150)
set_tests_properties(app.stability.600kg_ss2a_bonded_bars PROPERTIES PROCESSORS 2 TIMEOUT 900)

# ------------------------------------------------------------------ sequence: impact sequences
# Bad 'Impact <k>' input: exit 1 naming the file, the entry and the problem.
rc_app_refused(sequence.missing_mass sequence 1 impact_missing_mass.prm ""
               [[^rc_fdem: error in [^,]*impact_missing_mass\.prm, entry 'Impact 2/Drop-weight mass': missing: every impact needs the mass of its drop-weight \(> 0 kg\)]])
rc_app_refused(sequence.negative_speed sequence 1 impact_negative_speed.prm ""
               [[entry 'Impact 2/Speed': -8 m/s is not positive: give the downward speed as a positive number]])
rc_app_refused(sequence.zero_gap sequence 1 impact_zero_gap.prm ""
               [[entry 'Impact 2/Starting gap': 0 m is not positive: the drop-weight starts above the plate]])
rc_app_refused(sequence.kinetic_with_coefficient sequence 1 impact_kinetic_with_coefficient.prm ""
               [[entry 'Impact 2/Settling damping': 200 1/s is a coefficient of the viscous settling; 'Settling method = kinetic' takes none]])
rc_app_refused(sequence.rebounds_without_rebound_start sequence 1 impact_rebounds_without_rebound_start.prm ""
               [[entry 'Impact 2/Rebounds before settling': 2 rebounds are counted only with 'Settling start = rebound'; the settling starts at the lift here]])
rc_app_refused(sequence.unknown_settling_start sequence 1 impact_unknown_settling_start.prm ""
               [[impact_unknown_settling_start\.prm.*The entry value bounce for the entry named Settling start does not match]])
rc_app_refused(sequence.implausible_mass sequence 1 implausible_impact_mass.prm ""
               [[entry 'Impact 2/Drop-weight mass': 211000 kg is outside the plausible range 0\.001 to 100000 kg \(or 0\): did you mean 211 kg \(g given as kg\)\?]])
rc_app_refused(sequence.no_end sequence 1 impact_no_end.prm ""
               [[entry 'Impact 2': the stage has no end: give 'Maximum duration', or the rest criterion]])
rc_app_refused(sequence.without_drop_weight sequence 1 impact_without_drop_weight.prm ""
               [[entry 'Bodies': a scene with 'Impact <k>' subsections needs a body with the role drop-weight]])
# The end of a stage (the rest criterion, the settling's kinetic damping) does not depend on
# what is written: history rows at 1e-4 s and at 3.3e-5 s give the same VTU and breaks.csv.
rc_app_test(sequence.output_invariance sequence check_output_invariance.cmake
            -DSCENE_DIR=${RC_APP_SCENES}/impact_sequence -DSCENE_FILE=kinetic_settling.prm
            "-DHISTORY_INTERVALS=1e-4|3.3e-5")
set_tests_properties(app.sequence.output_invariance PROPERTIES LABELS "sequence;determinism")
# The three-impact scene against its references (history.csv, the summary with its
# per-stage keys); what the stages must show is tests/unit/impact_sequence_test.cc.
rc_app_test(sequence.three_impacts sequence run_regression.cmake
            -DNUMDIFF=${NUMDIFF_EXECUTABLE} -DSCENE_DIR=${RC_APP_SCENES}/impact_sequence
            -DTHREADS=2 -DRELATIVE_TOLERANCE=1e-6 -DABSOLUTE_TOLERANCE=1e-12)
set_tests_properties(app.sequence.three_impacts PROPERTIES
                     PROCESSORS 2 SKIP_REGULAR_EXPRESSION "SKIPPED: numdiff")

# ------------------------------------------------------------------ validation
# SS2a's first impact on 50 mm rectangles to 3 ms (benchmarks/hard_cases/make_coarse_scenes.sh)
# against its references: history.csv (deflection, impact force, reactions, energies),
# breaks.csv (every broken joint: time, place, mode) and the summary. The run is the same bit
# for bit on any number of threads (app.determinism.*), so the tolerance only allows for the
# printed digits: -r 1e-6. Any change of the physics moves these outputs by far more (a change
# of dt alone moves the deflection by 1e-3 and the broken joints' times); the references then
# change only by tests/scripts/regenerate_references.sh build/rc_fdem validation_ss2a_coarse,
# in a reviewed commit that says why.
rc_app_test(validation.ss2a_coarse_first_impact validation run_regression.cmake
            -DNUMDIFF=${NUMDIFF_EXECUTABLE} -DSCENE_DIR=${RC_APP_SCENES}/validation_ss2a_coarse
            -DTHREADS=2 -DRELATIVE_TOLERANCE=1e-6 -DABSOLUTE_TOLERANCE=1e-12)
set_tests_properties(app.validation.ss2a_coarse_first_impact PROPERTIES
                     PROCESSORS 2 SKIP_REGULAR_EXPRESSION "SKIPPED: numdiff")
# The reduced time-step study: the same scene at 1.0 / 0.5 / 0.25 of dt_critical
# (tests/scripts/check_time_step_study.py says what it asserts and what was measured).
if(EXISTS /usr/bin/python3)
  add_test(NAME app.validation.time_step_study
           COMMAND /usr/bin/python3 ${RC_APP_SCRIPTS}/check_time_step_study.py $<TARGET_FILE:rc_fdem>
                   ${RC_APP_WORK}/validation.time_step_study
                   ${RC_APP_SCENES}/validation_ss2a_coarse/scene.prm 1.0 0.5 0.25)
  set_tests_properties(app.validation.time_step_study PROPERTIES LABELS "validation" TIMEOUT 600
                       PROCESSORS 2)
endif()

# ------------------------------------------------------------------ restart
# Checkpoint and restart (tests/scripts/check_restart.cmake, doc/checkpoint_restart.md):
# a run stopped at a checkpoint (the test hook, SIGTERM, SIGKILL) and restarted must give
# the uninterrupted run's outputs byte for byte; damaged checkpoints are refused (exit 1).
rc_app_test(restart.stop restart check_restart.cmake -DSCENE_DIR=${RC_APP_SCENES}/restart
            -DMODE=stop "-DTHREADS=1|2" -DSTOP_AFTER=1500)
rc_app_test(restart.sigterm restart check_restart.cmake -DSCENE_DIR=${RC_APP_SCENES}/restart
            -DMODE=sigterm)
rc_app_test(restart.sigkill restart check_restart.cmake -DSCENE_DIR=${RC_APP_SCENES}/restart
            -DMODE=sigkill)
set_tests_properties(app.restart.stop app.restart.sigterm PROPERTIES PROCESSORS 2)
foreach(case truncated not_hdf5 not_ours format_version other_scene other_mesh)
  rc_app_test(restart.corrupt.${case} restart check_restart.cmake
              -DSCENE_DIR=${RC_APP_SCENES}/restart -DMODE=corrupt -DCASE=${case}
              -DTAMPER=$<TARGET_FILE:checkpoint_tamper>)
endforeach()
# An impact sequence (tests/scenes/impact_sequence/two_impacts.prm) continues bit for bit:
# stopped in the middle of its second impact and of its first settling stage, on 1 and 2
# threads; by SIGTERM once the first impact has ended; by SIGKILL then (restarted from the
# last 'Checkpoint interval' checkpoint); restarted from the
# checkpoint-impact-1.h5 of a finished run (whose last impact's checkpoint, with nothing
# left, is refused); a checkpoint given to the scene with a third impact is refused.
set(RC_TWO_IMPACTS ${RC_APP_SCENES}/impact_sequence/two_impacts.prm)
rc_app_test(restart.sequence_stop "restart;sequence" check_restart.cmake -DSCENE=${RC_TWO_IMPACTS}
            -DMODE=stop "-DTHREADS=1|2" "-DSTOP_AFTER=impact:2|settling:1")
rc_app_test(restart.sequence_sigterm "restart;sequence" check_restart.cmake -DSCENE=${RC_TWO_IMPACTS}
            -DMODE=sigterm "-DWAIT_REGEX=impact 1 \\(")
rc_app_test(restart.sequence_sigkill "restart;sequence" check_restart.cmake -DSCENE=${RC_TWO_IMPACTS}
            -DMODE=sigkill -DCHECKPOINT_INTERVAL=1e-3 "-DWAIT_REGEX=impact 1 \\(")
rc_app_test(restart.sequence_impact_checkpoint "restart;sequence" check_restart.cmake
            -DSCENE=${RC_TWO_IMPACTS} -DMODE=impact_checkpoint)
rc_app_test(restart.sequence_other_impacts "restart;sequence" check_restart.cmake
            -DSCENE=${RC_TWO_IMPACTS} -DMODE=corrupt -DCASE=other_sequence
            -DTAMPER=$<TARGET_FILE:checkpoint_tamper>)
# The same with kinetic settling (the shipped Toronto scenes' form since session 23): stopped
# in the free rebound of its first impact (the settling waits for its end), in the middle of
# its first settling stage, where the peak detection's last energy is part of the state, and
# in its second impact.
rc_app_test(restart.sequence_stop_kinetic "restart;sequence" check_restart.cmake
            -DSCENE=${RC_APP_SCENES}/impact_sequence/kinetic_settling.prm
            -DMODE=stop "-DTHREADS=1|2" "-DSTOP_AFTER=rebound:1|settling:1|impact:2")
set_tests_properties(app.restart.sequence_stop app.restart.sequence_sigterm
                     app.restart.sequence_impact_checkpoint app.restart.sequence_stop_kinetic
                     PROPERTIES PROCESSORS 2)
set_tests_properties(app.restart.sequence_stop PROPERTIES TIMEOUT 400)
# Bars on their own nodes with bond-slip (doc/theory/bonded_bars.md): the scene of
# restart.sequence_stop_kinetic with every bar line 'Bond model = bond-slip', written here
# from that scene and its beam (so that the two cannot drift apart). The bar nodes are
# state of their own: a restart continues them bit for bit, on 1 and 2 threads, and the
# kinetic settling sets them at rest with the concrete.
set(RC_BONDED_SCENE_DIR ${RC_APP_WORK}/bonded_bars_scene)
rc_write_bonded_bars_scene(${RC_APP_SCENES}/impact_sequence/beam.prm ${RC_BONDED_SCENE_DIR}/bonded_beam.prm)
file(READ ${RC_APP_SCENES}/impact_sequence/kinetic_settling.prm rc_scene_text)
string(REPLACE "include beam.prm" "include bonded_beam.prm" rc_scene_text "${rc_scene_text}")
string(REPLACE "set Name = kinetic_settling" "set Name = bonded_bars" rc_scene_text "${rc_scene_text}")
file(WRITE ${RC_BONDED_SCENE_DIR}/scene.prm "${rc_scene_text}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${RC_APP_SCENES}/impact_sequence/kinetic_settling.prm)
rc_app_test(restart.bonded_bars "restart;sequence;rebar" check_restart.cmake
            -DSCENE=${RC_BONDED_SCENE_DIR}/scene.prm
            -DMODE=stop "-DTHREADS=1|2" "-DSTOP_AFTER=settling:1|impact:2")
# and the fragmenting beam of determinism.rebar with its bars on their own nodes: the same
# output on 1 and 2 threads (this beam is large enough to run on both)
set(RC_BONDED_DETERMINISM_DIR ${RC_APP_WORK}/bonded_bars_determinism_scene)
rc_write_bonded_bars_scene(${RC_APP_SCENES}/rebar_determinism/scene.prm ${RC_BONDED_DETERMINISM_DIR}/scene.prm)
rc_app_test(determinism.bonded_bars "determinism;rebar" check_determinism.cmake
            -DSCENE_DIR=${RC_BONDED_DETERMINISM_DIR} "-DTHREAD_COUNTS=1|2")
set_tests_properties(app.restart.bonded_bars app.determinism.bonded_bars PROPERTIES PROCESSORS 2)

# ------------------------------------------------------------------ performance: what each effect cost
# summary.json's "effects" list every effect the scene switched on, and add up to the
# wall time within 5 %; an effect the scene does not ask for is not listed (not run).
rc_app_test(performance.effect_costs performance check_effect_costs.cmake
            -DSCENE_DIR=${RC_APP_SCENES}/rebar_determinism
            "-DEXPECTED=set-up|triangles (elastic, viscous damping)|fracture of concrete (tension and shear, rate effect)|bars|contact|aggregate interlock|threads waiting|energy ledger|output")
rc_app_test(performance.effect_costs_elastic performance check_effect_costs.cmake
            -DSCENE_DIR=${RC_APP_SCENES}/cantilever
            "-DEXPECTED=set-up|triangles (elastic|elastic bond joints|energy ledger|output"
            "-DABSENT=fracture|bars|contact|aggregate|settling")
set_tests_properties(app.performance.effect_costs PROPERTIES PROCESSORS 2)

# ------------------------------------------------------------------ load-cell peaks
# Each impact's peak impact force and support reaction as the test's load cells saw them
# (the largest mean over one 1/2400 s sampling interval) equal those recomputed from the
# contact impulses of history.csv written at every step, in both stages of two_impacts.prm
# to 12 ms (tests/scripts/check_load_cell_peaks.py).
if(EXISTS /usr/bin/python3)
  add_test(NAME app.sequence.load_cell_peaks
           COMMAND /usr/bin/python3 ${RC_APP_SCRIPTS}/check_load_cell_peaks.py $<TARGET_FILE:rc_fdem>
                   ${RC_TWO_IMPACTS} ${RC_APP_WORK}/sequence.load_cell_peaks 0.012)
  set_tests_properties(app.sequence.load_cell_peaks PROPERTIES LABELS "sequence;contact"
                       PROCESSORS 2 TIMEOUT 300)
endif()

# One bar parameter set: the static flexure scenes (rebar_beam_test, rebar_beam_flexure_test)
# give each bar line the crack-spacing entries of the shipped impact scenes, so that they
# check the bar setting the impact scenes use (tests/scripts/check_bar_settings.py).
if(EXISTS /usr/bin/python3)
  add_test(NAME app.validation.one_bar_parameter_set
           COMMAND /usr/bin/python3 ${RC_APP_SCRIPTS}/check_bar_settings.py ${CMAKE_SOURCE_DIR})
  set_tests_properties(app.validation.one_bar_parameter_set PROPERTIES LABELS "validation;rebar")
endif()

# ------------------------------------------------------------------ energy ledger
# summary.json's "energy", every term of the last history step by name: the terms add up to
# the residual, each force pass's stored energy is its history.csv column of that step
# (contact, bars and interlock; an impact sequence adds weight handling and settling).
if(EXISTS /usr/bin/python3)
  add_test(NAME app.energy.named_terms
           COMMAND /usr/bin/python3 ${RC_APP_SCRIPTS}/check_energy_summary.py $<TARGET_FILE:rc_fdem>
                   ${RC_APP_SCENES}/rebar_determinism/scene.prm ${RC_APP_WORK}/energy.named_terms
                   contact_energy_J=contact bar_stored_J=bars interlock_energy_J=aggregate)
  add_test(NAME app.energy.named_terms_sequence
           COMMAND /usr/bin/python3 ${RC_APP_SCRIPTS}/check_energy_summary.py $<TARGET_FILE:rc_fdem>
                   ${RC_TWO_IMPACTS} ${RC_APP_WORK}/energy.named_terms_sequence contact_energy_J=contact)
  set_tests_properties(app.energy.named_terms app.energy.named_terms_sequence PROPERTIES
                       LABELS "energy" PROCESSORS 2 TIMEOUT 300)
  set_tests_properties(app.energy.named_terms_sequence PROPERTIES LABELS "energy;sequence")
endif()

# ------------------------------------------------------------------ convergence
# Mesh objectivity of the Toronto impact (issue 16, doc/mesh_convergence.md): the SS2a first
# impact to 9 ms on the 35 and 25 mm unstructured meshes; the peak midspan deflection must
# agree within 5 %. Measured: 15.79 / 16.31 mm (3.2 %); with the paper's crack spacing h / 2
# it was 19.71 / 18.11 mm (8.8 %), with the strength factor capped per step 26.0 / 18.1 mm.
# The two scenes keep the viscosity 5e5 Pa s they were measured with; the shipped 1.72e5 Pa s
# damps the 35 mm mesh scale at 0.7 of critical only, and its convergence from 25 mm down is
# the accuracy-cost study's (doc/mesh_convergence.md, session 23).
if(EXISTS /usr/bin/python3)
  add_test(NAME app.convergence.ss2a_peak_deflection
           COMMAND /usr/bin/python3 ${RC_APP_SCRIPTS}/check_mesh_convergence.py $<TARGET_FILE:rc_fdem>
                   ${RC_APP_WORK}/convergence.ss2a_peak_deflection midspan_deflection 0.05 2e-3
                   ${RC_APP_SCENES}/convergence_ss2a/h35mm.prm ${RC_APP_SCENES}/convergence_ss2a/h25mm.prm)
  set_tests_properties(app.convergence.ss2a_peak_deflection PROPERTIES LABELS "convergence" TIMEOUT 1500
                       PROCESSORS 2)
endif()

# ------------------------------------------------------------------ bearings
# Supports and hold-downs held by pins and rollers let the beam turn on them (issue 14,
# item 1; tests/scripts/check_bearings.py states the figures): the first mode's period on
# pinned blocks matches the beam pinned at its soffit, fixed blocks clamp the ends.
rc_app_refused(bearings.not_a_support io 1 bearing_not_support.prm ""
               [[entry 'Body block/Bearing': a pin bearing holds a support or a hold-down; this body's role is deformable]])
rc_app_refused(bearings.without_point io 1 bearing_without_point.prm ""
               [[entry 'Body left_support/Bearing point': missing: a pin bearing needs the point at which the body is held]])
rc_app_refused(bearings.point_far io 1 bearing_point_far.prm ""
               [[entry 'Body left_support/Bearing point': the vertex nearest to \(-0\.9 -5\) is at \(-0\.9 -0\.05\), 4\.95 m away, farther than the size of the triangle there]])
if(EXISTS /usr/bin/python3)
  add_test(NAME app.bearings.free_rotation
           COMMAND /usr/bin/python3 ${RC_APP_SCRIPTS}/check_bearings.py $<TARGET_FILE:rc_fdem>
                   ${RC_APP_WORK}/bearings.free_rotation ${RC_APP_SCENES}/bearings)
  set_tests_properties(app.bearings.free_rotation PROPERTIES LABELS "elastic;contact" TIMEOUT 600
                       PROCESSORS 2)
endif()

# ------------------------------------------------------------------ pictures
# The crack pictures (scripts/crack_pictures.py, doc/output.md), driven by
# tests/scripts/check_crack_pictures.py with the system python (which runs the script at
# the end of a run); the tests that need matplotlib are skipped (exit 77) without it.
if(EXISTS /usr/bin/python3)
  foreach(mode crack_pattern sequence off without_python refuse)
    add_test(NAME app.pictures.${mode}
             COMMAND /usr/bin/python3 ${RC_APP_SCRIPTS}/check_crack_pictures.py ${mode}
                     --rc-fdem $<TARGET_FILE:rc_fdem> --work ${RC_APP_WORK}/pictures.${mode}
                     --scenes ${RC_APP_SCENES} --script ${CMAKE_SOURCE_DIR}/scripts/crack_pictures.py)
    set_tests_properties(app.pictures.${mode} PROPERTIES LABELS "pictures" TIMEOUT 300
                         SKIP_RETURN_CODE 77 ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
  endforeach()
  set_tests_properties(app.pictures.crack_pattern app.pictures.sequence PROPERTIES PROCESSORS 2)
else()
  message(STATUS "no /usr/bin/python3: the app.pictures tests are left out")
endif()
