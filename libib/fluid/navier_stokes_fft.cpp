#include "fluid/navier_stokes_fft.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ib {

namespace {

// Periodic neighbours of the row (j, k): linear index bases of the rows j +- 1 and k +- 1.
struct RowNeighbours {
  Index row, yp, ym, zp, zm;
};

RowNeighbours row_neighbours(const Grid& g, int j, int k) {
  const int ny = g.n[1], nz = g.n[2];
  const int jp = j + 1 == ny ? 0 : j + 1, jm = j == 0 ? ny - 1 : j - 1;
  const int kp = k + 1 == nz ? 0 : k + 1, km = k == 0 ? nz - 1 : k - 1;
  return {g.index(0, j, k), g.index(0, jp, k), g.index(0, jm, k), g.index(0, j, kp), g.index(0, j, km)};
}

// Calls body(rows) for every (j, k) row of the grid, the rows split between the threads.
template <class F>
void for_each_row(const Grid& g, ThreadPool& pool, F&& body) {
  const Index rows = Index(g.n[1]) * g.n[2];
  pool.parallel_for(rows, [&](Index begin, Index end, int) {
    for (Index r = begin; r < end; ++r) body(row_neighbours(g, int(r % g.n[1]), int(r / g.n[1])));
  });
}

}  // namespace

NavierStokesFft::NavierStokesFft(const Grid& grid, const FluidParams& params, ThreadPool& pool,
                                 FftPlanning planning, const std::string& wisdom_path)
    : params_(params), pool_(pool), fft_(grid, pool, planning, wisdom_path),
      range_(fft_.spectral_range()), rhs_(grid) {
  for (int d = 0; d < 3; ++d) {
    const int n = grid.n[std::size_t(d)];
    const double h = grid.h(d);
    auto& s = s_[std::size_t(d)];
    auto& lam = lambda_[std::size_t(d)];
    for (int m = range_.begin[std::size_t(d)]; m < range_.end[std::size_t(d)]; ++m) {
      const double theta = 2.0 * std::numbers::pi * m / n;
      s.push_back(std::sin(theta) / h);
      const double half = std::sin(0.5 * theta);
      lam.push_back(-4.0 * half * half / (h * h));
    }
  }
  for (auto& c : spectral_) c = fft_.make_spectral();
}

template <class Factor>
void NavierStokesFft::project_spectral(Factor factor) {
  const auto [nx, ny, nz] = range_.n;
  Complex* r0 = spectral_[0].data();
  Complex* r1 = spectral_[1].data();
  Complex* r2 = spectral_[2].data();
  pool_.parallel_for(Index(ny) * nz, [&](Index begin, Index end, int) {
    for (Index row = begin; row < end; ++row) {
      const int j = int(row % ny), k = int(row / ny);
      const double sy = s_[1][std::size_t(j)], sz = s_[2][std::size_t(k)];
      const double lyz = lambda_[1][std::size_t(j)] + lambda_[2][std::size_t(k)];
      const Index base = row * nx;
      for (int i = 0; i < nx; ++i) {
        const double sx = s_[0][std::size_t(i)];
        const double s2 = sx * sx + sy * sy + sz * sz;
        const double f = factor(lambda_[0][std::size_t(i)] + lyz);
        const Index c = base + i;
        if (s2 > 0.0) {
          const Complex q = (sx * r0[c] + sy * r1[c] + sz * r2[c]) / s2;
          r0[c] = f * (r0[c] - sx * q);
          r1[c] = f * (r1[c] - sy * q);
          r2[c] = f * (r2[c] - sz * q);
        } else {
          r0[c] *= f;
          r1[c] *= f;
          r2[c] *= f;
        }
      }
    }
  });
}

