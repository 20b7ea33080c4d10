// Camera: a rounded box body with a stepped cylindrical lens towards +z (focus ring, recessed
// front glass), an optional viewfinder hump on top (a slab whose upper corners are bevelled, as on
// an SLR prism), an optional hand grip at the -x end of the front (the photographer's right hand,
// since they look along +z) and a shutter button on top of the grip. y up, body bottom at y = 0.
#include <cmath>
#include <memory>

#include "core/data/metric_shape.h"
#include "core/data/sdf_primitives.h"

namespace dtf {

namespace {
struct CameraSdf {
  Eigen::Vector3f bodyCentre, bodyHalf;
  float bodyRound;
  Eigen::Vector2f lensXY;
  float frontZ;  // body front face
  float mountR, mountZ1, barrelR, barrelZ1, ringR, ringZ0, ringZ1, frontR, lensZ1, recessR, recessZ0;
  bool hasViewfinder;
  Eigen::Vector3f vfCentre, vfHalf;
  float vfBevel;  // horizontal inset of the bevel at the top
  bool hasGrip;
  Eigen::Vector3f gripCentre, gripHalf;
  float gripRound;
  Eigen::Vector3f shutterCentre;
  float shutterR, shutterH;

  float lens(const Eigen::Vector3f& p) const {
    Eigen::Vector3f q(p.x() - lensXY.x(), p.y() - lensXY.y(), p.z());
    float d = sdf::cylinderZ(q, mountR, frontZ - 0.004f, mountZ1, 0.001f);
    d = std::min(d, sdf::cylinderZ(q, barrelR, frontZ - 0.004f, barrelZ1, 0.001f));
    d = std::min(d, sdf::cylinderZ(q, ringR, ringZ0, ringZ1, 0.0015f));
    d = std::min(d, sdf::cylinderZ(q, frontR, barrelZ1 - 0.002f, lensZ1, 0.0015f));
    return std::max(d, -sdf::cylinderZ(q, recessR, recessZ0, lensZ1 + 0.01f));
  }
  float viewfinder(const Eigen::Vector3f& p) const {
    Eigen::Vector3f q = p - vfCentre;
    float d = sdf::roundBox(q, vfHalf, std::min(0.003f, 0.3f * vfHalf.minCoeff()));
    // Bevel planes through the top edges, tilted inwards: |x| + k (y - top) <= halfX - bevel.
    float top = vfHalf.y();
    Eigen::Vector2f nrm = Eigen::Vector2f(vfHalf.y(), vfBevel).normalized();  // normal of the bevel in (|x|, y)
    Eigen::Vector2f onPlane(vfHalf.x() - vfBevel, top);
    float dPlane = (Eigen::Vector2f(std::abs(q.x()), q.y()) - onPlane).dot(nrm);
    return std::max(d, dPlane);
  }

