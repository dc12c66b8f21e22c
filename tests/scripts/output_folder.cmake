# The output folder rule: rc_fdem deletes or replaces only folders it wrote itself
# (they hold the marker .rc_fdem-output), and a lock keeps two runs apart.
#
#   cmake -DRC_FDEM=<program> -DWORK_DIR=<scratch> -DSCENE=<tests/scenes/bad_input/valid.prm>
#         -DCASE=<case> -P output_folder.cmake
#
# The scene is copied to WORK_DIR/input with 'Output/Directory' set as the case needs;
# the program runs in WORK_DIR/run. Cases:
#   user_file        run/out/result is a file of the user: exit 1 naming the path and
#                    'Output/Directory'; the file is unchanged, nothing is written.
#   foreign_folder   run/out/result is a folder holding notes.txt: the same.
#   other_results    Directory = out, and run/out holds only another run's output folder
#                    (out/other, with its marker): the same, out/other unchanged.
#   virtual_fs       Directory = /proc/rc_fdem_test/result (no folder can be made there,
#                    even by root): exit 1 naming the kernel's virtual file system, also
#                    with --validate.
#   added_file       run/out/result is an earlier run's output to which the user added
#                    notes.txt: the same (the marker does not list notes.txt).
#   trailing_slash   Directory = out/result/ : exit 0, results in run/out/result, nothing
#                    inside it but the results (no out/result/.partial), no lock left.
#   dot              Directory = . : exit 1, nothing written.
#   scene_folder     Directory = the scene file's folder: exit 1, nothing written.
#   device           Directory = /dev/null : exit 1, /dev/null still a character device.
#   parent_is_file   Directory = out/notes.txt/result, out/notes.txt a file: exit 1 before
#                    the run (the folder cannot be made), nothing written.
#   lock_held        out/result.lock holds the id of a live process (1): exit 1 naming the
#                    process; lock and folder unchanged.
#   stale_lock       out/result.lock of a process that does not exist: the run takes the
#                    lock over, exits 0, and removes the lock at the end.
#   rerun            two good runs into out/result: both exit 0, the second replaces the
#                    first's files (its summary.json is new), no .previous/.partial/.lock.
cmake_minimum_required(VERSION 3.13) # NEW policies, e.g. no @VAR@ expansion (CMP0053)
include(${CMAKE_CURRENT_LIST_DIR}/test_helpers.cmake)
rc_require(RC_FDEM WORK_DIR SCENE CASE)

rc_fresh_dir("${WORK_DIR}")
set(run_dir "${WORK_DIR}/run")
rc_fresh_dir("${run_dir}")
set(result "${run_dir}/out/result")

# The scene with another 'Output/Directory'.
function(write_scene directory out)
  rc_copy_scene_folder("${SCENE}" "${WORK_DIR}/input" copy)
  file(READ "${copy}" text)
  string(REPLACE "set Directory = out/result" "set Directory = ${directory}" text "${text}")
  file(WRITE "${copy}" "${text}")
  set(${out} "${copy}" PARENT_SCOPE)
endfunction()

# exit 1, one line naming the scene, the entry and `what`; the run folder unchanged.
function(expect_refused scene what before)
  rc_run(r "${run_dir}" --threads 1 "${scene}")
  rc_expect_status(r 1)
  rc_expect_match(stderr "${r_stderr}" "^rc_fdem: error in [^\n]+\n$"
                  "entry 'Output/Directory': " "${what}")
  rc_expect_contains(stderr "${r_stderr}" "rc_fdem: error in ${scene}")
  if(NOT r_stdout STREQUAL "")
    message(FATAL_ERROR "expected no output on stdout, got\n${r_stdout}")
  endif()
  rc_expect_unchanged("${run_dir}" "${before}" "the working folder")
  message(STATUS "refused as expected: ${r_stderr}")
endfunction()

if(CASE STREQUAL "user_file")
  write_scene("out/result" scene)
  file(WRITE "${result}" "the user's file: must survive\n")
  rc_snapshot("${run_dir}" before)
  expect_refused("${scene}" "'out/result' is a file, not an output folder of rc_fdem" "${before}")

elseif(CASE STREQUAL "foreign_folder")
  write_scene("out/result" scene)
  file(WRITE "${result}/notes.txt" "the user's notes: must survive\n")
  rc_snapshot("${run_dir}" before)
  expect_refused("${scene}" "'out/result' is a folder that rc_fdem did not write" "${before}")

elseif(CASE STREQUAL "other_results")
  write_scene("out/other" scene)
  rc_run(r "${run_dir}" --threads 1 "${scene}")
  rc_expect_status(r 0)
  write_scene("out" scene)
  rc_snapshot("${run_dir}" before)
  expect_refused("${scene}" "'out' is a folder that rc_fdem did not write" "${before}")

