# The scenes and skeletons the program ships, compiled into crowd_builtin_data so that
# `crowd render` works from any directory without looking for data files
# (scenes/embedded.h: find_text("default.json"), find_text("skeletons/humanoid.json")).
file(GLOB skeleton_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/skeletons/*.json")
# Stored curves ship too (the default scene's motion refers to curves/hand_wave.json), and the
# raw samples they were made from (motion.samples, which the viewer re-vectorizes).
file(GLOB curve_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/curves/*.json"
                          "${CMAKE_CURRENT_SOURCE_DIR}/curves/*.csv")

crowd_embed_files(TARGET crowd_builtin_data NAMESPACE crowd::scenes::embedded HEADER_DIR scenes
                  BASE "${CMAKE_CURRENT_SOURCE_DIR}"
                  FILES "${CMAKE_CURRENT_SOURCE_DIR}/default.json" ${skeleton_files} ${curve_files})
