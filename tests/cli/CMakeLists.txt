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
  export_animation export_bad_paths
  view_bad_input view_no_display view_screenshot view_record_script)
foreach(name IN LISTS CROWD_CLI_CASES)
  add_test(NAME cli.${name}
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli_smoke.sh" "$<TARGET_FILE:crowd>" "${name}"
                   "${CMAKE_CURRENT_BINARY_DIR}/scratch/${name}" "${PROJECT_SOURCE_DIR}")
  # 77: the case cannot run here (no shared data, no ffmpeg, no xvfb) and says why.
  set_tests_properties(cli.${name} PROPERTIES ENVIRONMENT "${CROWD_GPU_TEST_ENV}" TIMEOUT 300 SKIP_RETURN_CODE 77)
endforeach()
# These start an X server (xvfb-run -a); one at a time, like tests/viewer's.
set_tests_properties(cli.view_screenshot cli.view_record_script PROPERTIES RESOURCE_LOCK xvfb)
