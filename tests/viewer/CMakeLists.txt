# The viewer's window-free parts (camera, input scripts, picking, clock, timing, pick, HUD parameters):
# plain unit tests.
add_executable(crowd_viewer_unit_tests orbit_camera_test.cpp input_script_test.cpp picking_test.cpp viewer_parts_test.cpp)
target_include_directories(crowd_viewer_unit_tests PRIVATE "${PROJECT_SOURCE_DIR}")
target_link_libraries(crowd_viewer_unit_tests PRIVATE crowd_viewer glfw crowd_warnings GTest::gtest_main)
gtest_discover_tests(crowd_viewer_unit_tests TEST_PREFIX "viewer.")

# The viewer in a window, under a virtual X display: each test runs in its own `xvfb-run`
# (the CROSSCOMPILING_EMULATOR property wraps discovery and every test).
find_program(CROWD_XVFB_RUN xvfb-run)
if(CROWD_XVFB_RUN)
  add_executable(crowd_viewer_window_tests viewer_window_test.cpp ../engine/image_compare.cpp)
  target_include_directories(crowd_viewer_window_tests PRIVATE "${PROJECT_SOURCE_DIR}")
  target_link_libraries(crowd_viewer_window_tests PRIVATE crowd_viewer crowd_gpu_test_main crowd_warnings)
  set_target_properties(crowd_viewer_window_tests PROPERTIES
    CROSSCOMPILING_EMULATOR "${CROWD_XVFB_RUN};-a;-s;-screen 0 1280x720x24")
  # One X server at a time: `xvfb-run -a` picks a free display number racily when two start
  # together.
  gtest_discover_tests(crowd_viewer_window_tests TEST_PREFIX "viewer."
    DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 RESOURCE_LOCK xvfb)
else()
  message(WARNING "xvfb-run not found (Debian: xvfb): the viewer's window tests are not built")
endif()
