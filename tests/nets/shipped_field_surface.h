// The shipped field (assets/field/model) and points on one of its training instances' surfaces,
// placed at a pose as a camera would see them: what the tests of the steps that fit the field to
// observed points (heading check, IR alignment) run on, with no generated data set.
#pragma once
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "nets/field/model_io.h"
#include "nets/field/query.h"
#include "nets/pose/inference.h"

namespace dtf::nets::test {

inline FieldModel shippedField() {
  const auto dir = std::filesystem::path(DTF_SOURCE_DIR) / "assets/field/model";
  EXPECT_TRUE(std::filesystem::exists(dir / "manifest.json"));
  return loadFieldModel(dir);
}

// Every third vertex of the instance's 48³ mesh at the pose, with its category and codes.
inline PoseQuery surfaceQuery(FieldModel& field, const std::string& instance, const ObjectPose& pose) {
  const int i = field.instanceIndex(instance);
  EXPECT_GE(i, 0) << instance;
  FieldMeshOptions mo;
  mo.resolution = 48;
  const FieldCode code = instanceFieldCode(field, i);
  TriangleMesh mesh = extractFieldMesh(field, code, mo);
  PoseQuery q;
  q.category = code.category;
  for (size_t k = 0; k < mesh.vertices.size(); k += 3)
    q.points.push_back((pose.R * (pose.scale() * mesh.vertices[k].cast<double>()) + pose.t).cast<float>());
  q.templateCode = code.templateCode;
  q.deformCode = code.deformCode;
  return q;
}

}  // namespace dtf::nets::test
