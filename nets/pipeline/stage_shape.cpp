// The shape stages of estimateObjects: v auto-decoded from the observed points
// (nets/field/code_inference.h), and the mesh of the field's shape for v (nets/field/query.h).
#include "nets/field/code_inference.h"
#include "nets/pipeline/estimation_stages.h"

namespace dtf::nets {

void inferObjectCodes(FrameEstimate& e) {
  for (size_t i = 0; i < e.result.objects.size(); ++i) {
    PipelineObject& obj = e.result.objects[i];
    // The observed points in the canonical frame of the estimated pose, seen along the ray to the object.
    const double s = obj.pose.scale();
    std::vector<Eigen::Vector3f> canonical;
    for (const Eigen::Vector3f& p : e.queries[i].points)
      canonical.push_back((obj.pose.R.transpose() * (p.cast<double>() - obj.pose.t) / s).cast<float>());
    Eigen::Vector3f view = (obj.pose.R.transpose() * obj.pose.t.normalized()).cast<float>();
    CodeFitResult fit = fitCode(e.field, obj.category, FitTarget::DeformationCode, fitDataFromObservedPoints(canonical, view),
                                e.field.net->categoryCodes.device());
    obj.deformCode = fit.code.deformCode;
  }
}

void extractObjectMeshes(FrameEstimate& e) {
  for (PipelineObject& obj : e.result.objects) {
    FieldCode code = categoryTemplateCode(e.field, obj.category);
    code.deformed = true;
    code.deformCode = obj.deformCode;
    obj.mesh = extractFieldMesh(e.field, code, e.options.mesh, e.field.net->categoryCodes.device());
  }
}

}  // namespace dtf::nets
