# parley_warnings(target): our own code builds with -Wall -Wextra and no warnings.
# Third-party headers (torch, Qt, OpenMesh, Eigen) are included as SYSTEM so their
# warnings do not drown ours.
function(parley_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-unused-parameter)
  if(PARLEY_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
