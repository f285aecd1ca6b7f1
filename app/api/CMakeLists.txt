# rendu_library: librendu.so, the library of include/rendu/rendu.h (docs/library.md). It holds the app's layers
# statically and exports the rendu:: names alone (rendu.map), so a program links it and nothing else.
# rendu_api: the interface, compiled once for the library and the Python module (app/python).
add_library(rendu_api OBJECT rendu.cpp)
target_include_directories(rendu_api PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(rendu_api PUBLIC rendu_arrays app_cli app_render PRIVATE rendu_warnings)
# rendu_arrays: meshes given as arrays, checked; on its own, so that the fuzz tree fuzzes it without the pipeline.
add_library(rendu_arrays STATIC mesh_arrays.cpp)
target_include_directories(rendu_arrays PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(rendu_arrays PUBLIC app_scene PRIVATE rendu_warnings)

# The sanitizer and fuzz trees build the interface's file (the fuzzers use it) but no shared library: their runtimes
# link into executables only.
if(RENDU_SANITIZE OR RENDU_SANITIZE_THREAD OR RENDU_FUZZ)
  return()
endif()

add_library(rendu_library SHARED)
add_library(rendu::rendu ALIAS rendu_library)
target_include_directories(rendu_library PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rendu_library PRIVATE rendu_api)
target_link_options(rendu_library PRIVATE "-Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/rendu.map" -Wl,--no-undefined)
set_target_properties(rendu_library PROPERTIES OUTPUT_NAME rendu EXPORT_NAME rendu VERSION ${PROJECT_VERSION} SOVERSION 0
                      LINK_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/rendu.map")

# The CMake package: find_package(rendu CONFIG REQUIRED) and target_link_libraries(app PRIVATE rendu::rendu).
include(CMakePackageConfigHelpers)
install(TARGETS rendu_library EXPORT renduTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT rendu NAMELINK_COMPONENT dev
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_SOURCE_DIR}/include/rendu/rendu.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rendu COMPONENT dev)
install(EXPORT renduTargets NAMESPACE rendu:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rendu COMPONENT dev)
configure_package_config_file(renduConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/renduConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rendu)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/renduConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/renduConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/renduConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rendu COMPONENT dev)
