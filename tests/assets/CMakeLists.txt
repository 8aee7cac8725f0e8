# assets/: every *_test.cpp here joins one binary. Tests that read ../shared/data skip, saying why,
# when it is absent.
file(GLOB assets_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
add_executable(crowd_assets_tests ${assets_tests})
target_include_directories(crowd_assets_tests PRIVATE "${PROJECT_SOURCE_DIR}")
target_compile_definitions(crowd_assets_tests PRIVATE CROWD_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
                                                      CROWD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
find_package(TinyGLTF REQUIRED)
target_link_libraries(crowd_assets_tests PRIVATE crowd_assets TinyGLTF::TinyGLTF crowd_warnings GTest::gmock GTest::gtest_main)
gtest_discover_tests(crowd_assets_tests TEST_PREFIX "assets.")
