// The deformation codes the detector's V map is measured against: the field model's own v for its
// training instances, and for instances the field never saw (the test split) the v found by the
// field's auto-decoding (fitCode, nets/field/code_inference.h) on the instance's SDF samples.
#pragma once
#include <torch/torch.h>

#include <filesystem>
#include <iosfwd>
#include <string>

#include "nets/detector/dataset.h"

namespace dtf::nets {

// Codes of every instance in DATA/instances/<split>/*.sdf (name = file stem, category from the
// name's prefix) plus the manifest's training codes. Fitted codes are cached in cacheFile (JSON
// {"codes": {name: [...]}}; empty path: no cache) so that repeated evaluations are cheap. Progress
// lines go to `log` when not null.
FieldCodeTable referenceCodesForSplit(const std::filesystem::path& fieldDir, const std::filesystem::path& dataDir,
                                      const std::string& split, torch::Device device,
                                      const std::filesystem::path& cacheFile, std::ostream* log);

}  // namespace dtf::nets
