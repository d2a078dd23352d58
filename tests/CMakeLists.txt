# One GoogleTest executable per area (tests/<area>/*.cpp). Fixtures are made inside the tests;
# data paths come from CMake (PARLEY_TEST_DATA_DIR, PARLEY_RESOURCE_DIR), never from the cwd.
# Each suite is labelled with its area (base, synth, model, hubert, speech, render, cli, widgets); GL tests are
# labelled gl and need a display (run under xvfb-run).
find_package(GTest REQUIRED)
find_package(nlohmann_json 3 QUIET)  # imported targets are directory-scoped: core's find is not visible here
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
if(TARGET parley_tests_base)
  # The fuzz findings' regression tests call internal checks (ZipRecordCheck) through core/src/base.
  target_include_directories(parley_tests_base PRIVATE ${CMAKE_SOURCE_DIR}/core/src)
endif()
parley_test_suite(parley_tests_synth synth synth parley_synth)
parley_test_suite(parley_tests_model model model parley_model parley_synth parley::torch)
if(TARGET parley_tests_model)
  # Model tests check internals (the modulation math, the loss) through core/src/model headers.
  target_include_directories(parley_tests_model PRIVATE ${CMAKE_SOURCE_DIR}/core/src)
  target_link_libraries(parley_tests_model PRIVATE nlohmann_json::nlohmann_json)
endif()
# Data-parallel training: ranks are parley-cli processes on c10d; the tests read their
# checkpoints through core/src/model and reuse the model suite's tiny corpus.
parley_test_suite(parley_tests_distributed distributed distributed parley_model parley_synth parley::torch)
if(TARGET parley_tests_distributed)
  target_include_directories(parley_tests_distributed PRIVATE ${CMAKE_SOURCE_DIR}/core/src ${CMAKE_CURRENT_SOURCE_DIR}/model)
  add_dependencies(parley_tests_distributed parley-cli)
endif()
parley_test_suite(parley_tests_hubert hubert hubert parley_hubert parley::torch)
if(TARGET parley_tests_hubert)
  # The layer-level tests reach the model through core/src/hubert, which only core and they see.
  target_include_directories(parley_tests_hubert PRIVATE ${CMAKE_SOURCE_DIR}/core/src)
endif()
parley_test_suite(parley_tests_character character character parley_character parley_synth parley_render)
if(TARGET parley_tests_character)
  # Character tests snap landmarks with the BVH from core/src/character.
  target_include_directories(parley_tests_character PRIVATE ${CMAKE_SOURCE_DIR}/core/src)
  target_compile_definitions(parley_tests_character PRIVATE _USE_MATH_DEFINES)
  target_link_libraries(parley_tests_character PRIVATE nlohmann_json::nlohmann_json)  # to damage a file's header
endif()
parley_test_suite(parley_tests_speech speech speech parley_speech parley_synth)
# The software renderer against PNG baselines (tests/render/baselines; PARLEY_UPDATE_BASELINES=1
# rewrites them), no display needed. Baselines are read back with zlib; one test runs parley-cli render.
find_package(ZLIB REQUIRED)
parley_test_suite(parley_tests_render render render parley_synth parley_character parley_render ZLIB::ZLIB)
if(TARGET parley_tests_render)
  target_compile_definitions(parley_tests_render PRIVATE PARLEY_RENDER_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/render/baselines")
  target_include_directories(parley_tests_render PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli)
  add_dependencies(parley_tests_render parley-cli)
endif()
# Blend-shape exports (glTF, weights tables, projection onto W); read back with tinygltf's loader.
find_package(TinyGLTF QUIET)
if(TinyGLTF_FOUND)
  parley_test_suite(parley_tests_blendshape blendshape blendshape parley_base parley_model parley_character parley_blendshape
                    TinyGLTF::TinyGLTF)
endif()
parley_test_suite(parley_tests_cli cli cli parley_base parley_synth parley_character)
if(TARGET parley_tests_cli)
  add_dependencies(parley_tests_cli parley-cli)
endif()
# GUI suites: widget tests run offscreen (label widgets); GL tests need a display with OpenGL 3.3
# core — run them under `xvfb-run -a ctest -L gl`; without one they skip and say so.
if(PARLEY_WITH_GUI AND TARGET parley_widgets)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Test)
  # parley_gui_test_suite(NAME DIR LABEL ENVIRONMENT LIBS...)
  function(parley_gui_test_suite name dir label environment)
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
    if(NOT sources)
      return()
    endif()
    # Test sources declare no Q_OBJECT classes, so no moc: they compile without waiting for core.
    add_executable(${name} ${sources})
    target_link_libraries(${name} PRIVATE parley_widgets ${ARGN} Qt6::Test GTest::gtest GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE
      PARLEY_RESOURCE_DIR="${PARLEY_RESOURCE_DIR}"
      PARLEY_BINARY_DIR="${CMAKE_BINARY_DIR}"
      PARLEY_GL_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/gl/baselines")
    parley_warnings(${name})
    gtest_discover_tests(${name} PROPERTIES LABELS ${label} ENVIRONMENT "${environment}" DISCOVERY_TIMEOUT 60)
  endfunction()
  parley_gui_test_suite(parley_tests_widgets widgets widgets "QT_QPA_PLATFORM=offscreen")
  if(TARGET parley_tests_widgets)
    # The training monitor's multi-process runs start the real parley-cli.
    target_compile_definitions(parley_tests_widgets PRIVATE PARLEY_CLI_PATH="$<TARGET_FILE:parley-cli>")
    add_dependencies(parley_tests_widgets parley-cli)
  endif()
  parley_gui_test_suite(parley_tests_gl gl gl "QT_QPA_PLATFORM=xcb" parley_synth)
  # The main window itself, built from the app's objects (all but main()); labelled widgets.
  if(TARGET parley_gui_objects)
    parley_gui_test_suite(parley_tests_app app widgets "QT_QPA_PLATFORM=offscreen" parley_synth)
    target_sources(parley_tests_app PRIVATE $<TARGET_OBJECTS:parley_gui_objects>)
    target_include_directories(parley_tests_app PRIVATE ${CMAKE_SOURCE_DIR}/app/gui ${CMAKE_CURRENT_SOURCE_DIR}/widgets)
  endif()
  # What packaging/run-tests.sh builds in this build: the GUI, the CLI and the GUI suites. The core
  # suites run in the Qt-free core build, so compiling them here as well would only cost CI time.
  add_custom_target(parley-gui-tests)
  foreach(_target parley parley-cli parley_tests_widgets parley_tests_gl parley_tests_app)
    if(TARGET ${_target})
      add_dependencies(parley-gui-tests ${_target})
    endif()
  endforeach()
endif()
