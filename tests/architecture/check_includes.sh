#!/usr/bin/env bash
# Fails when a file in retarget/ includes Vulkan, GLFW or engine/ headers, or when only
# engine/viewer/ is not the one to include GLFW or Dear ImGui. Prints each offending line.
set -u
root="$1"
status=0
if hits=$(grep -rnE '#\s*include\s*[<"](vulkan/|GLFW/|engine/|volk)' "$root/retarget"); then
  echo "retarget/ must not include Vulkan, GLFW or engine/ (DESIGN.md section 2):"
  echo "$hits"
  status=1
fi
if hits=$(grep -rnE '#\s*include\s*[<"](GLFW/|imgui|backends/imgui)' "$root/engine" "$root/tools" "$root/shaders" "$root/retarget" 2>/dev/null | grep -v "^$root/engine/viewer/"); then
  echo "only engine/viewer/ may include GLFW or Dear ImGui:"
  echo "$hits"
  status=1
fi
if grep -nE 'Vulkan::|glfw' "$root/retarget/CMakeLists.txt"; then
  echo "crowd_retarget must not link Vulkan or GLFW"
  status=1
fi
[[ $status -eq 0 ]] && echo "retarget/ is free of Vulkan, GLFW and engine/"
exit $status
