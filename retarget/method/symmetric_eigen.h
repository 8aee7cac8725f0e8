// Eigen-decomposition of a symmetric 3×3 matrix (double precision), shared by the motion
// surface's plane fit (smallest eigenvector: the normal) and least-squares line fitting in
// vectorization (largest eigenvector: the direction). Not the method itself; glm has none.
#pragma once
#include <array>

#include <glm/vec3.hpp>

namespace crowd::retarget {

using Matrix3d = std::array<std::array<double, 3>, 3>;  // row-major, symmetric

struct SymmetricEigen3 {
  std::array<double, 3> values{};      // ascending
  std::array<glm::dvec3, 3> vectors{}; // unit, vectors[i] belongs to values[i], orthogonal
};

// Never fails and never produces NaN for finite input.
SymmetricEigen3 symmetric_eigen(Matrix3d a);

}  // namespace crowd::retarget