namespace {

// The skew-symmetric convective flux of one direction d into component a over n nodes of a
// row: o += q [u_d (a_p - a_m) + d_p a_p - d_m a_m], with a_p / a_m (d_p / d_m) the values
// of u_a (u_d) at the +d / -d neighbours. Plain contiguous loops: they vectorise. With
// Assign the flux is stored (the row's first direction: no zero fill).
template <bool Assign = false>
void add_convective_flux(double* o, const double* dc, const double* dp, const double* dm,
                         const double* ap, const double* am, double q, int n) {
  for (int i = 0; i < n; ++i) {
    const double flux = q * (dc[i] * (ap[i] - am[i]) + dp[i] * ap[i] - dm[i] * am[i]);
    o[i] = Assign ? flux : o[i] + flux;
  }
}

// N(u) on the row r of all three components: o[a] points at the row of component a.
void convection_row(const Grid& g, const VectorField& u, const RowNeighbours& r, double* const (&o)[3]) {
  const int nx = g.n[0];
  const double q[3] = {0.25 / g.h(0), 0.25 / g.h(1), 0.25 / g.h(2)};
  const Index plus[3] = {0, r.yp, r.zp}, minus[3] = {0, r.ym, r.zm};
  const double* ux = u[0].data() + r.row;
  for (int a = 0; a < 3; ++a) {
    const double* ua = u[a].data();
    double* oa = o[a];
    // y (stored) and z (added): the neighbour rows
    const double *uy = u[1].data(), *uz = u[2].data();
    add_convective_flux<true>(oa, uy + r.row, uy + plus[1], uy + minus[1], ua + plus[1], ua + minus[1], q[1], nx);
    add_convective_flux(oa, uz + r.row, uz + plus[2], uz + minus[2], ua + plus[2], ua + minus[2], q[2], nx);
    // x: interior nodes shifted by one, the two end nodes wrapped
    const double* ar = ua + r.row;
    add_convective_flux(oa + 1, ux + 1, ux + 2, ux, ar + 2, ar, q[0], nx - 2);
    for (int i : {0, nx - 1}) {
      const int ip = i + 1 == nx ? 0 : i + 1, im = i == 0 ? nx - 1 : i - 1;
      oa[i] += q[0] * (ux[i] * (ar[ip] - ar[im]) + ux[ip] * ar[ip] - ux[im] * ar[im]);
    }
  }
}

}  // namespace

void NavierStokesFft::convection(const VectorField& u, VectorField& N) {
  const Grid& g = grid();
  if (N.size() != g.size()) N = VectorField(g);
  for_each_row(g, pool_, [&](const RowNeighbours& r) {
    double* const o[3] = {N[0].data() + r.row, N[1].data() + r.row, N[2].data() + r.row};
    convection_row(g, u, r, o);
  });
}

void NavierStokesFft::advance(const VectorField& u, const VectorField& g, double dt,
                              VectorField& u_next) {
  build_rhs(u, &g, nullptr, nullptr, dt);
  finish_step(dt, u_next);
}

void NavierStokesFft::advance(const VectorField& u, const VectorField& g, const VectorField& N_prev,
                              VectorField& N, double dt, VectorField& u_next) {
  build_rhs(u, &g, &N_prev, &N, dt);
  finish_step(dt, u_next);
}

VectorField& NavierStokesFft::begin_step(const VectorField& u, const VectorField* N_prev, VectorField* N,
                                         double dt) {
  build_rhs(u, nullptr, N_prev, N, dt);
  return rhs_;
}

void NavierStokesFft::build_rhs(const VectorField& u, const VectorField* g, const VectorField* N_prev,
                                VectorField* N, double dt) {
  const Grid& gr = grid();
  if (N && N->size() != gr.size()) *N = VectorField(gr);
  const double a = 0.5 * dt * params_.viscosity / params_.density;
  const int nx = gr.n[0];
  const double w[3] = {a / (gr.h(0) * gr.h(0)), a / (gr.h(1) * gr.h(1)), a / (gr.h(2) * gr.h(2))};
  const double centre = 1.0 - 2.0 * (w[0] + w[1] + w[2]);
  const bool first = N && N_prev->size() != gr.size();  // AB2's first step: N_prev := N(u)
  // rhs = (I + a L) u + dt g, with the 7-point L (contiguous loops along x, ends wrapped),
  // minus dt (3/2 N - 1/2 N_prev) when convecting: each row's N is made while its
  // neighbour rows are still in cache.
  for_each_row(gr, pool_, [&](const RowNeighbours& r) {
    if (N) {
      double* const o[3] = {(*N)[0].data() + r.row, (*N)[1].data() + r.row, (*N)[2].data() + r.row};
      convection_row(gr, u, r, o);
    }
    for (int d = 0; d < 3; ++d) {
      const double* U = u[d].data();
      const double* C = U + r.row;
      const double *Yp = U + r.yp, *Ym = U + r.ym, *Zp = U + r.zp, *Zm = U + r.zm;
      double* R = rhs_[d].data() + r.row;
      for (int i = 1; i < nx - 1; ++i)
        R[i] = centre * C[i] + w[0] * (C[i + 1] + C[i - 1]) + w[1] * (Yp[i] + Ym[i]) + w[2] * (Zp[i] + Zm[i]);
      for (int i : {0, nx - 1}) {
        const int ip = i + 1 == nx ? 0 : i + 1, im = i == 0 ? nx - 1 : i - 1;
        R[i] = centre * C[i] + w[0] * (C[ip] + C[im]) + w[1] * (Yp[i] + Ym[i]) + w[2] * (Zp[i] + Zm[i]);
      }
      if (g) {
        const double* G = (*g)[d].data() + r.row;
        for (int i = 0; i < nx; ++i) R[i] += dt * G[i];
      }
      if (N) {
        const double* Nn = (*N)[d].data() + r.row;
        const double* Np = (first ? *N : *N_prev)[d].data() + r.row;
        for (int i = 0; i < nx; ++i) R[i] -= dt * (1.5 * Nn[i] - 0.5 * Np[i]);
      }
    }
  });
}

