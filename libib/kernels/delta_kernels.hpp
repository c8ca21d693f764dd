#pragma once
// Regularised delta kernels phi(r) of the IB method (r in grid cells). The 3-D kernel is
// the tensor product delta_h(x) = prod_d phi(x_d / h_d) / h_d.
//
// Each kernel is a small type with
//   support          width in cells: phi(r) = 0 for |r| >= support / 2
//   phi(r)           the 1-D kernel
//   weights(d, w)    all `support` weights of one point at once: w[a] = phi(d + o - a),
//                    o = support/2 - 1 (even) or 1 (odd support), the offset
//                    d = s - first_node(s) - o of the point s = x / h (grid units), computed
//                    with the sqrt shared between the weights
//   first_node(s)    the lowest node the point touches
//
// Properties (tested in tests/libib/kernels): all satisfy the zeroth moment (sum phi = 1)
// and the first moment (sum (r - j) phi = 0). The Peskin kernels (ib3, ib4, ib6) satisfy the
// sum-of-squares condition sum phi^2 = C independent of the position; ib4 and ib6 also the
// even/odd condition (sum over even j = sum over odd j = 1/2); ib6 the second moment
// sum (r-j)^2 phi = K and the third moment. The cubic B-spline is C2, has the first moment
// but its second moment is 1/3 and it has no even/odd or sum-of-squares property.

#include "kernels/kernel_type.hpp"

#include <algorithm>
#include <cmath>

