# parley-cli: one file per verb (commands/*Command.cpp), each registering itself with the
# CommandRegistry, so adding a verb touches no shared list.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(parley-cli ${cli_sources})
target_include_directories(parley-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(parley-cli PRIVATE parley::core)
target_compile_definitions(parley-cli PRIVATE PARLEY_VERSION="${PROJECT_VERSION}"
                                              PARLEY_RESOURCE_DIR="${PARLEY_RESOURCE_DIR}"
                                              PARLEY_INSTALLED_RESOURCE_DIR="${CMAKE_INSTALL_FULL_DATADIR}/parley")
parley_warnings(parley-cli)
install(TARGETS parley-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
