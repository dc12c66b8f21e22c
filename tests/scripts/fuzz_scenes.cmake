# Fuzzing of the scene input: generated variants of a shipped scene, each changing one
# thing, must each end cleanly.
#
#   cmake -DRC_FDEM=<program> -DWORK_DIR=<scratch> -DSCENE=<scene.prm> -DSHARD=<n>
#         -DVARIANTS=<count> -DMODE=<run|validate> [-DKEEP_GOING=ON] -P fuzz_scenes.cmake
#
# Variant k of shard n (deterministic: the same variants on every run) takes the
# (k * 7919 + n * 104729)-th combination of a 'set' line of SCENE and a change: a value
# from a pool of broken and extreme values (empty, 0, -1, 1e300, nan, inf, text, a
# dangling operator, a list of the wrong length, ...), the line deleted, doubled, its
# entry name misspelt, or the file cut after it. Lines setting 'End time', 'Time step',
# 'Directory' or 'VTU interval' are left alone in MODE run, so that no variant runs
# for long or writes elsewhere. Each variant runs (MODE run) or is validated (MODE
# validate) in an empty folder, and must
#  - exit with 0, 1 or 3 (no signal, no other status);
#  - print no stack trace or deal.II exception report on either stream;
#  - on exit 1, print exactly one line 'rc_fdem: error in <file>...' and write nothing;
#  - on exit 0 or 3, leave no .partial folder and no lock.
# At the end it prints how many variants ended with each status. KEEP_GOING=ON: go on
# after a variant that fails these checks, count them, and fail at the end (to compare
# builds: the figures of issue 13).
cmake_minimum_required(VERSION 3.13) # NEW policies, e.g. no @VAR@ expansion (CMP0053)
include(${CMAKE_CURRENT_LIST_DIR}/test_helpers.cmake)
rc_require(RC_FDEM WORK_DIR SCENE SHARD VARIANTS MODE)

rc_fresh_dir("${WORK_DIR}")
rc_copy_scene_folder("${SCENE}" "${WORK_DIR}/input" scene_copy)
get_filename_component(scene_name "${scene_copy}" NAME_WE)
file(STRINGS "${scene_copy}" lines)
# file(STRINGS) splits at ';': read lines with their semicolons kept
file(READ "${scene_copy}" text)
string(REPLACE ";" "@SEMICOLON@" text "${text}")
string(REPLACE "\n" ";" lines "${text}")

set(set_lines "")
set(i 0)
foreach(line IN LISTS lines)
  if(line MATCHES "^ *set ([^=]*[^ =]) *=")
    set(name "${CMAKE_MATCH_1}")
    if(NOT (MODE STREQUAL "run" AND name MATCHES "^(End time|Time step|Directory|VTU interval|History interval)$"))
      list(APPEND set_lines ${i})
    endif()
  endif()
  math(EXPR i "${i} + 1")
endforeach()
list(LENGTH set_lines n_set_lines)
list(LENGTH lines n_lines)

set(pool "" "0" "-1" "1e300" "-1e300" "1e-300" "nan" "inf" "abc" "0@SEMICOLON@ -8*"
         "1, 2, 3" "1," "(" "1/0" "2e9" "0.5" "-0" "1e16" "true" "gmsh" "x*y*1e300"
         "0@SEMICOLON@ -8000" "100, 100" "support" "1e-9")
list(LENGTH pool n_pool)
math(EXPR n_changes "${n_pool} + 4") # + delete, double, misspell, cut
math(EXPR n_combinations "${n_set_lines} * ${n_changes}")

set(n_unclean 0)
# A variant that breaks a rule: stop, or (KEEP_GOING) count it and go to the next.
macro(fuzz_fail text)
  math(EXPR n_unclean "${n_unclean} + 1")
  if(KEEP_GOING)
    string(SUBSTRING "${text}" 0 600 _short)
    message(STATUS "UNCLEAN ${_short}")
    file(REMOVE_RECURSE "${run_dir}")
    continue()
  endif()
  message(FATAL_ERROR "${text}")