namespace ib {

// floor(s) as an int for |s| < 2^31, without the libm call that std::floor becomes on
// baseline x86-64 (no SSE4.1 rounding instruction); the weights loop calls it 3x per point.
inline int floor_to_int(double s) {
  const int i = int(s);
  return i - (s < double(i) ? 1 : 0);
}

// Peskin's 4-point kernel (Peskin 2002, Eq. 6.27).
struct Ib4Kernel {
  static constexpr int support = 4;
  static constexpr KernelType type = KernelType::ib4;
  static double phi(double r) {
    r = std::abs(r);
    if (r < 1.0) return (3.0 - 2.0 * r + std::sqrt(1.0 + 4.0 * r - 4.0 * r * r)) / 8.0;
    if (r < 2.0) return (5.0 - 2.0 * r - std::sqrt(-7.0 + 12.0 * r - 4.0 * r * r)) / 8.0;
    return 0.0;
  }
  static int first_node(double s) { return floor_to_int(s) - 1; }
  // d in [0, 1): distance of the point from node first_node + 1.
  static void weights(double d, double* w) {
    const double q = std::sqrt(1.0 + 4.0 * d - 4.0 * d * d);
    w[0] = (3.0 - 2.0 * d - q) * 0.125;
    w[1] = (3.0 - 2.0 * d + q) * 0.125;
    w[2] = (1.0 + 2.0 * d + q) * 0.125;
    w[3] = (1.0 + 2.0 * d - q) * 0.125;
  }
};

// The 3-point kernel of Roma, Peskin and Berger (1999).
struct Ib3Kernel {
  static constexpr int support = 3;
  static constexpr KernelType type = KernelType::ib3;
  static double phi(double r) {
    r = std::abs(r);
    if (r < 0.5) return (1.0 + std::sqrt(1.0 - 3.0 * r * r)) / 3.0;
    if (r < 1.5) return (5.0 - 3.0 * r - std::sqrt(1.0 - 3.0 * (1.0 - r) * (1.0 - r))) / 6.0;
    return 0.0;
  }
  static int first_node(double s) { return floor_to_int(s + 0.5) - 1; }
  // d in [-1/2, 1/2): distance of the point from its nearest node first_node + 1.
  static void weights(double d, double* w) {
    const double q = std::sqrt(1.0 - 3.0 * d * d);
    w[0] = (2.0 - 3.0 * d - q) / 6.0;
    w[1] = (1.0 + q) / 3.0;
    w[2] = (2.0 + 3.0 * d - q) / 6.0;
  }
};

// The 6-point kernel of Bao, Peskin and Yuan (J. Comput. Phys. 2016, arXiv:1505.07529):
// zeroth to third moments, even/odd and sum of squares, with the second moment
// K = 59/60 - sqrt(29)/20, the smallest K for which phi >= 0; then phi is C3.
struct Ib6Kernel {
  static constexpr int support = 6;
  static constexpr KernelType type = KernelType::ib6;
  static constexpr double K = 59.0 / 60.0 - 0.26925824035672520;  // sqrt(29)/20
  static int first_node(double s) { return floor_to_int(s) - 2; }
  // d in [0, 1): distance of the point from node first_node + 2. w[a] = phi(d + 2 - a).
  static void weights(double d, double* w) {
    // phi(d - 3) solves a quadratic (BPY 2016, Sec. 3); the others follow linearly from it.
    const double d2 = d * d, d3 = d2 * d;
    const double alpha = 28.0;
    const double beta = 9.0 / 4.0 - 1.5 * (K + d2) + (22.0 / 3.0 - 7.0 * K) * d - 7.0 / 3.0 * d3;
    const double gamma = 0.25 * ((161.0 / 36.0 - 59.0 / 6.0 * K + 5.0 * K * K) * 0.5 * d2 +
                                 (-109.0 / 24.0 + 5.0 * K) / 3.0 * d2 * d2 + 5.0 / 18.0 * d3 * d3);
    const double disc = std::max(beta * beta - 4.0 * alpha * gamma, 0.0);
    const double pm3 = (-beta + std::sqrt(disc)) / (2.0 * alpha);  // phi(d - 3)
    w[5] = pm3;
    w[4] = -3.0 * pm3 - 1.0 / 16.0 + 0.125 * (K + d2) + (3.0 * K - 1.0) / 12.0 * d + d3 / 12.0;
    w[3] = 2.0 * pm3 + 0.25 + (4.0 - 3.0 * K) / 6.0 * d - d3 / 6.0;
    w[2] = 2.0 * pm3 + 0.625 - 0.25 * (K + d2);
    w[1] = -3.0 * pm3 + 0.25 - (4.0 - 3.0 * K) / 6.0 * d + d3 / 6.0;
    w[0] = pm3 - 1.0 / 16.0 + 0.125 * (K + d2) - (3.0 * K - 1.0) / 12.0 * d - d3 / 12.0;
  }
  static double phi(double r) {
    if (std::abs(r) >= 3.0) return 0.0;
    // r = d + 2 - a with d in [0, 1): pick the branch a and reuse weights().
    const double f = std::floor(r);
    const double d = r - f;
    const int a = 2 - int(f);
    double w[6];
    weights(d, w);
    return w[a];
  }
};

// The cubic B-spline (4 points, C2).
struct BSpline4Kernel {
  static constexpr int support = 4;
  static constexpr KernelType type = KernelType::bspline4;
  static double phi(double r) {
    r = std::abs(r);
    if (r < 1.0) return 2.0 / 3.0 - r * r + 0.5 * r * r * r;
    if (r < 2.0) return (2.0 - r) * (2.0 - r) * (2.0 - r) / 6.0;
    return 0.0;
  }
  static int first_node(double s) { return floor_to_int(s) - 1; }
  static void weights(double d, double* w) {
    const double e = 1.0 - d;
    w[0] = e * e * e / 6.0;
    w[1] = (3.0 * d * d * d - 6.0 * d * d + 4.0) / 6.0;
    w[2] = (-3.0 * d * d * d + 3.0 * d * d + 3.0 * d + 1.0) / 6.0;
    w[3] = d * d * d / 6.0;
  }
};

// The offset o of weights(): w[a] = phi(d + o - a).
template <class Kernel>
constexpr int kernel_offset() {
  return Kernel::support % 2 == 0 ? Kernel::support / 2 - 1 : 1;
}

// Calls f(Kernel{}) with the kernel type named by `kernel`: the one place where the enum is
// turned into a type (once per step; the loops inside f are templated on the kernel).
template <class F>
decltype(auto) with_kernel(KernelType kernel, F&& f) {
  switch (kernel) {
    case KernelType::ib3: return f(Ib3Kernel{});
    case KernelType::ib6: return f(Ib6Kernel{});
    case KernelType::bspline4: return f(BSpline4Kernel{});
    case KernelType::ib4: break;
  }
  return f(Ib4Kernel{});
}

}  // namespace ib
