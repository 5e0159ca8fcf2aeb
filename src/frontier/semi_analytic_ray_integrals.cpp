// Ray-cast semi-analytic wall terms (see the header). Per point, each candidate face is reduced
// to three vectors and a number, so that the Moller-Trumbore test of one ray costs three dot
// products and one division: with s = x - a, e1 = b - a, e2 = c - a,
//   det = u . (e2 x e1),  bary_1 = u . (e2 x s)/det,  bary_2 = u . (s x e1)/det,
//   t = e2 . (s x e1)/det.
// 2D segments likewise: det = u . A, the segment parameter = u . B/det, t = tnum/det.
// Control variates per ray (infinite planes hit at t_k = d_k/mu_k, mu_k = -u . n_k > 0):
//   estimate += F(first face hit) - sum_k F_k + sum_pairs F(later plane of the pair),
// since a wedge's own ray value is F(first of the two) = F_a + F_b - F(later).
#include "flotsam/frontier/semi_analytic_ray_integrals.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace flotsam::semi_analytic {
namespace {

struct RayFace {
  Vec3 A, B, C;  // see the file comment (2D: C unused)
  double tnum;
  Vec3 n;
  int local_group;
};

struct CvPlane {
  Vec3 n;
  double d;
  int local_group;
  // per ray
  double t;
  RayValues v;
};

std::vector<double> normalised_breaks(std::vector<double> breaks) {
  const double two_pi = 2.0 * std::numbers::pi;
  for (double& b : breaks) b = std::fmod(std::fmod(b, two_pi) + two_pi, two_pi);
  breaks.push_back(0.0);
  std::sort(breaks.begin(), breaks.end());
  std::vector<double> out;
  for (double b : breaks)
    if (out.empty() || b - out.back() > 1e-12) out.push_back(b);
  if (two_pi - out.back() <= 1e-12) out.pop_back();
  out.push_back(two_pi);
  return out;
}

}  // namespace

double angle_xz(const Vec3& v) { return std::atan2(v.z(), v.x()); }

std::vector<Direction> sphere_directions(int polar, int azimuth) {
  std::vector<Direction> dirs;
  const double two_pi = 2.0 * std::numbers::pi;
  std::vector<double> mu, w;
  gauss_legendre(polar, mu, w);
  for (int i = 0; i < polar; ++i) {
    const double st = std::sqrt(std::max(0.0, 1.0 - mu[i] * mu[i]));
    for (int k = 0; k < azimuth; ++k) {
      const double ph = (k + 0.5) * two_pi / azimuth;
      dirs.push_back({Vec3(st * std::cos(ph), st * std::sin(ph), mu[i]), w[i] * two_pi / azimuth});
    }
  }
  return dirs;
}

std::vector<Direction> meridian_directions(const Vec3& axis, const Vec3& e1, const Vec3& e2,
                                           std::vector<double> breaks, int n_eta, int per_piece) {
  const std::vector<double> b = normalised_breaks(std::move(breaks));
  std::vector<double> ex, ew, px, pw;
  gauss_legendre(n_eta, ex, ew);
  gauss_legendre(per_piece, px, pw);
  std::vector<Direction> dirs;
  for (std::size_t p = 0; p + 1 < b.size(); ++p) {
    const double half = 0.5 * (b[p + 1] - b[p]), mid = 0.5 * (b[p + 1] + b[p]);
    for (int k = 0; k < per_piece; ++k) {
      const double ph = mid + half * px[k];
      const Vec3 perp = std::cos(ph) * e1 + std::sin(ph) * e2;
      for (int i = 0; i < n_eta; ++i) {
        const double st = std::sqrt(std::max(0.0, 1.0 - ex[i] * ex[i]));
        dirs.push_back({ex[i] * axis + st * perp, ew[i] * half * pw[k]});
      }
    }
  }
  return dirs;
}

std::vector<Direction> circle_directions(std::vector<double> breaks, int per_piece) {
  const std::vector<double> b = normalised_breaks(std::move(breaks));
  std::vector<double> px, pw;
  gauss_legendre(per_piece, px, pw);
  std::vector<Direction> dirs;
  for (std::size_t p = 0; p + 1 < b.size(); ++p) {
    const double half = 0.5 * (b[p + 1] - b[p]), mid = 0.5 * (b[p + 1] + b[p]);
    for (int k = 0; k < per_piece; ++k) {
      const double th = mid + half * px[k];
      dirs.push_back({Vec3(std::cos(th), 0.0, std::sin(th)), half * pw[k]});
    }
  }
  return dirs;
}

int RayTerms::group(int id, const Vec3& n) {
  for (std::size_t k = 0; k < ids.size(); ++k)
    if (ids[k] == id) return static_cast<int>(k);
  ids.push_back(id);
  normals.push_back(n);
  cont.push_back(0.0);
  visc.push_back(0.0);
  return static_cast<int>(ids.size()) - 1;
}

