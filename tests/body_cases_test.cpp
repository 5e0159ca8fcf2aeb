// Rigid-body cases at coarse resolution, run through the flotsam binary: what each must show
// physically (the gate follows its script and holds the water, a light body gets the added mass
// of potential flow, a floating cube leaves face-up), and the set-up errors users meet.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

#include "case_runner.hpp"
#include "flotsam/run/body_metrics.hpp"
#include "flotsam/run/series.hpp"
#include "flotsam/run/wedge_entry_Wagner1932.hpp"

using namespace flotsam;
using namespace flotsam::testing_cases;

namespace {

// Runs a scene of tests/data into dir; fails the test when the run fails.
void run_test_scene(const std::string& name, const fs::path& dir) {
  std::string err;
  ASSERT_EQ(run_flotsam("run " + (kSource / "tests/data" / name).string() + " -o " +
                            dir.string() + " --quiet",
                        &err),
            0)
      << err;
}

// The mean of a bodies.csv column over the rows whose time passes `keep`, and how many.
template <class Keep>
std::pair<double, int> mean_where(const Series& column, Keep keep) {
  double sum = 0.0;
  int n = 0;
  for (const auto& [t, value] : column)
    if (keep(t)) sum += value, ++n;
  return {n > 0 ? sum / n : 0.0, n};
}

}  // namespace

// The gate lifts at 0.11 m/s from t = 0.2 s: its height must be the script's to round-off, and
// the water (front probe: the most downstream fluid particle) must stay behind its upstream face
// (x = 0.30) until it lifts, then pass under it.
TEST(BodyCases, GateFollowsItsScriptAndHoldsTheWater) {
  const fs::path dir = fresh_dir("gate");
  run_case("gate-still-water", {"resolution.dx=0.01", "time.end=0.4"}, dir);
  const Series z = read_body_column(dir / "bodies.csv", "gate", "z");
  ASSERT_GT(z.size(), 50u);
  for (const auto& [t, value] : z)
    EXPECT_NEAR(value, 0.2 + 0.11 * std::max(0.0, t - 0.2), 1e-9) << "t = " << t;
  const Series front = read_probe(dir / "probes.csv", "front", "front");
  ASSERT_FALSE(front.empty());
  for (const auto& [t, x] : front)
    if (t <= 0.2) EXPECT_LT(x, 0.30) << "water passed the closed gate at t = " << t;
  EXPECT_GT(front.back().second, 0.33) << "the water did not pass under the lifted gate";
}

// A square of density 500 released in still water starts rising with
// a0 = (rho - rho_b) g V / (m + m_a). m_a = 4.754 rho (s/2)^2 for a square in unbounded potential
// flow (Newman 1977, table 4.2) gives 2.905 m/s2; in this tank (floor and walls, a free surface
// taken as phi = 0 at the impulsive start) a finite-volume Laplace solve gives m_a 1.5% larger,
// 4.83 rho (s/2)^2, so a0 = 2.875 m/s2. The weakly compressible fluid (c = 20 m/s) takes an
// acoustic transit time to respond and then rings in the tank, so the mean acceleration over the
// first 10 ms is expected within 20%.
//
// Measured 2.42 m/s2 (16% low) with the mirrored-flow continuity term; the paper's eq. (12) as
// written (fluid.body_continuity: own-velocity) gives 2.30 (20% low), and an added mass 50% too
// large once the acoustic start is over (mirror_velocity_Marrone2011.hpp says why); Adami's
// form (fluid.body_continuity: body-velocity) gives 2.56 (11% low). With the difference form of
// the pressure gradient next to bodies (fluid.body_pressure_gradient: difference, 2026-12-21)
// 2.62 and 2.74 (9% and 5% low). The rest of the deficit is not traced; this tank is not
// settled and rings (AcceleratedSquareFeelsThePotentialFlowAddedMassAtDepth, settled and
// kinematic, has m_a within 3%).
TEST(BodyCases, LightSquareGetsThePotentialFlowAddedMass) {
  const fs::path dir = fresh_dir("rising-square");
  run_test_scene("rising-square-2d.yaml", dir);
  const Series vz = read_body_column(dir / "bodies.csv", "square", "vz");
  ASSERT_GT(vz.size(), 10u);
  const double a0 = vz.back().second / vz.back().first;
  const double s = 0.05, rho = 1000.0, rho_b = 500.0, g = 9.81;
  const double expected = (rho - rho_b) * g * s * s / (rho_b * s * s + 4.826 * rho * s * s / 4);
  EXPECT_NEAR(a0, expected, 0.2 * expected);
}

