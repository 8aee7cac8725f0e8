add_executable(crowd_shader_tests layout_test.cpp spirv_reflection.cpp)
target_include_directories(crowd_shader_tests PRIVATE "${PROJECT_SOURCE_DIR}")
target_link_libraries(crowd_shader_tests PRIVATE crowd_shaders Vulkan::Vulkan GTest::gtest_main crowd_warnings)
# The layout probe is not embedded in the program; the test reads it from the build tree.
get_target_property(layout_probe_spv crowd_layout_probe_spirv SPIRV_FILE)
add_dependencies(crowd_shader_tests crowd_layout_probe_spirv)
target_compile_definitions(crowd_shader_tests PRIVATE CROWD_LAYOUT_PROBE_SPV="${layout_probe_spv}")
gtest_discover_tests(crowd_shader_tests TEST_PREFIX "shaders.")
