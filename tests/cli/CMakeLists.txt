# The `crowd` command as a user runs it. Each case is its own ctest test (cli.<case>), run by
# cli_smoke.sh against the built binary in a fresh scratch folder.
set(CROWD_CLI_CASES
  version help info render_default missing_scene malformed_scene unknown_field negative_count
  bad_frames unwritable_output too_many_characters no_vulkan_device
  dump_poses_jsonl dump_poses_csv wall_writing_dump unknown_skeleton bad_distribution missing_curve malformed_curve
  zero_count video_without_ffmpeg video_with_ffmpeg bench_smoke
  curve_vectorize curve_metrics curve_figures curve_bad_input
  acquire_capture acquire_drawing acquire_bad_input
  curve_from_bvh curve_from_bvh_bad_input render_mocap_wave render_gltf_crowd render_interrupted
  render_rerun_replaces_frames render_killed_then_rerun bench_interrupted render_frames_identical
  bench_baselines_capture
  export_animation export_bad_paths
  view_bad_input view_no_display view_screenshot view_record_script readme_synopses)
foreach(name IN LISTS CROWD_CLI_CASES)
  add_test(NAME cli.${name}
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli_smoke.sh" "$<TARGET_FILE:crowd>" "${name}"
                   "${CMAKE_CURRENT_BINARY_DIR}/scratch/${name}" "${PROJECT_SOURCE_DIR}")
  # 77: the case cannot run here (no shared data, no ffmpeg, no xvfb) and says why.
  set_tests_properties(cli.${name} PROPERTIES ENVIRONMENT "${CROWD_GPU_TEST_ENV}" TIMEOUT 300 SKIP_RETURN_CODE 77)
endforeach()
# These start an X server (xvfb-run -a); one at a time, like tests/viewer's.
set_tests_properties(cli.view_screenshot cli.view_record_script PROPERTIES RESOURCE_LOCK xvfb)

# The hostile-input catalogue (hostile_inputs.json, README.md): one test per case, each run by
# hostile_catalogue.py in a scratch folder of its own. Debian's python3 first: the driver needs
# nothing beyond the standard library, and a pyenv or venv shim may not be there for ctest.
find_program(CROWD_SYSTEM_PYTHON3 python3 PATHS /usr/bin /bin NO_DEFAULT_PATH)
find_program(CROWD_SYSTEM_PYTHON3 python3 REQUIRED)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/hostile_inputs.json")
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/hostile_inputs.json" crowd_hostile_cases)
string(JSON crowd_hostile_count LENGTH "${crowd_hostile_cases}")
math(EXPR crowd_hostile_last "${crowd_hostile_count} - 1")
foreach(index RANGE ${crowd_hostile_last})
  string(JSON name GET "${crowd_hostile_cases}" ${index} name)
  string(JSON case_timeout ERROR_VARIABLE no_timeout GET "${crowd_hostile_cases}" ${index} timeout_s)
  if(no_timeout)
    set(case_timeout 20)
  endif()
  # The driver kills crowd at the case's own timeout; ctest's is a backstop for the driver itself
  # (making and hashing the case's files, waiting for what the run left behind).
  math(EXPR test_timeout "${case_timeout} + 60")
  add_test(NAME cli.hostile.${name}
           COMMAND "${CROWD_SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/hostile_catalogue.py" "$<TARGET_FILE:crowd>"
                   "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/scratch/hostile/${name}" "${name}")
  # 77: the case needs the shared data folder, which is absent here.
  set_tests_properties(cli.hostile.${name} PROPERTIES ENVIRONMENT "${CROWD_GPU_TEST_ENV}" TIMEOUT ${test_timeout}
                       SKIP_RETURN_CODE 77 LABELS hostile)
endforeach()
