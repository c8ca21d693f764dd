#pragma once
// The frame of a bending beam (fg::Beam in network.hpp), shared by fibregen, which stores a
// beam's rest curvature in it, and ibsolve, whose beam force (libib/forces/beam_kernel.hpp)
// rotates the rest curvature with it.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace fg {

struct BeamFrame {
  Eigen::Vector3d t, w, n;  // along the fibre line, across it towards the frame point, normal
};

// t = unit(X_j - X_i); w = unit part of X_frame - X_k normal to t; n = t x w. The caller
// ensures X_i != X_j and X_frame off the line (fibregen's beams: a1-c-a3 with frame b1, ...).
inline BeamFrame beam_frame(const Eigen::Vector3d& xi, const Eigen::Vector3d& xk, const Eigen::Vector3d& xj,
                            const Eigen::Vector3d& x_frame) {
  const Eigen::Vector3d t = (xj - xi).normalized();
  const Eigen::Vector3d q = x_frame - xk;
  const Eigen::Vector3d w = (q - t.dot(q) * t).normalized();
  return {t, w, t.cross(w)};
}

// The curvature vector X_i - 2 X_k + X_j in the beam's frame: (C.t, C.w, C.n) [m]. The rest
// curvature of "bending_rest": "initial", for which the beam's energy is zero.
inline Eigen::Vector3d beam_curvature_in_frame(const Eigen::Vector3d& xi, const Eigen::Vector3d& xk,
                                               const Eigen::Vector3d& xj, const Eigen::Vector3d& x_frame) {
  const BeamFrame f = beam_frame(xi, xk, xj, x_frame);
  const Eigen::Vector3d B = xi - 2.0 * xk + xj;
  return {B.dot(f.t), B.dot(f.w), B.dot(f.n)};
}

}  // namespace fg
