# Command-line modes that succeed.
#
#   cmake -DRC_FDEM=<program> -DWORK_DIR=<scratch> -DMODE=<mode> [-DSCENE=<scene>]
#         -P check_cli.cmake
#
# MODE help             --help exits 0 and prints the usage (every option, the exit
#                       statuses) on stdout, nothing on stderr.
# MODE version          --version exits 0 and prints "rc_fdem <version>", with the git
#                       commit when the build was configured in a git work tree.
# MODE run              SCENE runs (exit 0, nothing on stderr) and prints EXPECT_REGEX.
# MODE print_parameters --print-parameters exits 0 and prints every subsection and
#                       key entries with their documentation.
# MODE validate         --validate SCENE exits 0, prints the triangle and joint
#                       counts, dt and dt / dt_critical, and writes nothing: the
#                       working folder stays empty, the scene folder unchanged.
cmake_minimum_required(VERSION 3.13) # NEW policies, e.g. no @VAR@ expansion (CMP0053)
include(${CMAKE_CURRENT_LIST_DIR}/test_helpers.cmake)
rc_require(RC_FDEM WORK_DIR MODE)

rc_fresh_dir("${WORK_DIR}")
set(run_dir "${WORK_DIR}/run")
rc_fresh_dir("${run_dir}")

if(MODE STREQUAL "help")
  rc_run(r "${run_dir}" --help)
  rc_expect_status(r 0)
  rc_expect_match(stdout "${r_stdout}" "^usage: rc_fdem" "--threads N" "--validate SCENE" "--version" "--progress S"
                  "--print-parameters" "--help" "exit status: 0 done, 1 input error, 2 usage error, 3")
  rc_expect_match(stderr "${r_stderr}" "^$")

elseif(MODE STREQUAL "version")
  rc_run(r "${run_dir}" --version)
  rc_expect_status(r 0)
  rc_expect_match(stdout "${r_stdout}" "^rc_fdem [0-9]+\\.[0-9]+\\.[0-9]+( \\(git [0-9a-f]+(\\+changes)?\\))?\n$")
  rc_expect_match(stderr "${r_stderr}" "^$")

elseif(MODE STREQUAL "run")
  rc_require(SCENE EXPECT_REGEX)
  rc_copy_scene_folder("${SCENE}" "${WORK_DIR}/input" scene_copy)
  rc_run(r "${run_dir}" --threads 1 "${scene_copy}")
  rc_expect_status(r 0)
  rc_expect_match(stdout "${r_stdout}" "${EXPECT_REGEX}")
  rc_expect_match(stderr "${r_stderr}" "^$")

elseif(MODE STREQUAL "print_parameters")
  rc_run(r "${run_dir}" --print-parameters)
  rc_expect_status(r 0)
  rc_expect_match(stderr "${r_stderr}" "^$")
  # every subsection
  rc_expect_contains(stdout "${r_stdout}"
                     "subsection Model" "subsection Time" "subsection Output"
                     "subsection Material <name>" "subsection Body <name>"
                     "subsection Constraint <name>" "subsection Probe <name>")
  # top-level lists and key entries, each directly after its documentation
  foreach(entry_and_doc
          "Materials|Names of the materials"
          "Bodies|Names of the bodies"
          "Plane model|2D idealisation"
          "End time|Simulated time"
          "Time step|dt_critical"
          "Energy residual bound|energy residual"
          "Directory|Output folder"
          "Young's modulus|Young's modulus E \\[Pa\\]"
          "Poisson's ratio|Poisson's ratio nu"
          "Joint normal penalty|Normal penalty p_n"
          "Joint tangential penalty|Tangential penalty p_t"
          "Mesh|Where the triangles come from"
          "Mesh file|Gmsh: the .msh file"
          "Initial velocity|Initial velocity x; y"
          "Selector|How nodes are chosen"
          "Directions|velocity components"
          "Quantity|displacement \\[m\\] or velocity"
          "Tensile strength|Plausible: 500000 to 2e\\+07 Pa"
          "Allow implausible values|For experts")
    string(REPLACE "|" ";" pair "${entry_and_doc}")
    list(GET pair 0 entry)
    list(GET pair 1 doc)
    # "# <doc ...>" comment lines, then "set <entry> = <default>"
    rc_expect_match(stdout "${r_stdout}"
                    "#[^\n]*${doc}[^\n]*\n([ ]*#[^\n]*\n)*[ ]*set ${entry} +=")
  endforeach()

elseif(MODE STREQUAL "validate")
  rc_require(SCENE)
  rc_copy_scene_folder("${SCENE}" "${WORK_DIR}/input" scene_copy)
  rc_snapshot("${WORK_DIR}/input" input_before)
  rc_run(r "${run_dir}" --validate "${scene_copy}")
  rc_expect_status(r 0)
  set(number "[0-9.]+(e[-+]?[0-9]+)?")
  rc_expect_match(stdout "${r_stdout}"
                  "^rc_fdem: [^\n]+ is valid: [1-9][0-9]* triangles, [0-9]+ joints, dt = ${number} s, dt / dt_critical = ${number}\n$")
  if(DEFINED EXPECT_REGEX AND NOT EXPECT_REGEX STREQUAL "")
    rc_expect_match(stdout "${r_stdout}" "${EXPECT_REGEX}")
  endif()
  rc_expect_match(stderr "${r_stderr}" "^$")
  rc_expect_unchanged("${run_dir}" "" "the working folder (--validate must write nothing)")
  rc_expect_unchanged("${WORK_DIR}/input" "${input_before}" "the scene folder")

else()
  message(FATAL_ERROR "test driver: unknown MODE '${MODE}'")
endif()
message(STATUS "${MODE}: as expected")
