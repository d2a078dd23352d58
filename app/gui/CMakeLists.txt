# parley: the desktop application. Only wiring lives here (main, main window, command line);
# everything reusable is in parley_widgets. As in widgets/, the sources compile as an object
# library that needs core's headers only, so they build while core (and libtorch) still compile.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Multimedia Charts)
# Everything but main() is an object library, so tests/app can build the main window as the app does.
file(GLOB gui_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
list(REMOVE_ITEM gui_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(parley_gui_objects OBJECT ${gui_sources})
set_target_properties(parley_gui_objects PROPERTIES AUTOMOC ON)
target_include_directories(parley_gui_objects PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(parley_gui_objects PRIVATE parley_widgets_objects)
target_compile_definitions(parley_gui_objects PRIVATE PARLEY_VERSION="${PROJECT_VERSION}")
parley_warnings(parley_gui_objects)

add_executable(parley main.cpp $<TARGET_OBJECTS:parley_gui_objects>)
target_include_directories(parley PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(parley PRIVATE parley_widgets parley_synth)
target_compile_definitions(parley PRIVATE PARLEY_VERSION="${PROJECT_VERSION}")
parley_warnings(parley)
install(TARGETS parley RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The embedded default (model, samples, icons) is installed once, for the CLI too, by packaging/.
