#include "nets/pipeline/heading_check.h"

#include <ATen/Parallel.h>

#include <algorithm>
#include <atomic>

#include "core/field/field_evaluator.h"
#include "nets/field/weights_export.h"
#include "nets/pipeline/category_check.h"

namespace dtf::nets {

field::HeadingSearchOptions localHeadingSearch() {
  field::HeadingSearchOptions o;
  o.coarseHeadings = 5;
  o.coarseSpanDeg = 40;
  o.fineRounds = 2;
  o.switchRatio = 0.95f;
  // 128 points: as accurate as 256 on validation at half the cost.
  o.points = 128;
  return o;
}

int checkHeadings(FieldModel& field, const std::vector<PoseQuery>& queries, std::vector<ObjectPose>& poses,
                  const HeadingCheckOptions& options) {
  if (!options.enabled && !options.localEnabled) return 0;
  if (poses.size() != queries.size()) throw std::invalid_argument("checkHeadings: one pose per query");
  auto among = [](const std::vector<Category>& list, Category c) { return std::find(list.begin(), list.end(), c) != list.end(); };
  // Each checked query with its search: all round, or local.
  std::vector<std::pair<size_t, const field::HeadingSearchOptions*>> asymmetric;
  for (size_t i = 0; i < queries.size(); ++i) {
    if (options.enabled && among(options.categories, queries[i].category))
      asymmetric.emplace_back(i, &options.search);
    else if (options.localEnabled && among(options.localCategories, queries[i].category))
      asymmetric.emplace_back(i, &options.localSearch);
  }
  if (asymmetric.empty()) return 0;
  const std::shared_ptr<const field::FieldWeights> weights = options.weights ? options.weights : plainFieldWeights(field);
  std::atomic<int> changed{0};
  at::parallel_for(0, static_cast<int64_t>(asymmetric.size()), 1, [&](int64_t begin, int64_t end) {
    for (int64_t j = begin; j < end; ++j) {
      const auto [i, search] = asymmetric[static_cast<size_t>(j)];
      const PoseQuery& q = queries[i];
      const field::FieldEvaluator shape(*weights, field::deformedTemplate(*weights, q.category, q.deformCode));
      const field::HeadingSearchResult r = field::searchHeading(shape, q.points, poses[i], *search);
      if (!r.changed) continue;
      poses[i] = r.pose;
      ++changed;
    }
  });
  return changed.load();
}

}  // namespace dtf::nets