// A square moved sideways at a constant acceleration a, 0.2 m under the surface, must feel the
// potential flow's m_a a (tests/data/accelerated-square-2d.yaml), and not more as it speeds up.
// Bound: 5% over 4-15 ms (after the acoustic start, 0.6 ms across the square; the tank's walls
// and surface change m_a by about 2%). Measured (2026-12-21): 2.3% high over 4-15 ms and 1.5%
// over 10-15 ms with the difference form next to bodies (sph/pressure_near_bodies.hpp); with
// the paper's symmetric form (fluid.body_pressure_gradient: symmetric) 16% and 22%, growing: its
// zeroth-order term, times the hydrostatic pressure, ties the first rows of water to the body.
TEST(BodyCases, AcceleratedSquareFeelsThePotentialFlowAddedMassAtDepth) {
  const fs::path dir = fresh_dir("accelerated-square");
  run_test_scene("accelerated-square-2d.yaml", dir);
  const Series fx = read_body_column(dir / "bodies.csv", "square", "fx_fluid");
  const double rho = 1000.0, s = 0.05, a = 2.875;
  const double expected = -4.754 * rho * (s / 2) * (s / 2) * a;
  const auto [early, n_early] = mean_where(fx, [](double t) { return t >= 0.004; });
  const auto [late, n_late] = mean_where(fx, [](double t) { return t >= 0.010; });
  ASSERT_GT(n_late, 8);
  EXPECT_NEAR(early, expected, 0.05 * std::abs(expected)) << "over 4-15 ms";
  EXPECT_NEAR(late, expected, 0.05 * std::abs(expected)) << "over 10-15 ms";
}

// A body with the density of water, released at rest in still water, stays where it is. The
// fluid's set-up is not still round a disc (the lattice cut by a curved face leaves gaps that
// the first row of water falls into), so the scene settles it for 1 s first (time.settle);
// without that the disc rises 0.13 m in 0.5 s. Bound: two fluid spacings (10 mm) in 0.5 s, the
// resolution of the surface the water sees (measured: 7.6 mm).
TEST(BodyCases, NeutralDiscStaysWhereItIsReleasedOnceTheWaterHasSettled) {
  const fs::path dir = fresh_dir("neutral-disc");
  run_test_scene("neutral-disc-2d.yaml", dir);
  const Series z = read_body_column(dir / "bodies.csv", "disc", "z");
  ASSERT_GT(z.size(), 40u);
  EXPECT_DOUBLE_EQ(z.front().first, 0.0) << "the clock must start after the settling";
  for (const auto& [t, value] : z) EXPECT_NEAR(value, 0.2, 0.01) << "t = " << t;
}

// A body that floats stably must stay as it floats. The 49 x 24 mm block of density 800.52 has
// GM = 8 mm face-up; released at its draft after the water has settled round it (time.settle,
// which packs the first rows into the lattice's gaps), it must stay within 5 deg of face-up over
// 1 s (the release rocks it, and SPH noise on a body 12 spacings wide), and float: the fluid's
// vertical force over the last 0.5 s is its weight within 5%. Measured: 1.6 deg, 9.24 N/m against
// 9.24 (2026-12-21: set-up takes out the water of its volume and moves the side rows, a quarter
// spacing off its faces, out to dx/2; left there, it rolled 4.8 deg in 1 s; 1.3 deg with the
// half-spacing cut; 1.1 deg and 9.30-9.41 N/m before commit 88a1d2d reordered the packing's
// sums). Before (2026-12-20) its particles lost a column to the mesh's single precision and the
// block capsized within 0.7 s; with that fixed but no settling it tilts 15 deg.
TEST(BodyCases, FloatingBlockStaysFaceUp) {
  const fs::path dir = fresh_dir("floating-block");
  run_test_scene("floating-block-2d.yaml", dir);
  const Series qw = read_body_column(dir / "bodies.csv", "block", "qw");
  const Series qy = read_body_column(dir / "bodies.csv", "block", "qy");
  ASSERT_EQ(qw.size(), qy.size());
  ASSERT_GT(qw.size(), 90u);
  for (std::size_t i = 0; i < qw.size(); ++i) {
    const double tilt = 2.0 * std::atan2(std::abs(qy[i].second), std::abs(qw[i].second));
    EXPECT_LT(tilt * 180.0 / std::numbers::pi, 5.0) << "t = " << qw[i].first;
  }
  const double weight = 800.52 * 0.049 * 0.024 * 9.81;
  const auto [mean, n] = mean_where(read_body_column(dir / "bodies.csv", "block", "fz_fluid"),
                                    [](double t) { return t >= 0.5; });
  ASSERT_GT(n, 40);
  EXPECT_NEAR(mean, weight, 0.05 * weight);
}

