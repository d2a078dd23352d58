# Installation layout and the Debian package (CPack). `cmake --build build/release --target package`
# writes parley_<version>_amd64.deb; `apt install ./parley_*.deb` pulls in its dependencies.
install(DIRECTORY ${PARLEY_RESOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/parley
        PATTERN "*.md" EXCLUDE)
if(PARLEY_WITH_GUI)
  install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/linux/org.parley.Parley.desktop
          DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/linux/org.parley.Parley.metainfo.xml
          DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
  install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/linux/org.parley.Parley.svg
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
endif()
install(FILES ${CMAKE_SOURCE_DIR}/LICENSE ${CMAKE_SOURCE_DIR}/README.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR})

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME parley)
set(CPACK_PACKAGE_VENDOR "Parley developers")
set(CPACK_PACKAGE_CONTACT "Parley developers <dev@parley.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Speech-driven 3D face animation with composite and regional facial movements")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_INSTALL_DIRECTORY /usr)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_LICENSE "GPL-3.0-or-later")
# Shared-library dependencies come from dpkg-shlibdeps; the rest are runtime needs it cannot see:
# an optimised BLAS (libtorch is 10-20x slower on the reference BLAS), espeak-ng's voice data,
# the Qt platform plugins and Mesa's GL drivers.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(_parley_depends "libopenblas0-pthread, espeak-ng-data")
if(PARLEY_WITH_GUI)
  string(APPEND _parley_depends ", qt6-qpa-plugins, libgl1-mesa-dri")
endif()
set(CPACK_DEBIAN_PACKAGE_DEPENDS "${_parley_depends}")
# eval-speech aligns phones with PocketSphinx's English acoustic model; everything else runs without it.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "pocketsphinx-en-us")
# synth --engines festival runs festival with these voices; nothing else needs them.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "festival, festvox-kdlpc16k, festvox-us-slt-hts")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "Parley turns speech into animated 3D face meshes.\n It implements Wu et al. (ACM MM 2023): speech features modulated by the style\n statistics of a reference clip, decoded by a non-autoregressive residual conv\n network, and mapped to vertex offsets through one sparse embedding matrix.\n Animates your own character (fitted from landmarks), and exports OBJ\n sequences, PC2 and MDD point caches, NPY and glTF blend shapes.")
include(CPack)
