// The pose stages of estimateObjects: the regression, and IR (nets/pipeline/refine_iterative.h).
#include "nets/pipeline/estimation_stages.h"

namespace dtf::nets {

void regressPoses(FrameEstimate& e) { e.poses = estimatePoses(e.pose, e.queries, 1, e.options.poseSubsets); }

void refineObjectPoses(FrameEstimate& e) {
  const PipelineOptions& o = e.options;
  for (size_t i = 0; i < e.result.objects.size(); ++i) {
    PipelineObject& obj = e.result.objects[i];
    // The re-run regression reads as many subsets as the first one did.
    RefineResult r = refinePose(e.pose, e.field, e.queries[i], obj.pose, o.refineIterations, o.poseSubsets, o.refine);
    obj.pose = r.pose;
    obj.deformCode = r.deformCode;
  }
}

}  // namespace dtf::nets
