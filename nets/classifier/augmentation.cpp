#include "nets/classifier/augmentation.h"

#include <algorithm>
#include <cmath>

namespace dtf::nets {

namespace {
Eigen::Vector3f mean(const std::vector<Eigen::Vector3f>& p) {
  Eigen::Vector3f m = Eigen::Vector3f::Zero();
  for (const auto& q : p) m += q;
  return m / static_cast<float>(p.size());
}

float radius(const std::vector<Eigen::Vector3f>& p, const Eigen::Vector3f& centre) {
  float r = 0;
  for (const auto& q : p) r = std::max(r, (q - centre).norm());
  return r;
}

Eigen::Vector3f randomUnit(std::mt19937& rng) {
  std::normal_distribution<float> n(0, 1);
  Eigen::Vector3f v(n(rng), n(rng), n(rng));
  return v.norm() > 1e-6f ? v.normalized() : Eigen::Vector3f::UnitX();
}
}  // namespace

std::vector<Eigen::Vector3f> spoilLikeADetectorMask(const std::vector<Eigen::Vector3f>& points,
                                                    const std::vector<Eigen::Vector3f>& neighbour,
                                                    const PointClassifierAugmentation& o, std::mt19937& rng) {
  std::vector<Eigen::Vector3f> out = points;
  if (out.empty()) return out;
  std::uniform_real_distribution<double> u(0, 1);
  const Eigen::Vector3f centre = mean(out);

  if (u(rng) < o.cutProbability && o.maxCutFraction > 0) {
    // Keep the points on one side of a plane whose normal is random: sort by the signed distance
    // and drop the top fraction.
    const Eigen::Vector3f n = randomUnit(rng);
    const double fraction = std::min(0.5, u(rng) * o.maxCutFraction);
    std::vector<std::pair<float, size_t>> order;
    for (size_t i = 0; i < out.size(); ++i) order.emplace_back(n.dot(out[i] - centre), i);
    std::sort(order.begin(), order.end());
    const size_t keep = out.size() - static_cast<size_t>(fraction * static_cast<double>(out.size()));
    std::vector<Eigen::Vector3f> kept;
    for (size_t k = 0; k < keep; ++k) kept.push_back(out[order[k].second]);
    out.swap(kept);
  }

  if (!neighbour.empty() && u(rng) < o.bleedProbability && o.maxBleedFraction > 0) {
    // The neighbour is moved beside this object, sideways to the camera ray, with its edge
    // facing the object a random part of this object's radius from its centre; the neighbour's
    // points within 1.2 radii of the centre are the ones a mask's edge would take in.
    const float r = radius(out, centre);
    const Eigen::Vector3f ray = centre.norm() > 1e-6f ? centre.normalized() : Eigen::Vector3f::UnitZ();
    Eigen::Vector3f side = randomUnit(rng);
    side -= side.dot(ray) * ray;
    side = side.norm() > 1e-6f ? side.normalized() : Eigen::Vector3f::UnitX();
    const Eigen::Vector3f* edge = &neighbour.front();
    for (const auto& q : neighbour)
      if (q.dot(side) < edge->dot(side)) edge = &q;
    const float gap = static_cast<float>(0.5 + 0.5 * u(rng)) * r;
    const Eigen::Vector3f shift = centre + side * gap - *edge;
    std::vector<Eigen::Vector3f> near;
    for (const auto& q : neighbour) {
      Eigen::Vector3f p = q + shift;
      if ((p - centre).norm() <= 1.2f * r) near.push_back(p);
    }
    std::shuffle(near.begin(), near.end(), rng);
    const size_t want = static_cast<size_t>(u(rng) * o.maxBleedFraction * static_cast<double>(out.size()));
    near.resize(std::min(near.size(), want));
    out.insert(out.end(), near.begin(), near.end());
  }

  if (o.noiseM > 0) {
    std::normal_distribution<float> n(0, static_cast<float>(o.noiseM));
    for (auto& p : out) p += Eigen::Vector3f(n(rng), n(rng), n(rng));
  }
  return out;
}

}  // namespace dtf::nets
