#include "retarget/method/symmetric_eigen.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/geometric.hpp>

namespace crowd::retarget {

// Cyclic Jacobi rotations: unconditionally stable, orthogonal eigenvectors even for repeated
// eigenvalues (where closed-form cubic solutions lose them), and quadratic convergence, so a
// handful of sweeps reach double precision.
SymmetricEigen3 symmetric_eigen(Matrix3d a) {
  Matrix3d v{{{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}}};
  for (int sweep = 0; sweep < 64; ++sweep) {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    const double diagonal = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
    if (off <= 1e-30 * diagonal || off == 0.0) break;
    for (const auto& [p, q] : {std::pair{0, 1}, std::pair{0, 2}, std::pair{1, 2}}) {
      if (a[p][q] == 0.0) continue;
      // Rotation angle φ with cot 2φ = θ zeroes a[p][q]; t = tan φ is the smaller root of
      // t² + 2tθ − 1 = 0 (|φ| <= π/4), with the large-θ limit to avoid overflowing θ².
      const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
      const double t = std::abs(theta) > 1e100
                           ? 0.5 / theta
                           : std::copysign(1.0, theta) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
      const double c = 1.0 / std::sqrt(t * t + 1.0);
      const double s = t * c;
      // a ← Jᵀ a J and v ← v J with J the identity but J[p][p] = J[q][q] = c, J[p][q] = s,
      // J[q][p] = −s.
      for (int k = 0; k < 3; ++k) {
        const double akp = a[k][p], akq = a[k][q];
        a[k][p] = c * akp - s * akq;
        a[k][q] = s * akp + c * akq;
      }
      for (int k = 0; k < 3; ++k) {
        const double apk = a[p][k], aqk = a[q][k];
        a[p][k] = c * apk - s * aqk;
        a[q][k] = s * apk + c * aqk;
      }
      for (int k = 0; k < 3; ++k) {
        const double vkp = v[k][p], vkq = v[k][q];
        v[k][p] = c * vkp - s * vkq;
        v[k][q] = s * vkp + c * vkq;
      }
    }
  }
  std::array<int, 3> order{0, 1, 2};
  std::sort(order.begin(), order.end(), [&](int x, int y) { return a[x][x] < a[y][y]; });
  SymmetricEigen3 result;
  for (int i = 0; i < 3; ++i) {
    const int column = order[i];
    result.values[i] = a[column][column];
    result.vectors[i] = glm::normalize(glm::dvec3(v[0][column], v[1][column], v[2][column]));
  }
  return result;
}

}  // namespace crowd::retarget
