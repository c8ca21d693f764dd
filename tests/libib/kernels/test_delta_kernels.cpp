// Properties of the delta kernels (Peskin 2002, Sec. 6; Bao-Peskin-Yuan 2016): the moment
// conditions, the even/odd partition of unity and the sum-of-squares condition, evaluated
// as sums over the integer lattice for offsets r in [0, 1). Each prints its worst deviation.

#include "kernels/delta_kernels.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace ib {
namespace {

// Sums of f(j, phi(r - j)) over the lattice j for r on a fine sample of [0, 1).
template <class Kernel, class F>
std::vector<double> lattice_sums(F f) {
  std::vector<double> sums;
  for (int q = 0; q < 200; ++q) {
    const double r = (q + 0.37) / 200.0;
    double sum = 0.0;
    for (int j = -8; j <= 8; ++j) sum += f(j, r - j, Kernel::phi(r - j));
    sums.push_back(sum);
  }
  return sums;
}

double max_deviation(const std::vector<double>& v, double target) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x - target));
  return m;
}

double spread_of(const std::vector<double>& v) {
  auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return *hi - *lo;
}

template <class Kernel>
class DeltaKernel : public ::testing::Test {};
using Kernels = ::testing::Types<Ib3Kernel, Ib4Kernel, Ib6Kernel, BSpline4Kernel>;
TYPED_TEST_SUITE(DeltaKernel, Kernels);

TYPED_TEST(DeltaKernel, WeightsMatchPhiAndFirstNode) {
  using K = TypeParam;
  double worst = 0.0;
  for (int q = 0; q < 1000; ++q) {
    const double s = -7.0 + 14.0 * q / 999.0 + 1e-3;  // grid units
    const int first = K::first_node(s);
    double w[K::support];
    K::weights(s - first - kernel_offset<K>(), w);
    double total = 0.0;
    for (int a = 0; a < K::support; ++a) {
      worst = std::max(worst, std::abs(w[a] - K::phi(s - (first + a))));
      total += w[a];
    }
    // the nodes just outside the stencil carry no weight
    EXPECT_EQ(K::phi(s - (first - 1)), 0.0);
    EXPECT_EQ(K::phi(s - (first + K::support)), 0.0);
    EXPECT_NEAR(total, 1.0, 1e-14);
  }
  fmt::print("{}: max |weights() - phi()| = {:.2e}\n", to_string(K::type), worst);
  EXPECT_LT(worst, 1e-14);
}

TYPED_TEST(DeltaKernel, ZerothAndFirstMoments) {
  using K = TypeParam;
  const auto m0 = lattice_sums<K>([](int, double, double p) { return p; });
  const auto m1 = lattice_sums<K>([](int, double x, double p) { return x * p; });
  const double e0 = max_deviation(m0, 1.0), e1 = max_deviation(m1, 0.0);
  fmt::print("{}: max |sum phi - 1| = {:.2e}, max |sum (r-j) phi| = {:.2e}\n", to_string(K::type), e0, e1);
  EXPECT_LT(e0, 1e-14);
  EXPECT_LT(e1, 1e-14);
}

TYPED_TEST(DeltaKernel, ContinuousAndNonNegativeOnItsSupport) {
  using K = TypeParam;
  double jump = 0.0, min_phi = 1.0;
  for (int q = 0; q <= 60000; ++q) {
    const double r = -0.5 * K::support + K::support * q / 60000.0;
    jump = std::max(jump, std::abs(K::phi(r + 1e-9) - K::phi(r - 1e-9)));
    min_phi = std::min(min_phi, K::phi(r));
  }
  fmt::print("{}: max jump across 2e-9 = {:.2e}, min phi = {:.3e}\n", to_string(K::type), jump, min_phi);
  EXPECT_LT(jump, 1e-7);
  EXPECT_GE(min_phi, -1e-15);
  EXPECT_EQ(K::phi(0.5 * K::support), 0.0);
  EXPECT_EQ(K::phi(-0.5 * K::support), 0.0);
}

