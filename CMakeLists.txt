cmake_minimum_required(VERSION 3.25)
project(VectorCrowd VERSION 0.1.0 LANGUAGES C CXX)

# Why: one list of options, so presets and the two Quick-start scripts stay in agreement.
option(CROWD_WERROR "Treat compiler warnings as errors (on in every preset and in CI)" OFF)
option(CROWD_BUILD_TESTS "Build the test suite" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Vulkan 1.3 REQUIRED COMPONENTS glslangValidator)
find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# PNG encoding of captured frames (engine/png_file.cpp): libspng, one call per image at zlib level 1
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)
# CRC-32 of the files a render shard writes (tools/file_checksum.cpp)
find_package(ZLIB REQUIRED)
# The viewer (engine/viewer): window and HUD.
find_package(glfw3 3.3 REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_program(SPIRV_VAL spirv-val REQUIRED)

# Warnings for our own code only (third-party headers are included as SYSTEM by their targets).
add_library(crowd_warnings INTERFACE)
target_compile_options(crowd_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  # The Vulkan C API idiom `VkFoo x{VK_STRUCTURE_TYPE_FOO};` trips this on every struct (LAVAPIPE.md).
  -Wno-missing-field-initializers
  $<$<BOOL:${CROWD_WERROR}>:-Werror>)

# GLM conventions shared by every target: Vulkan clip space depth [0, 1], radians only.
add_library(crowd_glm INTERFACE)
target_link_libraries(crowd_glm INTERFACE glm::glm)
target_compile_definitions(crowd_glm INTERFACE GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS GLM_ENABLE_EXPERIMENTAL)

include(GNUInstallDirs)
include(cmake/EmbedFiles.cmake)

add_subdirectory(scenes)
add_subdirectory(shaders)
add_subdirectory(retarget)
add_subdirectory(acquire)
add_subdirectory(assets)
add_subdirectory(engine)
add_subdirectory(engine/viewer)
add_subdirectory(tools)
include(cmake/Install.cmake)

if(CROWD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(benchmarks)
