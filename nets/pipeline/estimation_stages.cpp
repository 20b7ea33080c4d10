#include "nets/pipeline/estimation_stages.h"

namespace dtf::nets {

std::vector<float> codeRow(const torch::Tensor& codes, int64_t row) {
  torch::Tensor c = codes.index({row}).detach().cpu().to(torch::kFloat).contiguous();
  return std::vector<float>(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
}

FrameEstimate::FrameEstimate(PoseNetwork& pose, FieldModel& field, const RgbdFrame& frame,
                             const std::vector<Detection>& detections, const PipelineOptions& options)
    : pose(pose),
      field(field),
      frame(frame),
      detections(detections),
      options(options),
      masked(detections.size()),
      named(detections.size()),
      probabilities(detections.size()) {
  for (size_t k = 0; k < detections.size(); ++k) named[k] = detections[k].category;
}

int64_t FrameEstimate::deformCodeDim() const { return field.net->deformCodes.size(1); }

std::vector<float> FrameEstimate::templateCode(Category category) const {
  return codeRow(field.net->categoryCodes, categoryIndex(category));
}

float FrameEstimate::trimRadius(Category category) const {
  return 0.75f * pose->meanSizes()[categoryIndex(category)].norm().item<float>();
}

}  // namespace dtf::nets
