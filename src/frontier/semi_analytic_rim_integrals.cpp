// Rim terms (see the header). Canonical frame: plane z = 0 with n = z, face x >= 0 reaching 8h,
// rim along y. The plane is its own control variate, so the rays carry only the part of the
// support beyond the rim; its integrand jumps on the plane through x_0 and the rim and has C^2
// kinks where the plane's hit crosses q = 1, 2, all handled by line_directions.
#include "flotsam/frontier/semi_analytic_rim_integrals.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "flotsam/frontier/semi_analytic_edge_integrals.hpp"
#include "flotsam/frontier/semi_analytic_faces.hpp"
#include "flotsam/frontier/semi_analytic_lagrange.hpp"
#include "flotsam/frontier/semi_analytic_ray_integrals.hpp"

namespace flotsam::semi_analytic {

RimTable::RimTable(const RadialSet& radial, const PlaneIntegrals& plane, int n_rho, int n_psi,
                   int n_eta, int per_piece)
    : radial_(radial),
      plane_(plane),
      h_(radial.h()),
      n_rho_(n_rho),
      n_psi_(n_psi),
      n_eta_(n_eta),
      per_piece_(per_piece),
      d_rho_(2.0 * radial.h() / n_rho),
      d_psi_(std::numbers::pi / n_psi) {
  table_.resize(static_cast<std::size_t>(n_rho + 1) * (n_psi + 1));
#pragma omp parallel for schedule(dynamic, 4)
  for (int k = 0; k < static_cast<int>(table_.size()); ++k) {
    const int i = k / (n_psi + 1), j = k % (n_psi + 1);
    const double rho = std::max(i * d_rho_, 1e-7 * h_), psi = j * d_psi_;
    table_[k] = quadrature(rho * std::sin(psi), rho * std::cos(psi));
  }
}

RimValues RimTable::beyond(double d, double s) const {
  RimValues r;
  if (s <= 0.0) return r;
  const PlaneValues p = plane_.at(d);
  r.gamma = p.gamma;
  r.gz = p.grad_p;
  r.mxx = p.moment_t;
  r.myy = radial_.dim() == 3 ? p.moment_t : 0.0;
  r.mzz = p.moment_n;
  r.cont = p.grad_b;
  r.visc = p.visc_b;
  return r;
}

RimValues RimTable::quadrature(double d, double s) const {
  d = std::max(d, 0.0);
  if (std::hypot(d, s) >= 2.0 * h_) return beyond(d, s);
  const int dim = radial_.dim();
  const double L = 8.0 * h_;
  const Vec3 n(0.0, 0.0, 1.0), ey(0.0, 1.0, 0.0), ex(1.0, 0.0, 0.0);
  WallGeometry g;
  g.dim = dim;
  if (dim == 3) {
    const Vec3 p0 = -L * ey, u = 2.0 * L * ey, v = L * ex;
    g.faces.push_back(WallFace{p0, p0 + v, p0 + u + v, n, 0});
    g.faces.push_back(WallFace{p0, p0 + u + v, p0 + u, n, 0});
  } else {
    g.faces.push_back(WallFace{Vec3::Zero(), L * ex, L * ex, n, 0});
  }
  const PreparedWalls walls = prepare_walls(g, h_);
  const Vec3 x(s, 0.0, d);
  ControlVariates cv;
  cv.planes = {walls.faces.front().group};
  const std::array<LinePlane, 1> planes{LinePlane{d, n}};
  const std::array<Vec3, 1> splits{Vec3(-x.z(), 0.0, x.x())};  // the plane through x and the rim
  const std::vector<Direction> dirs = line_directions(dim, h_, planes, splits, n_eta_, per_piece_);
  std::vector<int> faces(walls.faces.size());
  for (std::size_t i = 0; i < faces.size(); ++i) faces[i] = static_cast<int>(i);
  RayIntegrator rays(walls, radial_);
  RayTerms t;
  rays.integrate(x, faces, cv, dirs, t);
  RimValues r = beyond(d, 1.0);  // the plane's exact terms, added back
  r.gamma += t.gamma;
  r.gx += t.grad.x();
  r.gz += t.grad.z();
  r.mxx += t.moment(0, 0);
  r.mzz += t.moment(2, 2);
  r.mxz += t.moment(0, 2);
  r.myy += t.moment(1, 1);
  for (std::size_t k = 0; k < t.ids.size(); ++k) {
    r.cont += t.cont[k];
    r.visc += t.visc[k];
  }
  return r;
}

RimValues RimTable::at(double d, double s) const {
  d = std::max(d, 0.0);
  const double rho = std::hypot(d, s);
  if (rho >= 2.0 * h_) return beyond(d, s);
  const double ur = rho / d_rho_, up = std::atan2(d, s) / d_psi_;
  const Lagrange4 lr = lagrange4_stencil(ur, n_rho_), lp = lagrange4_stencil(up, n_psi_);
  const int ir = lr.first, ip = lp.first;
  const std::array<double, 4>& wr = lr.w;
  const std::array<double, 4>& wp = lp.w;
  RimValues e;
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) {
      const double w = wr[a] * wp[b];
      const RimValues& v = table_[static_cast<std::size_t>(ir + a) * (n_psi_ + 1) + ip + b];
      e.gamma += w * v.gamma;
      e.gx += w * v.gx;
      e.gz += w * v.gz;
      e.mxx += w * v.mxx;
      e.mzz += w * v.mzz;
      e.mxz += w * v.mxz;
      e.myy += w * v.myy;
      e.cont += w * v.cont;
      e.visc += w * v.visc;
    }
  return e;
}

void RimTable::add(double d, double s, const Vec3& n, const Vec3& inward, int dim, double& gamma,
                   Vec3& grad_p, Mat3& moment_p, Vec3& continuity, Mat3& viscosity) const {
  const RimValues e = at(d, s);
  const Mat3 b11 = inward * inward.transpose(), b33 = n * n.transpose();
  const Mat3 b13 = inward * n.transpose();
  gamma += e.gamma;
  grad_p += e.gx * inward + e.gz * n;
  moment_p += e.mxx * b11 + e.mzz * b33 + e.mxz * (b13 + b13.transpose());
  if (dim == 3) moment_p += e.myy * (Mat3::Identity() - b11 - b33);
  continuity += e.cont * n;
  viscosity += e.visc * b33;
}

}  // namespace flotsam::semi_analytic
