#include "core/eval/metrics_report.h"

#include <cstdio>

#include "core/common/atomic_file.h"

namespace dtf {

namespace {

nlohmann::ordered_json metricValues(const std::array<double, kNumMetrics>& values) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (int m = 0; m < kNumMetrics; ++m) j[metricDefinitions()[m].key] = values[m];
  return j;
}

}  // namespace

nlohmann::ordered_json metricsToJson(const NocsMetrics& metrics) {
  nlohmann::ordered_json j;
  j["iou_mode"] = iouModeName(metrics.iouMode);
  j["mAP"] = metricValues(metrics.mAP);
  j["per_category"] = nlohmann::ordered_json::object();
  for (const auto& [c, cm] : metrics.perCategory) j["per_category"][categoryName(c)] = metricValues(cm.ap);
  return j;
}

void writeMetricsJson(const std::filesystem::path& file, const NocsMetrics& metrics) {
  writeBytesAtomically(file, metricsToJson(metrics).dump(2) + "\n");
}

std::string metricsTable(const NocsMetrics& metrics) {
  std::string out;
  char buf[64];
  auto cell = [&](const char* fmt, auto value, int width) {
    std::snprintf(buf, sizeof buf, fmt, width, value);
    out += buf;
  };
  cell("%-*s", "category", 10);
  cell("%*s", "#gt", 5);
  cell("%*s", "#pred", 6);
  for (const auto& d : metricDefinitions()) cell("%*s", d.key, 10);
  out += "\n";
  for (const auto& [c, cm] : metrics.perCategory) {
    cell("%-*s", categoryName(c).c_str(), 10);
    cell("%*d", cm.numTruths, 5);
    cell("%*d", cm.numPredictions, 6);
    for (double v : cm.ap) cell("%*.1f", v, 10);
    out += "\n";
  }
  cell("%-*s", "mAP", 21);
  for (double v : metrics.mAP) cell("%*.1f", v, 10);
  out += "\n(AP in %, 3D IoU mode \"" + std::string(iouModeName(metrics.iouMode)) + "\")\n";
  return out;
}

}  // namespace dtf
