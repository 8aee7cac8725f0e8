add_executable(crowd_tools_tests background_writer_test.cpp cli_values_test.cpp curve_figures_test.cpp error_text_test.cpp
                                 shard_test.cpp)
target_include_directories(crowd_tools_tests PRIVATE "${PROJECT_SOURCE_DIR}")
target_link_libraries(crowd_tools_tests PRIVATE crowd_cli GTest::gmock GTest::gtest_main crowd_warnings)
gtest_discover_tests(crowd_tools_tests TEST_PREFIX "tools.")
target_compile_definitions(crowd_tools_tests PRIVATE CROWD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
