#include "core/field/dense_layer.h"

#include <Eigen/Core>
#include <algorithm>
#include <atomic>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define DTF_HAVE_AVX2_KERNEL 1
#endif

namespace dtf::field {
namespace {

std::atomic<int> ceiling{static_cast<int>(DenseLayerKernel::Avx512)};

// Eigen's blocked product: the fallback on CPUs without AVX2 (and what the SIMD kernels are
// compared against).
void denseLayerPortable(const DenseLayerShape& s, const float* w, const float* b, const float* x, float* y,
                        size_t columns) {
  using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const Eigen::Map<const RowMajor> W(w, s.outputs, s.inputs);
  const Eigen::Map<const RowMajor> X(x, s.inputs, static_cast<long>(columns));
  Eigen::Map<RowMajor> Y(y, s.outputs, static_cast<long>(columns));
  Y.noalias() = W * X;
  Y.colwise() += Eigen::Map<const Eigen::VectorXf>(b, s.outputs);
  if (s.relu) Y = Y.cwiseMax(0.f);
}

#ifdef DTF_HAVE_AVX2_KERNEL
// R output rows x 16 points held in 2R registers while the inputs stream past: 2 loads and R
// broadcasts feed 2R fused multiply-adds (R = 6 measured ~15% faster than 4 on the field's layers).
template <int R>
__attribute__((target("avx2,fma"))) void rowsAvx2(const DenseLayerShape& s, const float* w, const float* b,
                                                  const float* x, float* y, size_t columns, int o) {
  for (size_t j = 0; j < columns; j += 16) {
    __m256 acc[R][2];
    for (int r = 0; r < R; ++r) acc[r][0] = acc[r][1] = _mm256_set1_ps(b[o + r]);
    const float* in = x + j;
    for (int k = 0; k < s.inputs; ++k, in += columns) {
      const __m256 x0 = _mm256_loadu_ps(in), x1 = _mm256_loadu_ps(in + 8);
      for (int r = 0; r < R; ++r) {
        const __m256 wk = _mm256_set1_ps(w[static_cast<size_t>(o + r) * s.inputs + k]);
        acc[r][0] = _mm256_fmadd_ps(wk, x0, acc[r][0]);
        acc[r][1] = _mm256_fmadd_ps(wk, x1, acc[r][1]);
      }
    }
    const __m256 zero = _mm256_setzero_ps();
    for (int r = 0; r < R; ++r) {
      if (s.relu) {
        acc[r][0] = _mm256_max_ps(acc[r][0], zero);
        acc[r][1] = _mm256_max_ps(acc[r][1], zero);
      }
      float* out = y + static_cast<size_t>(o + r) * columns + j;
      _mm256_storeu_ps(out, acc[r][0]);
      _mm256_storeu_ps(out + 8, acc[r][1]);
    }
  }
}

__attribute__((target("avx2,fma"))) void denseLayerAvx2(const DenseLayerShape& s, const float* w, const float* b,
                                                        const float* x, float* y, size_t columns) {
  int o = 0;
  for (; o + 6 <= s.outputs; o += 6) rowsAvx2<6>(s, w, b, x, y, columns, o);  // 12 of the 16 registers
  switch (s.outputs - o) {
    case 5: rowsAvx2<5>(s, w, b, x, y, columns, o); break;
    case 4: rowsAvx2<4>(s, w, b, x, y, columns, o); break;
    case 3: rowsAvx2<3>(s, w, b, x, y, columns, o); break;
    case 2: rowsAvx2<2>(s, w, b, x, y, columns, o); break;
    case 1: rowsAvx2<1>(s, w, b, x, y, columns, o); break;
    default: break;
  }
}

// The same with 512-bit registers: 8 rows x 32 points in 16 of the 32 registers (12 rows measured no faster).
template <int R>
__attribute__((target("avx512f"))) void rowsAvx512(const DenseLayerShape& s, const float* w, const float* b,
                                                  const float* x, float* y, size_t columns, int o) {
  for (size_t j = 0; j < columns; j += 32) {
    __m512 acc[R][2];
    for (int r = 0; r < R; ++r) acc[r][0] = acc[r][1] = _mm512_set1_ps(b[o + r]);
    const float* in = x + j;
    for (int k = 0; k < s.inputs; ++k, in += columns) {
      const __m512 x0 = _mm512_loadu_ps(in), x1 = _mm512_loadu_ps(in + 16);
      for (int r = 0; r < R; ++r) {
        const __m512 wk = _mm512_set1_ps(w[static_cast<size_t>(o + r) * s.inputs + k]);
        acc[r][0] = _mm512_fmadd_ps(wk, x0, acc[r][0]);
        acc[r][1] = _mm512_fmadd_ps(wk, x1, acc[r][1]);
      }
    }
    const __m512 zero = _mm512_setzero_ps();
    for (int r = 0; r < R; ++r) {
      if (s.relu) {
        acc[r][0] = _mm512_max_ps(acc[r][0], zero);
        acc[r][1] = _mm512_max_ps(acc[r][1], zero);
      }
      float* out = y + static_cast<size_t>(o + r) * columns + j;
      _mm512_storeu_ps(out, acc[r][0]);
      _mm512_storeu_ps(out + 16, acc[r][1]);
    }
  }
}

__attribute__((target("avx512f"))) void denseLayerAvx512(const DenseLayerShape& s, const float* w, const float* b,
                                                          const float* x, float* y, size_t columns) {
  int o = 0;
  for (; o + 8 <= s.outputs; o += 8) rowsAvx512<8>(s, w, b, x, y, columns, o);
  for (; o + 4 <= s.outputs; o += 4) rowsAvx512<4>(s, w, b, x, y, columns, o);
  switch (s.outputs - o) {
    case 3: rowsAvx512<3>(s, w, b, x, y, columns, o); break;
    case 2: rowsAvx512<2>(s, w, b, x, y, columns, o); break;
    case 1: rowsAvx512<1>(s, w, b, x, y, columns, o); break;
    default: break;
  }
}

bool cpuHasAvx512() {
  static const bool has = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f");
  }();
  return has;
}

bool cpuHasAvx2Fma() {
  static const bool has = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  }();
  return has;
}
#endif

}  // namespace

