find_package(GTest REQUIRED)
include(GoogleTest)

# GPU test binaries link crowd_gpu_test_main, whose main() pins lavapipe and the test
# environment (tests/support/gpu_test_main.cpp). Commands run through add_test get the same
# environment from CROWD_GPU_TEST_ENV.
# Mesa names its manifest after the processor (lvp_icd.x86_64.json, lvp_icd.aarch64.json).
set(CROWD_LAVAPIPE_ICD "/usr/share/vulkan/icd.d/lvp_icd.${CMAKE_SYSTEM_PROCESSOR}.json")
set(CROWD_GPU_TEST_ENV
  "VK_DRIVER_FILES=${CROWD_LAVAPIPE_ICD}"
  "LP_NATIVE_VECTOR_WIDTH=256"
  "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/test-runtime"
  "MESA_SHADER_CACHE_DIR=${CMAKE_BINARY_DIR}/mesa-shader-cache")
file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/test-runtime")
file(CHMOD "${CMAKE_BINARY_DIR}/test-runtime" DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)

add_subdirectory(support)
add_subdirectory(retarget)
add_subdirectory(acquire)
add_subdirectory(assets)
add_subdirectory(shaders)
add_subdirectory(engine)
add_subdirectory(viewer)
add_subdirectory(tools)
add_subdirectory(cli)
add_subdirectory(farm)
add_subdirectory(install)
add_subdirectory(architecture)
add_subdirectory(fuzz)