// A block lifting off a floor must draw water into the gap that opens under it. The rising
// block (net buoyancy 2.3 N/m; one row of water under it at dx = 2 mm) with fluid.body_shifting
// must have risen more than 5 dx (10 mm) by 0.5 s, upright (tilt under 5 deg at every output);
// in the experiment it has risen 39 mm by 0.36 s. Without the shifting the rows under it
// stretch rather than take in a new row, their pressure falls, and it rises less than 0.2 mm in
// 0.5 s: the water holds it down (README, "Particle shifting next to bodies"). Measured: 15.1 mm
// with it, 0.15 mm without.
TEST(BodyCases, LiftingBlockDrawsWaterUnderItWithParticleShifting) {
  const fs::path dir = fresh_dir("lifting-block");
  run_test_scene("lifting-block-2d.yaml", dir);
  const Series z = read_body_column(dir / "bodies.csv", "block", "z");
  const Series qw = read_body_column(dir / "bodies.csv", "block", "qw");
  const Series qy = read_body_column(dir / "bodies.csv", "block", "qy");
  ASSERT_GT(z.size(), 45u);
  ASSERT_EQ(qw.size(), qy.size());
  EXPECT_GT(z.back().second - z.front().second, 0.010) << "at t = " << z.back().first;
  for (std::size_t i = 0; i < qw.size(); ++i) {
    const double tilt = 2.0 * std::atan2(std::abs(qy[i].second), std::abs(qw[i].second));
    EXPECT_LT(tilt * 180.0 / std::numbers::pi, 5.0) << "t = " << qw[i].first;
  }
}

// Where the water must move with the body, the coupling must move it: a piston accelerating a
// water column at a = 2 m/s2 carries rho (g + a) H W = 708.6 N/m. The weakly compressible column
// rings about that value with the period 4H/c = 0.06 s; averaged over two periods (t = 0.03 to
// 0.15 s) the force is expected within 2% (half the dynamic part rho a H W = 120 N/m would be 8%).
TEST(BodyCases, PistonCarriesTheWaterColumn) {
  const fs::path dir = fresh_dir("piston");
  run_test_scene("piston-2d.yaml", dir);
  const auto [mean, n] = mean_where(read_body_column(dir / "bodies.csv", "piston", "fz_fluid"),
                                    [](double t) { return t >= 0.03 && t < 0.15; });
  ASSERT_GT(n, 20);
  const double expected = -1000.0 * (9.81 + 2.0) * 0.3 * 0.2;
  EXPECT_NEAR(mean, expected, 0.02 * std::abs(expected));
}

// A body moved steadily through still water is held up by Archimedes' rho g A = 24.5 N/m (the
// dynamic pressure rho U^2 / 2 = 5 Pa is 0.25% of the hydrostatic one at its depth) and resisted:
// with fluid.body_continuity: body-velocity (Adami's form of eq. 12), over each 0.1 s from 0.1 to
// 0.6 s (the 0.05 s ramp rings the tank with period 4H/c = 0.08 s), the vertical force within 10%,
// the start's ringing and the SPH noise on a body 10 spacings wide; the horizontal force against
// the motion. Measured: 24.2-26.1 N/m and -3.3 to -6.1 N/m (a drag 3-6 times the ~1 N/m of this
// Reynolds number, about 6). The default mirrored flow lets the density by the faces drift from
// where the particles are: 20.2-24.4 N/m and, from 0.3 s, a thrust of 2-5 N/m (README).
TEST(BodyCases, TranslatingSquareKeepsItsBuoyancyWithTheBodyVelocityContinuity) {
  const fs::path dir = fresh_dir("translating-square");
  run_test_scene("translating-square-2d.yaml", dir);
  const double buoyancy = 1000.0 * 9.81 * 0.05 * 0.05;
  const Series fz = read_body_column(dir / "bodies.csv", "square", "fz_fluid");
  for (double t0 = 0.1; t0 < 0.55; t0 += 0.1) {
    const auto [mean, n] = mean_where(fz, [&](double t) { return t >= t0 && t < t0 + 0.1; });
    ASSERT_GT(n, 5);
    EXPECT_NEAR(mean, buoyancy, 0.1 * buoyancy) << "from t = " << t0 << " s";
  }
  const auto [drag, n] = mean_where(read_body_column(dir / "bodies.csv", "square", "fx_fluid"),
                                    [](double t) { return t >= 0.1; });
  ASSERT_GT(n, 20);
  EXPECT_LT(drag, 0.0) << "the water pushes the square along";
}

