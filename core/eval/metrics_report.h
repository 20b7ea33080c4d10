// The output side of `dtf metrics`: the metrics JSON (percent) and a readable table.
//   {"iou_mode": "exact", "mAP": {"iou25": .., "iou50": .., "iou75": .., "5deg2cm": .., "5deg5cm": ..,
//    "10deg2cm": .., "10deg5cm": .., "10deg10cm": ..}, "per_category": {"bottle": {same keys}, ...}}
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "core/eval/nocs_metrics.h"

namespace dtf {

nlohmann::ordered_json metricsToJson(const NocsMetrics& metrics);
// Atomic write of metricsToJson, indented.
void writeMetricsJson(const std::filesystem::path& file, const NocsMetrics& metrics);
// One row per category with ground truth (with #gt and #pred), then the mean row.
std::string metricsTable(const NocsMetrics& metrics);

}  // namespace dtf
