# Other tools' formats: BVH motion in and out, glTF characters (skins, meshes) in and animation
# out. Depends on retarget/ (and tinygltf, from Debian's libtinygltf-dev); used by tools/ and by
# engine/ (meshes). retarget/ never includes it (retarget/README.md).
file(GLOB assets_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")

find_package(TinyGLTF REQUIRED)
add_library(crowd_assets STATIC ${assets_sources})
target_include_directories(crowd_assets PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>" "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
set_target_properties(crowd_assets PROPERTIES EXPORT_NAME assets)
target_link_libraries(crowd_assets PUBLIC crowd_retarget PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json crowd_warnings)
