// The noise-free images of one rendered scene view, as the renderer hands them to the sensor
// models and the ground truth: lit colour, exact camera-z depth, instance ids and the NOCS map.
#pragma once
#include <opencv2/core.hpp>

namespace dtf {

struct SceneFrameImages {
  cv::Mat colorBgr;    // CV_8UC3, lit, noise-free
  cv::Mat depthM;      // CV_32FC1 camera z in metres, 0 where nothing was drawn
  cv::Mat instanceId;  // CV_8UC1 instance id 1..n, 255 = background (table, floor, nothing)
  cv::Mat coord;       // CV_32FC3 NOCS coordinate (centred, -0.5..0.5) of category objects, NaN elsewhere
};

// What a sensor style produces from them: the two images that differ between styles.
struct SensorImages {
  cv::Mat colorBgr;  // CV_8UC3
  cv::Mat depthMm;   // CV_16UC1 millimetres, 0 = no reading
};

}  // namespace dtf
