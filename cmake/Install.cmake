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
# The headers a consumer may include: every header of the three rooms except those that name
# OpenCV or tinygltf, directly or through another of the rooms' headers. Those two libraries are
# private to acquire/ and assets/ (their static libraries link them; their entry headers do not
# include them), so a consumer needs neither's headers to compile.
file(GLOB_RECURSE crowd_room_headers RELATIVE "${PROJECT_SOURCE_DIR}" CONFIGURE_DEPENDS
     "${PROJECT_SOURCE_DIR}/retarget/*.h" "${PROJECT_SOURCE_DIR}/assets/*.h" "${PROJECT_SOURCE_DIR}/acquire/*.h")
set(crowd_private_headers "")
foreach(header IN LISTS crowd_room_headers)
  file(STRINGS "${PROJECT_SOURCE_DIR}/${header}" names_library REGEX "#[ \t]*include[ \t]*[<\"](opencv2/|tiny_gltf)")
  if(names_library)
    list(APPEND crowd_private_headers "${header}")
  endif()
endforeach()
set(crowd_grew TRUE)
while(crowd_grew)
  set(crowd_grew FALSE)
  foreach(header IN LISTS crowd_room_headers)
    if(header IN_LIST crowd_private_headers)
      continue()
    endif()
    file(STRINGS "${PROJECT_SOURCE_DIR}/${header}" includes REGEX "#[ \t]*include[ \t]*\"")
    foreach(private IN LISTS crowd_private_headers)
      string(FIND "${includes}" "\"${private}\"" at)
      if(NOT at EQUAL -1)
        list(APPEND crowd_private_headers "${header}")
        set(crowd_grew TRUE)
        break()
      endif()
    endforeach()
  endforeach()
endwhile()
foreach(header IN LISTS crowd_room_headers)
  if(NOT header IN_LIST crowd_private_headers)
    get_filename_component(folder "${header}" DIRECTORY)
    install(FILES "${PROJECT_SOURCE_DIR}/${header}" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/${folder}")
  endif()
endforeach()
install(EXPORT VectorCrowdTargets NAMESPACE VectorCrowd:: DESTINATION "${CROWD_CMAKE_PACKAGE_DIR}")

configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/VectorCrowdConfig.cmake.in"
                              "${PROJECT_BINARY_DIR}/VectorCrowdConfig.cmake"
                              INSTALL_DESTINATION "${CROWD_CMAKE_PACKAGE_DIR}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/VectorCrowdConfigVersion.cmake"
                                 COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/VectorCrowdConfig.cmake" "${PROJECT_BINARY_DIR}/VectorCrowdConfigVersion.cmake"
        DESTINATION "${CROWD_CMAKE_PACKAGE_DIR}")
