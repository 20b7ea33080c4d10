// Morphing between two codes of the field: endpoints (a category template, a training instance,
// or a detection's code), a blend weight t with play / ping-pong, and the LiveShape of the blend.
#pragma once
#include <string>
#include <vector>

#include "app/viewer/live_shape.h"
#include "app/viewer/predicted_objects.h"

namespace dtf::viewer {

struct CodeEndpoint {
  std::string label;
  field::ShapeCode code;
};

// Everything a user can pick as an endpoint: the six templates, the field's training instances
// (g + v) and the frame's detections (g + predicted v).
std::vector<CodeEndpoint> endpointChoices(const field::FieldWeights& weights, const std::vector<PredictedObject>& predictions);
// "mug" (template), a training instance name ("mug_0003") or "object:K" (detection K); throws
// InputError naming the text when it is none of these.
CodeEndpoint resolveEndpoint(const std::string& text, const field::FieldWeights& weights,
                             const std::vector<PredictedObject>& predictions);

class Interpolation {
 public:
  void setEndpoints(CodeEndpoint a, CodeEndpoint b);
  bool ready() const { return ready_; }
  const CodeEndpoint& a() const { return a_; }
  const CodeEndpoint& b() const { return b_; }
  void setT(float t);
  float t() const { return t_; }
  field::ShapeCode codeAt(float t) const { return field::blendCodes(a_.code, b_.code, t); }
  // While playing, t runs 0 -> 1 -> 0 at `speed` per second.
  void advance(float seconds);

  bool playing = false;
  float speed = 0.4f;
  LiveShape shape;

 private:
  CodeEndpoint a_, b_;
  bool ready_ = false;
  float t_ = 0.5f;
  float direction_ = 1.f;
};

}  // namespace dtf::viewer