TEST(DeltaKernels, EvenOddPartitionOfUnity) {  // ib4 and ib6: even and odd sums are 1/2 each
  auto even = [](int j, double, double p) { return j % 2 == 0 ? p : 0.0; };
  auto odd = [](int j, double, double p) { return j % 2 != 0 ? p : 0.0; };
  const double e4 = std::max(max_deviation(lattice_sums<Ib4Kernel>(even), 0.5), max_deviation(lattice_sums<Ib4Kernel>(odd), 0.5));
  const double e6 = std::max(max_deviation(lattice_sums<Ib6Kernel>(even), 0.5), max_deviation(lattice_sums<Ib6Kernel>(odd), 0.5));
  const double e3 = max_deviation(lattice_sums<Ib3Kernel>(even), 0.5);
  fmt::print("even/odd sums - 1/2: ib4 {:.2e}, ib6 {:.2e}; ib3 (not expected to hold) {:.2e}\n", e4, e6, e3);
  EXPECT_LT(e4, 1e-14);
  EXPECT_LT(e6, 1e-14);
  EXPECT_GT(e3, 1e-3);
}

TEST(DeltaKernels, SumOfSquares) {  // Peskin kernels: sum phi^2 = C for every offset
  auto sq = [](int, double, double p) { return p * p; };
  const auto s3 = lattice_sums<Ib3Kernel>(sq), s4 = lattice_sums<Ib4Kernel>(sq), s6 = lattice_sums<Ib6Kernel>(sq);
  const auto sb = lattice_sums<BSpline4Kernel>(sq);
  fmt::print("sum phi^2: ib3 {:.15f} (1/2) spread {:.1e}; ib4 {:.15f} (3/8) spread {:.1e}; ib6 {:.15f} spread {:.1e}; "
             "bspline4 spread {:.1e} (not constant)\n",
             s3[0], spread_of(s3), s4[0], spread_of(s4), s6[0], spread_of(s6), spread_of(sb));
  EXPECT_LT(max_deviation(s3, 0.5), 1e-14);
  EXPECT_LT(max_deviation(s4, 0.375), 1e-14);
  EXPECT_LT(spread_of(s6), 1e-14);
  EXPECT_GT(spread_of(sb), 1e-3);
}

TEST(DeltaKernels, SecondAndThirdMoments) {
  auto m2 = [](int, double x, double p) { return x * x * p; };
  auto m3 = [](int, double x, double p) { return x * x * x * p; };
  const auto s6 = lattice_sums<Ib6Kernel>(m2), sb = lattice_sums<BSpline4Kernel>(m2), s4 = lattice_sums<Ib4Kernel>(m2);
  const double t6 = max_deviation(lattice_sums<Ib6Kernel>(m3), 0.0), tb = max_deviation(lattice_sums<BSpline4Kernel>(m3), 0.0);
  fmt::print("second moment: ib6 {:.15f} (K = {:.15f}), bspline4 {:.15f} (1/3), ib4 varies by {:.3f}; "
             "third moment: ib6 {:.1e}, bspline4 {:.1e}\n",
             s6[0], Ib6Kernel::K, sb[0], spread_of(s4), t6, tb);
  EXPECT_LT(max_deviation(s6, Ib6Kernel::K), 1e-14);
  EXPECT_LT(max_deviation(sb, 1.0 / 3.0), 1e-14);
  EXPECT_LT(t6, 1e-14);
  EXPECT_LT(tb, 1e-14);
  EXPECT_GT(spread_of(s4), 1e-2);  // ib4 has no second-moment condition
}

TEST(DeltaKernels, NamesParseOnce) {
  EXPECT_EQ(parse_kernel_type("ib4"), KernelType::ib4);
  EXPECT_EQ(parse_kernel_type("ib3"), KernelType::ib3);
  EXPECT_EQ(parse_kernel_type("ib6"), KernelType::ib6);
  EXPECT_EQ(parse_kernel_type("bspline4"), KernelType::bspline4);
  for (KernelType k : {KernelType::ib3, KernelType::ib4, KernelType::ib6, KernelType::bspline4}) {
    EXPECT_EQ(parse_kernel_type(to_string(k)), k);
    EXPECT_EQ(kernel_support(k), with_kernel(k, [](auto kernel) { return decltype(kernel)::support; }));
  }
  try {
    parse_kernel_type("IB4");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("\"IB4\""), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bspline4"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_kernel_type(""), std::invalid_argument);
}

}  // namespace
}  // namespace ib
