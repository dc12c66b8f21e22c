# Unit and verification tests: every tests/unit/<name>_test.cc is one Google Test
# program. Its labels come from a line '// ctest-labels: a b c' in the file.
file(GLOB RC_FDEM_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cc)
foreach(test_source ${RC_FDEM_UNIT_TESTS})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(${test_name} ${test_source})
  target_link_libraries(${test_name} rc_fdem_lib GTest::gtest GTest::gtest_main)
  deal_ii_setup_target(${test_name})
  add_test(NAME ${test_name} COMMAND ${test_name})
  file(STRINGS ${test_source} label_line REGEX "^// ctest-labels:" LIMIT_COUNT 1)
  if(label_line)
    string(REGEX REPLACE "^// ctest-labels: *" "" labels "${label_line}")
    string(REPLACE " " ";" labels "${labels}")
  else()
    set(labels unit)
  endif()
  # Waiting threads sleep rather than spin: a busy machine (ctest -j2) stays fast.
  set_tests_properties(${test_name} PROPERTIES LABELS "${labels}"
                       ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
endforeach()
# the fast impacts of the stability suite run on two threads (tests/unit/fast_impact_case.h)
set_tests_properties(stability_impact_20_m_per_s_test stability_impact_50_m_per_s_test
                     PROPERTIES PROCESSORS 2)

# doc/parameters.md must be what the program prints.
add_test(NAME doc_parameters_up_to_date
  COMMAND ${CMAKE_COMMAND} -DRC_FDEM=$<TARGET_FILE:rc_fdem> -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_parameter_doc.cmake)
set_tests_properties(doc_parameters_up_to_date PROPERTIES LABELS "doc;cli")
# makes the damaged checkpoints of the app.restart.corrupt.* tests
add_executable(checkpoint_tamper tools/checkpoint_tamper.cc)
deal_ii_setup_target(checkpoint_tamper)

include(app_tests.cmake)
