# What a run prints, and that printing never changes what it computes.
#
#   cmake -DRC_FDEM=<program> -DWORK_DIR=<scratch> -DSCENE_DIR=<folder with scene.prm>
#         -DMODE=<invariance|killed> -P check_log.cmake
#
# MODE invariance  SCENE_DIR/scene.prm (contact_determinism: drop-weight, supports,
#   fracture with rate effect, damping, friction) runs with progress lines every 0.05 s
#   of wall time and with none (--progress 1000). Asserts: the first lines name the
#   version and the effects with their constants; the first run printed progress lines
#   (simulated time, percent, step rate, time left); each run's out/log.txt is what it
#   printed on stdout; history.csv, breaks.csv and every VTU file are byte-identical
#   between the two runs (the date line of deal.II's VTU header blanked).
# MODE killed  SCENE_DIR/scene.prm (rebar_determinism, end time 4e-3 s: ~100 s) is killed after a few
#   seconds: what it printed until then (stdout is a pipe, not a terminal) holds the
#   header and progress lines, and out.partial/log.txt holds them too. Then the same
#   scene with a tiny end time runs into the same folder: it takes over the dead run's
#   lock, removes its out.partial, and exits 0.
cmake_minimum_required(VERSION 3.13) # NEW policies, e.g. no @VAR@ expansion (CMP0053)
include(${CMAKE_CURRENT_LIST_DIR}/test_helpers.cmake)
rc_require(RC_FDEM WORK_DIR SCENE_DIR MODE)
rc_fresh_dir("${WORK_DIR}")

if(MODE STREQUAL "invariance")
  set(first "")
  foreach(interval 0.05 1000)
    set(run_dir "${WORK_DIR}/progress-${interval}")
    rc_fresh_dir("${run_dir}")
    file(COPY "${SCENE_DIR}/scene.prm" DESTINATION "${run_dir}")
    rc_run(r "${run_dir}" --threads 1 --progress ${interval} scene.prm)
    rc_expect_status(r 0)
    rc_expect_match(stdout "${r_stdout}"
                    "^rc_fdem [0-9.]+[^\n]*: scene 'contact_determinism'"
                    "\n  effects switched on:\n"
                    "body weight: drop-weight, material steel \\(E = 2e\\+11 Pa[^\n]*mass 40 kg"
                    "body left_support: support, fixed"
                    "viscous damping: concrete 10000 Pa s"
                    "fracture of concrete: tensile strength 3e\\+06 Pa[^\n]*rate effect \\(f'c 3e\\+07 Pa"
                    "contact: [^\n]*friction coefficient 0.4 \\(Coulomb friction\\)")
    if(interval STREQUAL "0.05")
      rc_expect_match(stdout "${r_stdout}"
                      "\n  progress: t = [0-9.e+-]+ s of 0.0006 s \\([0-9.]+ %\\), step [0-9]+ of [0-9]+, [0-9.e+]+ steps/s, about [0-9.]+ (s|min) left\n")
    elseif(r_stdout MATCHES "progress: ")
      message(FATAL_ERROR "--progress 1000 printed progress lines:\n${r_stdout}")
    endif()
    file(READ "${run_dir}/out/log.txt" log)
    if(NOT log STREQUAL r_stdout)
      message(FATAL_ERROR "out/log.txt is not what the run printed:\n--- log.txt:\n${log}\n--- stdout:\n${r_stdout}")
    endif()
    file(GLOB files RELATIVE "${run_dir}/out" "${run_dir}/out/*.vtu" "${run_dir}/out/history.csv"
         "${run_dir}/out/breaks.csv")
    list(SORT files)
    if(first STREQUAL "")
      set(first "${run_dir}")
      set(first_files "${files}")
      continue()
    endif()
    if(NOT files STREQUAL first_files)
      message(FATAL_ERROR "the runs wrote different files:\n  ${first_files}\n  ${files}")
    endif()
    foreach(f ${files})
      rc_comparable("${first}/out/${f}" a)
      rc_comparable("${run_dir}/out/${f}" b)
      if(NOT a STREQUAL b)
        message(FATAL_ERROR "out/${f} depends on how often progress is printed")
      endif()
    endforeach()
    list(LENGTH files n)
    message(STATUS "progress every 0.05 s and never: ${n} files identical")
  endforeach()

elseif(MODE STREQUAL "killed")
  set(run_dir "${WORK_DIR}/run")
  rc_fresh_dir("${run_dir}")
  file(READ "${SCENE_DIR}/scene.prm" scene_text)
  if(NOT scene_text MATCHES "set End time *= *[^\n]*")
    message(FATAL_ERROR "the scene has no 'set End time' line")
  endif()
  # ten times longer than the scene: it must still be running when it is killed
  string(REGEX REPLACE "set End time *= *[^\n]*" "set End time = 4e-3" long "${scene_text}")
  file(WRITE "${run_dir}/scene.prm" "${long}")
  execute_process(COMMAND "${RC_FDEM}" --threads 1 --progress 0.1 scene.prm
                  WORKING_DIRECTORY "${run_dir}" RESULT_VARIABLE status
                  OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 6)
  message(STATUS "killed after 6 s: status '${status}'")
  if(status EQUAL 0)
    message(FATAL_ERROR "the run ended within 6 s; the test needs a longer scene")
  endif()
  rc_expect_match("stdout of the killed run" "${out}" "effects switched on" "\n  progress: t = ")
  file(READ "${run_dir}/out.partial/log.txt" log)
  rc_expect_match("out.partial/log.txt of the killed run" "${log}" "effects switched on" "\n  progress: t = ")
  if(NOT EXISTS "${run_dir}/out.lock")
    message(FATAL_ERROR "the killed run left no lock (expected a stale one)")
  endif()
  string(REGEX REPLACE "set End time *= *[^\n]*" "set End time = 2e-7" short "${scene_text}")
  file(WRITE "${run_dir}/scene.prm" "${short}")
  rc_run(r "${run_dir}" --threads 1 scene.prm)
  rc_expect_status(r 0)
  foreach(gone out.partial out.lock)
    if(EXISTS "${run_dir}/${gone}")
      message(FATAL_ERROR "the run after the killed one left ${gone}")
    endif()
  endforeach()
  if(NOT EXISTS "${run_dir}/out/summary.json")
    message(FATAL_ERROR "the run after the killed one wrote no out/summary.json")
  endif()
else()
  message(FATAL_ERROR "test driver: unknown MODE '${MODE}'")
endif()
message(STATUS "${MODE}: as expected")
