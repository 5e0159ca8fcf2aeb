// Validation metrics of rigid bodies, read from a finished run's bodies.csv (and probes.csv):
//  - body-series: one column of one body (validation.body, validation.column: x, z, vz, wy...)
//    against a two-column reference (t, value), the rms difference at the reference times the
//    run reached, in the run's units (reference time x time_scale from time.start, reference
//    value x value_scale). Reported as "<column>-rms".
//  - floating-equilibrium: where a floating body ends up. tilt-min-deg: the smallest angle
//    between a body axis and the vertical at the end (about 0 when floating face-up, 45 edge-up,
//    54.7 corner-up); waterline-offset: |z_centre - z_surface| at the end, z_surface from the
//    free-surface probe validation.probe; late-angular-speed: the largest |w| over the last
//    half second.
//  - body-peak-loads: the peaks of the body's vertical acceleration a_z/g = (fz_fluid/m + g_z)/g
//    and of its angular acceleration my_fluid/I_yy (2D; m and I from the scene's mass and
//    inertia), for slamming cases compared with Wagner's estimate.
#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "flotsam/io/scene.hpp"

namespace flotsam {

struct MetricValue;

// (t, value) of one body's column in bodies.csv, in time order.
std::vector<std::pair<double, double>> read_body_column(const std::filesystem::path& bodies_csv,
                                                        const std::string& body,
                                                        const std::string& column);

std::vector<MetricValue> body_series_metric(const Scene& scene, const std::filesystem::path& dir);
std::vector<MetricValue> floating_equilibrium_metric(const Scene& scene,
                                                     const std::filesystem::path& dir);

std::vector<MetricValue> body_peak_loads_metric(const Scene& scene,
                                                const std::filesystem::path& dir);

// The body-series comparison plot (run and reference) into dir/<body>-<column>.png.
bool plot_body_series(const Scene& scene, const std::filesystem::path& dir);
// body-peak-loads: <body>-az.png (a_z / g, with the momentum theory of the wedge's entry where
// validation.wedge is given) and <body>-angular-acceleration.png.
bool plot_body_peak_loads(const Scene& scene, const std::filesystem::path& dir);

}  // namespace flotsam
