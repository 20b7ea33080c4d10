// A small instance set for the scene tests: one instance of each category at the resolution
// dtf synth renders (128 cells), generated once per test process.
#pragma once
#include <vector>

#include "core/data/shape_instance.h"

namespace dtf::render::test {

inline const std::vector<ShapeInstance>& sceneTestInstances() {
  static const std::vector<ShapeInstance> instances = [] {
    std::vector<ShapeInstance> v;
    ShapeMeshOptions options;
    options.resolution = 128;  // as dtf synth renders: 64 cells lose thin bowl walls
    for (Category c : kCategories) {
      v.push_back(generateShape(c, 1000 + categoryId(c), options));
      v.back().name = categoryName(c) + "_9000";
    }
    return v;
  }();
  return instances;
}

}  // namespace dtf::render::test
