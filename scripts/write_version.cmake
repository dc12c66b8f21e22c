# Writes the header with the version and the git commit of the source tree, for
# `rc_fdem --version` and the checkpoints' program_version. Run at configure time and at
# every build (the rc_fdem_version target of CMakeLists.txt), so that a new commit or an
# edit is seen without re-running cmake; the header is rewritten only when its text
# changes, so that source/app/version.cc alone is rebuilt then.
#   cmake -DSOURCE_DIR=... -DOUT=.../rc_fdem_version.h -DVERSION=x.y.z [-DGIT_EXECUTABLE=git] -P write_version.cmake
set(commit "")
if(GIT_EXECUTABLE)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
                  WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE commit
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_status)
  if(NOT git_status EQUAL 0)
    set(commit "")
  else()
    execute_process(COMMAND ${GIT_EXECUTABLE} diff --quiet HEAD
                    WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE git_dirty ERROR_QUIET)
    if(NOT git_dirty EQUAL 0)
      string(APPEND commit "+changes")
    endif()
  endif()
endif()
file(WRITE ${OUT}.new "#define RC_FDEM_VERSION \"${VERSION}\"\n#define RC_FDEM_GIT_COMMIT \"${commit}\"\n")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different ${OUT}.new ${OUT})
