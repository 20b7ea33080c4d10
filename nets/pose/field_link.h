// What the pose regression takes from a trained deformable template field: the category template
// codes g, each training instance's deformation code v, the frozen template network T (for the
// shape-invariant loss) and surface points of each category's template (decoded from g once).
#pragma once
#include <torch/torch.h>

#include <array>
#include <string>
#include <vector>

#include "nets/field/model.h"
#include "nets/pose/losses.h"

namespace dtf::nets {

struct PoseFieldLink {
  FieldModel* field = nullptr;   // not owned; the template network is frozen by makePoseFieldLink
  torch::Tensor categoryCodes;   // 6 x Zg (detached)
  TemplateSdf templateSdf;       // B x K x 3 points, B x Zg codes -> B x K
  std::array<torch::Tensor, 6> templatePoints;  // per category: K x 3 surface points of T(., g_i)

  int64_t templateCodeDim() const { return categoryCodes.size(1); }
  int64_t deformationCodeDim() const;
  // v of a training instance (1 x Zv); zeros (the template itself) for a name the field lacks.
  torch::Tensor deformationCode(const std::string& instance) const;
};

// Freezes the field's parameters (requires_grad false) and decodes each category template into
// `templatePoints` surface points (marching cubes at `resolution`, then uniform sampling).
PoseFieldLink makePoseFieldLink(FieldModel& field, int templatePoints, int resolution, torch::Device device);

}  // namespace dtf::nets