// A square held still under water 15 deg off the fluid lattice, once the water has settled round
// it (0.5 s), feels Archimedes' rho g A = 24.53 N/m within 3% (the square on the lattice gets
// 24.39, -0.6%; the pressure integration of eq. 7 over body particles at dx/2). Set-up must take
// out the water of its volume: the half-spacing rule took 120 particles for its 100 cells, and
// the square felt 28.01 N/m (+14%) (README, "A held body at an angle").
TEST(BodyCases, SquareHeldAtAnAngleToTheLatticeFeelsArchimedesBuoyancy) {
  const fs::path dir = fresh_dir("held-tilted-square");
  run_test_scene("held-tilted-square-2d.yaml", dir);
  const double buoyancy = 1000.0 * 9.81 * 0.05 * 0.05;
  const auto [mean, n] = mean_where(read_body_column(dir / "bodies.csv", "square", "fz_fluid"),
                                    [](double t) { return t >= 0.2; });
  ASSERT_GT(n, 50);
  EXPECT_NEAR(mean, buoyancy, 0.03 * buoyancy);
}

// Free slip: a disc spinning at 2 rad/s (rim speed 0.1 m/s) drags no water and feels no torque.
// Bounds: the torque a no-slip disc would feel at this Reynolds number is of order
// 4 pi mu_art R^2 w ~ 0.05 N m/m; the free-slip torque must stay below a tenth of it.
TEST(BodyCases, SpinningDiscLeavesTheWaterStill) {
  const fs::path dir = fresh_dir("disc");
  run_test_scene("spinning-disc-2d.yaml", dir);
  const auto [mean, n] = mean_where(read_body_column(dir / "bodies.csv", "disc", "my_fluid"),
                                    [](double t) { return t > 0.05; });
  ASSERT_GT(n, 20);
  EXPECT_LT(std::abs(mean), 0.005);
}

// Floating face-up is unstable for a cube of relative density 0.5 (metacentric height < 0): at
// the end (3 s) the cube must have rolled at least 30 deg away from face-up, with its centre on
// the waterline within one dx (half submerged), and have settled: angular speed under
// 0.05 rad/s over the last half second (the bodies issue's criteria; the shipped dx = 0.01 m).
TEST(BodyCases, FloatingCubeLeavesFaceUpAndSettles) {
  const fs::path dir = fresh_dir("floating-cube");
  const auto m = run_case("floating-cube", {}, dir);
  EXPECT_GE(metric(m, "tilt-min-deg"), 30.0);
  EXPECT_LT(metric(m, "waterline-offset"), 0.01);
  EXPECT_LT(metric(m, "late-angular-speed"), 0.05);
}

// Yettou et al. (2006): the 25 deg wedge dropped at 5.05 m/s must follow the measured downward
// speed within the bodies issue's 0.3 m/s rms over the data's 40 ms (the experiment's scatter
// and Wagner's theory differ from each other by about that much). The shipped dx = 0.005 m.
TEST(BodyCases, WedgeSlowsDownAsInTheExperiment) {
  const fs::path dir = fresh_dir("wedge-symmetric");
  const auto m = run_case("wedge-symmetric-2d", {}, dir);
  EXPECT_LT(metric(m, "vz-rms"), 0.3);
}

