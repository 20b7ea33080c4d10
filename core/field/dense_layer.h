// One fully connected layer over a block of points, the inner loop of the libtorch-free field
// evaluator: y = W x + b (then max(0, .) for hidden layers). Activations are stored feature-major
// (row f holds feature f of every point of the block, `columns` floats apart), so one SIMD
// register holds one feature of 8 points and a weight is broadcast against it.
//
// Why not Eigen: the project builds for any x86-64 (no -march), where Eigen's products use SSE2
// only. This layer has AVX-512 and AVX2+FMA kernels chosen at run time when the CPU has them
// (AVX2: every x86 laptop of the last decade), which is what brings a 64^3 re-mesh near the
// viewer's frame budget, and Eigen otherwise (same results up to float rounding order).
#pragma once
#include <cstddef>

namespace dtf::field {

struct DenseLayerShape {
  int outputs = 0, inputs = 0;
  bool relu = true;
};

// weights: outputs x inputs, row-major; bias: outputs; x: inputs rows, y: outputs rows, each of
// `columns` floats (columns a multiple of 32, the widest kernel's point block; the caller pads).
void denseLayer(const DenseLayerShape& shape, const float* weights, const float* bias, const float* x, float* y,
                size_t columns);

// The implementations, slowest first. Without the x86 kernels (another architecture, another
// compiler) only Portable exists.
enum class DenseLayerKernel { Portable = 0, Avx2Fma = 1, Avx512 = 2 };

// What denseLayer runs now: the best this CPU has, up to the limit below.
DenseLayerKernel activeDenseLayerKernel();
const char* denseLayerKernelName(DenseLayerKernel kernel);  // "portable", "avx2-fma", "avx512"

// Benchmarks and tests compare the kernels in one run: later calls use at most `best`
// (process-wide; the default allows every kernel).
void limitDenseLayerKernel(DenseLayerKernel best);

}  // namespace dtf::field
