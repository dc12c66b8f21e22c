# What is written must never change the state: the same scene run with history rows
# at different intervals must give the same trajectory, bit for bit.
#
#   cmake -DRC_FDEM=<program> -DSCENE_DIR=<folder with scene.prm> -DWORK_DIR=<scratch>
#         -DHISTORY_INTERVALS=<a|b|...> [-DSCENE_FILE=<name, default scene.prm>]
#         -P check_output_invariance.cmake
#
# Runs SCENE_DIR/SCENE_FILE (it writes to 'Output/Directory = out'; the other .prm files of
# SCENE_DIR are copied beside it, for its 'include' lines) once per history
# interval, with 'Output/History interval' replaced, on one thread each, and asserts
# against the first run that every VTU series (triangles, joints, bars) and breaks.csv
# are byte-identical (the date line of deal.II's VTU header blanked). History rows
# are energy evaluations: a history step runs the energy variants of the passes, so
# this catches any difference between the forces of a history step and of a plain step
# (it caught floating-point contraction that differed between the two instances).
cmake_minimum_required(VERSION 3.13)
include(${CMAKE_CURRENT_LIST_DIR}/test_helpers.cmake)
rc_require(RC_FDEM SCENE_DIR WORK_DIR HISTORY_INTERVALS)
string(REPLACE "|" ";" intervals "${HISTORY_INTERVALS}")

if(NOT DEFINED SCENE_FILE)
  set(SCENE_FILE scene.prm)
endif()

rc_fresh_dir("${WORK_DIR}")
file(READ "${SCENE_DIR}/${SCENE_FILE}" scene_text)
if(NOT scene_text MATCHES "set History interval *= *[^\n]*")
  message(FATAL_ERROR "${SCENE_DIR}/${SCENE_FILE} has no 'set History interval' line to vary")
endif()
file(GLOB fragments "${SCENE_DIR}/*.prm")

set(first "")
foreach(interval ${intervals})
  set(run_dir "${WORK_DIR}/history-${interval}")
  rc_fresh_dir("${run_dir}")
  string(REGEX REPLACE "set History interval *= *[^\n]*" "set History interval = ${interval}"
         text "${scene_text}")
  file(COPY ${fragments} DESTINATION "${run_dir}")
  file(WRITE "${run_dir}/scene.prm" "${text}")
  rc_run(r "${run_dir}" --threads 1 scene.prm)
  rc_expect_status(r 0)
  file(GLOB files RELATIVE "${run_dir}/out" "${run_dir}/out/*.vtu" "${run_dir}/out/breaks.csv")
  list(SORT files)
  list(LENGTH files n_files)
  if(first STREQUAL "")
    if(n_files LESS 4)
      message(FATAL_ERROR "expected VTU series and breaks.csv, got: ${files}")
    endif()
    set(first "${interval}")
    set(first_files "${files}")
    continue()
  endif()
  if(NOT files STREQUAL first_files)
    message(FATAL_ERROR "History interval ${interval} wrote\n  ${files}\n${first} wrote\n  ${first_files}")
  endif()
  foreach(f ${files})
    rc_comparable("${WORK_DIR}/history-${first}/out/${f}" first_run)
    rc_comparable("${run_dir}/out/${f}" this_run)
    if(NOT first_run STREQUAL this_run)
      message(FATAL_ERROR "out/${f} differs between History interval ${first} and ${interval}: "
                          "writing history changed the trajectory\n"
                          "  ${WORK_DIR}/history-${first}/out/${f}\n  ${run_dir}/out/${f}")
    endif()
  endforeach()
  message(STATUS "History interval ${interval}: all ${n_files} files identical to ${first}")
endforeach()
