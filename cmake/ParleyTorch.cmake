# Finds Debian's libtorch and exposes it as the imported target parley::torch with its
# include directories marked SYSTEM (its headers are noisy under -Wextra).
if(NOT TARGET parley::torch)
  find_package(Torch REQUIRED)
  add_library(parley_torch INTERFACE)
  target_link_libraries(parley_torch INTERFACE ${TORCH_LIBRARIES})
  target_include_directories(parley_torch SYSTEM INTERFACE ${TORCH_INCLUDE_DIRS})
  add_library(parley::torch ALIAS parley_torch)
endif()