elseif(CASE STREQUAL "virtual_fs")
  write_scene("/proc/rc_fdem_test/result" scene)
  set(what "cannot write into '/proc': it lies on the kernel's virtual file system")
  rc_run(v "${run_dir}" --validate "${scene}")
  rc_expect_status(v 1)
  rc_expect_match(stderr "${v_stderr}" "${what}")
  expect_refused("${scene}" "${what}" "")

elseif(CASE STREQUAL "added_file")
  write_scene("out/result" scene)
  rc_run(r "${run_dir}" --threads 1 "${scene}")
  rc_expect_status(r 0)
  file(WRITE "${result}/notes.txt" "the user's notes among the results: must survive\n")
  rc_snapshot("${run_dir}" before)
  expect_refused("${scene}" "'out/result' holds 'notes.txt', which rc_fdem did not write" "${before}")

elseif(CASE STREQUAL "trailing_slash")
  write_scene("out/result/" scene)
  rc_run(r "${run_dir}" --threads 1 "${scene}")
  rc_expect_status(r 0)
  foreach(f summary.json history.csv scene.prm log.txt triangles.pvd .rc_fdem-output)
    if(NOT EXISTS "${result}/${f}")
      message(FATAL_ERROR "no ${f} in out/result")
    endif()
  endforeach()
  file(GLOB inside LIST_DIRECTORIES true "${result}/*.partial" "${result}/*.failed" "${result}/.*")
  list(FILTER inside EXCLUDE REGEX "/\\.rc_fdem-output$")
  if(inside OR EXISTS "${result}.partial" OR EXISTS "${result}.lock")
    message(FATAL_ERROR "left behind: ${inside} (or out/result.partial, out/result.lock)")
  endif()

elseif(CASE STREQUAL "dot")
  write_scene("." scene)
  expect_refused("${scene}" "'\\.' is not a folder rc_fdem may write its results into" "")

elseif(CASE STREQUAL "scene_folder")
  write_scene("${WORK_DIR}/input/" scene)
  rc_snapshot("${WORK_DIR}/input" input_before)
  expect_refused("${scene}" "is the folder that holds the scene file" "")
  rc_expect_unchanged("${WORK_DIR}/input" "${input_before}" "the scene's folder")

elseif(CASE STREQUAL "device")
  write_scene("/dev/null" scene)
  expect_refused("${scene}" "'/dev/null' is a device or another special file" "")
  if(IS_DIRECTORY "/dev/null" OR EXISTS "/dev/null.partial")
    message(FATAL_ERROR "/dev/null was replaced")
  endif()

elseif(CASE STREQUAL "parent_is_file")
  write_scene("out/notes.txt/result" scene)
  file(WRITE "${run_dir}/out/notes.txt" "the user's notes\n")
  rc_snapshot("${run_dir}" before)
  expect_refused("${scene}" "'out/notes.txt' is not a folder, so 'out/notes.txt/result' cannot be made in it" "${before}")

elseif(CASE STREQUAL "lock_held")
  write_scene("out/result" scene)
  file(MAKE_DIRECTORY "${run_dir}/out")
  # process 1 always exists
  file(WRITE "${result}.lock" "rc_fdem lock, process 1 is writing into 'out/result'\n")
  rc_snapshot("${run_dir}" before)
  expect_refused("${scene}" "another run \\(process 1\\) is writing into 'out/result'" "${before}")

elseif(CASE STREQUAL "stale_lock")
  write_scene("out/result" scene)
  file(MAKE_DIRECTORY "${run_dir}/out")
  # above any pid_max of Linux (at most 2^22): no such process
  file(WRITE "${result}.lock" "rc_fdem lock, process 99999999 is writing into 'out/result'\n")
  rc_run(r "${run_dir}" --threads 1 "${scene}")
  rc_expect_status(r 0)
  if(EXISTS "${result}.lock" OR NOT EXISTS "${result}/summary.json")
    message(FATAL_ERROR "the stale lock was not taken over and released, or no results")
  endif()

elseif(CASE STREQUAL "rerun")
  write_scene("out/result" scene)
  rc_run(r "${run_dir}" --threads 1 "${scene}")
  rc_expect_status(r 0)
  file(WRITE "${result}/summary.json" "stand-in: the next run must replace it\n")
  # the marker does not list a changed file differently: our own files may change
  rc_run(r "${run_dir}" --threads 1 "${scene}")
  rc_expect_status(r 0)
  file(READ "${result}/summary.json" summary)
  if(NOT summary MATCHES "\"status\": \"finished\"")
    message(FATAL_ERROR "the second run did not replace summary.json:\n${summary}")
  endif()
  foreach(d "${result}.previous" "${result}.partial" "${result}.failed" "${result}.lock")
    if(EXISTS "${d}")
      message(FATAL_ERROR "left behind: ${d}")
    endif()
  endforeach()

else()
  message(FATAL_ERROR "test driver: unknown CASE '${CASE}'")
endif()
message(STATUS "${CASE}: as expected")