// The paper's heeled wedge (Sec. III.A) at its soft K runs through the slam, and its peak
// vertical acceleration lies between the two momentum theories of its entry (the strip estimate,
// each face with its own deadrise): von Karman's, whose water surface stays level, wets the wedge
// too slowly and is the lower bound; Wagner's flat plate over-predicts the force (Zhao & Faltinsen
// 1993) and is the upper. The face turned down slams first and harder, so the moment turns the
// heel back (negative about y). At dx = 0.004 m, half the paper's spacing.
TEST(BodyCases, HeeledWedgeSlamsBetweenVonKarmanAndWagnerAndTurnsBackItsHeel) {
  const fs::path dir = fresh_dir("wedge-asymmetric");
  const auto m = run_case("wedge-asymmetric-2d", {"resolution.dx=0.004"}, dir);
  const WedgeDrop drop{.mass = 120.08, .speed = 3.459, .deadrise_deg = 20, .heel_deg = 5,
                       .half_breadth = 0.305};
  auto peak = [&](WettingModel model) {
    double a = 0.0;
    for (const WedgeEntryPoint& p : wedge_entry(drop, model, 0.03, 1e-6))
      a = std::max(a, p.acceleration / 9.81);
    return a;
  };
  EXPECT_GT(metric(m, "peak-az-over-g"), peak(WettingModel::VonKarman));
  EXPECT_LT(metric(m, "peak-az-over-g"), peak(WettingModel::Wagner));
  EXPECT_LT(metric(m, "peak-angular-acceleration"), 0.0);
}

TEST(BodyCases, BodyScenesBuildTheBodyStages) {
  const fs::path dir = fresh_dir("gate-stages");
  run_case("gate-still-water", {"resolution.dx=0.02", "time.end=0.01"}, dir);
  const std::string summary = read(dir / "summary.json");
  for (const char* stage : {"rigid-step-bullet", "body-particles", "body-pressure", "body-loads"})
    EXPECT_NE(summary.find(stage), std::string::npos) << stage;
  EXPECT_NE(summary.find("\"n_bodies\": 1"), std::string::npos) << summary;
}

// A body that starts through a frontier or inside another body is bad input: exit 2, naming
// both.
TEST(BodyCases, OverlapsAreInputErrors) {
  const std::string scene = (kSource / "cases/floating-cube/scene.yaml").string();
  std::string err;
  EXPECT_EQ(run_flotsam("check " + scene + " --set resolution.dx=0.02 --set "
                                           "bodies.0.position=[0.1,0.1,0.01]",
                        &err),
            2);
  EXPECT_NE(err.find("body 'cube' starts inside frontier 'tank'"), std::string::npos) << err;
  EXPECT_NE(err.find("bodies.0"), std::string::npos) << err;
  // Two cubes 1 cm apart, centre to centre.
  const fs::path twin = fresh_dir("twin-cubes");
  fs::create_directories(twin);
  std::string text = read(scene);
  const std::string cube = "../../assets/cube-0.05.obj";
  text.replace(text.find(cube), cube.size(), (kSource / "assets/cube-0.05.obj").string());
  text.replace(text.find("probes:"), 7,
               "  - {name: twin, mesh: " + (kSource / "assets/cube-0.05.obj").string() +
                   ", mass: 0.0625, position: [0.11, 0.1, 0.13]}\nprobes:");
  std::ofstream(twin / "scene.yaml") << text;
  EXPECT_EQ(run_flotsam("check " + (twin / "scene.yaml").string() + " --set resolution.dx=0.02",
                        &err),
            2);
  EXPECT_NE(err.find("body 'cube' starts inside body 'twin'"), std::string::npos) << err;
}

TEST(BodyCases, OpenBodyMeshIsAnInputError) {
  const std::string scene = (kSource / "cases/floating-cube/scene.yaml").string();
  std::string err;
  EXPECT_EQ(run_flotsam("check " + scene + " --set resolution.dx=0.02 --set bodies.0.mesh=" +
                            (kSource / "tests/data/open-box.obj").string(),
                        &err),
            2);
  EXPECT_NE(err.find("open-box.obj"), std::string::npos) << err;
  EXPECT_NE(err.find("open edges"), std::string::npos) << err;
}

// Bullet runs on one thread and every body loop either gathers per particle or sums in particle
// order, so a scene with a dynamic body gives the same bodies.csv for 1 and 2 threads.
TEST(BodyCases, BodyResultsDoNotDependOnTheThreadCount) {
  const std::string scene = (kSource / "cases/floating-cube/scene.yaml").string();
  std::string bodies[2];
  for (int threads = 1; threads <= 2; ++threads) {
    const fs::path dir = fresh_dir("threads-" + std::to_string(threads));
    std::string err;
    ASSERT_EQ(run_flotsam("run " + scene + " -o " + dir.string() +
                              " --quiet --set resolution.dx=0.02 --set time.end=0.2 --threads " +
                              std::to_string(threads),
                          &err),
              0)
        << err;
    bodies[threads - 1] = read(dir / "bodies.csv");
  }
  EXPECT_GT(bodies[0].size(), 1000u);
  EXPECT_EQ(bodies[0], bodies[1]);
}
