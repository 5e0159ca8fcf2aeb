// What an impact did, read back from a run's bodies.csv (DESIGN.md contract) with the scene's
// bodies and frontiers: each impact's restitution, momentum and energy change, and the deepest
// any body went into a frontier or another body. `flotsam compare-impact` reports these for each
// impact model; the impact tests assert them.
#pragma once
#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "flotsam/body/body_setup.hpp"
#include "flotsam/frontier/wall_geometry.hpp"

namespace flotsam {

// One body's rows of bodies.csv, in time order.
struct BodyTrack {
  std::string name;
  std::vector<double> t;
  std::vector<Vec3> x, v, w, contact;
  std::vector<Eigen::Quaterniond> q;  // rotation from the set-up attitude
};

// Every body's track, in the order bodies first appear. InputError when unreadable.
std::vector<BodyTrack> read_body_tracks(const std::filesystem::path& bodies_csv);

// An impact: the rows during which a contact acted on the bodies involved (merged when they
// overlap in time), with their state just before and just after.
struct ImpactEvent {
  double t_start = 0.0, t_end = 0.0;
  std::vector<int> bodies;           // indices into the tracks (one: against a frontier)
  double restitution = 0.0;          // -(u_after . n)/(u_before . n), u the (relative) velocity
                                     // of the centres, n along the impulse
  double energy_change = 0.0;        // (KE_after - KE_before)/KE_before, rotation included
  double momentum_change = 0.0;      // |P_after - P_before| / sum |m v_before| (two bodies)
  bool ongoing = false;              // still in contact at the end: the three above are not set
};

struct ImpactReport {
  std::vector<ImpactEvent> events;
  double largest_penetration = 0.0;  // m: the deepest a mesh vertex went into a frontier or body
  double penetration_time = 0.0;     // when
};

// `dry`: the scene has no fluid, so any change of velocity is a contact (Bullet's impulses act
// within one step, which an output row may not fall on; its velocities always show them).
ImpactReport analyse_impacts(const std::vector<BodyTrack>& tracks, const BodySetup& setup,
                             const WallGeometry& walls, int dim, bool dry);

}  // namespace flotsam
