#include "nets/pose/field_link.h"

#include "core/geometry/surface_sampling.h"
#include "nets/field/query.h"

namespace dtf::nets {

int64_t PoseFieldLink::deformationCodeDim() const { return field->net->deformCodes.size(1); }

torch::Tensor PoseFieldLink::deformationCode(const std::string& instance) const {
  const int i = field->instanceIndex(instance);
  if (i < 0) return torch::zeros({1, deformationCodeDim()}, categoryCodes.options());
  return field->net->deformCodes.detach().index({i}).unsqueeze(0).to(categoryCodes.device());
}

PoseFieldLink makePoseFieldLink(FieldModel& field, int templatePoints, int resolution, torch::Device device) {
  for (auto& p : field.net->parameters()) p.set_requires_grad(false);
  field.net->eval();
  PoseFieldLink link;
  link.field = &field;
  link.categoryCodes = field.net->categoryCodes.detach().to(device, torch::kFloat);
  DeformableTemplateField net = field.net;
  link.templateSdf = [net](const torch::Tensor& points, const torch::Tensor& codes) mutable {
    const int64_t B = points.size(0), K = points.size(1);
    torch::Tensor c = codes.unsqueeze(1).expand({B, K, codes.size(1)}).reshape({B * K, codes.size(1)});
    return net->templateSdf(points.reshape({B * K, 3}), c).reshape({B, K});
  };
  FieldMeshOptions mesh;
  mesh.resolution = resolution;
  for (int c = 0; c < 6; ++c) {
    TriangleMesh m = extractFieldMesh(field, categoryTemplateCode(field, kCategories[c]), mesh, device);
    torch::Tensor pts = torch::zeros({templatePoints, 3});
    if (!m.empty()) {
      std::vector<Eigen::Vector3f> s = sampleSurfaceUniform(m, templatePoints, 100 + c);
      for (int i = 0; i < templatePoints; ++i)
        for (int k = 0; k < 3; ++k) pts[i][k] = s[i][k];
    }
    link.templatePoints[c] = pts.to(device);
  }
  return link;
}

}  // namespace dtf::nets
