/* The yardstick of issue #6: a plain, well-written C WCSPH step, to measure flotsam's step
 * against on the same particles and cores.
 *
 * What it is, on purpose and no more: cubic spline kernel, h = 1.3 dx; a cell list of side 2h
 * rebuilt every step by a counting sort, with the particles reordered into cell order; one
 * gather-only OpenMP loop over the 27 cells around each particle (no neighbour lists, no SIMD
 * intrinsics); continuity + momentum + Monaghan artificial viscosity; linear equation of state
 * p = c^2 (rho - rho0); symplectic Euler; double precision. No walls: a particle that leaves the
 * tank is put back on its face with the normal velocity reversed (a cost of nothing, so that
 * the yardstick is a lower bound on what a real boundary costs).
 *
 * The block is `flotsam bench`'s: a column a x a x 2a of water (a = 0.5 m, dx = a / n with
 * n = round(cbrt(N / 2))) at the left end of a closed 4a x a x 3a tank, c = 10 sqrt(2 g 2a).
 *
 *   yardstick_wcsph [particles=100000] [steps=100] [threads=all]   prints one JSON object
 */
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
  double *x, *y, *z, *vx, *vy, *vz, *rho, *ax, *ay, *az, *drho;
} Particles;

static double *alloc_doubles(size_t n) {
  double *p = malloc(n * sizeof(double));
  if (!p) {
    fprintf(stderr, "yardstick: out of memory\n");
    exit(1);
  }
  return p;
}

static void alloc_particles(Particles *p, size_t n) {
  double **fields[] = {&p->x, &p->y, &p->z, &p->vx, &p->vy, &p->vz,
                       &p->rho, &p->ax, &p->ay, &p->az, &p->drho};
  for (size_t f = 0; f < sizeof fields / sizeof fields[0]; ++f) *fields[f] = alloc_doubles(n);
}

