// The libtorch-free field evaluator's dense-layer kernels (core/field/dense_layer.h) against each
// other, here in the core tests so that the sanitizer build (scripts/asan-tests.sh) runs the SIMD
// code too; the comparison with libtorch is in tests/nets/field_plain_evaluator_test.cpp.
#include <gtest/gtest.h>

#include <random>

#include "core/field/dense_layer.h"
#include "core/field/field_evaluator.h"
#include "core/field/field_weights.h"
#include "core/field/shape_code.h"

namespace dtf::field {
namespace {

// Each SIMD kernel this CPU has computes the portable (Eigen) product, for every row remainder of
// the kernels' row blocking (4, 6 and 8 rows) and with and without the ReLU.
TEST(DenseLayer, KernelsAgreeForEveryShape) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  for (int outputs : {1, 2, 3, 4, 5, 7, 8, 11, 64})
    for (int inputs : {3, 35, 99})
      for (bool relu : {false, true}) {
        const size_t columns = 64;
        std::vector<float> w(static_cast<size_t>(outputs * inputs)), b(static_cast<size_t>(outputs)),
            x(static_cast<size_t>(inputs) * columns);
        for (auto* v : {&w, &b, &x})
          for (float& e : *v) e = u(rng);
        const DenseLayerShape shape{outputs, inputs, relu};
        std::vector<float> portable(static_cast<size_t>(outputs) * columns);
        limitDenseLayerKernel(DenseLayerKernel::Portable);
        denseLayer(shape, w.data(), b.data(), x.data(), portable.data(), columns);
        for (auto kernel : {DenseLayerKernel::Avx2Fma, DenseLayerKernel::Avx512}) {
          limitDenseLayerKernel(kernel);
          std::vector<float> fast(portable.size());
          denseLayer(shape, w.data(), b.data(), x.data(), fast.data(), columns);
          for (size_t i = 0; i < fast.size(); ++i) {
            ASSERT_NEAR(fast[i], portable[i], 1e-4f)
                << denseLayerKernelName(activeDenseLayerKernel()) << " " << outputs << "x" << inputs
                << " element " << i;
            if (relu) ASSERT_GE(fast[i], 0.f);
          }
        }
        limitDenseLayerKernel(DenseLayerKernel::Avx512);
      }
}

// The whole evaluator on the shipped weights: every kernel gives the same SDF and correspondences,
// also for a point count that is not a multiple of the kernels' 32-point blocks.
TEST(DenseLayer, ShippedFieldGivesTheSameShapeWithEveryKernel) {
  const FieldWeights weights = readFieldWeights(std::filesystem::path(DTF_SOURCE_DIR) / "assets/field/field.dtfw");
  const FieldEvaluator field(weights, instanceShape(weights, 3));
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-0.55f, 0.55f);
  std::vector<Eigen::Vector3f> points(1037);
  for (auto& p : points) p = {u(rng), u(rng), u(rng)};
  limitDenseLayerKernel(DenseLayerKernel::Portable);
  std::vector<float> reference;
  field.sdf(points, reference);
  const auto referenceCoordinates = field.templateCoordinates(points);
  for (auto kernel : {DenseLayerKernel::Avx2Fma, DenseLayerKernel::Avx512}) {
    limitDenseLayerKernel(kernel);
    std::vector<float> sdf;
    field.sdf(points, sdf);
    const auto coordinates = field.templateCoordinates(points);
    ASSERT_EQ(sdf.size(), reference.size());
    for (size_t i = 0; i < sdf.size(); ++i) {
      ASSERT_NEAR(sdf[i], reference[i], 1e-5f) << denseLayerKernelName(activeDenseLayerKernel()) << " point " << i;
      ASSERT_LT((coordinates[i] - referenceCoordinates[i]).norm(), 1e-5f) << "point " << i;
    }
  }
  limitDenseLayerKernel(DenseLayerKernel::Avx512);
}

}  // namespace
}  // namespace dtf::field
