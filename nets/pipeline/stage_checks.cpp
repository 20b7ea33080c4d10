// The check stages of estimateObjects: second opinions on the pose regression's category
// (nets/pipeline/category_check.h) and heading (nets/pipeline/heading_check.h).
#include "nets/pipeline/estimation_stages.h"

namespace dtf::nets {

void checkObjectCategories(FrameEstimate& e) {
  const CategoryCheckOptions& o = e.options.categoryCheck;
  std::vector<std::vector<Category>> tries;
  for (const PipelineObject& obj : e.result.objects)
    tries.push_back(categoriesToTry(obj.category, e.detections[static_cast<size_t>(obj.detection)].categoryScores, o));
  auto candidates = fitCategoryCandidates(e.pose, e.field, e.queries, e.poses, tries, o);
  for (size_t i = 0; i < e.result.objects.size(); ++i) {
    const size_t k = chooseCategory(candidates[i], o);
    if (k == 0) continue;
    // Another category: its g, its pose, and v = 0 (the detector's v was read for the other one).
    const Category c = candidates[i][k].category;
    e.result.objects[i].category = c;
    e.result.objects[i].deformCode.assign(static_cast<size_t>(e.deformCodeDim()), 0.0f);
    e.queries[i].category = c;
    e.queries[i].templateCode = e.templateCode(c);
    e.queries[i].deformCode = e.result.objects[i].deformCode;
    e.poses[i] = candidates[i][k].pose;
  }
}

void checkObjectHeadings(FrameEstimate& e) { checkHeadings(e.field, e.queries, e.poses, e.options.headingCheck); }

}  // namespace dtf::nets
