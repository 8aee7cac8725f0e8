# The method itself, pure C++20: no Vulkan, GLFW or engine/ code may enter here (DESIGN.md §2).
file(GLOB retarget_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")

find_package(Threads REQUIRED)
add_library(crowd_retarget STATIC ${retarget_sources})
target_include_directories(crowd_retarget PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>" "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
set_target_properties(crowd_retarget PROPERTIES EXPORT_NAME retarget)
target_link_libraries(crowd_retarget
  PUBLIC crowd_glm nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE crowd_builtin_data crowd_warnings)
# Where a scene's relative glTF and BVH paths are looked for after the scene's folder
# (retarget/kind_asset.h): the shared data beside the source tree, unless CROWD_DATA_DIR says.
target_compile_definitions(crowd_retarget PRIVATE CROWD_DEFAULT_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
