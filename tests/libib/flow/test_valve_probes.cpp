// The valve probes (probes/orifice_area.hpp, probes/valve_events.hpp): the orifice area of
// known configurations and opening/closing times of a synthetic series.

#include "probes/flow_probes.hpp"
#include "probes/orifice_area.hpp"
#include "probes/valve_events.hpp"

#include "element/quad_reconstruction.hpp"
#include "quad_net.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ib {
namespace {

const TubeSection tube{2, {0.04, 0.04}, 0.028};

// A flat structured quad mesh in the plane z = z0 over [x0, x1] x [y0, y1] (m x m quads),
// as fibre points (a1, a3, b1, b3, c per element) and reconstruction coefficients.
struct FlatMesh {
  std::vector<ValveQuad> quads;
  Eigen::Matrix3Xd X;
};

FlatMesh flat_mesh(double x0, double x1, double y0, double y1, double z0, int m) {
  FlatMesh mesh;
  std::vector<Eigen::Vector3d> pts;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) {
      const double xa = x0 + (x1 - x0) * i / m, xb = x0 + (x1 - x0) * (i + 1) / m;
      const double ya = y0 + (y1 - y0) * j / m, yb = y0 + (y1 - y0) * (j + 1) / m;
      const fg::QuadNodes N = {Eigen::Vector3d(xa, ya, z0), Eigen::Vector3d(xb, ya, z0),
                               Eigen::Vector3d(xb, yb, z0), Eigen::Vector3d(xa, yb, z0)};
      const auto p = fg::fibre_points_of_quad(N);
      ValveQuad q;
      q.recon = fg::reconstruction_coefficients(N);
      for (const auto& x : {p.a1, p.a3, p.b1, p.b3, p.c}) {
        q.points[pts.size() % 5] = std::int64_t(pts.size());
        pts.push_back(x);
      }
      mesh.quads.push_back(q);
    }
  mesh.X.resize(3, Eigen::Index(pts.size()));
  for (std::size_t k = 0; k < pts.size(); ++k) mesh.X.col(Eigen::Index(k)) = pts[k];
  return mesh;
}

TEST(OrificeArea, NoValveGivesTheTubeArea) {
  const double exact = std::numbers::pi * tube.radius * tube.radius;
  std::printf("  resolution   disc area / (pi R^2) - 1\n");
  for (int n : {100, 200, 400, 800}) {
    const double a = raster_disc_area(tube, n);
    std::printf("  %-12d %.2e\n", n, a / exact - 1.0);
    EXPECT_NEAR(a / exact, 1.0, 2.0 * 2.0 / n);  // one raster cell's worth of perimeter
  }
  EXPECT_NEAR(raster_disc_area(tube, 400) / exact, 1.0, 1.0e-3);
}

TEST(OrificeArea, AFlatDiscCoveringTheTubeClosesIt) {
  const auto plate = flat_mesh(0.01, 0.07, 0.01, 0.07, 0.05, 12);
  EXPECT_EQ(orifice_area(tube, plate.quads, plate.X, 400), 0.0);
}

TEST(OrificeArea, HalfAPlateLeavesHalfTheDisc) {
  // Covers y < 0.04 (the lower half): the open area is half the disc, to a raster row.
  const auto plate = flat_mesh(0.0, 0.08, 0.0, 0.04, 0.05, 10);
  const double half = 0.5 * raster_disc_area(tube, 400);
  const double a = orifice_area(tube, plate.quads, plate.X, 400);
  EXPECT_NEAR(a / half, 1.0, 2.0 * (2.0 * tube.radius / 400) / tube.radius);
  // Tilting the plate about the x axis out of the section plane does not change its
  // projection along z.
  auto tilted = plate;
  for (Eigen::Index k = 0; k < tilted.X.cols(); ++k) tilted.X(2, k) += 0.3 * tilted.X(1, k);
  EXPECT_EQ(orifice_area(tube, tilted.quads, tilted.X, 400), a);
}

