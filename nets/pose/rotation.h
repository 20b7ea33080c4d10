// The rotation head's output mapping (paper 3.3): 9 unconstrained numbers, read as a 3x3 matrix,
// are mapped to the nearest rotation in the Frobenius sense by SVD with the determinant forced to
// +1 ("special orthogonalisation", Levinson et al. 2020). Differentiable through torch's SVD.
#pragma once
#include <torch/types.h>

namespace dtf::nets {

// nine: B x 9 (row-major 3x3) -> B x 3 x 3 proper rotations R = U diag(1, 1, det(U V^T)) V^T.
// Any input gives a rotation, including all-zero or rank-deficient matrices (the SVD then picks
// some orthonormal U, V); gradients are only finite where the singular values are distinct.
torch::Tensor nineToRotation(const torch::Tensor& nine);

}  // namespace dtf::nets