int main(int argc, char **argv) {
  const long wanted = argc > 1 ? atol(argv[1]) : 100000;
  const int steps = argc > 2 ? atoi(argv[2]) : 100;
  if (argc > 3) omp_set_num_threads(atoi(argv[3]));
  const int warmup = 10;

  const int nb = (int)fmax(4.0, lround(cbrt(wanted / 2.0)));
  const double a = 0.5, dx = a / nb, h = 1.3 * dx, rho0 = 1000.0, g = -9.81;
  const double c = 10.0 * sqrt(2.0 * 9.81 * 2.0 * a), alpha = 0.05;
  const double mass = rho0 * dx * dx * dx;
  const double lx = 4 * a, ly = a, lz = 3 * a;
  const double dt = 0.1 * 2.0 * h / c; /* flotsam's default CFL 0.1 on 2h */
  const size_t n = (size_t)nb * nb * 2 * nb;

  Particles p, q; /* q: reorder scratch */
  alloc_particles(&p, n);
  alloc_particles(&q, n);
  size_t k = 0;
  for (int iz = 0; iz < 2 * nb; ++iz)
    for (int iy = 0; iy < nb; ++iy)
      for (int ix = 0; ix < nb; ++ix, ++k) {
        p.x[k] = (ix + 0.5) * dx, p.y[k] = (iy + 0.5) * dx, p.z[k] = (iz + 0.5) * dx;
        p.vx[k] = p.vy[k] = p.vz[k] = 0.0;
        /* hydrostatic start */
        p.rho[k] = rho0 + rho0 * 9.81 * (2 * a - p.z[k]) / (c * c);
      }

  /* Cells of side >= 2h, one ghost layer on each side. */
  const double cell = 2.0 * h;
  const int cx = (int)ceil(lx / cell) + 2, cy = (int)ceil(ly / cell) + 2,
            cz = (int)ceil(lz / cell) + 2;
  const size_t ncells = (size_t)cx * cy * cz;
  unsigned *start = calloc(ncells + 1, sizeof(unsigned));
  unsigned *fill = malloc(ncells * sizeof(unsigned));
  unsigned *pcell = malloc(n * sizeof(unsigned));
  unsigned *order = malloc(n * sizeof(unsigned));

  const double sigma = 1.0 / (M_PI * h * h * h * h); /* c_3 / h^(d+1) of (1/r) dW/dr */
  const double support2 = 4.0 * h * h, eta2 = 0.01 * h * h, c2 = c * c;
  double t0 = 0.0;
  for (int s = 0; s < warmup + steps; ++s) {
    if (s == warmup) t0 = omp_get_wtime();
    /* 1. cell list: counting sort, particles reordered into cell order */
#pragma omp parallel for schedule(static)
    for (size_t i = 0; i < n; ++i) {
      const int ix = 1 + (int)(p.x[i] / cell), iy = 1 + (int)(p.y[i] / cell),
                iz = 1 + (int)(p.z[i] / cell);
      pcell[i] = (unsigned)(((size_t)iz * cy + iy) * cx + ix);
    }
    memset(start, 0, (ncells + 1) * sizeof(unsigned));
    for (size_t i = 0; i < n; ++i) ++start[pcell[i] + 1];
    for (size_t cc = 0; cc < ncells; ++cc) start[cc + 1] += start[cc];
    memcpy(fill, start, ncells * sizeof(unsigned));
    for (size_t i = 0; i < n; ++i) order[fill[pcell[i]]++] = (unsigned)i;
#pragma omp parallel for schedule(static)
    for (size_t i = 0; i < n; ++i) {
      const unsigned o = order[i];
      q.x[i] = p.x[o], q.y[i] = p.y[o], q.z[i] = p.z[o];
      q.vx[i] = p.vx[o], q.vy[i] = p.vy[o], q.vz[i] = p.vz[o];
      q.rho[i] = p.rho[o];
    }
    { Particles tmp = p; p = q; q = tmp; }

    /* 2. rates: gather over the 27 cells around each particle */
#pragma omp parallel for schedule(dynamic, 256)
    for (size_t i = 0; i < n; ++i) {
      const double xi = p.x[i], yi = p.y[i], zi = p.z[i];
      const double vxi = p.vx[i], vyi = p.vy[i], vzi = p.vz[i], rhoi = p.rho[i];
      const double pi = c2 * (rhoi - rho0), pri = pi / (rhoi * rhoi);
      const int ix = 1 + (int)(xi / cell), iy = 1 + (int)(yi / cell), iz = 1 + (int)(zi / cell);
      double axi = 0, ayi = 0, azi = 0, dr = 0;
      for (int kz = iz - 1; kz <= iz + 1; ++kz)
        for (int ky = iy - 1; ky <= iy + 1; ++ky)
          for (int kx = ix - 1; kx <= ix + 1; ++kx) {
            const size_t cc = ((size_t)kz * cy + ky) * cx + kx;
            for (unsigned j = start[cc]; j < start[cc + 1]; ++j) {
              const double rx = xi - p.x[j], ry = yi - p.y[j], rz = zi - p.z[j];
              const double r2 = rx * rx + ry * ry + rz * rz;
              if (r2 >= support2 || j == i) continue;
              const double r = sqrt(r2), qq = r / h;
              const double dw = qq < 1.0 ? -3.0 * qq + 2.25 * qq * qq
                                         : -0.75 * (2.0 - qq) * (2.0 - qq);
              const double f = sigma * dw / r; /* (1/r) dW/dr */
              const double rhoj = p.rho[j], pj = c2 * (rhoj - rho0);
              const double ux = vxi - p.vx[j], uy = vyi - p.vy[j], uz = vzi - p.vz[j];
              const double ur = ux * rx + uy * ry + uz * rz;
              dr += mass * ur * f;
              double pij = pri + pj / (rhoj * rhoj);
              if (ur < 0.0) { /* Monaghan viscosity, approaching pairs */
                const double mu = h * ur / (r2 + eta2);
                pij += -alpha * c * mu / (0.5 * (rhoi + rhoj));
              }
              const double s = -mass * pij * f;
              axi += s * rx, ayi += s * ry, azi += s * rz;
            }
          }
      p.ax[i] = axi, p.ay[i] = ayi, p.az[i] = azi + g, p.drho[i] = dr;
    }

    /* 3. symplectic Euler, the tank's faces as mirrors */
#pragma omp parallel for schedule(static)
    for (size_t i = 0; i < n; ++i) {
      p.vx[i] += dt * p.ax[i], p.vy[i] += dt * p.ay[i], p.vz[i] += dt * p.az[i];
      p.rho[i] += dt * p.drho[i];
      p.x[i] += dt * p.vx[i], p.y[i] += dt * p.vy[i], p.z[i] += dt * p.vz[i];
      if (p.x[i] < 0.0) p.x[i] = 0.0, p.vx[i] = -p.vx[i];
      if (p.x[i] > lx) p.x[i] = lx, p.vx[i] = -p.vx[i];
      if (p.y[i] < 0.0) p.y[i] = 0.0, p.vy[i] = -p.vy[i];
      if (p.y[i] > ly) p.y[i] = ly, p.vy[i] = -p.vy[i];
      if (p.z[i] < 0.0) p.z[i] = 0.0, p.vz[i] = -p.vz[i];
      if (p.z[i] > lz) p.z[i] = lz, p.vz[i] = -p.vz[i];
    }
  }
  const double wall = omp_get_wtime() - t0;
  double rho_sum = 0.0;
  for (size_t i = 0; i < n; ++i) rho_sum += p.rho[i];
  const int threads = omp_get_max_threads();
  printf("{\"program\": \"yardstick_wcsph\", \"particles\": %zu, \"steps\": %d, \"threads\": %d, "
         "\"wall_s\": %.6g, \"particle_steps_per_s\": %.6g, \"per_thread\": %.6g, "
         "\"mean_rho\": %.10g}\n",
         n, steps, threads, wall, n * (double)steps / wall, n * (double)steps / wall / threads,
         rho_sum / n);
  return 0;
}
