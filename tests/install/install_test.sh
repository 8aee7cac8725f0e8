#!/usr/bin/env bash
# tests/install/install_test.sh BUILD SOURCE SCRATCH: `cmake --install` into a fresh prefix, then a
# project outside the tree finds the package (find_package(VectorCrowd)), builds against the
# installed headers and libraries only, and runs; the installed crowd program runs too.
set -uo pipefail
build="$1"; source="$2"; scratch="$3"
rm -rf "$scratch"; mkdir -p "$scratch"; cd "$scratch" || exit 1
fail() { echo "FAIL (install): $*"; exit 1; }

cmake --install "$build" --prefix "$scratch/prefix" >install.log 2>&1 || { cat install.log; fail "cmake --install"; }
for f in bin/crowd lib/libcrowd_retarget.a include/retarget/method/crowd_motion.h include/assets/bvh.h \
         lib/cmake/VectorCrowd/VectorCrowdConfig.cmake lib/cmake/VectorCrowd/VectorCrowdConfigVersion.cmake; do
  [[ -e "prefix/$f" ]] || fail "prefix/$f was not installed"
done
# Nothing of the renderer's internals leaks into the installed headers, nor any header that names
# OpenCV or tinygltf (private to acquire/ and assets/).
[[ ! -e prefix/include/engine && ! -e prefix/include/shaders ]] || fail "engine/ or shaders/ headers were installed"
if hits=$(grep -rlE '#\s*include\s*[<"](opencv2/|tiny_gltf)' prefix/include); then fail "installed headers name OpenCV or tinygltf: $hits"; fi
[[ -e prefix/include/acquire/drawing_curve.h && ! -e prefix/include/acquire/foreground.h ]] || fail "acquire's entry headers"
"$scratch/prefix/bin/crowd" --version | grep -q '^crowd ' || fail "the installed crowd does not run"

# The consumer sees the installed tree only: not the source tree, not the build tree.
cmake -S "$source/tests/install/consumer" -B consumer-build -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$scratch/prefix" >configure.log 2>&1 || { cat configure.log; fail "configuring the consumer"; }
if grep -q -- "-I$source\b\|-I$build\b" consumer-build/build.ninja; then
  fail "the consumer's build includes the source or build tree"
fi
cmake --build consumer-build >build.log 2>&1 || { cat build.log; fail "building the consumer"; }
./consumer-build/consumer >run.log 2>&1 || { cat run.log; fail "the consumer failed"; }
cat run.log
grep -q "^retarget: 21 joints posed, 2 chains" run.log || fail "the consumer's retarget line"
grep -q "no-such-drawing.png" run.log || fail "the consumer's acquire line"
[[ -x consumer-build/every_header ]] || fail "the every-header check was not built"
echo "PASS (install)"
