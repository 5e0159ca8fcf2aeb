// `flotsam compare-impact SCENE -o DIR` (DESIGN.md): the scene once with the paper's impact model
// (impact.model: boundary-force) and once with Bullet's own contacts (impact.model: bullet), each
// in DIR/<model>/, then DIR/impact_compare.csv (model,metric,value: each impact's restitution,
// energy and momentum change, the largest penetration, the wall time) and
// DIR/impact_trajectories.png overlaying every body's trajectory under both models.
#pragma once
#include <filesystem>
#include <vector>

#include "flotsam/io/scene.hpp"
#include "flotsam/run/runner.hpp"

namespace flotsam {

struct CompareImpactOptions {
  RunOptions run;                   // its out_dir is DIR
  std::vector<Override> overrides;  // applied to both runs
};

// Returns the exit code: 0, or 3 when a run stopped as unstable (its rows are still written).
int compare_impact(const std::filesystem::path& scene_file, const CompareImpactOptions& options);

}  // namespace flotsam
