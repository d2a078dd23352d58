# Finds Debian's libtorch and exposes it as the imported target parley::torch with its
# include directories marked SYSTEM (its headers are noisy under -Wextra).
if(NOT TARGET parley::torch)
  find_package(Torch REQUIRED)
  # Torch's imported targets are directory-scoped; tests/ and app/ link parley::torch too.
  foreach(_torch_target torch torch_cpu torch_library torch_cpu_library c10)
    if(TARGET ${_torch_target})
      set_target_properties(${_torch_target} PROPERTIES IMPORTED_GLOBAL TRUE)
    endif()
  endforeach()
  add_library(parley_torch INTERFACE)
  target_link_libraries(parley_torch INTERFACE ${TORCH_LIBRARIES})
  target_include_directories(parley_torch SYSTEM INTERFACE ${TORCH_INCLUDE_DIRS})
  add_library(parley::torch ALIAS parley_torch)
endif()
