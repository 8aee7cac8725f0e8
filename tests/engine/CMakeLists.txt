add_executable(crowd_engine_tests
  bench_baselines_test.cpp
  camera_test.cpp
  crowd_outcome_parity_test.cpp
  crowd_parity_test.cpp
  crowd_renderer_test.cpp
  determinism_test.cpp
  shipped_scenes_test.cpp
  skinned_mesh_test.cpp
  file_output_test.cpp
  frames_in_flight_test.cpp
  golden_image_test.cpp
  gpu_ik_property_test.cpp
  image_compare.cpp
  non_finite_results_test.cpp
  overlay_lines_test.cpp
  validation_gate_test.cpp)
target_include_directories(crowd_engine_tests PRIVATE "${PROJECT_SOURCE_DIR}")
target_compile_definitions(crowd_engine_tests PRIVATE CROWD_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
  CROWD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(crowd_engine_tests PRIVATE crowd_engine crowd_assets crowd_gpu_test_main crowd_warnings)
gtest_discover_tests(crowd_engine_tests TEST_PREFIX "engine."
  DISCOVERY_TIMEOUT 60)
