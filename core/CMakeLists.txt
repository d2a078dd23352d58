# Parley's core: plain C++17, no Qt anywhere. One static library per area so a change in one
# area rebuilds only that area; parley::core links them all.
include(ParleyTorch)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
pkg_check_modules(SAMPLERATE REQUIRED IMPORTED_TARGET samplerate)
pkg_check_modules(ESPEAKNG REQUIRED IMPORTED_TARGET espeak-ng)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMesh REQUIRED)
# assimp imports FBX/glTF/Collada characters. Through pkg-config (just -lassimp): Debian 12's
# CMake package (assimp-5.2) also puts draco, minizip and a static librt on every link line.
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
find_package(nlohmann_json 3 REQUIRED)
# glTF 2.0 export (blend shapes). Debian ships tinygltf as a shared library with its own config.
find_package(TinyGLTF REQUIRED)

# parley_area(NAME DIR): a static library of every .cpp under src/DIR.
function(parley_area name dir)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${dir}/*.cpp)
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  parley_warnings(${name})
endfunction()

# Data layer: audio, meshes, npy/pickle, datasets, exports, metrics.
parley_area(parley_base base)
target_link_libraries(parley_base
  PUBLIC Eigen3::Eigen
  PRIVATE PkgConfig::SNDFILE PkgConfig::SAMPLERATE nlohmann_json::nlohmann_json)
target_link_libraries(parley_base PRIVATE OpenMeshCore PkgConfig::ASSIMP TinyGLTF::TinyGLTF)
get_target_property(_om_inc OpenMeshCore INTERFACE_INCLUDE_DIRECTORIES)
if(_om_inc)
  target_include_directories(parley_base SYSTEM PRIVATE ${_om_inc})
endif()
target_compile_definitions(parley_base PRIVATE _USE_MATH_DEFINES)

# Offscreen CPU rendering (software rasteriser, PNG output) for the CLI, docs and thumbnails.
find_package(ZLIB REQUIRED)
parley_area(parley_render render)
target_link_libraries(parley_render PUBLIC parley_base PRIVATE ZLIB::ZLIB)

# The procedural head, its rig and the espeak-ng driven synthetic corpus.
parley_area(parley_synth synth)
target_link_libraries(parley_synth PUBLIC parley_base parley_render
  PRIVATE PkgConfig::ESPEAKNG nlohmann_json::nlohmann_json)
# flite, the corpus' second speech engine (voices from recorded speakers). Debian's flite1-dev
# has no pkg-config file: the voice, language and lexicon libraries are found one by one.
find_path(FLITE_INCLUDE_DIR flite/flite.h REQUIRED)
set(_flite_libs "")
foreach(_lib flite_cmu_us_slt flite_cmu_us_rms flite_cmu_us_awb flite_cmu_us_kal16 flite_usenglish flite_cmulex flite)
  find_library(FLITE_${_lib}_LIBRARY ${_lib} REQUIRED)
  list(APPEND _flite_libs ${FLITE_${_lib}_LIBRARY})
endforeach()
target_include_directories(parley_synth SYSTEM PRIVATE ${FLITE_INCLUDE_DIR})
target_link_libraries(parley_synth PRIVATE ${_flite_libs} m)

# HuBERT / wav2vec 2.0 in libtorch and the safetensors reader.
parley_area(parley_hubert hubert)
# torch stays PRIVATE: its public headers are torch-free, so every user that needs torch says so
# itself and the boundary is checked by the build (the layer and model headers live in src/).
target_link_libraries(parley_hubert PUBLIC parley_base PRIVATE parley::torch nlohmann_json::nlohmann_json)
target_precompile_headers(parley_hubert PRIVATE <torch/torch.h>)
# The precompiled torch header pays only in sources that use torch: forced into one that does not,
# it costs as much again as the source itself (ModelConfig.cpp: 20 s alone, 37 s with it).
set_source_files_properties(
  src/hubert/HubertConfig.cpp src/hubert/Precision.cpp src/hubert/SafeTensors.cpp src/hubert/WeightNames.cpp
  src/hubert/WeightsLocation.cpp
  PROPERTIES SKIP_PRECOMPILE_HEADERS ON)

# The paper's network, training, inference, checkpoints. Public headers never include
# torch (pimpl), so widgets/ and the GUI never compile torch headers.
parley_area(parley_model model)
target_link_libraries(parley_model PUBLIC parley_base PRIVATE parley_hubert parley_synth parley_speech parley::torch nlohmann_json::nlohmann_json)
target_precompile_headers(parley_model PRIVATE <torch/torch.h>)
set_source_files_properties(
  src/model/AugmentationConfig.cpp src/model/BlasThreads.cpp src/model/ElementLocality.cpp src/model/Evaluation.cpp
  src/model/ModelConfig.cpp src/model/Regions.cpp src/model/RunningSpeechLevel.cpp src/model/SilenceGate.cpp
  src/model/TrainingRecords.cpp src/model/Windowing.cpp src/model/distributed/DistributedEnvironment.cpp
  src/model/distributed/LocalLauncher.cpp
  PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
# Data-parallel training on c10d (TCPStore, ProcessGroupGloo, Reducer), all inside libtorch (whose
# CMake config defines USE_C10D_GLOO); its Gloo headers come from libgloo-dev. Debian's libtorch-dev lacks one header reducer.hpp includes:
# a stand-in (model/distributed/compat) fills in only when the real one is absent.
find_path(GLOO_INCLUDE_DIR gloo/algorithm.h REQUIRED)
target_include_directories(parley_model SYSTEM PRIVATE ${GLOO_INCLUDE_DIR})
set(_dist_autograd torch/csrc/distributed/autograd/context/context.h)
set(_have_dist_autograd OFF)
foreach(_dir IN LISTS TORCH_INCLUDE_DIRS)
  if(EXISTS "${_dir}/${_dist_autograd}")
    set(_have_dist_autograd ON)
  endif()
endforeach()
if(NOT _have_dist_autograd)
  target_include_directories(parley_model SYSTEM PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/model/distributed/compat)
endif()
# NCCL for ranks on CUDA: only with a CUDA libtorch (TorchConfig fills TORCH_CUDA_LIBRARIES) that
# ships ProcessGroupNCCL.hpp; Debian's CPU-only one has the header but no CUDA.
set(PARLEY_WITH_NCCL OFF)
foreach(_dir IN LISTS TORCH_INCLUDE_DIRS)
  if(TORCH_CUDA_LIBRARIES AND EXISTS "${_dir}/torch/csrc/distributed/c10d/ProcessGroupNCCL.hpp")
    set(PARLEY_WITH_NCCL ON)
  endif()
endforeach()
if(PARLEY_WITH_NCCL)
  target_compile_definitions(parley_model PRIVATE PARLEY_WITH_NCCL)
endif()
message(STATUS "Parley: NCCL for data-parallel CUDA ranks: ${PARLEY_WITH_NCCL}")

# Characters: fitting the model's template to a user's own head mesh and retargeting onto it.
parley_area(parley_character character)
target_link_libraries(parley_character PUBLIC parley_base PRIVATE parley_synth parley_render ZLIB::ZLIB
                      nlohmann_json::nlohmann_json OpenMeshCore OpenMeshTools)
if(_om_inc)
  target_include_directories(parley_character SYSTEM PRIVATE ${_om_inc})
endif()
target_compile_definitions(parley_character PRIVATE _USE_MATH_DEFINES)

# Speech analysis: phone timings by PocketSphinx (forced alignment, phone decoding) and lip
# metrics of an animation against them. PocketSphinx stays PRIVATE: no public header includes it.
pkg_check_modules(POCKETSPHINX REQUIRED pocketsphinx)
pkg_get_variable(POCKETSPHINX_MODELDIR pocketsphinx modeldir)
parley_area(parley_speech speech)
# Its pkg-config file lists include folders Debian does not have (/usr/include/sphinxbase); keep
# the ones that exist, as system headers so their warnings are not ours.
set(_ps_inc "")
foreach(_dir IN LISTS POCKETSPHINX_INCLUDE_DIRS)
  if(EXISTS "${_dir}")
    list(APPEND _ps_inc "${_dir}")
  endif()
endforeach()
target_include_directories(parley_speech SYSTEM PRIVATE ${_ps_inc})
target_link_libraries(parley_speech PUBLIC parley_base
  PRIVATE parley_synth ${POCKETSPHINX_LINK_LIBRARIES} nlohmann_json::nlohmann_json)
target_compile_definitions(parley_speech PRIVATE PARLEY_POCKETSPHINX_MODELDIR="${POCKETSPHINX_MODELDIR}")

# Blend shapes of a trained model (W's elements as named targets, on the template or a character)
# and their export, shared by the CLI and the GUI.
parley_area(parley_blendshape blendshape)
target_link_libraries(parley_blendshape PUBLIC parley_base parley_model parley_character)

add_library(parley_core INTERFACE)
target_link_libraries(parley_core INTERFACE parley_base parley_render parley_synth parley_hubert parley_model
                      parley_character parley_speech parley_blendshape)
add_library(parley::core ALIAS parley_core)
