# parley_widgets: the Qt layer (document + undo, viewport, timeline, library, mixer, inspector,
# training monitor, export). It links core but never sees torch: core's public headers are pimpl.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets OpenGL OpenGLWidgets Multimedia Charts)
find_package(glm CONFIG QUIET)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)   # core's character headers (Similarity) use Eigen types

file(GLOB_RECURSE widget_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*/*.h)

# The sources compile as an object library that sees only core's headers, not its libraries,
# so moc and the compiler need not wait for core (and libtorch) to be built; the static library
# then adds the link dependencies.
add_library(parley_widgets_objects OBJECT ${widget_sources})
set_target_properties(parley_widgets_objects PROPERTIES AUTOMOC ON)
target_include_directories(parley_widgets_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/core/include)
target_link_libraries(parley_widgets_objects PUBLIC
  Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Multimedia Qt6::Charts Eigen3::Eigen)
if(TARGET glm::glm)
  target_link_libraries(parley_widgets_objects PUBLIC glm::glm)
endif()
target_compile_definitions(parley_widgets_objects PRIVATE
  PARLEY_VERSION="${PROJECT_VERSION}"
  PARLEY_RESOURCE_DIR="${PARLEY_RESOURCE_DIR}"
  PARLEY_INSTALLED_RESOURCE_DIR="${CMAKE_INSTALL_FULL_DATADIR}/parley")
parley_warnings(parley_widgets_objects)

add_library(parley_widgets STATIC $<TARGET_OBJECTS:parley_widgets_objects>)
# synth: the training monitor generates corpora; hubert: Preferences checks the HuBERT weights;
# character: the Character panel fits and binds a user's head mesh.
target_link_libraries(parley_widgets PUBLIC parley_widgets_objects parley_base parley_model parley_synth parley_hubert parley_character parley_blendshape)
