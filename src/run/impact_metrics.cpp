#include "flotsam/run/impact_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include "flotsam/core/errors.hpp"
#include "flotsam/run/series.hpp"

namespace flotsam {
namespace {

Vec3 cells_vec(const std::vector<std::string>& c, int first) {
  return {std::stod(c[first]), std::stod(c[first + 1]), std::stod(c[first + 2])};
}

const BodyModel* model_of(const BodySetup& setup, const std::string& name) {
  for (const BodyModel& b : setup.bodies)
    if (b.name == name) return &b;
  return nullptr;
}

double kinetic_energy(const BodyModel& b, const BodyTrack& tr, std::size_t i) {
  const Mat3 r = tr.q[i].toRotationMatrix();
  const Mat3 inertia = r * b.inertia * r.transpose();
  return 0.5 * b.mass * tr.v[i].squaredNorm() + 0.5 * tr.w[i].dot(inertia * tr.w[i]);
}

}  // namespace

std::vector<BodyTrack> read_body_tracks(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot read it (was the run made with bodies?)");
  std::string line;
  std::getline(in, line);  // header
  std::vector<BodyTrack> tracks;
  std::map<std::string, std::size_t> index;
  while (std::getline(in, line)) {
    const std::vector<std::string> c = csv_cells(line);
    if (c.size() < 24) continue;
    auto [it, added] = index.try_emplace(c[1], tracks.size());
    if (added) tracks.push_back(BodyTrack{c[1]});
    BodyTrack& tr = tracks[it->second];
    tr.t.push_back(std::stod(c[0]));
    tr.x.push_back(cells_vec(c, 2));
    tr.q.emplace_back(std::stod(c[5]), std::stod(c[6]), std::stod(c[7]), std::stod(c[8]));
    tr.v.push_back(cells_vec(c, 9));
    tr.w.push_back(cells_vec(c, 12));
    tr.contact.push_back(cells_vec(c, 21));
  }
  if (tracks.empty()) throw InputError(file.string() + ": no body rows");
  return tracks;
}

ImpactReport analyse_impacts(const std::vector<BodyTrack>& tracks, const BodySetup& setup,
                             const WallGeometry& walls, int dim, bool dry) {
  ImpactReport report;
  const std::size_t rows = tracks.front().t.size();
  // Which rows of which body feel a contact. Thresholds far above rounding (1e-14 of the
  // momentum scale) and far below any real contact.
  std::vector<std::vector<bool>> touched(tracks.size(), std::vector<bool>(rows, false));
  for (std::size_t b = 0; b < tracks.size(); ++b) {
    const BodyTrack& tr = tracks[b];
    const BodyModel* m = model_of(setup, tr.name);
    if (!m || m->kinematic || tr.t.size() != rows) continue;
    double v_scale = 1e-12;
    for (const Vec3& v : tr.v) v_scale = std::max(v_scale, v.norm());
    const double duration = std::max(tr.t.back() - tr.t.front(), 1e-12);
    const double force_scale = m->mass * v_scale / duration;
    for (std::size_t i = 0; i < rows; ++i) {
      bool on = tr.contact[i].norm() > 1e-8 * force_scale;
      if (dry && i > 0)
        on = on || (tr.v[i] - tr.v[i - 1]).norm() > 1e-9 * v_scale ||
             (tr.w[i] - tr.w[i - 1]).norm() * (m->bounds.max - m->bounds.min).norm() > 1e-9 * v_scale;
      touched[b][i] = on;
    }
  }
  // Events: maximal runs of rows where some body is touched; the bodies touched in them.
  for (std::size_t i = 1; i < rows;) {
    auto any = [&](std::size_t r) {
      for (const auto& row : touched) if (row[r]) return true;
      return false;
    };
    if (!any(i)) {
      ++i;
      continue;
    }
    const std::size_t first = i;
    while (i < rows && any(i)) ++i;
    const std::size_t before = first - 1, after = i;
    ImpactEvent e;
    e.t_start = tracks.front().t[first];
    e.t_end = tracks.front().t[after - 1];
    for (std::size_t b = 0; b < tracks.size(); ++b)
      for (std::size_t r = first; r < after; ++r)
        if (touched[b][r]) {
          e.bodies.push_back(static_cast<int>(b));
          break;
        }
    if (after >= rows) {  // still in contact at the end (resting, or landing): no "after"
      e.ongoing = true;
      report.events.push_back(e);
      break;
    }
    double ke0 = 0.0, ke1 = 0.0;
    Vec3 p0 = Vec3::Zero(), p1 = Vec3::Zero();
    double momentum_scale = 0.0;  // sum of |m v|: head-on, the total momentum itself is 0
    for (int b : e.bodies) {
      const BodyModel& m = *model_of(setup, tracks[b].name);
      ke0 += kinetic_energy(m, tracks[b], before);
      ke1 += kinetic_energy(m, tracks[b], after);
      p0 += m.mass * tracks[b].v[before];
      p1 += m.mass * tracks[b].v[after];
      momentum_scale += m.mass * tracks[b].v[before].norm();
    }
    e.energy_change = ke0 > 0.0 ? (ke1 - ke0) / ke0 : 0.0;
    const BodyTrack& a = tracks[e.bodies[0]];
    Vec3 u0 = a.v[before], u1 = a.v[after];
    if (e.bodies.size() >= 2) {
      const BodyTrack& b = tracks[e.bodies[1]];
      u0 -= b.v[before];
      u1 -= b.v[after];
      e.momentum_change = (p1 - p0).norm() / std::max(1e-300, momentum_scale);
    }
    const Vec3 impulse = a.v[after] - a.v[before];
    if (impulse.norm() > 0.0 && std::abs(u0.dot(impulse.normalized())) > 0.0)
      e.restitution = -u1.dot(impulse.normalized()) / u0.dot(impulse.normalized());
    report.events.push_back(e);
  }
  // Penetration: every mesh vertex of every body at every row, against the frontiers and the
  // other bodies (exact for a convex body on a plane).
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t b = 0; b < tracks.size(); ++b) {
      const BodyModel* m = model_of(setup, tracks[b].name);
      if (!m || tracks[b].t.size() != rows) continue;
      const Mat3 r = tracks[b].q[i].toRotationMatrix();
      for (const Vec3& v0 : m->mesh.vertices) {
        Vec3 p = tracks[b].x[i] + r * (v0 - m->centre);
        if (dim == 2) p.y() = 0.0;
        double depth = 0.0;
        if (!walls.faces.empty()) depth = std::max(depth, -nearest_wall(walls, p).distance);
        for (std::size_t o = 0; o < tracks.size(); ++o) {
          const BodyModel* other = model_of(setup, tracks[o].name);
          if (o == b || !other) continue;
          const Mat3 ro = tracks[o].q[i].toRotationMatrix();
          depth = std::max(depth, depth_inside(*other, other->centre + ro.transpose() * (p - tracks[o].x[i]), dim));
        }
        if (depth > report.largest_penetration)
          report.largest_penetration = depth, report.penetration_time = tracks[b].t[i];
      }
    }
  }
  return report;
}

}  // namespace flotsam
