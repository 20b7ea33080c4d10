#include "nets/pose/rotation.h"

#include <torch/torch.h>

namespace dtf::nets {

torch::Tensor nineToRotation(const torch::Tensor& nine) {
  torch::Tensor m = nine.reshape({-1, 3, 3});
  auto [u, s, vh] = torch::linalg::svd(m, /*full_matrices=*/false, c10::nullopt);
  // Flip the last singular direction when U V^T is a reflection, so det(R) = +1.
  torch::Tensor det = torch::linalg::det(torch::matmul(u, vh)).detach();
  torch::Tensor sign = torch::ones_like(s);
  sign.select(1, 2).copy_(torch::sign(det) + (det == 0).to(det.dtype()));
  return torch::matmul(u * sign.unsqueeze(1), vh);
}

}  // namespace dtf::nets
