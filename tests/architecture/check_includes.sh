#!/usr/bin/env bash
# The rooms' include rules (the folder READMEs): retarget/ includes no Vulkan, GLFW, OpenCV,
# tinygltf, engine/, acquire/ or assets/; acquire/ no Vulkan, GLFW or engine/; assets/ no Vulkan,
# GLFW, OpenCV, engine/ or acquire/; only acquire/ (and the tests and benchmarks of it) include
# OpenCV; only assets/ includes tinygltf; only engine/viewer/ includes GLFW or Dear ImGui. Prints
# each offending line.
set -u
root="$1"
status=0
if hits=$(grep -rnE '#\s*include\s*[<"](vulkan/|GLFW/|engine/|acquire/|assets/|opencv2/|tiny_gltf|volk)' "$root/retarget"); then
  echo "retarget/ must not include Vulkan, GLFW, OpenCV, tinygltf, engine/, acquire/ or assets/ (retarget/README.md):"
  echo "$hits"
  status=1
fi
# The method is independent of the GPU's data layout too; the only generated code it includes is
# the embedded scene data (scenes/embedded.h).
if hits=$(grep -rnE '#\s*include\s*[<"]shaders/' "$root/retarget"); then
  echo "retarget/ must not include shaders/ (the GPU's layout is engine/'s to pack):"
  echo "$hits"
  status=1
fi
if hits=$(grep -rnE '#\s*include\s*"' "$root/retarget" | grep -vE '#\s*include\s*"(retarget/|scenes/embedded\.h")'); then
  echo "retarget/ includes only retarget/ headers and the embedded scene data (scenes/embedded.h):"
  echo "$hits"
  status=1
fi
if hits=$(grep -rnE '#\s*include\s*[<"](vulkan/|GLFW/|engine/|volk|imgui)' "$root/acquire"); then
  echo "acquire/ must not include Vulkan, GLFW, Dear ImGui or engine/:"
  echo "$hits"
  status=1
fi
if hits=$(grep -rnE '#\s*include\s*[<"](vulkan/|GLFW/|engine/|acquire/|opencv2/|volk|imgui)' "$root/assets"); then
  echo "assets/ must not include Vulkan, GLFW, OpenCV, Dear ImGui, engine/ or acquire/:"
  echo "$hits"
  status=1
fi
if hits=$(grep -rnE '#\s*include\s*[<"]tiny_gltf' "$root/engine" "$root/tools" "$root/shaders" "$root/acquire" 2>/dev/null); then
  echo "only assets/ may include tinygltf (the others use assets/'s headers):"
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
# Headers one room includes from another must not pull in the other room's private library,
# directly or through the headers they include in turn (followed to the end):
# check_transitive ROOM LIBRARY_PATTERN WHAT FOLDER...
check_transitive() {
  local room="$1" library="$2" what="$3"
  shift 3
  local -A seen=()
  local -a pending
  local header
  includes_of() { grep -hoE "#\s*include\s*\"$room/[a-z_]+\.h\"" "$@" 2>/dev/null | grep -oE "$room/[a-z_]+\.h" | sort -u; }
  pending=($(includes_of $(find "$@" -name '*.h' -o -name '*.cpp')))
  while ((${#pending[@]})); do
    header="${pending[0]}"
    pending=("${pending[@]:1}")
    [[ -n "${seen[$header]:-}" ]] && continue
    seen[$header]=1
    if grep -nE "#\s*include\s*<$library" "$root/$header"; then
      echo "$header, which $what includes (directly or through another $room/ header), brings ${library%/} in"
      status=1
    fi
    pending+=($(includes_of "$root/$header"))
  done
}
check_transitive acquire opencv2/ "tools/" "$root/tools"
# tinygltf is crowd_assets' private dependency.
check_transitive assets tiny_gltf "tools/ or engine/" "$root/tools" "$root/engine"
if grep -nE 'Vulkan::|glfw|opencv|TinyGLTF|crowd_assets' "$root/retarget/CMakeLists.txt"; then
  echo "crowd_retarget must not link Vulkan, GLFW, OpenCV, tinygltf or assets/"
  status=1
fi
[[ $status -eq 0 ]] && echo "the rooms keep to their include rules"
exit $status
