# The method itself, pure C++20: no Vulkan, GLFW or engine/ code may enter here (retarget/README.md).
# The paper's steps: curves, cusps, vectorization, the mapping onto each character's surface,
# the reach, and the per-character and per-crowd step the GPU is held to.
set(retarget_method_sources
  method/character_retarget.cpp
  method/crowd_motion.cpp
  method/curve.cpp
  method/curve_mirror.cpp
  method/curve_recorder.cpp
  method/curve_sampling.cpp
  method/curve_scaling.cpp
  method/cusps.cpp
  method/dominant_point_metrics.cpp
  method/grid_mapping.cpp
  method/limited_reach.cpp
  method/motion_surface.cpp
  method/playback_order.cpp
  method/reach.cpp
  method/reach_drop.cpp
  method/reach_fit.cpp
  method/symmetric_eigen.cpp
  method/target_surface.cpp
  method/vector_curve_builder.cpp
  method/vector_curve_json.cpp
  method/vectorize.cpp)
# The chain solvers and joint limits.
set(retarget_ik_sources
  ik/direction_math.cpp
  ik/ik_ccd.cpp
  ik/ik_chain.cpp
  ik/ik_fabrik.cpp
  ik/ik_two_bone.cpp
  ik/joint_limits.cpp)
# Scenes, skeletons, crowd generation and the text formats the method reads.
set(retarget_scene_sources
  scene/crowd.cpp
  scene/curve_csv.cpp
  scene/distribution.cpp
  scene/float_text.cpp
  scene/input_files.cpp
  scene/json_source.cpp
  scene/kind_asset.cpp
  scene/scene.cpp
  scene/scene_characters.cpp
  scene/scene_motion.cpp
  scene/scene_targets.cpp
  scene/skeleton.cpp
  scene/skeleton_geometry.cpp
  scene/text_file.cpp)

find_package(Threads REQUIRED)
add_library(crowd_retarget STATIC ${retarget_method_sources} ${retarget_ik_sources} ${retarget_scene_sources})
target_include_directories(crowd_retarget PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>" "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
set_target_properties(crowd_retarget PROPERTIES EXPORT_NAME retarget)
target_link_libraries(crowd_retarget
  PUBLIC crowd_glm nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE crowd_builtin_data crowd_warnings)
# Where a scene's relative glTF and BVH paths are looked for after the scene's folder
# (retarget/scene/kind_asset.h): the shared data beside the source tree, unless CROWD_DATA_DIR says.
target_compile_definitions(crowd_retarget PRIVATE CROWD_DEFAULT_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
