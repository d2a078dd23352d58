# One GoogleTest executable per area (tests/<area>/*.cpp). Fixtures are made inside the tests;
# data paths come from CMake (PARLEY_TEST_DATA_DIR, PARLEY_RESOURCE_DIR), never from the cwd.
# Each suite is labelled with its area (base, synth, model, hubert, cli, widgets); GL tests are
# labelled gl and need a display (run under xvfb-run).
find_package(GTest REQUIRED)
include(GoogleTest)

set(PARLEY_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# parley_test_suite(NAME DIR LABEL LIBS...)
function(parley_test_suite name dir label)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main GTest::gmock)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(${name} PRIVATE
    PARLEY_TEST_DATA_DIR="${PARLEY_TEST_DATA_DIR}"
    PARLEY_RESOURCE_DIR="${PARLEY_RESOURCE_DIR}"
    PARLEY_CLI_PATH="$<TARGET_FILE:parley-cli>"
    PARLEY_BINARY_DIR="${CMAKE_BINARY_DIR}")
  parley_warnings(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

parley_test_suite(parley_tests_base base base parley_base)
parley_test_suite(parley_tests_synth synth synth parley_synth)
parley_test_suite(parley_tests_model model model parley_model parley_synth)
parley_test_suite(parley_tests_hubert hubert hubert parley_hubert parley::torch)
parley_test_suite(parley_tests_cli cli cli parley_base)
if(TARGET parley_tests_cli)
  add_dependencies(parley_tests_cli parley-cli)
endif()
if(PARLEY_WITH_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/widgets)
  include(${CMAKE_CURRENT_SOURCE_DIR}/widgets/Tests.cmake OPTIONAL)
endif()
