#include "core/nets/pipeline_heading_check.h"

#include <ATen/Parallel.h>

#include <algorithm>
#include <atomic>

#include "core/field/field_evaluator.h"
#include "core/nets/field_weights_export.h"
#include "core/nets/pipeline_category_check.h"

namespace dtf::nets {

bool headingCheckEnabled(const std::string& mode, int refineIterations, const std::string& option) {
  return categoryCheckEnabled(mode, refineIterations, /*pointClassifier=*/false, option);
}

int checkHeadings(FieldModel& field, const std::vector<PoseQuery>& queries, std::vector<ObjectPose>& poses,
                  const HeadingCheckOptions& options) {
  if (!options.enabled) return 0;
  if (poses.size() != queries.size()) throw std::invalid_argument("checkHeadings: one pose per query");
  std::vector<size_t> asymmetric;
  for (size_t i = 0; i < queries.size(); ++i)
    if (std::find(options.categories.begin(), options.categories.end(), queries[i].category) != options.categories.end())
      asymmetric.push_back(i);
  if (asymmetric.empty()) return 0;
  const std::shared_ptr<const field::FieldWeights> weights = options.weights ? options.weights : plainFieldWeights(field);
  std::atomic<int> changed{0};
  at::parallel_for(0, static_cast<int64_t>(asymmetric.size()), 1, [&](int64_t begin, int64_t end) {
    for (int64_t j = begin; j < end; ++j) {
      const size_t i = asymmetric[static_cast<size_t>(j)];
      const PoseQuery& q = queries[i];
      const field::FieldEvaluator shape(*weights, field::deformedTemplate(*weights, q.category, q.deformCode));
      const field::HeadingSearchResult r = field::searchHeading(shape, q.points, poses[i], options.search);
      if (!r.changed) continue;
      poses[i] = r.pose;
      ++changed;
    }
  });
  return changed.load();
}

}  // namespace dtf::nets
