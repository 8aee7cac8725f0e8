# Every *_test.cpp here joins one binary, so adding a test file needs no edit of this list.
file(GLOB retarget_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
add_executable(crowd_retarget_tests ${retarget_tests})
# CROWD_SOURCE_DIR: the scene tests read shipped files (scenes/curves/hand_wave.json) from the tree.
target_compile_definitions(crowd_retarget_tests PRIVATE CROWD_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
                                                        CROWD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(crowd_retarget_tests PRIVATE crowd_retarget crowd_warnings GTest::gmock GTest::gtest_main)
gtest_discover_tests(crowd_retarget_tests TEST_PREFIX "retarget.")
