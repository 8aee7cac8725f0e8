#!/usr/bin/env bash
# The rooms' include rules (DESIGN.md section 2): retarget/ includes no Vulkan, GLFW, OpenCV,
# engine/ or acquire/; acquire/ no Vulkan, GLFW or engine/; only acquire/ (and the tests and
# benchmarks of it) include OpenCV; only engine/viewer/ includes GLFW or Dear ImGui. Prints each
# offending line.
set -u
root="$1"
status=0
if hits=$(grep -rnE '#\s*include\s*[<"](vulkan/|GLFW/|engine/|acquire/|opencv2/|volk)' "$root/retarget"); then
  echo "retarget/ must not include Vulkan, GLFW, OpenCV, engine/ or acquire/ (DESIGN.md section 2):"
  echo "$hits"
  status=1
fi
if hits=$(grep -rnE '#\s*include\s*[<"](vulkan/|GLFW/|engine/|volk|imgui)' "$root/acquire"); then
  echo "acquire/ must not include Vulkan, GLFW, Dear ImGui or engine/:"
  echo "$hits"
  status=1
fi
if hits=$(grep -rnE '#\s*include\s*[<"]opencv2/' "$root/engine" "$root/tools" "$root/shaders" "$root/scenes" 2>/dev/null); then
  echo "only acquire/ may include OpenCV (the command line uses acquire/'s OpenCV-free entry points):"
  echo "$hits"
  status=1
fi
if hits=$(grep -rnE '#\s*include\s*[<"](GLFW/|imgui|backends/imgui)' "$root/engine" "$root/tools" "$root/shaders" "$root/retarget" "$root/acquire" 2>/dev/null | grep -v "^$root/engine/viewer/"); then
  echo "only engine/viewer/ may include GLFW or Dear ImGui:"
  echo "$hits"
  status=1
fi
# The headers tools/ includes from acquire/ must not pull OpenCV in, directly or through the
# acquire/ headers they include in turn (followed to the end).
acquire_includes() { grep -hoE '#\s*include\s*"acquire/[a-z_]+\.h"' "$@" 2>/dev/null | grep -oE 'acquire/[a-z_]+\.h' | sort -u; }
declare -A seen=()
pending=($(acquire_includes $(find "$root/tools" -name '*.h' -o -name '*.cpp')))
while ((${#pending[@]})); do
  header="${pending[0]}"
  pending=("${pending[@]:1}")
  [[ -n "${seen[$header]:-}" ]] && continue
  seen[$header]=1
  if grep -nE '#\s*include\s*<opencv2/' "$root/$header"; then
    echo "$header, which tools/ includes (directly or through another acquire/ header), brings OpenCV in"
    status=1
  fi
  pending+=($(acquire_includes "$root/$header"))
done
if grep -nE 'Vulkan::|glfw|opencv' "$root/retarget/CMakeLists.txt"; then
  echo "crowd_retarget must not link Vulkan, GLFW or OpenCV"
  status=1
fi
[[ $status -eq 0 ]] && echo "the rooms keep to their include rules"
exit $status
