# `cmake --install build --prefix P` (docs/extending.md "Installing the SDK"):
#   P/bin/bebal, P/bin/bebal-studio           (RPATH $ORIGIN/../lib: relocatable)
#   P/lib/libbebal.so.X.Y.Z, .so.X.Y, .so      (Bebal::core)
#   P/include/bebal/core/…                     (BEBAL_PUBLIC_HEADERS; the include directory is P/include/bebal)
#   P/lib/cmake/Bebal/                         (find_package(Bebal 0.2 CONFIG) → Bebal::core)
#   P/lib/pkgconfig/bebal.pc                   (pkg-config --cflags --libs bebal)
#   P/share/bebal/worlds/, behaviours.dtd, examples/
# and `cpack -G DEB` (in the build folder) packs the same tree as a Debian package.
include(CMakePackageConfigHelpers)

install(TARGETS bebal_core EXPORT BebalTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} NAMELINK_COMPONENT Development)
foreach(header IN LISTS BEBAL_PUBLIC_HEADERS)
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${header})
  get_filename_component(dir ${rel} DIRECTORY)
  install(FILES ${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/bebal/${dir} COMPONENT Development)
endforeach()

set(BEBAL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Bebal)
install(EXPORT BebalTargets NAMESPACE Bebal:: DESTINATION ${BEBAL_CMAKE_DIR} COMPONENT Development)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/BebalConfig.cmake.in ${PROJECT_BINARY_DIR}/BebalConfig.cmake
                              INSTALL_DESTINATION ${BEBAL_CMAKE_DIR} PATH_VARS CMAKE_INSTALL_DATADIR)
# 0.x: a minor version may break the API, so 0.2 accepts 0.2.* only.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/BebalConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/BebalConfig.cmake ${PROJECT_BINARY_DIR}/BebalConfigVersion.cmake
        DESTINATION ${BEBAL_CMAKE_DIR} COMPONENT Development)

# pkg-config: paths relative to the .pc file, so a moved tree still works.
file(RELATIVE_PATH BEBAL_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" BEBAL_PC_TO_PREFIX "${BEBAL_PC_TO_PREFIX}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/bebal.pc.in ${PROJECT_BINARY_DIR}/bebal.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/bebal.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT Development)

# Resources: the shared world include files, the behaviours DTD and the examples.
set(BEBAL_SHARE_DIR ${CMAKE_INSTALL_DATADIR}/bebal)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/worlds/ DESTINATION ${BEBAL_SHARE_DIR}/worlds)
install(FILES ${PROJECT_SOURCE_DIR}/resources/behaviours.dtd DESTINATION ${BEBAL_SHARE_DIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/ DESTINATION ${BEBAL_SHARE_DIR}/examples)
# The examples include the shipped devices by name (`include "bebal/pioneer.inc"`): an
# installed program finds them in <its folder>/../share/bebal/worlds (core/formats/worldsearchpath).

# Debian package: cpack -G DEB (in the build folder).
set(CPACK_PACKAGE_NAME bebal)
set(CPACK_PACKAGE_VENDOR "Bebal Studio")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "Bebal Studio developers <bebal@localhost>")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# Dependencies from dpkg-shlibdeps (the libraries the programs and libbebal link), the package's
# own libbebal found in its staging tree.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "")
set(CPACK_GENERATOR DEB)
include(CPack)
