# The rules of the house (the folder READMEs): who may include whom (Vulkan, GLFW, ImGui, OpenCV, the rooms).
add_test(NAME architecture.include_rules
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/check_includes.sh" "${PROJECT_SOURCE_DIR}")
# Docs a cloner can follow, comments that say why (no paths outside the repository, no tickets).
add_test(NAME architecture.docs_stand_alone
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/check_docs.sh" "${PROJECT_SOURCE_DIR}")
