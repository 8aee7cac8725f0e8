# acquire/: unit tests on frames and drawings made here with OpenCV, and end-to-end tests on the
# capture scenes as `crowd render` renders them (a ctest fixture renders each once).
set(acquire_unit_tests
  camera_model_test.cpp capture_rig_test.cpp match_cost_test.cpp effector_tracker_test.cpp foreground_test.cpp
  frame_sequence_test.cpp drawing_curve_test.cpp acquisition_test.cpp marker_candidates_test.cpp)
add_executable(crowd_acquire_tests ${acquire_unit_tests})
target_include_directories(crowd_acquire_tests PRIVATE "${PROJECT_SOURCE_DIR}")
target_compile_definitions(crowd_acquire_tests PRIVATE CROWD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(crowd_acquire_tests PRIVATE crowd_acquire crowd_engine crowd_opencv crowd_warnings GTest::gmock
                                                  GTest::gtest_main)
gtest_discover_tests(crowd_acquire_tests TEST_PREFIX "acquire.")

# The capture scenes rendered once, with the true effector path (the pose dump) beside them.
set(capture_dir "${CMAKE_BINARY_DIR}/test-output/capture")
foreach(scene capture_arm capture_arm_house)
  add_test(NAME acquire.render_${scene}
           COMMAND crowd render "${PROJECT_SOURCE_DIR}/scenes/${scene}.json" -o "${capture_dir}/${scene}"
                   --dump-poses "${capture_dir}/${scene}.poses.jsonl" --validate)
  set_tests_properties(acquire.render_${scene} PROPERTIES ENVIRONMENT "${CROWD_GPU_TEST_ENV}" FIXTURES_SETUP capture_renders
                                                          TIMEOUT 300)
endforeach()
add_executable(crowd_acquire_capture_tests capture_test.cpp)
target_include_directories(crowd_acquire_capture_tests PRIVATE "${PROJECT_SOURCE_DIR}")
target_compile_definitions(crowd_acquire_capture_tests PRIVATE CROWD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                               CROWD_CAPTURE_DIR="${capture_dir}")
target_link_libraries(crowd_acquire_capture_tests PRIVATE crowd_acquire crowd_opencv crowd_warnings
                                                          nlohmann_json::nlohmann_json GTest::gtest_main)
gtest_discover_tests(crowd_acquire_capture_tests TEST_PREFIX "acquire."
                     PROPERTIES FIXTURES_REQUIRED capture_renders)