TEST(ValveTimes, FindsOpeningAndClosingCrossings) {
  // a(t) = max(0, sin(2 pi t)) sampled every 1 ms over two periods: open where sin > 0.1.
  std::vector<double> t, a;
  for (int i = 0; i <= 2000; ++i) {
    t.push_back(i * 1.0e-3);
    a.push_back(std::max(0.0, std::sin(2.0 * std::numbers::pi * t.back())));
  }
  const auto v = valve_times(t, a, 0.1);
  EXPECT_NEAR(v.threshold, 0.1, 1e-6);
  ASSERT_EQ(v.opening.size(), 2u);
  ASSERT_EQ(v.closing.size(), 2u);
  const double t_open = std::asin(0.1) / (2.0 * std::numbers::pi);  // 0.01594 s
  for (int k = 0; k < 2; ++k) {
    std::printf("  opening %.6f s (exact %.6f), closing %.6f s (exact %.6f)\n", v.opening[k], k + t_open,
                v.closing[k], k + 0.5 - t_open);
    EXPECT_NEAR(v.opening[k], k + t_open, 1.0e-5);  // linear interpolation of a smooth curve
    EXPECT_NEAR(v.closing[k], k + 0.5 - t_open, 1.0e-5);
  }
  // A closed valve in a tube already shows the disc outside its leaflets: the same series on
  // top of a constant area gives the same times (the threshold counts from the minimum).
  std::vector<double> offset(a);
  for (double& x : offset) x += 5.0;
  const auto vo = valve_times(t, offset, 0.1);
  EXPECT_NEAR(vo.threshold, 5.1, 1e-6);
  ASSERT_EQ(vo.opening.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(vo.opening[std::size_t(k)], v.opening[std::size_t(k)], 1e-12);
    EXPECT_NEAR(vo.closing[std::size_t(k)], v.closing[std::size_t(k)], 1e-12);
  }
  // A valve that never opens has no events; a series that starts open has a closing first.
  EXPECT_TRUE(valve_times(t, std::vector<double>(t.size(), 0.0)).opening.empty());
  std::vector<double> b(a.begin() + 250, a.end());
  std::vector<double> tb(t.begin(), t.begin() + std::ptrdiff_t(b.size()));
  const auto vb = valve_times(tb, b);
  ASSERT_FALSE(vb.closing.empty());
  EXPECT_LT(vb.closing.front(), vb.opening.front());
}

// On --resume the orifice series comes back from the kept probes.csv rows, so the opening
// times cover the whole run; a folder without the probe's column restores nothing.
TEST(FlowProbes, RestoredSeriesGivesTheWholeRunsTimes) {
  const auto plate = test::build_quad_net(test::square_grid(0.01, 0.01, 2, 2), 1e6, 1e-4, {"leaflet"});
  FlowSpec flow;
  flow.tube = tube;
  FlowProbeSpec spec;
  spec.name = "orifice_area";
  spec.type = FlowProbeType::orifice_area;
  spec.regions = {"leaflet"};
  const Grid grid({0.08, 0.08, 0.16}, {8, 8, 16});
  FlowProbes probes(grid, flow, {spec}, {{&plate.net, 0}}, plate.net.points);
  std::vector<double> t, a;
  std::vector<std::vector<double>> rows;
  for (int i = 0; i <= 100; ++i) {
    t.push_back(i * 0.01);
    a.push_back(2.0e-3 + 1.0e-4 * std::max(0.0, std::sin(2.0 * std::numbers::pi * t.back())));
    rows.push_back({t.back(), -1.0, a.back()});  // time, another probe's column, the area
  }
  probes.restore_series({"p_in", "orifice_area"}, rows);
  const auto restored = probes.valve_times().at(0).second, whole = valve_times(t, a);
  std::printf("  restored: opening %.4f s, closing %.4f s (whole series: %.4f, %.4f)\n", restored.opening.at(0),
              restored.closing.at(0), whole.opening.at(0), whole.closing.at(0));
  EXPECT_EQ(restored.opening, whole.opening);
  EXPECT_EQ(restored.closing, whole.closing);
  probes.restore_series({"p_in", "other"}, rows);
  EXPECT_TRUE(probes.valve_times().at(0).second.opening.empty());
}

}  // namespace
}  // namespace ib
