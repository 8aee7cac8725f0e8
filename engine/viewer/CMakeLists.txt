# The real-time viewer (`crowd view`): the only code that touches GLFW and Dear ImGui
# (engine/viewer/README.md). Dear ImGui comes from Debian's libimgui-dev, with its GLFW and Vulkan backends.
# glfw and PkgConfig::IMGUI are found in the top-level CMakeLists.txt.

add_library(crowd_viewer STATIC
  frame_timing.cpp
  hud_backend.cpp
  hud_parameters.cpp
  input_script.cpp
  orbit_camera.cpp
  picked_character.cpp
  picking.cpp
  playback_clock.cpp
  presenter.cpp
  record_layout.cpp
  swapchain.cpp
  viewer_app.cpp
  viewer_hud.cpp
  window.cpp)
target_include_directories(crowd_viewer PUBLIC "${PROJECT_SOURCE_DIR}")
# The backends' headers are included as <backends/imgui_impl_*.h> under the imgui folder.
target_link_libraries(crowd_viewer
  PUBLIC crowd_engine
  PRIVATE glfw PkgConfig::IMGUI crowd_warnings)
