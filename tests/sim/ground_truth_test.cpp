// Ground truth for metrics: distances to the true surfaces and which body they belong to, and
// contacts of the robot with objects.

#include "autoscan/sim/ground_truth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "autoscan/sim/errors.h"
#include "autoscan/sim/simulation.h"
#include "autoscan/sim/world_spec.h"
#include "test_support.h"

namespace autoscan::sim {
namespace {

WorldSpec Yard() { return LoadWorldSpec(test::SourcePath("tests/data/trial_yard.yaml")); }

TEST(SurfaceDistance, IsTheExactDistanceToTheNearestSurface) {
  const World world(Yard());
  const SurfaceDistance truth(world);
  int body = -2;
  // Above the open plane: the height.
  EXPECT_NEAR(truth({3.0, 0.0, 0.37}, 2.0, &body), 0.37, 1e-9);
  EXPECT_EQ(body, 0);
  EXPECT_NEAR(truth({3.0, 0.0, -0.05}), 0.05, 1e-9);
  // In front of the north shed's south face (y = 6.5), half a metre up: 0.4 m away.
  EXPECT_NEAR(truth({0.0, 6.1, 1.5}, 2.0, &body), 0.4, 1e-6);
  EXPECT_EQ(world.bodies()[static_cast<std::size_t>(body)].name, "shed_north");
  // Beyond the cap nothing is found.
  EXPECT_DOUBLE_EQ(truth({3.0, 0.0, 5.0}, 2.0, &body), 2.0);
  EXPECT_EQ(body, -1);
  // A point beyond one cell still finds the surface within the cap (the wider search).
  EXPECT_NEAR(truth({3.0, 0.0, 1.7}, 2.0), 1.7, 1e-9);
  EXPECT_THROW(SurfaceDistance bad(world, 0.0), InputError);
}

// Distance from p to segment ab.
double ToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double s = std::clamp((p - a).dot(ab) / std::max(1e-300, ab.squaredNorm()), 0.0, 1.0);
  return (a + s * ab - p).norm();
}

// Distance from p to triangle abc: to its plane where p projects inside it, else to its edges.
double ToTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                  const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  double best = std::min({ToSegment(p, a, b), ToSegment(p, b, c), ToSegment(p, c, a)});
  if (n.squaredNorm() > 0) {
    const Eigen::Vector3d q = p - n * (p - a).dot(n) / n.squaredNorm();
    const bool inside = (b - a).cross(q - a).dot(n) >= 0 && (c - b).cross(q - b).dot(n) >= 0 &&
                        (a - c).cross(q - c).dot(n) >= 0;
    if (inside) best = std::min(best, (q - p).norm());
  }
  return best;
}

// Points all over the yard, near and above its surfaces: the distance found through the cells is
// the least over every triangle of the world, and the body is that triangle's (where no other
// body comes within 1e-6 m of the same distance).
TEST(SurfaceDistance, MatchesABruteForceSearchOverEveryTriangle) {
  const World world(Yard());
  const SurfaceDistance truth(world);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-9.0, 9.0), h(-0.3, 2.5);
  int found = 0;
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector3d p(u(rng), u(rng), h(rng));
    double best = 2.0, second = 2.0;
    int best_body = -1;
    for (std::size_t b = 0; b < world.bodies().size(); ++b) {
      const TriangleMesh& m = world.bodies()[b].mesh_W;
      double nearest = std::numeric_limits<double>::infinity();
      for (const auto& t : m.triangles) {
        nearest =
            std::min(nearest, ToTriangle(p, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]));
      }
      if (nearest < best) {
        second = best;
        best = nearest;
        best_body = static_cast<int>(b);
      } else {
        second = std::min(second, nearest);
      }
    }
    int body = -2;
    const double d = truth(p, 2.0, &body);
    EXPECT_NEAR(d, best, 1e-9) << p.transpose();
    if (second - best > 1e-6) {
      EXPECT_EQ(body, best_body) << p.transpose();
    }
    found += best < 2.0;
  }
  EXPECT_GT(found, 300);
}

// A 4 m box on terrain sloping 10 degrees along +x, placed at the terrain height of its centre:
// its downhill edge floats 2 tan(10 deg) = 0.353 m; sunk by that much, nothing floats.
TEST(FloatingGap, IsHowFarABaseStandsAboveTheSlope) {
  WorldSpec w;
  w.terrain.kind = TerrainSpec::Kind::kHeightfield;
  w.terrain.heightfield.size_x = w.terrain.heightfield.size_y = 30.0;
  w.terrain.heightfield.resolution = 0.5;
  w.terrain.heightfield.relief = 0.0;
  w.terrain.heightfield.slope_deg = 10.0;
  ObjectSpec box;
  box.name = "box";
  box.size = {4, 4, 2};
  w.objects.push_back(box);
  const double expected = 2.0 * std::tan(10.0 * M_PI / 180.0);
  EXPECT_NEAR(FloatingGap(World(w), World(w).bodies()[1].mesh_W), expected, 0.01);
  w.objects[0].position.z() = -expected - 0.01;
  const World sunk(w);
  EXPECT_EQ(FloatingGap(sunk, sunk.bodies()[1].mesh_W), 0.0);
}

TEST(VehicleContacts, DrivingIntoAShedTouchesIt) {
  Simulation simulation(Yard());
  simulation.Settle();
  EXPECT_TRUE(simulation.vehicle().state().touching.empty());  // the plane is ground
  // Face the north shed (6.5 m north) and drive into it.
  WorldSpec spec = Yard();
  spec.robot.spawn = {0.0, 3.0, M_PI / 2};
  Simulation toward(spec);
  toward.Settle();
  toward.vehicle().SetCommand({0.8, 0.0});
  bool touched = false;
  for (int i = 0; i < 240 * 8 && !touched; ++i) {
    toward.Step();
    for (const int b : toward.vehicle().state().touching) {
      touched =
          touched || toward.world().bodies()[static_cast<std::size_t>(b)].name == "shed_north";
    }
  }
  EXPECT_TRUE(touched);
}

}  // namespace
}  // namespace autoscan::sim
