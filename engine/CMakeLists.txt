add_library(crowd_engine STATIC
  atomic_file.cpp
  barriers.cpp
  bench_baselines.cpp
  buffer.cpp
  camera.cpp
  commands.cpp
  context.cpp
  crowd_gpu_data.cpp
  crowd_renderer.cpp
  frame_uniforms.cpp
  image.cpp
  memory.cpp
  overlay_lines.cpp
  pipeline.cpp
  png_file.cpp
  render_target.cpp
  skinned_meshes.cpp
  timestamps.cpp
  validation_messenger.cpp
  vulkan_error.cpp)
target_include_directories(crowd_engine PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(crowd_engine
  PUBLIC crowd_retarget crowd_shaders Vulkan::Vulkan crowd_glm
  PRIVATE crowd_assets PkgConfig::STB PkgConfig::SPNG crowd_warnings)
