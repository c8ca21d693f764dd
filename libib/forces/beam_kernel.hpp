#pragma once
// The three-point bending beam (beyond the paper; issue 8, network.hpp's fg::Beam): for the
// fibre-line points X_i, X_k, X_j and a frame point X_p off the line,
//   W = k_b/2 |B - C|^2,  B = X_i - 2 X_k + X_j,  C = c_t t + c_w w + c_n n,
// with the beam's frame
//   t = d / |d|, d = X_j - X_i;   w = q_perp / |q_perp|, q = X_p - X_k, q_perp = q - (q.t) t;
//   n = t x w.
// W depends on the points only through lengths and angles, so it is invariant under rigid
// motions: its forces sum to zero and carry no net torque, and a rigidly rotated curved beam
// feels nothing (a rest curvature fixed in space, as in the usual IB beam, would pull a
// leaflet back towards its initial orientation). With c = 0 it is the linear beam
// k_b/2 |X_i - 2X_k + X_j|^2, whose force on a fibre of spacing ds with k_b = EI / ds^3 is
// the continuum -EI X'''' ds.
//
// The gradient is written out by hand (derivation below) rather than by automatic
// differentiation: it runs for every beam at every time step, and Eigen's AutoDiff with 12
// derivatives costs about 20x the ~150 flops of this version.
//
// Derivation. Write r = (B.t - c_t, B.w - c_w, B.n - c_n), so W = k_b/2 |r|^2 and
//   dW / k_b = r_t (t.dB + B.dt) + r_w (w.dB + B.dw) + r_n (n.dB + dt.(w x B) + dw.(B x t)).
// The dw terms: dw = P_w dq_perp / |q_perp| with P_w = I - w w^T, so a.dw = u.dq_perp for
// a = r_w B + r_n (B x t), u = P_w a / |q_perp|; and
//   dq_perp = dq - (t.q) dt - t (q.dt) - t (t.dq),
// so u.dq_perp = (P_t u).dq - ((t.q) u + (u.t) q).dt with P_t = I - t t^T. Finally
// dt = P_t dd / |d|. Collecting, with v = r_t B + r_n (w x B) - (t.q) u - (u.t) q:
//   dW = g_B.dB + g_d.dd + g_q.dq,
//   g_B = k_b (r_t t + r_w w + r_n n),  g_d = k_b P_t v / |d|,  g_q = k_b P_t u,
// and dB = dX_i - 2 dX_k + dX_j, dd = dX_j - dX_i, dq = dX_p - dX_k give the point gradients.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>

namespace ib {

struct BeamState {
  double energy = 0.0;                    // W [J]
  std::array<Eigen::Vector3d, 4> grad{};  // dW/dX for (i, k, j, p) [N]; the force is -grad
  bool degenerate = false;  // X_i = X_j or X_p on the fibre line: the frame is undefined, and
                            // the beam acts as straight (c = 0) for this configuration
};

inline BeamState beam_state(const Eigen::Vector3d& xi, const Eigen::Vector3d& xk,
                            const Eigen::Vector3d& xj, const Eigen::Vector3d& xp, double kb,
                            const Eigen::Vector3d& c) {
  BeamState s;
  const Eigen::Vector3d B = xi - 2.0 * xk + xj;
  const auto straight = [&] {
    s.energy = 0.5 * kb * B.squaredNorm();
    s.grad = {kb * B, -2.0 * kb * B, kb * B, Eigen::Vector3d::Zero()};
    return s;
  };
  if (c.isZero(0.0)) return straight();

  const Eigen::Vector3d d = xj - xi;
  const double L = d.norm();
  const Eigen::Vector3d q = xp - xk;
  if (!(L > 0.0)) {
    s.degenerate = true;
    return straight();
  }
  const Eigen::Vector3d t = d / L;
  const double tq = t.dot(q);
  const Eigen::Vector3d q_perp = q - tq * t;
  const double M = q_perp.norm();
  if (!(M > 1e-12 * q.norm())) {
    s.degenerate = true;
    return straight();
  }
  const Eigen::Vector3d w = q_perp / M;
  const Eigen::Vector3d n = t.cross(w);

  const Eigen::Vector3d r(B.dot(t) - c[0], B.dot(w) - c[1], B.dot(n) - c[2]);
  s.energy = 0.5 * kb * r.squaredNorm();

  const Eigen::Vector3d a = r[1] * B + r[2] * B.cross(t);
  const Eigen::Vector3d u = (a - w.dot(a) * w) / M;
  const Eigen::Vector3d v = r[0] * B + r[2] * w.cross(B) - tq * u - u.dot(t) * q;
  const Eigen::Vector3d g_B = kb * (r[0] * t + r[1] * w + r[2] * n);
  const Eigen::Vector3d g_d = (kb / L) * (v - t.dot(v) * t);
  const Eigen::Vector3d g_q = kb * (u - t.dot(u) * t);
  s.grad = {g_B - g_d, -2.0 * g_B - g_q, g_B + g_d, g_q};
  return s;
}

}  // namespace ib
