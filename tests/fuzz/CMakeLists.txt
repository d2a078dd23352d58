# libFuzzer targets, one per parser (tests/fuzz/<Format>Fuzz.cpp), built by the `fuzz` preset
# (PARLEY_FUZZ=ON) instead of the normal build. The preset puts ASan + UBSan on everything; here
# the parsers get libFuzzer's coverage instrumentation (-fsanitize=fuzzer-no-link) and the
# targets its driver (-fsanitize=fuzzer). See tests/fuzz/README.md and run-fuzzers.sh.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "PARLEY_FUZZ needs clang (libFuzzer): configure with the fuzz preset")
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
pkg_check_modules(SAMPLERATE REQUIRED IMPORTED_TARGET samplerate)
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMesh REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(TinyGLTF REQUIRED)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
set(_core ${PROJECT_SOURCE_DIR}/core)
# The data layer as parley_base compiles it (every .cpp of core/src/base, so a reader split into
# new files needs no change here), plus the torch-free safetensors reader of the
# hubert area and the character binding file. No libtorch, Qt, rendering or speech code: the build
# stays a few minutes.
file(GLOB_RECURSE _parsers CONFIGURE_DEPENDS ${_core}/src/base/*.cpp)
# ...less what no reader calls: augmentation, metrics, glTF and blend-shape code, tuning. Under the
# sanitizers each costs as much to compile as a reader, and CI builds this tree on two cores.
foreach(_file AudioAugmentation AudioNoise BlendShapeProjection GltfVertices GltfWriter HeapTuning Metrics RankPercentile
              RoomReverb RuntimeTuning SpeedPerturbation TelephoneChannel)
  list(REMOVE_ITEM _parsers ${_core}/src/base/${_file}.cpp)
endforeach()
list(APPEND _parsers ${_core}/src/hubert/SafeTensors.cpp)
# The .parleychar reader and what a binding needs to be read, checked and applied.
foreach(_file CharacterFile CharacterBinding Retargeter Landmarks Similarity)
  list(APPEND _parsers ${_core}/src/character/${_file}.cpp)
endforeach()
find_package(ZLIB REQUIRED)

add_library(parley_fuzz_parsers STATIC ${_parsers})
target_include_directories(parley_fuzz_parsers PUBLIC ${_core}/include ${_core}/src)
target_link_libraries(parley_fuzz_parsers PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::SNDFILE PkgConfig::SAMPLERATE OpenMeshCore PkgConfig::ASSIMP TinyGLTF::TinyGLTF ZLIB::ZLIB)
get_target_property(_om_inc OpenMeshCore INTERFACE_INCLUDE_DIRECTORIES)
if(_om_inc)
  target_include_directories(parley_fuzz_parsers SYSTEM PRIVATE ${_om_inc})
endif()
target_compile_definitions(parley_fuzz_parsers PRIVATE _USE_MATH_DEFINES)
target_compile_options(parley_fuzz_parsers PRIVATE -fsanitize=fuzzer-no-link)
parley_warnings(parley_fuzz_parsers)

# parley_fuzz_target(Format): tests/fuzz/<Format>Fuzz.cpp -> executable <format>-fuzz.
set(PARLEY_FUZZ_TARGETS "")
function(parley_fuzz_target format)
  string(TOLOWER ${format} lower)
  add_executable(${lower}-fuzz ${format}Fuzz.cpp)
  target_link_libraries(${lower}-fuzz PRIVATE parley_fuzz_parsers)
  target_compile_options(${lower}-fuzz PRIVATE -fsanitize=fuzzer)
  target_link_options(${lower}-fuzz PRIVATE -fsanitize=fuzzer)
  parley_warnings(${lower}-fuzz)
  set(PARLEY_FUZZ_TARGETS ${PARLEY_FUZZ_TARGETS} ${lower}-fuzz PARENT_SCOPE)
endfunction()

foreach(_format Npy Pc2 Mdd Obj ObjSequence Off Ply Stl Pickle SafeTensors Zip Wav WeightsCsv WeightsJson
                DatasetManifest IndexList FramePattern CharacterFile)
  parley_fuzz_target(${_format})
endforeach()

# Seed corpora in build/fuzz/corpus/<target>/: the fixtures of tests/data, plus files written by
# Parley's own writers and a few hand-made variants (FuzzSeeds.cpp), so nothing binary is committed.
add_executable(parley-fuzz-seeds FuzzSeeds.cpp)
target_link_libraries(parley-fuzz-seeds PRIVATE parley_fuzz_parsers)
parley_warnings(parley-fuzz-seeds)
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/corpus/.stamp
  COMMAND parley-fuzz-seeds ${PROJECT_SOURCE_DIR}/tests/data ${CMAKE_BINARY_DIR}/corpus
  COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_BINARY_DIR}/corpus/.stamp
  DEPENDS parley-fuzz-seeds
  COMMENT "Writing the fuzz seed corpora")
add_custom_target(parley-fuzz-corpus ALL DEPENDS ${CMAKE_BINARY_DIR}/corpus/.stamp)
# run-fuzzers.sh reads the list of targets from here.
file(WRITE ${CMAKE_BINARY_DIR}/fuzz-targets.txt "")
foreach(_target IN LISTS PARLEY_FUZZ_TARGETS)
  file(APPEND ${CMAKE_BINARY_DIR}/fuzz-targets.txt "${_target}\n")
endforeach()
