// Convex-wedge residuals (see the header). The wedge is built in a canonical frame: n_a = x,
// n_b = (c, 0, s), edge along y through the origin, each plane a half-plane face reaching 8h
// from the edge (beyond any support that meets the wedge's residual: d_a, d_b < 2h). The
// quadrature uses the ray integrator with the two planes as control variates, so the rays
// return E directly; only rays meeting both planes within 2h contribute, and their integrand
// jumps on three kinds of meridians about the edge: the two planes' horizons and the plane
// through x_0 and the edge (which plane a ray meets first); its radial tails are only C^2
// where a hit crosses q = 2 (and q = 1 for the cubic spline), curves that are known in closed
// form. Breaking the azimuth and, per azimuth, the polar angle there, graded geometrically
// towards the planes' horizons (line_directions), gives spectral convergence (measured: 1e-8
// with 8 x 8 nodes per piece).
// At rho = 0 the split terms depend on the direction of approach: the row is evaluated at
// rho = 1e-7 h, its limit.
#include "flotsam/frontier/semi_analytic_edge_integrals.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "flotsam/frontier/semi_analytic_faces.hpp"
#include "flotsam/frontier/semi_analytic_lagrange.hpp"

namespace flotsam::semi_analytic {
EdgeTable::EdgeTable(const RadialSet& radial, double cos_angle, int n_rho, int n_psi, int n_eta,
                     int per_piece)
    : radial_(radial),
      c_(cos_angle),
      s_(std::sqrt(std::max(0.0, 1.0 - cos_angle * cos_angle))),
      h_(radial.h()),
      n_rho_(n_rho),
      n_psi_(n_psi),
      n_eta_(n_eta),
      per_piece_(per_piece),
      d_rho_(2.0 * std::sqrt(2.0) * radial.h() / n_rho),
      d_t_(1.0 / n_psi) {
  table_.resize(static_cast<std::size_t>(n_rho + 1) * (n_psi + 1));
#pragma omp parallel for schedule(dynamic, 4)
  for (int k = 0; k < static_cast<int>(table_.size()); ++k) {
    const int i = k / (n_psi + 1), j = k % (n_psi + 1);
    const double rho = std::max(i * d_rho_, 1e-7 * h_), psi = std::atan(j * d_t_);
    const EdgeValues e = quadrature(rho * std::cos(psi), rho * std::sin(psi));
    const double v[11] = {e.gamma, e.gx,     e.gz,     e.mxx,    e.mzz,   e.mxz,
                          e.myy,   e.cont_a, e.cont_b, e.visc_a, e.visc_b};
    for (int q = 0; q < 16; ++q) table_[k].v[q] = q < 11 ? static_cast<float>(v[q]) : 0.0f;
  }
}

EdgeValues EdgeTable::quadrature(double da, double db) const {
  da = std::max(da, 0.0);
  db = std::max(db, 0.0);
  if (da >= 2.0 * h_ || db >= 2.0 * h_) return {};
  const int dim = radial_.dim();
  const double L = 8.0 * h_;
  const Vec3 na(1.0, 0.0, 0.0), nb(c_, 0.0, s_), tb(s_, 0.0, -c_), ey(0.0, 1.0, 0.0);
  WallGeometry g;
  g.dim = dim;
  if (dim == 3) {
    auto quad = [&](const Vec3& p0, const Vec3& u, const Vec3& v, const Vec3& n) {
      g.faces.push_back(WallFace{p0, p0 + u, p0 + u + v, n, 0});
      g.faces.push_back(WallFace{p0, p0 + u + v, p0 + v, n, 0});
    };
    quad(-L * ey, 2.0 * L * ey, L * Vec3(0.0, 0.0, 1.0), na);
    quad(-L * ey, 2.0 * L * ey, L * tb, nb);
  } else {
    g.faces.push_back(
        WallFace{Vec3::Zero(), L * Vec3(0.0, 0.0, 1.0), L * Vec3(0.0, 0.0, 1.0), na, 0});
    g.faces.push_back(WallFace{Vec3::Zero(), L * tb, L * tb, nb, 0});
  }
  const PreparedWalls walls = prepare_walls(g, h_);
  const Vec3 x(da, 0.0, (db - c_ * da) / s_);
  const int ga = walls.faces.front().group, gb = walls.faces.back().group;
  ControlVariates cv;
  cv.planes = {ga, gb};
  const std::array<LinePlane, 2> planes{LinePlane{da, na}, LinePlane{db, nb}};
  const std::array<Vec3, 1> splits{Vec3(db * na - da * nb)};
  const std::vector<Direction> dirs = line_directions(dim, h_, planes, splits, n_eta_, per_piece_);
  std::vector<int> faces(walls.faces.size());
  for (std::size_t i = 0; i < faces.size(); ++i) faces[i] = static_cast<int>(i);
  RayIntegrator rays(walls, radial_);
  RayTerms t;
  rays.integrate(x, faces, cv, dirs, t);
  EdgeValues e;
  e.gamma = t.gamma;
  e.gx = t.grad.x();
  e.gz = t.grad.z();
  e.mxx = t.moment(0, 0);
  e.mzz = t.moment(2, 2);
  e.mxz = t.moment(0, 2);
  e.myy = t.moment(1, 1);
  for (std::size_t k = 0; k < t.ids.size(); ++k) {
    (t.ids[k] == ga ? e.cont_a : e.cont_b) += t.cont[k];
    (t.ids[k] == ga ? e.visc_a : e.visc_b) += t.visc[k];
  }
  return e;
}

std::vector<Direction> line_directions(int dim, double h, std::span<const LinePlane> planes,
                                       std::span<const Vec3> splits, int n_eta, int per_piece) {
  // Azimuth phi (about y, in the x-z plane) breaks: each plane's horizon, each split plane
  // u . m = 0, and where a plane's hit at theta = pi/2 crosses q = 2, 1, 1/2, 1/4, ... (q is
  // polynomial in 1/cos(phi - beta), whose pole, the horizon, the pieces then approach only
  // geometrically, as in PlaneIntegrals). Per azimuth node, the polar angle theta from y is
  // broken likewise where t_k = d_k / (sin(theta) kappa_k), kappa_k = -perp . n_k, crosses
  // those q, and integrated in theta (dOmega = sin(theta) dtheta dphi) so that no square root
  // of 1 - eta^2 sits at a piece end.
  const double half_pi = 0.5 * std::numbers::pi;
  std::vector<double> breaks;
  auto split = [&](const Vec3& m) {
    if (m.norm() == 0.0) return;
    breaks.push_back(angle_xz(m) + half_pi);
    breaks.push_back(angle_xz(m) - half_pi);
  };
  for (const LinePlane& p : planes) split(p.n);
  for (const Vec3& m : splits) split(m);
  // q levels 2, 1, 1/2, ... down to the plane's own distance d/h (hits have q >= d/h), or
  // 1/256 (finer grading changed nothing above 1e-8).
  auto levels = [&](double d, double kappa, auto&& add) {
    for (double q = 2.0; q * h * kappa > d && q > 1.0 / 256; q *= 0.5) add(d / (q * h * kappa));
  };
  for (const LinePlane& p : planes) {
    const double beta = angle_xz(-p.n);
    levels(p.d, 1.0, [&](double r) {
      breaks.push_back(beta + std::acos(r));
      breaks.push_back(beta - std::acos(r));
    });
  }
  if (dim == 2) return circle_directions(breaks, 2 * per_piece);
  const std::vector<Direction> phis = circle_directions(breaks, per_piece);
  std::vector<double> gx, gw;
  gauss_legendre(n_eta, gx, gw);
  std::vector<Direction> dirs;
  const Vec3 ey(0.0, 1.0, 0.0);
  const double pi = std::numbers::pi;
  for (const Direction& ph : phis) {
    std::vector<double> tb{0.0, pi};
    for (const LinePlane& p : planes) {
      const double kappa = -ph.u.dot(p.n);
      if (kappa <= 0.0) continue;
      levels(p.d, kappa, [&](double r) {
        tb.push_back(std::asin(r));
        tb.push_back(pi - std::asin(r));
      });
    }
    std::sort(tb.begin(), tb.end());
    for (std::size_t j = 0; j + 1 < tb.size(); ++j) {
      const double half = 0.5 * (tb[j + 1] - tb[j]), mid = 0.5 * (tb[j + 1] + tb[j]);
      if (half <= 0.0) continue;
      for (int i = 0; i < n_eta; ++i) {
        const double th = mid + half * gx[i];
        dirs.push_back(
            {std::cos(th) * ey + std::sin(th) * ph.u, ph.weight * half * gw[i] * std::sin(th)});
      }
    }
  }
  return dirs;
}

EdgeValues EdgeTable::at(double da, double db) const {
  da = std::max(da, 0.0);
  db = std::max(db, 0.0);
  if (da >= 2.0 * h_ || db >= 2.0 * h_) return {};
  // The table holds psi <= pi/4 (d_b <= d_a); the other half is the mirror image, which swaps
  // the planes and reflects the (b1, b3) components by M = [[c, s], [s, -c]].
  const bool mirror = db > da;
  if (mirror) std::swap(da, db);
  // Uniform in t = tan(psi) = d_b/d_a on [0, 1]: no atan at run time.
  const double ur = std::sqrt(da * da + db * db) / d_rho_, up = da > 0.0 ? db / da / d_t_ : 0.0;
  const Lagrange4 lr = lagrange4_stencil(ur, n_rho_), lp = lagrange4_stencil(up, n_psi_);
  const int ir = lr.first, ip = lp.first;
  const std::array<double, 4>& wr = lr.w;
  const std::array<double, 4>& wp = lp.w;
  // Floats, one cache line per entry: the 16-point sum vectorises.
  alignas(64) float acc[16] = {};
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) {
      const float w = static_cast<float>(wr[a] * wp[b]);
      const float* v = table_[static_cast<std::size_t>(ir + a) * (n_psi_ + 1) + ip + b].v;
      for (int q = 0; q < 16; ++q) acc[q] += w * v[q];
    }
  EdgeValues e{acc[0], acc[1], acc[2], acc[3], acc[4], acc[5],
               acc[6], acc[7], acc[8], acc[9], acc[10]};
  if (!mirror) return e;
  const double c = c_, s = s_;
  EdgeValues m = e;
  m.gx = c * e.gx + s * e.gz;
  m.gz = s * e.gx - c * e.gz;
  // M [[xx, xz], [xz, zz]] M
  m.mxx = c * c * e.mxx + 2.0 * c * s * e.mxz + s * s * e.mzz;
  m.mzz = s * s * e.mxx - 2.0 * c * s * e.mxz + c * c * e.mzz;
  m.mxz = c * s * e.mxx + (s * s - c * c) * e.mxz - c * s * e.mzz;
  std::swap(m.cont_a, m.cont_b);
  std::swap(m.visc_a, m.visc_b);
  return m;
}

void EdgeTable::add(double da, double db, const Vec3& na, const Vec3& nb, int dim, double& gamma,
                    Vec3& grad_p, Mat3& moment_p, Vec3& continuity, Mat3& viscosity) const {
  if (da >= 2.0 * h_ || db >= 2.0 * h_) return;
  const EdgeValues e = at(da, db);
  const Vec3 b1 = na, b3 = (nb - c_ * na) / s_;
  gamma += e.gamma;
  grad_p += e.gx * b1 + e.gz * b3;
  // moment += mxx b1b1 + mzz b3b3 + mxz (b1b3 + b3b1) + myy (I - b1b1 - b3b3) (3D).
  const double myy = dim == 3 ? e.myy : 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      moment_p(i, j) += (e.mxx - myy) * b1[i] * b1[j] + (e.mzz - myy) * b3[i] * b3[j] +
                        e.mxz * (b1[i] * b3[j] + b3[i] * b1[j]) + (i == j ? myy : 0.0);
  continuity += e.cont_a * na + e.cont_b * nb;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      viscosity(i, j) += e.visc_a * na[i] * na[j] + e.visc_b * nb[i] * nb[j];
}

}  // namespace flotsam::semi_analytic
