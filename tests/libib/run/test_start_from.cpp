// The transfer of displacements between two meshes of the same structure
// (run/start_from.hpp, `"static": {"start_from": ...}`): exact for a uniform displacement
// and on coincident points, consistent (its error on a smooth field falls with the earlier
// mesh's spacing; order printed), never mixing two leaflets a gap apart, and refusing a kind
// of point the earlier network lacks.

#include "run/start_from.hpp"

#include "quad_net.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

using ib::test::build_quad_net;
using ib::test::square_grid;

double mean_rest(const fg::Network& net) {
  double s = 0.0;
  for (const auto& g : net.segments) s += g.rest_length;
  return s / double(net.segments.size());
}

// A smooth displacement field [m] over the 10 mm square.
Eigen::Matrix3Xd smooth_field(const Eigen::Matrix3Xd& X) {
  Eigen::Matrix3Xd U(3, X.cols());
  for (Eigen::Index p = 0; p < X.cols(); ++p) {
    const double x = X(0, p) / 0.01, y = X(1, p) / 0.01;
    U.col(p) = 1e-3 * Eigen::Vector3d(0.2 * x * y, 0.1 * std::sin(3.0 * x), std::sin(M_PI * x) * std::sin(M_PI * y));
  }
  return U;
}

TEST(StartFrom, UniformDisplacementAndCoincidentPointsAreExact) {
  const auto coarse = build_quad_net(square_grid(0.01, 0.01, 5, 5), 1e6, 1e-4);
  const auto fine = build_quad_net(square_grid(0.01, 0.01, 13, 13), 1e6, 1e-4);
  const Eigen::Vector3d shift(1e-4, -2e-4, 3e-4);
  const Eigen::Matrix3Xd U0 = shift.replicate(1, coarse.net.num_points());
  const double r = 2.0 * mean_rest(coarse.net);
  const Eigen::Matrix3Xd U = ib::transfer_displacements(coarse.net.points, U0, ib::point_kinds(coarse.net),
                                                        fine.net.points, ib::point_kinds(fine.net), r);
  const double uniform_error = (U.colwise() - shift).cwiseAbs().maxCoeff();
  // the same mesh: every point takes its own earlier displacement
  const Eigen::Matrix3Xd Uc = smooth_field(coarse.net.points);
  const Eigen::Matrix3Xd Us = ib::transfer_displacements(coarse.net.points, Uc, ib::point_kinds(coarse.net),
                                                         coarse.net.points, ib::point_kinds(coarse.net), r);
  const double same_mesh_error = (Us - Uc).cwiseAbs().maxCoeff();
  fmt::print("uniform displacement: max error {:.1e} m of {:.1e}; same mesh: max error {:.1e} m\n", uniform_error,
             shift.norm(), same_mesh_error);
  EXPECT_LE(uniform_error, 1e-15);
  EXPECT_EQ(same_mesh_error, 0.0);
}

TEST(StartFrom, ErrorOnASmoothFieldFallsWithTheEarlierSpacing) {
  const auto fine = build_quad_net(square_grid(0.01, 0.01, 48, 48), 1e6, 1e-4);
  const Eigen::Matrix3Xd exact = smooth_field(fine.net.points);
  double previous = 0.0;
  for (const int n : {6, 12, 24}) {
    const auto coarse = build_quad_net(square_grid(0.01, 0.01, n, n), 1e6, 1e-4);
    const Eigen::Matrix3Xd U =
        ib::transfer_displacements(coarse.net.points, smooth_field(coarse.net.points), ib::point_kinds(coarse.net),
                                   fine.net.points, ib::point_kinds(fine.net), 2.0 * mean_rest(coarse.net));
    const double error = (U - exact).colwise().norm().maxCoeff() / exact.colwise().norm().maxCoeff();
    if (previous > 0.0)
      fmt::print("earlier mesh {:2d}x{:2d}: max relative error {:.3e}, order {:.2f}\n", n, n, error,
                 std::log2(previous / error));
    else
      fmt::print("earlier mesh {:2d}x{:2d}: max relative error {:.3e}\n", n, n, error);
    if (previous > 0.0) {
      EXPECT_LT(error, 0.6 * previous);  // at least ~first order
    }
    EXPECT_LT(error, 0.2);
    previous = error;
  }
}

TEST(StartFrom, TwoLeafletsAGapApartNeverMix) {
  // Two parallel 10 mm leaflets 0.1 mm apart (less than a tenth of the radius), displaced
  // in opposite directions: each point of the finer pair takes its own leaflet's.
  const ib::test::QuadMesh two = ib::test::two_sheets(0.01, 0.01, 4, 1e-4);
  ib::test::QuadMesh fine_two = two;  // the same sheets, points at other places: shifted by a third of a cell
  fine_two.nodes.row(0).array() += 0.01 / 12.0;
  const auto coarse = build_quad_net(two, 1e6, 1e-4, {"anterior", "posterior"});
  const auto fine = build_quad_net(fine_two, 1e6, 1e-4, {"anterior", "posterior"});
  const auto ck = ib::point_kinds(coarse.net), fk = ib::point_kinds(fine.net);
  Eigen::Matrix3Xd U0(3, coarse.net.num_points());
  for (Eigen::Index p = 0; p < U0.cols(); ++p)
    U0.col(p) = Eigen::Vector3d(0, 0, ck[std::size_t(p)] == "region:anterior" ? -1e-3 : 1e-3);
  const Eigen::Matrix3Xd U = ib::transfer_displacements(coarse.net.points, U0, ck, fine.net.points, fk,
                                                        2.0 * mean_rest(coarse.net));
  double worst = 0.0;
  for (Eigen::Index q = 0; q < U.cols(); ++q)
    worst = std::max(worst, std::abs(U(2, q) - (fk[std::size_t(q)] == "region:anterior" ? -1e-3 : 1e-3)));
  fmt::print("two leaflets 0.1 mm apart, radius {:.2f} mm: max error {:.1e} m of 1e-3\n",
             2e3 * mean_rest(coarse.net), worst);
  EXPECT_LE(worst, 1e-15);
}

TEST(StartFrom, AKindTheEarlierNetworkLacksIsRefused) {
  const auto a = build_quad_net(square_grid(0.01, 0.01, 3, 3), 1e6, 1e-4, {"anterior"});
  const auto b = build_quad_net(square_grid(0.01, 0.01, 3, 3), 1e6, 1e-4, {"posterior"});
  const Eigen::Matrix3Xd U0 = Eigen::Matrix3Xd::Zero(3, a.net.num_points());
  try {
    ib::transfer_displacements(a.net.points, U0, ib::point_kinds(a.net), b.net.points, ib::point_kinds(b.net), 1e-3);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    fmt::print("refused: {}\n", e.what());
    EXPECT_NE(std::string(e.what()).find("region:posterior"), std::string::npos);
  }
}

}  // namespace
