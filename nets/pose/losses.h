// The training losses of the pose regression (paper 3.4).
#pragma once
#include <torch/types.h>

#include <functional>

namespace dtf::nets {

// L_pose: model points (canonical, diagonal 1) placed by the true and by the predicted similarity
// (p = scale R x + t, scale = |size|); mean over the true points of the distance to the nearest
// predicted point (the paper's one-sided form, distances not squared, metres). Chamfer is blind
// to the symmetries of a shape, so symmetric objects need no special case here.
//   modelPoints B x M x 3; R B x 3 x 3; t, size B x 3 (true and predicted).
torch::Tensor poseChamferLoss(const torch::Tensor& modelPoints, const torch::Tensor& Rtrue, const torch::Tensor& tTrue,
                              const torch::Tensor& sizeTrue, const torch::Tensor& Rpred, const torch::Tensor& tPred,
                              const torch::Tensor& sizePred);

// L1 on the rotation matrix entries; for axis-symmetric objects only on the y column (their
// rotation about y is undefined). symmetric: B bool.
torch::Tensor rotationL1Loss(const torch::Tensor& Rtrue, const torch::Tensor& Rpred, const torch::Tensor& symmetric);
// Squared error of the rotation head's raw 3x3 output (before the SVD) against the true rotation,
// y column only for axis-symmetric objects. Why: through the SVD alone the regression collapsed to
// one constant yaw for every object (a yaw spread over the circle drives the best constant x and z
// columns to zero, where the projection is ill-conditioned and its gradient useless); the raw
// matrix is a plain regression target with no such trap, and the SVD still projects it at use.
torch::Tensor rawRotationLoss(const torch::Tensor& Rtrue, const torch::Tensor& nine, const torch::Tensor& symmetric);

// The template network as the pose code sees it: canonical points B x K x 3 and codes B x Z ->
// SDF B x K. The field's template network T(p, z), frozen (its parameters are not trained here).
using TemplateSdf = std::function<torch::Tensor(const torch::Tensor& points, const torch::Tensor& codes)>;

// L_t-r, the shape-invariant loss, in a differentiable form. The paper decodes a "rotated
// template" from the code g + f_r, rotates it back by the true R and takes the Chamfer distance of
// 1024 points on it to 1024 points on the plain template. Sampling points on a decoded surface is
// not differentiable with respect to the code, so we compare the two surfaces through their SDFs:
// the inverse-rotated template has SDF x -> T(R x, g + f_r), the plain template x -> T(x, g).
// At the template's surface points (T = 0) the first is the distance to the inverse-rotated
// surface (one side of the Chamfer distance); at the jittered near-surface points agreement of
// the two SDFs rules out extra surface (the other side). Loss: mean |T(R x, g + f) - T(x, g)|.
//   templatePoints B x K x 3 surface points of each sample's category template (canonical),
//   jitter std of the near-surface copies, codeShift = projected f_r (B x Z), g B x Z.
torch::Tensor shapeInvariantLoss(const TemplateSdf& templateSdf, const torch::Tensor& templatePoints,
                                 const torch::Tensor& Rtrue, const torch::Tensor& g, const torch::Tensor& codeShift,
                                 double jitter = 0.02);

}  // namespace dtf::nets
