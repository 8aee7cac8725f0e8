# Fuzz targets, one per parser (tests/fuzz/README.md). Each TARGET_fuzz.cpp defines
# LLVMFuzzerTestOneInput and is built
#   - always, with replay_main.cpp, as crowd_fuzz_replay_TARGET: the test fuzz.replay_TARGET feeds
#     it the seed corpus (seeds.txt) and every file of regressions/TARGET, once each;
#   - with CROWD_FUZZ=ON (clang only), also as the libFuzzer binary crowd_fuzz_TARGET, which
#     tools/fuzz.sh runs. In that build every target links copies of the project's libraries
#     built with AddressSanitizer, UBSan and coverage, the replays included, so they replay the
#     regressions under the sanitizers.
option(CROWD_FUZZ "Build the libFuzzer targets with ASan and UBSan (clang only; tools/fuzz.sh)" OFF)

set(crowd_fuzz_seeds "${CMAKE_CURRENT_SOURCE_DIR}/seeds.txt")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${crowd_fuzz_seeds}")

if(CROWD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CROWD_FUZZ needs clang (libFuzzer), got ${CMAKE_CXX_COMPILER_ID}: configure with "
                        "CC=clang CXX=clang++, as tools/fuzz.sh does")
  endif()
  # -O1 and assertions whatever the build type; _GLIBCXX_ASSERTIONS turns an out-of-range
  # operator[] of the standard containers into an abort the fuzzer sees. Undefined behaviour
  # aborts too, instead of printing and going on.
  set(crowd_fuzz_compile_options -O1 -g -fno-omit-frame-pointer -UNDEBUG -D_GLIBCXX_ASSERTIONS
      -fsanitize=address,undefined -fno-sanitize-recover=all -fsanitize=fuzzer-no-link)
  set(crowd_fuzz_link_options -fsanitize=address,undefined)

  # A copy of the library `original` compiled with the options above, with the same sources,
  # include folders, definitions and dependencies, a copy of the project's own library wherever
  # the original links one.
  function(crowd_fuzz_library copy original)
    get_target_property(sources ${original} SOURCES)
    add_library(${copy} STATIC EXCLUDE_FROM_ALL ${sources})
    foreach(property INCLUDE_DIRECTORIES INTERFACE_INCLUDE_DIRECTORIES COMPILE_DEFINITIONS
                     INTERFACE_COMPILE_DEFINITIONS COMPILE_OPTIONS LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
      get_target_property(value ${original} ${property})
      if(value)
        list(TRANSFORM value REPLACE "^crowd_retarget$" crowd_retarget_fuzz)
        set_property(TARGET ${copy} PROPERTY ${property} "${value}")
      endif()
    endforeach()
    target_compile_options(${copy} PRIVATE ${crowd_fuzz_compile_options})
  endfunction()
  # The imported targets the originals link, which are visible only where they were found.
  find_package(TinyGLTF REQUIRED)
  crowd_fuzz_library(crowd_retarget_fuzz crowd_retarget)
  crowd_fuzz_library(crowd_assets_fuzz crowd_assets)
endif()

# The seed folders of `target` listed in seeds.txt, as arguments for the replay: an
# "--ext=..." before each folder, and "--optional" before one outside the source tree.
function(crowd_fuzz_seed_arguments target out)
  file(STRINGS "${crowd_fuzz_seeds}" lines REGEX "^[a-z_]+[ \t]")
  set(arguments)
  foreach(line IN LISTS lines)
    string(REGEX MATCHALL "[^ \t]+" fields "${line}")
    list(GET fields 0 name)
    if(NOT name STREQUAL target)
      continue()
    endif()
    list(GET fields 1 extensions)
    list(GET fields 2 folder)
    cmake_path(ABSOLUTE_PATH folder BASE_DIRECTORY "${PROJECT_SOURCE_DIR}" NORMALIZE OUTPUT_VARIABLE path)
    cmake_path(IS_PREFIX PROJECT_SOURCE_DIR "${path}" NORMALIZE inside)
    if(inside)
      list(APPEND arguments "--ext=${extensions}" "${path}")
    else()
      list(APPEND arguments "--ext=${extensions}" --optional "${path}" --required)
    endif()
  endforeach()
  set(${out} ${arguments} PARENT_SCOPE)
endfunction()

add_library(crowd_fuzz_replay_main OBJECT replay_main.cpp)
target_include_directories(crowd_fuzz_replay_main PRIVATE "${PROJECT_SOURCE_DIR}")
target_link_libraries(crowd_fuzz_replay_main PRIVATE crowd_warnings)
if(CROWD_FUZZ)
  target_compile_options(crowd_fuzz_replay_main PRIVATE ${crowd_fuzz_compile_options})
endif()

# crowd_fuzz_target(TARGET LIBRARIES lib... [SOURCES file...] [INCLUDES dir...])
function(crowd_fuzz_target target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LIBRARIES;SOURCES;INCLUDES")
  set(libraries ${arg_LIBRARIES})
  if(CROWD_FUZZ)
    list(TRANSFORM libraries APPEND _fuzz)
  endif()

  set(replay crowd_fuzz_replay_${target})
  add_executable(${replay} ${target}_fuzz.cpp ${arg_SOURCES})
  target_link_libraries(${replay} PRIVATE crowd_fuzz_replay_main)
  set(executables ${replay})
  if(CROWD_FUZZ)
    add_executable(crowd_fuzz_${target} ${target}_fuzz.cpp ${arg_SOURCES})
    list(APPEND executables crowd_fuzz_${target})
  endif()
  foreach(executable IN LISTS executables)
    target_include_directories(${executable} PRIVATE "${PROJECT_SOURCE_DIR}" ${arg_INCLUDES})
    target_link_libraries(${executable} PRIVATE ${libraries} crowd_warnings)
    if(CROWD_FUZZ)
      target_compile_options(${executable} PRIVATE ${crowd_fuzz_compile_options})
      target_link_options(${executable} PRIVATE ${crowd_fuzz_link_options})
    endif()
  endforeach()
  if(CROWD_FUZZ)
    target_link_options(crowd_fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endif()

  crowd_fuzz_seed_arguments(${target} seeds)
  add_test(NAME fuzz.replay_${target}
           COMMAND ${replay} ${seeds} --ext= "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target}")
  # 77: no input at all to replay, which is neither a pass nor a failure.
  set_tests_properties(fuzz.replay_${target} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS fuzz)
endfunction()

# The scene target reads bvh: and gltf: kinds through assets/'s readers, as the `crowd` command does.
crowd_fuzz_target(scene LIBRARIES crowd_assets)
crowd_fuzz_target(skeleton LIBRARIES crowd_retarget)
crowd_fuzz_target(curve_csv LIBRARIES crowd_retarget)
crowd_fuzz_target(vector_curve LIBRARIES crowd_retarget)
# The script reader alone, without the viewer library (and the Vulkan engine it links); it takes
# only GLFW's key codes from its header.
crowd_fuzz_target(input_script LIBRARIES crowd_retarget
                  SOURCES "${PROJECT_SOURCE_DIR}/engine/viewer/input_script.cpp"
                  INCLUDES "$<TARGET_PROPERTY:glfw,INTERFACE_INCLUDE_DIRECTORIES>")
crowd_fuzz_target(bvh LIBRARIES crowd_assets)
crowd_fuzz_target(gltf LIBRARIES crowd_assets)
