#include "nets/field/batch_sampler.h"

#include <stdexcept>
#include <string>

#include "core/common/error.h"

namespace dtf::nets {

FieldBatchSampler::FieldBatchSampler(const std::vector<FieldShape>& shapes, torch::Device device) : device_(device) {
  if (shapes.empty()) throw std::invalid_argument("FieldBatchSampler: no shapes");
  int64_t nv = 0, ns = 0;
  for (const auto& s : shapes) {
    if (s.samples.points.empty() || s.samples.points.size() != s.samples.sdf.size())
      throw InputError(s.name, "shape has no volume samples (or points and sdf differ in count)");
    nv += static_cast<int64_t>(s.samples.points.size());
    ns += static_cast<int64_t>(s.samples.surfacePoints.size());
  }
  const int64_t n = static_cast<int64_t>(shapes.size());
  volume_ = torch::empty({nv, 4});
  surface_ = torch::zeros({std::max<int64_t>(ns, 1), 3});
  volumeStart_ = torch::empty({n}, torch::kInt64);
  volumeCount_ = torch::empty({n}, torch::kInt64);
  surfaceStart_ = torch::empty({n}, torch::kInt64);
  surfaceCount_ = torch::empty({n}, torch::kInt64);
  float* v = volume_.data_ptr<float>();
  float* s = surface_.data_ptr<float>();
  int64_t vi = 0, si = 0;
  for (int64_t k = 0; k < n; ++k) {
    const SdfSamples& smp = shapes[k].samples;
    volumeStart_[k] = vi;
    volumeCount_[k] = static_cast<int64_t>(smp.points.size());
    for (size_t i = 0; i < smp.points.size(); ++i, ++vi) {
      for (int d = 0; d < 3; ++d) v[vi * 4 + d] = smp.points[i][d];
      v[vi * 4 + 3] = smp.sdf[i];
    }
    surfaceStart_[k] = si;
    surfaceCount_[k] = static_cast<int64_t>(smp.surfacePoints.size());
    for (size_t i = 0; i < smp.surfacePoints.size(); ++i, ++si)
      for (int d = 0; d < 3; ++d) s[si * 3 + d] = smp.surfacePoints[i][d];
  }
  for (torch::Tensor* t : {&volume_, &volumeStart_, &volumeCount_, &surface_, &surfaceStart_, &surfaceCount_})
    *t = t->to(device_);
}

FieldBatch FieldBatchSampler::sample(int instances, int pointsPerInstance, float surfaceFraction,
                                     std::optional<BatchShard> shard) const {
  auto longOpts = torch::TensorOptions().dtype(torch::kInt64).device(device_);
  const BatchShard rows = shard ? *shard : BatchShard{0, instances};
  if (rows.begin < 0 || rows.end > instances || rows.begin > rows.end)
    throw std::invalid_argument("FieldBatchSampler: shard [" + std::to_string(rows.begin) + ", " +
                                std::to_string(rows.end) + ") outside a batch of " + std::to_string(instances));
  const int nSurface = static_cast<int>(pointsPerInstance * surfaceFraction);
  const int nVolume = pointsPerInstance - nSurface;
  // The whole batch's draws, in the order a single process makes them; then the shard's rows.
  torch::Tensor allInstances = torch::randint(numShapes(), {instances}, longOpts);
  torch::Tensor u = torch::rand({instances, nVolume}, torch::TensorOptions().device(device_));
  torch::Tensor us = nSurface > 0 ? torch::rand({instances, nSurface}, torch::TensorOptions().device(device_))
                                  : torch::Tensor();
  const int64_t n = rows.size();
  FieldBatch b;
  b.volumePerInstance = nVolume;
  b.batchInstances = allInstances.slice(0, rows.begin, rows.end);
  u = u.slice(0, rows.begin, rows.end);
  // Volume samples: start + floor(u * count) per point.
  torch::Tensor inst = b.batchInstances.unsqueeze(1);
  torch::Tensor vIdx = volumeStart_.index_select(0, b.batchInstances).unsqueeze(1) +
                       (u * volumeCount_.index_select(0, b.batchInstances).unsqueeze(1)).to(torch::kInt64);
  torch::Tensor vol = volume_.index_select(0, vIdx.reshape({-1}));
  std::vector<torch::Tensor> pts{vol.slice(1, 0, 3)}, sdf{vol.select(1, 3)};
  std::vector<torch::Tensor> ids{inst.expand({n, nVolume}).reshape({-1})};
  if (nSurface > 0) {
    us = us.slice(0, rows.begin, rows.end);
    // Shapes without surface samples fall back to their volume samples for these points.
    torch::Tensor count = surfaceCount_.index_select(0, b.batchInstances);
    torch::Tensor has = count > 0;
    torch::Tensor sIdx = surfaceStart_.index_select(0, b.batchInstances).unsqueeze(1) +
                         (us * count.clamp_min(1).unsqueeze(1)).to(torch::kInt64);
    torch::Tensor vIdx2 = volumeStart_.index_select(0, b.batchInstances).unsqueeze(1) +
                          (us * volumeCount_.index_select(0, b.batchInstances).unsqueeze(1)).to(torch::kInt64);
    torch::Tensor surf = surface_.index_select(0, sIdx.reshape({-1}));
    torch::Tensor vol2 = volume_.index_select(0, vIdx2.reshape({-1}));
    torch::Tensor useSurf = has.unsqueeze(1).expand({n, nSurface}).reshape({-1, 1});
    pts.push_back(torch::where(useSurf, surf, vol2.slice(1, 0, 3)));
    sdf.push_back(torch::where(useSurf.squeeze(1), torch::zeros_like(vol2.select(1, 3)), vol2.select(1, 3)));
    ids.push_back(inst.expand({n, nSurface}).reshape({-1}));
  }
  b.points = torch::cat(pts, 0);
  b.sdf = torch::cat(sdf, 0);
  b.instance = torch::cat(ids, 0);
  return b;
}

}  // namespace dtf::nets
