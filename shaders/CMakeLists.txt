# Shaders are compiled at build time (glslangValidator, Vulkan 1.3 SPIR-V), validated with
# spirv-val, and embedded into crowd_shaders: the program never reads shader files at run time.
# Depfiles make an edit to an included header (shaders/shared/*.h, shaders/include/*.glsl)
# rebuild every shader that includes it.
set(CROWD_SHADER_SOURCES
  crowd_pose.comp
  capsule.vert
  capsule.frag
  ground.vert
  ground.frag
  overlay_line.vert
  overlay_line.frag
  mesh.vert
  mesh.frag
  shadow.vert
  shadow.frag
  # the bare references of `crowd bench --baselines`
  baseline_rest_pose.comp
  baseline_two_bone.comp
  baseline_capsule_write.comp
  baseline_mesh.vert
  baseline_mesh.frag)

set(spv_dir "${CMAKE_CURRENT_BINARY_DIR}/spv")

# Compiles shaders/SOURCE into OUTPUT (SPIR-V) and validates it.
function(crowd_compile_shader source output)
  set(input "${CMAKE_CURRENT_SOURCE_DIR}/${source}")
  get_filename_component(output_dir "${output}" DIRECTORY)
  add_custom_command(
    OUTPUT "${output}"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${output_dir}"
    COMMAND Vulkan::glslangValidator --quiet --target-env vulkan1.3 -g
            -I${CMAKE_CURRENT_SOURCE_DIR} --depfile "${output}.d" -o "${output}" "${input}"
    COMMAND ${SPIRV_VAL} --target-env vulkan1.3 "${output}"
    DEPENDS "${input}"
    DEPFILE "${output}.d"
    COMMENT "GLSL -> SPIR-V ${source}"
    VERBATIM)
endfunction()

set(spv_files "")
foreach(source IN LISTS CROWD_SHADER_SOURCES)
  crowd_compile_shader("${source}" "${spv_dir}/${source}.spv")
  list(APPEND spv_files "${spv_dir}/${source}.spv")
endforeach()

# The layout probe declares every shared struct for tests/shaders/layout_test.cpp, which reads
# its SPIR-V from the build tree: it is compiled and validated with the others but not shipped.
set(layout_probe_spv "${CMAKE_CURRENT_BINARY_DIR}/test-spv/layout_probe.comp.spv")
crowd_compile_shader(layout_probe.comp "${layout_probe_spv}")
add_custom_target(crowd_layout_probe_spirv ALL DEPENDS "${layout_probe_spv}")
set_property(TARGET crowd_layout_probe_spirv PROPERTY SPIRV_FILE "${layout_probe_spv}")

crowd_embed_files(TARGET crowd_shaders_spirv NAMESPACE crowd::shaders::embedded HEADER_DIR shaders
                  BASE "${spv_dir}" FILES ${spv_files})

add_library(crowd_shaders STATIC shader_library.cpp)
target_include_directories(crowd_shaders PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(crowd_shaders PUBLIC crowd_glm PRIVATE crowd_shaders_spirv crowd_warnings)