void NavierStokesFft::finish_step(double dt, VectorField& u_next) {
  const Grid& gr = grid();
  const double a = 0.5 * dt * params_.viscosity / params_.density;
  fft_.forward(rhs_, spectral_);
  const double inv_n = 1.0 / double(gr.size());
  project_spectral([&](double lambda) { return inv_n / (1.0 - a * lambda); });
  if (u_next.size() != gr.size()) u_next = VectorField(gr);
  fft_.inverse(spectral_, u_next, false);
}

void NavierStokesFft::add_forced_response(const VectorField& g, double dt, VectorField& u) {
  const Grid& gr = grid();
  const double a = 0.5 * dt * params_.viscosity / params_.density;
  fft_.forward(g, spectral_);
  const double scale = dt / double(gr.size());
  project_spectral([&](double lambda) { return scale / (1.0 - a * lambda); });
  fft_.inverse(spectral_, rhs_, false);
  pool_.parallel_for(gr.size(), [&](Index begin, Index end, int) {
    for (int d = 0; d < 3; ++d) {
      double* o = u[d].data();
      const double* r = rhs_[d].data();
      for (Index c = begin; c < end; ++c) o[c] += r[c];
    }
  });
}

void NavierStokesFft::viscous_inverse(VectorField& g, double dt) {
  const Grid& gr = grid();
  const double a = 0.5 * dt * params_.viscosity / params_.density;
  const double inv_n = 1.0 / double(gr.size());
  fft_.forward(g, spectral_);
  const auto [nx, ny, nz] = range_.n;
  pool_.parallel_for(Index(ny) * nz, [&](Index begin, Index end, int) {
    for (Index row = begin; row < end; ++row) {
      const double lyz = lambda_[1][std::size_t(row % ny)] + lambda_[2][std::size_t(row / ny)];
      for (int i = 0; i < nx; ++i) {
        const double f = inv_n / (1.0 - a * (lambda_[0][std::size_t(i)] + lyz));
        for (auto& c : spectral_) c[std::size_t(row * nx + i)] *= f;
      }
    }
  });
  fft_.inverse(spectral_, g, false);
}

void NavierStokesFft::project(VectorField& u) {
  fft_.forward(u, spectral_);
  const double inv_n = 1.0 / double(grid().size());
  project_spectral([&](double) { return inv_n; });
  fft_.inverse(spectral_, u, false);
}

void NavierStokesFft::pressure(const VectorField& g, ScalarField& p) {
  fft_.forward(g, spectral_);
  const auto [nx, ny, nz] = range_.n;
  const double scale = params_.density / double(grid().size());
  Complex* out = spectral_[0].data();
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const Index c = i + Index(nx) * (j + Index(ny) * k);
        const double sx = s_[0][std::size_t(i)], sy = s_[1][std::size_t(j)], sz = s_[2][std::size_t(k)];
        const double s2 = sx * sx + sy * sy + sz * sz;
        // D.G p = D.g:  -|s|^2 p = i s.g
        out[c] = s2 > 0.0 ? Complex(0.0, -scale / s2) *
                                (sx * spectral_[0][std::size_t(c)] + sy * spectral_[1][std::size_t(c)] +
                                 sz * spectral_[2][std::size_t(c)])
                          : Complex(0.0);
      }
  if (p.size() != grid().size()) p = ScalarField(grid());
  fft_.inverse(spectral_[0], p, false);
}

}  // namespace ib
