# `cmake --install` and find_package(VectorCrowd): a consumer project built against the installed
# tree only (install_test.sh).
add_test(NAME install.consumer_builds_against_the_package
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh" "${CMAKE_BINARY_DIR}" "${PROJECT_SOURCE_DIR}"
                 "${CMAKE_CURRENT_BINARY_DIR}/scratch")
set_tests_properties(install.consumer_builds_against_the_package PROPERTIES TIMEOUT 300 LABELS install)
