// The real sensor style's parameters drawn per frame, for training data that covers more than one
// sensor: noise scale 0.7-1.8x the Kinect v1 model, baseline 5-9.5 cm (shadow widths, disparity
// steps), 0-8 dropout blobs, a 50-90% chance of losing a step pixel, of which 10-50% read a mixed
// depth instead (flying pixels), depth lost around the highlights of glossy objects (glossiness
// from the object's specular weight) and, rarely (3% of the category objects), an object that
// reads like a transparent one (no depth on its interior).
#pragma once
#include "core/data/random.h"
#include "core/data/scene_layout.h"
#include "core/data/sensor_model.h"

namespace dtf {

RealSensorOptions sampleRealSensorOptions(const SceneLayout& layout, Rng& rng);

}  // namespace dtf
