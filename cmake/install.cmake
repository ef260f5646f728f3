# What `cmake --install build [--prefix P]` puts in place: the program (bin/torslip), the library
# torslip_core as lib/libtorslip_core.a with the public headers (include/torslip/), and
# lib/cmake/torslip/torslipConfig.cmake, so that another project's
#   find_package(torslip)  and  target_link_libraries(app PRIVATE torslip::torslip)
# build against it (tests/install/ checks it). Included by CMakeLists.txt.
include(CMakePackageConfigHelpers)
include(GNUInstallDirs)

set_target_properties(torslip_core PROPERTIES EXPORT_NAME torslip)
add_library(torslip::torslip ALIAS torslip_core)
set(TORSLIP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/torslip)

install(TARGETS torslip RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS torslip_core EXPORT torslipTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/torslip DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT torslipTargets NAMESPACE torslip:: DESTINATION ${TORSLIP_CMAKE_DIR})
configure_package_config_file(cmake/torslipConfig.cmake.in ${CMAKE_BINARY_DIR}/torslipConfig.cmake
                              INSTALL_DESTINATION ${TORSLIP_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/torslipConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/torslipConfig.cmake ${CMAKE_BINARY_DIR}/torslipConfigVersion.cmake
        DESTINATION ${TORSLIP_CMAKE_DIR})

# The check: an install into a temporary prefix, and a small outside project built against it
# (not under the sanitizers, whose runtime the outside project would have to link as well).
if(TORSLIP_TESTS AND NOT TORSLIP_SANITIZE)
  add_test(NAME install_consumer
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/install/check_install.sh ${CMAKE_BINARY_DIR}
                   ${CMAKE_COMMAND} ${CMAKE_CXX_COMPILER}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(install_consumer PROPERTIES LABELS unit TIMEOUT 600)
endif()
