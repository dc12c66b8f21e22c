# Regression test of one application scene against its stored reference output.
#
#   cmake -DRC_FDEM=<program> -DNUMDIFF=<numdiff> -DSCENE_DIR=<tests/scenes/NAME>
#         -DWORK_DIR=<scratch> [-DTHREADS=2] [-DRELATIVE_TOLERANCE=1e-6]
#         [-DABSOLUTE_TOLERANCE=1e-12] -P run_regression.cmake
#
# Runs SCENE_DIR/scene.prm (copied with its meshes to WORK_DIR/input) in
# WORK_DIR/run; the scene writes to 'Output/Directory = out'. Asserts
#  - exit status 0;
#  - out/history.csv equals SCENE_DIR/history.csv within the tolerances, and so does
#    out/breaks.csv where SCENE_DIR holds a breaks.csv reference
#    (numdiff: two numbers are equal when their absolute OR their relative
#    difference is within its tolerance; text fields, e.g. the header, and the
#    number of rows and columns must match exactly);
#  - the deterministic keys of out/summary.json (see summary_keys.cmake: no wall
#    time) equal SCENE_DIR/summary.json within the same tolerances.
# References change only through tests/scripts/regenerate_references.sh.
# Without numdiff the test prints "SKIPPED: numdiff" (ctest then reports it skipped).
cmake_minimum_required(VERSION 3.13) # NEW policies, e.g. no @VAR@ expansion (CMP0053)
include(${CMAKE_CURRENT_LIST_DIR}/test_helpers.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/summary_keys.cmake)
rc_require(RC_FDEM SCENE_DIR WORK_DIR)
if(NOT DEFINED THREADS)
  set(THREADS 2)
endif()
if(NOT DEFINED RELATIVE_TOLERANCE)
  set(RELATIVE_TOLERANCE 1e-6)
endif()
if(NOT DEFINED ABSOLUTE_TOLERANCE)
  set(ABSOLUTE_TOLERANCE 1e-12)
endif()
if(NOT DEFINED NUMDIFF OR NOT EXISTS "${NUMDIFF}")
  message("SKIPPED: numdiff is not installed (apt-get install numdiff), cannot compare")
  return()
endif()

foreach(f scene.prm history.csv summary.json)
  if(NOT EXISTS "${SCENE_DIR}/${f}")
    message(FATAL_ERROR "${SCENE_DIR}/${f} is missing (references: tests/scripts/regenerate_references.sh)")
  endif()
endforeach()

rc_fresh_dir("${WORK_DIR}")
rc_copy_scene_folder("${SCENE_DIR}/scene.prm" "${WORK_DIR}/input" scene_copy)
set(run_dir "${WORK_DIR}/run")
rc_fresh_dir("${run_dir}")
rc_run(r "${run_dir}" --threads ${THREADS} "${scene_copy}")
rc_expect_status(r 0)
set(out "${run_dir}/out")

# numdiff FILE1 FILE2 with the tolerances; fails showing the differences.
function(rc_numdiff reference produced)
  execute_process(COMMAND "${NUMDIFF}" -s " \t\n,:" -r ${RELATIVE_TOLERANCE} -a ${ABSOLUTE_TOLERANCE}
                          "${reference}" "${produced}"
                  RESULT_VARIABLE status OUTPUT_VARIABLE diff ERROR_VARIABLE diff)
  if(NOT status EQUAL 0)
    string(SUBSTRING "${diff}" 0 6000 diff)
    message(FATAL_ERROR "${produced}\ndiffers from the reference\n${reference}\n"
                        "(numdiff -r ${RELATIVE_TOLERANCE} -a ${ABSOLUTE_TOLERANCE}, status ${status}):\n${diff}")
  endif()
  message(STATUS "equal within -r ${RELATIVE_TOLERANCE} -a ${ABSOLUTE_TOLERANCE}: ${reference}")
endfunction()

rc_numdiff("${SCENE_DIR}/history.csv" "${out}/history.csv")
if(EXISTS "${SCENE_DIR}/breaks.csv") # the joints that broke: when, where, in which mode
  rc_numdiff("${SCENE_DIR}/breaks.csv" "${out}/breaks.csv")
endif()
rc_summary_keys("${out}/summary.json" "${WORK_DIR}/summary_keys.json")
rc_numdiff("${SCENE_DIR}/summary.json" "${WORK_DIR}/summary_keys.json")
