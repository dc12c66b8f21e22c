# A hard case of the stability suite (doc/verification_stability.md 4): the scene must
# run to its end time without a stop, its largest energy residual within BOUND, and it
# must be hard (at least MIN_BROKEN concrete joints broken).
#
#   cmake -DRC_FDEM=<program> -DWORK_DIR=<scratch> -DSCENE=<tests/scenes/X/scene.prm>
#         -DBOUND=<relative residual> -DMIN_BROKEN=<joints> -P check_hard_case.cmake
cmake_minimum_required(VERSION 3.13)
include(${CMAKE_CURRENT_LIST_DIR}/test_helpers.cmake)
rc_require(RC_FDEM WORK_DIR SCENE BOUND MIN_BROKEN)

rc_fresh_dir("${WORK_DIR}")
rc_copy_scene_folder("${SCENE}" "${WORK_DIR}/input" scene_copy)
execute_process(COMMAND "${RC_FDEM}" --threads 2 "${scene_copy}"
                WORKING_DIRECTORY "${WORK_DIR}/input"
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 900)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the hard case stopped (exit ${status}):\n${err}\n--- stdout (tail):\n${out}")
endif()
file(READ "${WORK_DIR}/input/out/summary.json" json)
foreach(key max_energy_residual broken_joints end_time_s)
  if(NOT json MATCHES "\"${key}\": *([^,\n}]+)")
    message(FATAL_ERROR "summary.json has no '${key}':\n${json}")
  endif()
  string(STRIP "${CMAKE_MATCH_1}" ${key})
endforeach()
message(STATUS "t = ${end_time_s} s, largest relative residual ${max_energy_residual} "
               "(bound ${BOUND}), ${broken_joints} broken joints")
# (if() compares numbers as doubles, exponent form included)
if(max_energy_residual GREATER BOUND)
  message(FATAL_ERROR "largest relative energy residual ${max_energy_residual} exceeds ${BOUND}")
endif()
if(broken_joints LESS MIN_BROKEN)
  message(FATAL_ERROR "only ${broken_joints} joints broke (at least ${MIN_BROKEN} expected): "
                      "the scene is no longer the hard case it stands for")
endif()
