# main() for GPU test binaries (pins lavapipe and the test environment).
add_library(crowd_gpu_test_main STATIC gpu_test_main.cpp)
target_compile_definitions(crowd_gpu_test_main PRIVATE CROWD_BUILD_DIR="${CMAKE_BINARY_DIR}"
                                                        CROWD_LAVAPIPE_ICD="${CROWD_LAVAPIPE_ICD}")
target_include_directories(crowd_gpu_test_main PRIVATE "${PROJECT_SOURCE_DIR}")
target_link_libraries(crowd_gpu_test_main PUBLIC GTest::gtest PRIVATE crowd_assets)

# AddressSanitizer builds: LeakSanitizer reports false leaks because the Vulkan loader dlcloses
# the driver before the report; preloading this shim (dlclose does nothing) keeps the symbols.
if(CMAKE_CXX_FLAGS MATCHES "sanitize=address")
  add_library(crowd_no_dlclose SHARED no_dlclose.c)
  # Not instrumented itself: it is preloaded into every process a test starts, Xvfb and the
  # shells of xvfb-run too, which would crash on an unresolved __asan_init.
  target_compile_options(crowd_no_dlclose PRIVATE -fno-sanitize=all)
  target_link_options(crowd_no_dlclose PRIVATE -fno-sanitize=all)
endif()