endmacro()
set(counts_0 0)
set(counts_1 0)
set(counts_3 0)
math(EXPR last "${VARIANTS} - 1")
foreach(k RANGE ${last})
  math(EXPR c "(${k} * 7919 + ${SHARD} * 104729) % ${n_combinations}")
  math(EXPR which_line "${c} / ${n_changes}")
  math(EXPR change "${c} % ${n_changes}")
  list(GET set_lines ${which_line} line_index)
  list(GET lines ${line_index} line)
  set(out_lines "${lines}")
  if(change LESS n_pool)
    list(GET pool ${change} value)
    string(REGEX REPLACE "=.*$" "= ${value}" new_line "${line}")
    list(REMOVE_AT out_lines ${line_index})
    list(INSERT out_lines ${line_index} "${new_line}")
    set(what "value '${value}'")
  else()
    math(EXPR kind "${change} - ${n_pool}")
    if(kind EQUAL 0)
      list(REMOVE_AT out_lines ${line_index})
      set(what "deleted")
    elseif(kind EQUAL 1)
      list(INSERT out_lines ${line_index} "${line}")
      set(what "doubled")
    elseif(kind EQUAL 2)
      string(REGEX REPLACE "set ([^=]*[^ =]) *=" "set \\1x =" new_line "${line}")
      list(REMOVE_AT out_lines ${line_index})
      list(INSERT out_lines ${line_index} "${new_line}")
      set(what "name misspelt")
    else()
      math(EXPR keep "${line_index} + 1")
      list(SUBLIST out_lines 0 ${keep} out_lines)
      set(what "file cut after it")
    endif()
  endif()
  string(REPLACE ";" "\n" variant "${out_lines}")
  string(REPLACE "@SEMICOLON@" ";" variant "${variant}")
  string(REPLACE "@SEMICOLON@" ";" shown_line "${line}")
  string(STRIP "${shown_line}" shown_line)
  set(variant_file "${WORK_DIR}/input/${scene_name}_fuzz_${k}.prm")
  file(WRITE "${variant_file}" "${variant}\n")
  set(run_dir "${WORK_DIR}/run-${k}")
  rc_fresh_dir("${run_dir}")
  if(MODE STREQUAL "validate")
    set(args --validate)
  else()
    set(args --threads 1)
  endif()
  execute_process(COMMAND "${RC_FDEM}" ${args} "${variant_file}" WORKING_DIRECTORY "${run_dir}"
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  set(label "variant ${k} (line ${line_index}: '${shown_line}', ${what})")
  if(NOT status MATCHES "^(0|1|3)$")
    fuzz_fail("${label}: exit status '${status}'\n--- stdout:\n${out}\n--- stderr:\n${err}")
  endif()
  if("${out}${err}" MATCHES "Stacktrace|An error occurred in line|-----------------------")
    fuzz_fail("${label}: a stack trace or exception report\n--- stdout:\n${out}\n--- stderr:\n${err}")
  endif()
  if(status EQUAL 1)
    if(NOT err MATCHES "^rc_fdem: error in [^\n]+\n$" OR NOT out STREQUAL "")
      fuzz_fail("${label}: exit 1 without exactly one error line\n--- stdout:\n${out}\n--- stderr:\n${err}")
    endif()
    rc_snapshot("${run_dir}" after)
    if(NOT after STREQUAL "")
      fuzz_fail("${label}: refused, but wrote\n${after}")
    endif()
  else()
    # the shipped scenes write to out/result or output/<Name> ('Directory' is never changed)
    file(GLOB left LIST_DIRECTORIES true "${run_dir}/out/*.partial" "${run_dir}/out/*.lock"
         "${run_dir}/output/*.partial" "${run_dir}/output/*.lock")
    if(left)
      fuzz_fail("${label}: left ${left}")
    endif()
  endif()
  math(EXPR counts_${status} "${counts_${status}} + 1")
  file(REMOVE_RECURSE "${run_dir}")
endforeach()
message(STATUS "${VARIANTS} variants of ${scene_name} (${MODE}): exit 0: ${counts_0}, exit 1: ${counts_1}, exit 3: ${counts_3}, unclean: ${n_unclean}")
if(n_unclean GREATER 0)
  message(FATAL_ERROR "${n_unclean} of ${VARIANTS} variants did not end cleanly")
endif()