void denseLayer(const DenseLayerShape& shape, const float* weights, const float* bias, const float* x, float* y,
                size_t columns) {
#ifdef DTF_HAVE_AVX2_KERNEL
  switch (activeDenseLayerKernel()) {
    case DenseLayerKernel::Avx512: return denseLayerAvx512(shape, weights, bias, x, y, columns);
    case DenseLayerKernel::Avx2Fma: return denseLayerAvx2(shape, weights, bias, x, y, columns);
    case DenseLayerKernel::Portable: break;
  }
#endif
  denseLayerPortable(shape, weights, bias, x, y, columns);
}

DenseLayerKernel activeDenseLayerKernel() {
  const int limit = ceiling.load(std::memory_order_relaxed);
#ifdef DTF_HAVE_AVX2_KERNEL
  if (limit >= static_cast<int>(DenseLayerKernel::Avx512) && cpuHasAvx512()) return DenseLayerKernel::Avx512;
  if (limit >= static_cast<int>(DenseLayerKernel::Avx2Fma) && cpuHasAvx2Fma()) return DenseLayerKernel::Avx2Fma;
#endif
  (void)limit;
  return DenseLayerKernel::Portable;
}

const char* denseLayerKernelName(DenseLayerKernel kernel) {
  switch (kernel) {
    case DenseLayerKernel::Avx512: return "avx512";
    case DenseLayerKernel::Avx2Fma: return "avx2-fma";
    case DenseLayerKernel::Portable: break;
  }
  return "portable";
}

void limitDenseLayerKernel(DenseLayerKernel best) { ceiling = static_cast<int>(best); }

}  // namespace dtf::field