RayIntegrator::RayIntegrator(const PreparedWalls& walls, const RadialSet& radial)
    : walls_(walls), radial_(radial) {}

void RayIntegrator::integrate(const Vec3& x, std::span<const int> faces, const ControlVariates& cv,
                              std::span<const Direction> dirs, RayTerms& out) const {
  const int dim = walls_.dim;
  const double h = radial_.h(), support = 2.0 * h;
  const double eps_t = 1e-9 * h;  // a hit this close counts as on the face
  constexpr double kBary = 1e-12;
  constexpr double kInf = std::numeric_limits<double>::infinity();

  std::vector<RayFace> rf;
  rf.reserve(faces.size());
  for (int fi : faces) {
    const Face& f = walls_.faces[fi];
    RayFace r;
    r.n = f.n;
    r.local_group = out.group(f.group, walls_.groups[f.group].n);
    if (dim == 3) {
      const Vec3 s = x - f.a, e1 = f.b - f.a, e2 = f.c - f.a;
      r.A = e2.cross(e1);
      r.B = e2.cross(s);
      r.C = s.cross(e1);
      r.tnum = e2.dot(r.C);
    } else {
      const Vec3 e = f.b - f.a, w = f.a - x;
      r.A = Vec3(-e.z(), 0.0, e.x());
      r.B = Vec3(w.z(), 0.0, -w.x());
      r.C = Vec3::Zero();
      r.tnum = e.x() * w.z() - e.z() * w.x();
    }
    rf.push_back(r);
  }
  std::vector<CvPlane> planes;
  for (int g : cv.planes) {
    const PlaneGroup& pg = walls_.groups[g];
    planes.push_back({pg.n, std::max(pg.n.dot(x) - pg.offset, 0.0), out.group(g, pg.n), kInf, {}});
  }
  std::vector<std::pair<int, int>> pairs;  // indices into planes
  for (const auto& [a, b] : cv.pairs) {
    int ia = -1, ib = -1;
    for (std::size_t k = 0; k < cv.planes.size(); ++k) {
      if (cv.planes[k] == a) ia = static_cast<int>(k);
      if (cv.planes[k] == b) ib = static_cast<int>(k);
    }
    if (ia >= 0 && ib >= 0) pairs.push_back({ia, ib});
  }

  double gamma = 0.0;
  Vec3 grad = Vec3::Zero();
  Mat3 moment = Mat3::Zero();
  auto accumulate = [&](const Vec3& u, double w, const RayValues& v, int lg) {
    const double un = u.dot(out.normals[lg]);
    gamma += w * v.gamma;
    grad += (w * v.grad_p) * u;
    moment.noalias() += (w * v.moment_p) * (u * u.transpose());
    out.cont[lg] += w * un * v.grad_b;
    out.visc[lg] += w * un * un * v.visc_b;
  };
  for (const Direction& dir : dirs) {
    const Vec3& u = dir.u;
    double tmin = kInf;
    int hit = -1;
    bool front = false;
    for (std::size_t k = 0; k < rf.size(); ++k) {
      const RayFace& r = rf[k];
      const double det = u.dot(r.A);
      if (std::abs(det) < 1e-300) continue;
      const double inv = 1.0 / det;
      const double b1 = u.dot(r.B) * inv;
      if (b1 < -kBary || b1 > 1.0 + kBary) continue;
      if (dim == 3) {
        const double b2 = u.dot(r.C) * inv;
        if (b2 < -kBary || b1 + b2 > 1.0 + kBary) continue;
      }
      double t = r.tnum * inv;
      const bool from_front = u.dot(r.n) < 0.0;
      if (from_front ? t < -eps_t : t <= eps_t) continue;
      t = std::max(t, 0.0);
      if (t < tmin) {
        tmin = t;
        hit = static_cast<int>(k);
        front = from_front;
      }
    }
    const double w = dir.weight;
    if (hit >= 0 && front && tmin < support)
      accumulate(u, w, radial_.at(tmin / h), rf[hit].local_group);
    for (CvPlane& p : planes) {
      const double mu = -u.dot(p.n);
      p.t = mu > 0.0 && p.d < support * mu ? p.d / mu : kInf;
      if (p.t == kInf) continue;
      p.v = radial_.at(p.t / h);
      accumulate(u, -w, p.v, p.local_group);
    }
    for (const auto& [ia, ib] : pairs) {
      const CvPlane& a = planes[ia];
      const CvPlane& b = planes[ib];
      if (a.t == kInf || b.t == kInf) continue;
      const CvPlane& later = a.t > b.t ? a : b;
      accumulate(u, w, later.v, later.local_group);
    }
  }
  out.gamma += gamma;
  out.grad += grad;
  out.moment += 0.5 * (moment + moment.transpose());
}

}  // namespace flotsam::semi_analytic
