# cmake --install: the runtime libraries (static and shared), their public headers, seamless-bake and
# seamless-play (when built), the CMake package (find_package(seamless CONFIG)) and pkg-config files.
include(CMakePackageConfigHelpers)

set(SEAMLESS_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/seamless" CACHE STRING
    "Where the CMake package goes, relative to the prefix")

install(TARGETS seamless_runtime seamless_runtime_shared seamless_runtime_gles seamless_runtime_gles_shared
        EXPORT seamlessRuntimeTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime NAMELINK_COMPONENT runtime
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
# The public headers only (runtime/src stays private).
install(FILES ${PROJECT_SOURCE_DIR}/runtime/include/seamless/seamless.h
              ${PROJECT_SOURCE_DIR}/runtime/include/seamless/seamless.hpp
              ${PROJECT_SOURCE_DIR}/runtime/include/seamless/seam_format.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/seamless COMPONENT runtime)
install(EXPORT seamlessRuntimeTargets NAMESPACE seamless:: FILE seamlessRuntimeTargets.cmake
        DESTINATION ${SEAMLESS_INSTALL_CMAKEDIR} COMPONENT runtime)
foreach(t seamless_runtime seamless_runtime_shared seamless_runtime_gles seamless_runtime_gles_shared)
  string(REPLACE "seamless_" "" exported ${t})
  set_target_properties(${t} PROPERTIES EXPORT_NAME ${exported})
endforeach()

set(seamless_tools "")
if(TARGET seamless-bake)
  list(APPEND seamless_tools seamless-bake)
  set_target_properties(seamless-bake PROPERTIES EXPORT_NAME bake)
  install(TARGETS seamless-bake EXPORT seamlessToolTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tools)
  install(EXPORT seamlessToolTargets NAMESPACE seamless:: FILE seamlessToolTargets.cmake
          DESTINATION ${SEAMLESS_INSTALL_CMAKEDIR} COMPONENT tools)
endif()
if(TARGET seamless-play)
  install(TARGETS seamless-play RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tools)
endif()

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/seamlessConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/seamlessConfig.cmake
                              INSTALL_DESTINATION ${SEAMLESS_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/seamlessConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/seamlessConfig.cmake ${PROJECT_BINARY_DIR}/seamlessConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/SeamlessAddTransition.cmake
        DESTINATION ${SEAMLESS_INSTALL_CMAKEDIR} COMPONENT runtime)

# pkg-config: seamless (the GL-free core) and seamless-gles (the renderer; requires seamless). Static
# linking adds Libs.private (pkg-config --static).
# Relocatable: the prefix is found from the .pc file's own place (pkg-config's ${pcfiledir}).
file(RELATIVE_PATH SEAMLESS_PC_TO_PREFIX "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
foreach(pc seamless seamless-gles)
  configure_file(${PROJECT_SOURCE_DIR}/cmake/${pc}.pc.in ${PROJECT_BINARY_DIR}/${pc}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/${pc}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT runtime)
endforeach()
