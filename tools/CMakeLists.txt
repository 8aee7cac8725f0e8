configure_file(version.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/tools/version.h" @ONLY)

# Everything of the command line but main(), so tests can call the pieces directly.
add_library(crowd_cli STATIC
  acquire_command.cpp
  animation_export_command.cpp
  background_writer.cpp
  bench_capture.cpp
  bench_command.cpp
  cpu_crowd_timer.cpp
  curve_command.cpp
  curve_from_bvh.cpp
  curve_map_figure.cpp
  curve_plot_figure.cpp
  figure_support.cpp
  curve_input.cpp
  standard_model.cpp
  svg_canvas.cpp
  info_command.cpp
  render_command.cpp
  frame_capture.cpp
  cli_values.cpp
  frame_statistics.cpp
  error_text.cpp
  file_checksum.cpp
  interruption.cpp
  output_folder.cpp
  output_paths.cpp
  pose_dump.cpp
  merge_command.cpp
  render_stats.cpp
  shard.cpp
  shard_manifest.cpp
  reach_tally.cpp
  progress.cpp
  video_encoder.cpp
  view_command.cpp)
target_include_directories(crowd_cli PUBLIC "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_link_libraries(crowd_cli
  PUBLIC crowd_engine crowd_viewer crowd_retarget crowd_acquire crowd_assets CLI11::CLI11
  PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB crowd_warnings)

add_executable(crowd crowd_main.cpp)
target_link_libraries(crowd PRIVATE crowd_cli crowd_warnings)
