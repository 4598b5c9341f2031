# Installation: the library (shared with soname, static), the header, a relocatable CMake
# package (rvk::rvk, rvk::rvk_static) and rvk.pc.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS rvk rvk_static EXPORT rvkTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES "${PROJECT_SOURCE_DIR}/include/rvk/rvk.h" "${PROJECT_SOURCE_DIR}/include/rvk/rvk.hpp"
  "${PROJECT_BINARY_DIR}/include/rvk/rvk_version.h"
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rvk)
install(EXPORT rvkTargets NAMESPACE rvk:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rvk)
configure_package_config_file(cmake/rvkConfig.cmake.in "${PROJECT_BINARY_DIR}/rvkConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rvk)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/rvkConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES "${PROJECT_BINARY_DIR}/rvkConfig.cmake" "${PROJECT_BINARY_DIR}/rvkConfigVersion.cmake"
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rvk)
configure_file(cmake/rvk.pc.in "${PROJECT_BINARY_DIR}/rvk.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/rvk.pc" DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
