#include "core/io/capture_files.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "core/common/error.h"
#include "core/io/frame_prefix.h"

namespace dtf {

namespace fs = std::filesystem;

std::array<double, 4> parseIntrinsicsFlag(const std::string& text) {
  const std::string expected = "expected fx,fy,cx,cy in pixels (e.g. 615.4,615.7,320.1,241.3), got '" + text + "'";
  std::array<double, 4> values{};
  size_t start = 0;
  for (size_t k = 0; k < 4; ++k) {
    const size_t comma = text.find(',', start);
    if ((comma == std::string::npos) != (k == 3)) throw InputError("--intrinsics", expected);
    const std::string field = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const char* begin = field.c_str();
    char* end = nullptr;
    values[k] = std::strtod(begin, &end);
    while (*end == ' ') ++end;
    if (end == begin || *end != '\0' || field.find_first_not_of(' ') == std::string::npos)
      throw InputError("--intrinsics", expected);
    if (!std::isfinite(values[k])) throw InputError("--intrinsics", "value " + std::to_string(k + 1) + " is not finite; " + expected);
    start = comma + 1;
  }
  if (!(values[0] > 0 && values[1] > 0))
    throw InputError("--intrinsics", "fx and fy must be positive focal lengths in pixels; " + expected);
  return values;
}

std::string capturePrefix(const CaptureSpec& spec) {
  const bool files = !spec.color.empty() || !spec.depth.empty();
  if (files && !spec.frame.empty())
    throw InputError("--color/--depth", "name the frame one way: its prefix (" + spec.frame +
                                            ") or its two files --color FILE --depth FILE, not both");
  if (!files) {
    if (spec.frame.empty())
      throw InputError("--frame", "no frame: give its prefix DIR/NNNN, or --color FILE --depth FILE");
    return framePrefixOf(spec.frame);
  }
  if (spec.color.empty()) throw InputError("--depth", "--depth " + spec.depth + " needs --color FILE too");
  if (spec.depth.empty()) throw InputError("--color", "--color " + spec.color + " needs --depth FILE too");
  const std::string prefix = framePrefixOf(spec.color);
  if (prefix != spec.color) return prefix;
  const fs::path file(spec.color);
  return (file.parent_path() / file.stem()).string();
}

FrameReadOptions captureReadOptions(const CaptureSpec& spec, FrameAnnotations annotations) {
  FrameReadOptions o;
  o.annotations = annotations;
  if (!spec.color.empty() || !spec.depth.empty()) {
    o.colorFile = spec.color;
    o.depthFile = spec.depth;
  }
  if (!spec.intrinsics.empty()) o.pinhole = parseIntrinsicsFlag(spec.intrinsics);
  if (!(std::isfinite(spec.depthScale) && spec.depthScale > 0))
    throw InputError("--depth-scale", "must be a positive number of depth units per metre (1000: millimetres, "
                                      "5000: TUM), got " + std::to_string(spec.depthScale));
  o.depthUnitsPerMetre = spec.depthScale;
  return o;
}

RgbdFrame readCapture(const CaptureSpec& spec, FrameAnnotations annotations) {
  const FrameReadOptions options = captureReadOptions(spec, annotations);
  return readNocsFrame(capturePrefix(spec), options);
}

}  // namespace dtf
