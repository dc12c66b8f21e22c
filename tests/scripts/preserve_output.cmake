# A run that fails must leave an earlier output folder exactly as it was.
#
#   cmake -DRC_FDEM=<program> -DWORK_DIR=<scratch> -DSCENE_DIR=<tests/scenes/bad_input>
#         -P preserve_output.cmake
#
# A good run of valid.prm makes WORK_DIR/run/out/result (the scenes of SCENE_DIR
# write to 'out/result'); its history.csv is then replaced by a stand-in (a file
# the marker lists: the program wrote it, so it may replace it). Then
#  1. an input error (out_of_range.prm): exit 1; everything in WORK_DIR/run is
#     byte-identical, and no out/result.partial or .failed appears;
#  2. a run failure (run_failure.prm, energy residual bound 1e-30): exit 3 with
#     "run failed" on stderr naming out/result.failed; out/result is byte-identical;
#     the failed run's files are in out/result.failed (scene.prm, history.csv,
#     log.txt, and summary.json with "status": "failed" and the reason); no
#     .partial or .lock left;
#  3. a good run (valid.prm): exit 0; out/result is replaced by the new results
#     (the stand-in gone, history.csv and summary.json there), and
#     out/result.failed, .partial, .previous and .lock are gone.
cmake_minimum_required(VERSION 3.13) # NEW policies, e.g. no @VAR@ expansion (CMP0053)
include(${CMAKE_CURRENT_LIST_DIR}/test_helpers.cmake)
rc_require(RC_FDEM WORK_DIR SCENE_DIR)

rc_fresh_dir("${WORK_DIR}")
rc_copy_scene_folder("${SCENE_DIR}/valid.prm" "${WORK_DIR}/input" valid)
set(input "${WORK_DIR}/input")
set(run_dir "${WORK_DIR}/run")
set(result "${run_dir}/out/result")
file(MAKE_DIRECTORY "${run_dir}")
rc_run(r0 "${run_dir}" --threads 1 "${valid}")
rc_expect_status(r0 0)
set(stand_in "time_s,step\nresults of an earlier run: must survive failed runs\n")
file(WRITE "${result}/history.csv" "${stand_in}")
rc_snapshot("${run_dir}" run_before)
rc_snapshot("${result}" result_before)

# 1. input error
rc_run(r1 "${run_dir}" "${input}/out_of_range.prm")
rc_expect_status(r1 1)
rc_expect_match(stderr "${r1_stderr}" "Poisson's ratio")
rc_expect_unchanged("${run_dir}" "${run_before}" "the folder holding the earlier output")

# 2. run failure
rc_run(r2 "${run_dir}" --threads 1 "${input}/run_failure.prm")
rc_expect_status(r2 3)
rc_expect_match(stderr "${r2_stderr}" "^rc_fdem: run failed: .*Energy residual bound"
                "this run's output is in [^\n]*out/result\\.failed\\)")
rc_expect_unchanged("${result}" "${result_before}" "the earlier output folder out/result")
foreach(f scene.prm history.csv log.txt summary.json)
  if(NOT EXISTS "${result}.failed/${f}")
    message(FATAL_ERROR "the failed run's ${f} is not in out/result.failed")
  endif()
endforeach()
file(READ "${result}.failed/summary.json" failed_summary)
rc_expect_match("out/result.failed/summary.json" "${failed_summary}"
                "\"status\": \"failed\"" "\"reason\": \"the energy residual [^\"]*Energy residual bound")
file(READ "${result}.failed/log.txt" failed_log)
rc_expect_match("out/result.failed/log.txt" "${failed_log}" "run failed: the energy residual")
foreach(d "${result}.partial" "${result}.previous" "${result}.lock")
  if(EXISTS "${d}")
    message(FATAL_ERROR "the failed run left '${d}' behind")
  endif()
endforeach()

# 3. a good run replaces the earlier output and clears the failed one
rc_run(r3 "${run_dir}" --threads 1 "${valid}")
rc_expect_status(r3 0)
file(READ "${result}/history.csv" history)
if(history STREQUAL stand_in)
  message(FATAL_ERROR "a successful run kept the earlier run's history.csv in out/result")
endif()
foreach(f scene.prm history.csv summary.json triangles.pvd)
  if(NOT EXISTS "${result}/${f}")
    message(FATAL_ERROR "a successful run wrote no ${f} into out/result")
  endif()
endforeach()
foreach(d "${result}.failed" "${result}.partial" "${result}.previous" "${result}.lock")
  if(EXISTS "${d}")
    message(FATAL_ERROR "a successful run left '${d}' behind")
  endif()
endforeach()
message(STATUS "earlier output preserved through an input error and a run failure")
