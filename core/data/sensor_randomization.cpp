#include "core/data/sensor_randomization.h"

#include <algorithm>

namespace dtf {

RealSensorOptions sampleRealSensorOptions(const SceneLayout& layout, Rng& rng) {
  RealSensorOptions o;
  o.noiseScale = rng.uniform(0.7, 1.8);
  o.baselineM = rng.uniform(0.05, 0.095);
  o.maxDropoutBlobs = static_cast<int>(rng.below(9));
  o.edgeLossChance = rng.uniform(0.5, 0.9);
  o.flyingPixelChance = rng.uniform(0.1, 0.5);
  for (const SceneObject& object : layout.objects) {
    if (object.instanceId < 0 || object.instanceId > 254) continue;
    // The appearance's specular weight runs 0.05-0.5; the matte half loses no depth to highlights.
    o.glossiness[object.instanceId] = std::clamp((object.appearance.specular - 0.2f) / 0.3f, 0.0f, 1.0f);
    const double transparentDraw = rng.uniform();
    o.transparent[object.instanceId] = !object.distractor && transparentDraw < 0.03;
  }
  return o;
}

}  // namespace dtf
