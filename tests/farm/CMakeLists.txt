# Farmed renders (docs/farm.md): shards and merge against one single-machine run, and the same on a
# real one-node Slurm cluster that each Slurm case starts and stops (slurm_cluster.sh). Each case
# is its own ctest test (farm.<case>), run by farm_test.sh in a fresh scratch folder.
set(CROWD_FARM_CASES shards_match_single_run merge_refuses slurm_array_matches_single_run slurm_cancel_and_resume)
foreach(name IN LISTS CROWD_FARM_CASES)
  add_test(NAME farm.${name}
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/farm_test.sh" "$<TARGET_FILE:crowd>" "${name}"
                   "${CMAKE_CURRENT_BINARY_DIR}/scratch/${name}" "${PROJECT_SOURCE_DIR}")
  # 77: no Slurm or munge here, or not root; the case says which.
  set_tests_properties(farm.${name} PROPERTIES ENVIRONMENT "${CROWD_GPU_TEST_ENV}" TIMEOUT 300 SKIP_RETURN_CODE 77
                       LABELS farm)
endforeach()
# One cluster at a time: each takes the machine's cores as its node's.
set_tests_properties(farm.slurm_array_matches_single_run farm.slurm_cancel_and_resume PROPERTIES RESOURCE_LOCK slurm)