  float operator()(const Eigen::Vector3f& p, int* part) const {
    float d[5];
    d[0] = sdf::roundBox(p - bodyCentre, bodyHalf, bodyRound);
    d[1] = lens(p);
    d[2] = hasViewfinder ? viewfinder(p) : 1e9f;
    d[3] = hasGrip ? sdf::roundBox(p - gripCentre, gripHalf, gripRound) : 1e9f;
    d[4] = sdf::cylinderY(p - shutterCentre, shutterR, -shutterH, shutterH, 0.001f);
    int best = 0;
    for (int i = 1; i < 5; ++i)
      if (d[i] < d[best]) best = i;
    if (part) *part = best;
    return d[best];
  }
};
}  // namespace

MetricShape buildCamera(const ShapeParams& params) {
  const float W = static_cast<float>(shapeParam(params, "body_width"));
  const float H = W * static_cast<float>(shapeParam(params, "body_height_ratio"));
  const float D = W * static_cast<float>(shapeParam(params, "body_depth_ratio"));
  const float lensR = H * static_cast<float>(shapeParam(params, "lens_radius_ratio"));
  const float lensL = static_cast<float>(shapeParam(params, "lens_length"));
  const float vfH = H * static_cast<float>(shapeParam(params, "viewfinder_height"));
  const float gripD = static_cast<float>(shapeParam(params, "grip_depth"));
  const float gripW = W * static_cast<float>(shapeParam(params, "grip_width_ratio"));

  CameraSdf c;
  c.bodyCentre = Eigen::Vector3f(0, 0.5f * H, 0);
  c.bodyHalf = Eigen::Vector3f(0.5f * W, 0.5f * H, 0.5f * D);
  c.bodyRound = static_cast<float>(shapeParam(params, "body_rounding")) * 0.5f * std::min(H, D);
  c.frontZ = 0.5f * D;
  // Keep the lens clear of the grip and inside the body outline.
  float lensX = W * static_cast<float>(shapeParam(params, "lens_offset_x"));
  float lensY = 0.5f * H + H * static_cast<float>(shapeParam(params, "lens_offset_y"));
  const float ringRatio = static_cast<float>(shapeParam(params, "focus_ring_ratio"));
  const float frontRatio = static_cast<float>(shapeParam(params, "lens_front_ratio"));
  const float maxR = std::max({1.08f, ringRatio, frontRatio}) * lensR;
  lensY = std::clamp(lensY, maxR + 0.002f, H - maxR - 0.002f);
  const float xLo = -0.5f * W + gripW + maxR - 0.004f, xHi = 0.5f * W - maxR - 0.004f;
  lensX = xLo <= xHi ? std::clamp(lensX, xLo, xHi) : 0.5f * (xLo + xHi);
  c.lensXY = Eigen::Vector2f(lensX, lensY);
  c.mountR = 1.08f * lensR;
  c.mountZ1 = c.frontZ + std::min(0.006f, 0.25f * lensL);
  c.barrelR = lensR;
  c.barrelZ1 = c.frontZ + 0.65f * lensL;
  c.ringR = ringRatio * lensR;
  c.ringZ0 = c.frontZ + 0.3f * lensL;
  c.ringZ1 = c.frontZ + 0.55f * lensL;
  c.frontR = frontRatio * lensR;
  c.lensZ1 = c.frontZ + lensL;
  c.recessR = 0.78f * std::min(c.frontR, lensR);
  c.recessZ0 = c.lensZ1 - std::min(static_cast<float>(shapeParam(params, "lens_recess")), 0.4f * lensL);

  c.hasViewfinder = vfH > 0.006f;
  const float vfW = W * static_cast<float>(shapeParam(params, "viewfinder_width_ratio"));
  // The hump sinks 5 mm into the body (a volume overlap, not a face contact), centred over the lens.
  const float sink = 0.005f;
  c.vfHalf = Eigen::Vector3f(0.5f * vfW, 0.5f * (vfH + sink), 0.4f * D);
  c.vfCentre = Eigen::Vector3f(lensX, H + 0.5f * (vfH - sink), -0.05f * D);
  c.vfBevel = std::min(0.3f * vfW, 0.6f * vfH);

  c.hasGrip = gripD > 0.004f;
  c.gripHalf = Eigen::Vector3f(0.5f * gripW, 0.46f * H, 0.5f * (gripD + 0.01f));
  c.gripCentre = Eigen::Vector3f(-0.5f * W + 0.5f * gripW, 0.5f * H, c.frontZ + 0.5f * (gripD - 0.01f));
  c.gripRound = std::min(0.35f * std::min(gripW, gripD + 0.01f), 0.008f);

  c.shutterR = static_cast<float>(shapeParam(params, "shutter_radius"));
  c.shutterH = 0.0035f;  // half height: sits 3.5 mm into the body, stands 3.5 mm above it
  c.shutterCentre = Eigen::Vector3f(-0.5f * W + 0.5f * gripW, H, 0.5f * D - 0.6f * std::min(gripW, D));

  MetricShape shape;
  shape.bounds = Eigen::AlignedBox3f(c.bodyCentre - c.bodyHalf, c.bodyCentre + c.bodyHalf);
  shape.bounds.extend(Eigen::Vector3f(lensX - maxR, lensY - maxR, c.lensZ1));
  shape.bounds.extend(Eigen::Vector3f(lensX + maxR, lensY + maxR, c.lensZ1));
  if (c.hasViewfinder) shape.bounds.extend(Eigen::Vector3f(lensX, H + vfH, 0));
  if (c.hasGrip) shape.bounds.extend(Eigen::Vector3f(-0.5f * W, 0.5f * H, c.frontZ + gripD));
  shape.bounds.extend(Eigen::Vector3f(c.shutterCentre.x(), H + c.shutterH, c.shutterCentre.z()));
  shape.partNames = {"body", "lens", "viewfinder", "grip", "shutter"};
  auto camera = std::make_shared<CameraSdf>(c);
  shape.eval = [camera](const Eigen::Vector3f& p, int* part) { return (*camera)(p, part); };
  return shape;
}

}  // namespace dtf
