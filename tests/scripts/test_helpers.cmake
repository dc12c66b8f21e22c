# Helpers shared by the application test drivers in this folder (cmake -P scripts).
# include(${CMAKE_CURRENT_LIST_DIR}/test_helpers.cmake)

# rc_require(VAR...): stop with a clear message when a -D variable is missing.
macro(rc_require)
  foreach(_rc_var ${ARGN})
    if(NOT DEFINED ${_rc_var} OR "${${_rc_var}}" STREQUAL "")
      message(FATAL_ERROR "test driver: -D${_rc_var}=... is required")
    endif()
  endforeach()
endmacro()

# rc_fresh_dir(DIR): DIR exists and is empty.
function(rc_fresh_dir dir)
  file(REMOVE_RECURSE "${dir}")
  file(MAKE_DIRECTORY "${dir}")
endfunction()

# rc_snapshot(DIR OUT): a text that changes whenever anything below DIR is
# created, removed or modified: every entry (folders too) with the SHA-256 of
# each file's bytes. An empty folder gives an empty text.
function(rc_snapshot dir out)
  set(text "")
  if(EXISTS "${dir}")
    file(GLOB_RECURSE entries LIST_DIRECTORIES true RELATIVE "${dir}" "${dir}/*")
    list(SORT entries)
    foreach(entry ${entries})
      if(IS_DIRECTORY "${dir}/${entry}")
        string(APPEND text "${entry}/\n")
      else()
        file(SHA256 "${dir}/${entry}" hash)
        string(APPEND text "${entry} ${hash}\n")
      endif()
    endforeach()
  endif()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# rc_expect_unchanged(DIR BEFORE WHAT): fail, listing the difference, unless the
# snapshot of DIR equals BEFORE.
function(rc_expect_unchanged dir before what)
  rc_snapshot("${dir}" after)
  if(NOT after STREQUAL before)
    message(FATAL_ERROR "${what} was changed by the run.\n"
                        "before:\n${before}\nafter:\n${after}")
  endif()
endfunction()

# rc_run(OUT_PREFIX WORKING_DIRECTORY ARG...): runs ${RC_FDEM} ARG... in the given
# folder; sets OUT_PREFIX_status, OUT_PREFIX_stdout, OUT_PREFIX_stderr.
function(rc_run prefix workdir)
  execute_process(COMMAND "${RC_FDEM}" ${ARGN}
                  WORKING_DIRECTORY "${workdir}"
                  RESULT_VARIABLE status
                  OUTPUT_VARIABLE out
                  ERROR_VARIABLE err
                  TIMEOUT 600) # (ctest's per-test TIMEOUT is the real limit; a loaded machine is slow)
  string(REPLACE ";" " " shown "${ARGN}")
  message(STATUS "ran: rc_fdem ${shown}  (in ${workdir}) -> exit status ${status}")
  set(${prefix}_status "${status}" PARENT_SCOPE)
  set(${prefix}_stdout "${out}" PARENT_SCOPE)
  set(${prefix}_stderr "${err}" PARENT_SCOPE)
endfunction()

# rc_expect_status(PREFIX EXPECTED): fail unless the run's exit status is EXPECTED;
# shows what the program printed.
function(rc_expect_status prefix expected)
  if(NOT "${${prefix}_status}" STREQUAL "${expected}")
    message(FATAL_ERROR "expected exit status ${expected}, got '${${prefix}_status}'\n"
                        "--- stdout:\n${${prefix}_stdout}\n--- stderr:\n${${prefix}_stderr}")
  endif()
endfunction()

# rc_expect_match(TEXT_NAME TEXT REGEX...): fail unless TEXT matches every REGEX.
function(rc_expect_match name text)
  foreach(regex ${ARGN})
    if(NOT text MATCHES "${regex}")
      message(FATAL_ERROR "${name} does not match the regular expression\n  ${regex}\n"
                          "--- ${name}:\n${text}")
    endif()
  endforeach()
endfunction()

# rc_expect_contains(TEXT_NAME TEXT LITERAL...): fail unless TEXT contains every LITERAL.
function(rc_expect_contains name text)
  foreach(literal ${ARGN})
    string(FIND "${text}" "${literal}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "${name} does not contain\n  ${literal}\n--- ${name}:\n${text}")
    endif()
  endforeach()
endfunction()

# rc_copy_scene_folder(SCENE DEST OUT_VAR): copies the folder holding SCENE (the
# scene file and the meshes beside it, without reference outputs) to DEST and sets
# OUT_VAR to the copy of the scene file.
function(rc_copy_scene_folder scene dest out)
  get_filename_component(scene_dir "${scene}" DIRECTORY)
  get_filename_component(scene_name "${scene}" NAME)
  rc_fresh_dir("${dest}")
  file(COPY "${scene_dir}/" DESTINATION "${dest}"
       PATTERN "history.csv" EXCLUDE PATTERN "summary.json" EXCLUDE PATTERN "breaks.csv" EXCLUDE)
  set(${out} "${dest}/${scene_name}" PARENT_SCOPE)
endfunction()

# rc_comparable(FILE OUT): what of an output file must be identical between two runs of one
# scene (thread counts, a restart): summary.json without its wall times and thread count,
# log.txt without the lines of wall time and threads, the VTU and PVD files with deal.II's
# date line blanked (unless STRICT_HEADERS is ON), checkpoint.h5 only that it is there,
# any other file byte for byte.
function(rc_comparable file out)
  get_filename_component(name "${file}" NAME)
  if(name STREQUAL "summary.json")
    file(READ "${file}" text)
    string(REGEX REPLACE "\n *\"(threads|steps_run|wall_time_s|triangle_steps_per_second)\": [^\n]*" "" text "${text}")
    # what each effect cost: wall times, and "threads waiting" on several threads only
    string(REGEX REPLACE ",\n  \"effects\": \\[[^]]*\\]" "" text "${text}")
  elseif(name STREQUAL "checkpoint.h5")
    # the state, not a result: its records' padding bytes may differ; what it holds is
    # checked by the restart tests (check_restart.cmake)
    set(text "(checkpoint.h5: see app.restart.*)")
  elseif(name STREQUAL "log.txt")
    file(STRINGS "${file}" lines)
    # (the effect cost table: its header and rows ending in "share%  us per step")
    list(FILTER lines EXCLUDE REGEX "thread\\(s\\)|progress: |triangle-steps/s|checkpoint at t = |us per step$|[0-9]% +[0-9]+\\.[0-9]+$")
    string(JOIN "\n" text ${lines})
  elseif(name MATCHES "\\.(vtu|pvd)$")
    file(READ "${file}" text)
    if(NOT STRICT_HEADERS)
      string(REGEX REPLACE
             "\n#This file was generated by the deal.II library on [0-9/:]+ at [0-9/:]+\n"
             "\n#(date line blanked)\n" text "${text}")
    endif()
  else()
    file(SHA256 "${file}" text)
  endif()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()
