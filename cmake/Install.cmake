# `cmake --install BUILD [--prefix DIR]`: the crowd program, and the method as libraries with
# their headers and a CMake package, so that another project can embed it:
#
#   find_package(VectorCrowd REQUIRED)
#   target_link_libraries(my_tool PRIVATE VectorCrowd::retarget)   # also ::assets, ::acquire
#
# VectorCrowd::retarget is the method and its CPU reference (no Vulkan); ::assets adds BVH and
# glTF in and out (tinygltf), ::acquire the paper's acquisition (OpenCV). The renderer stays in
# the program: its shaders and Vulkan set-up are not an API.
include(CMakePackageConfigHelpers)

set(CROWD_CMAKE_PACKAGE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/VectorCrowd")

install(TARGETS crowd RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
# The libraries' own dependencies travel with them: the embedded built-in scenes and skeletons,
# the GLM conventions, and the interface targets that name third-party libraries.
set_target_properties(crowd_builtin_data PROPERTIES EXPORT_NAME builtin_data)
set_target_properties(crowd_glm PROPERTIES EXPORT_NAME glm_conventions)
set_target_properties(crowd_warnings PROPERTIES EXPORT_NAME warnings)
install(TARGETS crowd_retarget crowd_assets crowd_acquire crowd_builtin_data crowd_glm crowd_warnings crowd_opencv
        EXPORT VectorCrowdTargets
        ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
        INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
foreach(room IN ITEMS retarget assets acquire)
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/${room}/" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/${room}"
          FILES_MATCHING PATTERN "*.h")
endforeach()
install(EXPORT VectorCrowdTargets NAMESPACE VectorCrowd:: DESTINATION "${CROWD_CMAKE_PACKAGE_DIR}")

configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/VectorCrowdConfig.cmake.in"
                              "${PROJECT_BINARY_DIR}/VectorCrowdConfig.cmake"
                              INSTALL_DESTINATION "${CROWD_CMAKE_PACKAGE_DIR}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/VectorCrowdConfigVersion.cmake"
                                 COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/VectorCrowdConfig.cmake" "${PROJECT_BINARY_DIR}/VectorCrowdConfigVersion.cmake"
        DESTINATION "${CROWD_CMAKE_PACKAGE_DIR}")
