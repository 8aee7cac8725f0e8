// The bare reference kernels of `crowd bench --baselines` (engine/bench_baselines.cpp): each does
// one stage's memory traffic and nothing else, through bound storage buffers, so the product's
// stage can be read as a ratio to it. Binding 0 is the kernel's input, 1 its output, 2 a second
// input; the push constant holds the element count.
#ifndef CROWD_BASELINE_BINDINGS_GLSL
#define CROWD_BASELINE_BINDINGS_GLSL
#extension GL_GOOGLE_include_directive : require
#include "shared/gpu_types.h"

layout(local_size_x = 64) in;
layout(push_constant) uniform BaselinePush { uvec4 counts; } push;  // x elements, y joints per character
#endif
