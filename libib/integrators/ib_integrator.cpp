#include "integrators/ib_integrator.hpp"

#include "coupling/delta_weights.hpp"
#include "coupling/spread_interpolate.hpp"
#include "fluid/navier_stokes_fft.hpp"
#include "grid/thread_pool.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace ib {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Adds the seconds of its lifetime to a PhaseTimes entry.
class PhaseTimer {
 public:
  explicit PhaseTimer(double& sink) : sink_(sink), start_(Clock::now()) {}
  ~PhaseTimer() { sink_ += seconds_since(start_); }
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;

 private:
  double& sink_;
  Clock::time_point start_;
};

}  // namespace

IbState make_state(const Grid& grid, Eigen::Matrix3Xd X) {
  IbState s;
  s.X = std::move(X);
  s.u = VectorField(grid);
  return s;
}

struct IbIntegrator::Impl {
  Grid grid;
  IbParams params;
  std::vector<const ForceModel*> forces;
  ThreadPool pool;
  NavierStokesFft fluid;
  BodyForce body_force;
  PhaseTimes times;

  // Moving / fixed split (moving.empty() && fixed.empty(): every point moves, no gathers).
  std::vector<Index> moving, fixed;
  Index split_points = -1;  // #points the split was built for
  DeltaWeights w_fixed;
  bool have_fixed_weights = false;

  // Work arrays, kept between steps so that a step allocates nothing.
  DeltaWeights w_moving;
  Eigen::Matrix3Xd X_half, U, F, X_gather, F_gather;
  VectorField f, N, u_next;
  std::vector<VectorField> spread_scratch;

  Impl(const Grid& g, const IbParams& p, std::vector<const ForceModel*> fm, const std::string& wisdom)
      : grid(g), params(p), forces(std::move(fm)), pool(p.threads),
        fluid(g, FluidParams{p.density, p.viscosity, p.convection}, pool, p.fft_planning, wisdom),
        f(g), u_next(g) {
    if (!(p.density > 0.0)) throw std::invalid_argument(fmt::format("IbParams: density must be > 0, got {}", p.density));
    if (!(p.viscosity >= 0.0)) throw std::invalid_argument(fmt::format("IbParams: viscosity must be >= 0, got {}", p.viscosity));
  }

  bool all_move() const { return fixed.empty(); }

  void prepare_split(const Eigen::Matrix3Xd& X) {
    if (split_points == X.cols()) return;
    split_points = X.cols();
    std::vector<char> is_fixed(std::size_t(X.cols()), 0);
    for (Index id : params.fixed_points) {
      if (id < 0 || id >= X.cols())
        throw std::invalid_argument(fmt::format("IbParams: fixed point {} out of range [0, {})", id, X.cols()));
      is_fixed[std::size_t(id)] = 1;
    }
    moving.clear();
    fixed.clear();
    for (Index p = 0; p < X.cols(); ++p) (is_fixed[std::size_t(p)] ? fixed : moving).push_back(p);
    have_fixed_weights = false;
  }

  static void gather(const Eigen::Matrix3Xd& A, const std::vector<Index>& ids, Eigen::Matrix3Xd& out) {
    out.resize(3, Index(ids.size()));
    for (std::size_t q = 0; q < ids.size(); ++q) out.col(Index(q)) = A.col(ids[q]);
  }

  // Weights of the moving points of X.
  void moving_weights(const Eigen::Matrix3Xd& X, DeltaWeights& w) {
    PhaseTimer timer(times.weights);
    if (all_move()) {
      compute_weights(grid, params.kernel, X, pool, w);
    } else {
      gather(X, moving, X_gather);
      compute_weights(grid, params.kernel, X_gather, pool, w);
    }
  }

  void ensure_fixed_weights(const Eigen::Matrix3Xd& X) {
    if (all_move() || have_fixed_weights) return;
    PhaseTimer timer(times.weights);
    gather(X, fixed, X_gather);
    compute_weights(grid, params.kernel, X_gather, pool, w_fixed);
    have_fixed_weights = true;
  }

  // U = J u at the moving points (3 x #moving).
  void interpolate_moving(const VectorField& u, const DeltaWeights& w, Eigen::Matrix3Xd& out) {
    PhaseTimer timer(times.interpolate);
    ib::interpolate(w, u, pool, out);
  }

  // X_out = X + c U on the moving points (fixed points keep X).
  void move(const Eigen::Matrix3Xd& X, double c, const Eigen::Matrix3Xd& Um, Eigen::Matrix3Xd& X_out) {
    if (all_move()) {
      X_out = X + c * Um;
      return;
    }
    X_out = X;
    for (std::size_t q = 0; q < moving.size(); ++q) X_out.col(moving[q]) += c * Um.col(Index(q));
  }

  // F = the sum of the force models at (X, t).
  void total_force(const Eigen::Matrix3Xd& X, double t) {
    PhaseTimer timer(times.forces);
    F.setZero(3, X.cols());
    for (const ForceModel* model : forces) model->add_forces(X, t, F);
  }

  // f = S F / rho over moving and fixed points, + body force / rho.
  void spread_force(const DeltaWeights& w_move, double t, const VectorField& u) {
    {
      PhaseTimer timer(times.spread);
      f.fill(0.0);
      const double inv_rho = 1.0 / params.density;
      if (all_move()) {
        F_gather = F * inv_rho;
        spread(w_move, F_gather, grid, pool, f, spread_scratch);
      } else {
        gather(F, moving, F_gather);
        F_gather *= inv_rho;
        spread(w_move, F_gather, grid, pool, f, spread_scratch);
        gather(F, fixed, F_gather);
        F_gather *= inv_rho;
        spread(w_fixed, F_gather, grid, pool, f, spread_scratch);
      }
    }
    if (body_force) {
      VectorField& body = u_next;  // free at this point of the step
      body.fill(0.0);
      body_force(t, u, body);
      const double inv_rho = 1.0 / params.density;
      for (int d = 0; d < 3; ++d)
        for (Index c = 0; c < grid.size(); ++c) f[d][c] += inv_rho * body[d][c];
    }
  }

  // f <- f - (3/2 N^n - 1/2 N^{n-1}) with N^n = N(u) (stored in N); first step: N^{-1} = N^n.
  void subtract_convection(const VectorField& u, const VectorField& N_prev) {
    fluid.convection(u, N);
    const bool first = N_prev.size() != grid.size();
    const VectorField& Nm = first ? N : N_prev;
    pool.parallel_for(grid.size(), [&](Index begin, Index end, int) {
      for (int d = 0; d < 3; ++d) {
        double* g = f[d].data();
        const double* a = N[d].data();
        const double* b = Nm[d].data();
        for (Index c = begin; c < end; ++c) g[c] -= 1.5 * a[c] - 0.5 * b[c];
      }
    });
  }
};

IbIntegrator::IbIntegrator(const Grid& grid, const IbParams& params,
                           std::vector<const ForceModel*> forces, const std::string& wisdom_path)
    : impl_(std::make_unique<Impl>(grid, params, std::move(forces), wisdom_path)) {}

IbIntegrator::~IbIntegrator() = default;

void IbIntegrator::step(IbState& s, double dt) {
  Impl& m = *impl_;
  const auto start = Clock::now();
  const double fft_before = m.fluid.fft_seconds();
  const double t_half = s.t + 0.5 * dt;
  m.prepare_split(s.X);
  m.ensure_fixed_weights(s.X);

  // U^n = J(X^n) u^n (or U^{n-1/2});  X^{n+1/2} = X^n + dt/2 U^n
  const bool extrapolate = m.params.predictor == Predictor::extrapolate &&
                           s.velocity_prev.cols() == Index(m.all_move() ? s.X.cols() : Index(m.moving.size()));
  if (extrapolate) {
    m.U = s.velocity_prev;
  } else {
    m.moving_weights(s.X, m.w_moving);
    m.interpolate_moving(s.u, m.w_moving, m.U);
  }
  m.move(s.X, 0.5 * dt, m.U, m.X_half);

  // F^{n+1/2} = F(X^{n+1/2}, t^{n+1/2});  f^{n+1/2} / rho = S(X^{n+1/2}) F / rho (+ body force)
  m.total_force(m.X_half, t_half);
  m.moving_weights(m.X_half, m.w_moving);
  m.spread_force(m.w_moving, t_half, s.u);

  // g = f / rho - (3/2 N(u^n) - 1/2 N(u^{n-1}));  u^{n+1} = P (I - aL)^{-1} [(I + aL) u^n + dt g]
  if (m.params.convection) m.subtract_convection(s.u, s.convection_prev);
  m.fluid.advance(s.u, m.f, dt, m.u_next);

  // X^{n+1} = X^n + dt J(X^{n+1/2}) (u^n + u^{n+1}) / 2
  std::swap(s.u, m.u_next);  // s.u = u^{n+1}, u_next = u^n
  for (int d = 0; d < 3; ++d) {
    double* a = m.u_next[d].data();
    const double* b = s.u[d].data();
    for (Index c = 0; c < m.grid.size(); ++c) a[c] = 0.5 * (a[c] + b[c]);
  }
  m.interpolate_moving(m.u_next, m.w_moving, m.U);
  m.move(s.X, dt, m.U, m.X_half);
  std::swap(s.X, m.X_half);

  if (m.params.predictor == Predictor::extrapolate) s.velocity_prev = m.U;
  if (m.params.convection) std::swap(s.convection_prev, m.N);
  s.t += dt;
  ++s.step;

  m.times.fft += m.fluid.fft_seconds() - fft_before;
  m.times.total += seconds_since(start);
  ++m.times.steps;
  const PhaseTimes& T = m.times;
  m.times.rest = T.total - T.fft - T.spread - T.interpolate - T.weights - T.forces;
}

ScalarField IbIntegrator::pressure(const IbState& s) {
  Impl& m = *impl_;
  m.prepare_split(s.X);
  m.ensure_fixed_weights(s.X);
  m.total_force(s.X, s.t);
  m.moving_weights(s.X, m.w_moving);
  m.spread_force(m.w_moving, s.t, s.u);
  if (m.params.convection) {
    m.fluid.convection(s.u, m.N);
    for (int d = 0; d < 3; ++d)
      for (Index c = 0; c < m.grid.size(); ++c) m.f[d][c] -= m.N[d][c];
  }
  ScalarField p(m.grid);
  m.fluid.pressure(m.f, p);
  return p;
}

Eigen::VectorXd IbIntegrator::interpolate(const ScalarField& field, const Eigen::Matrix3Xd& at) {
  DeltaWeights w;
  compute_weights(impl_->grid, impl_->params.kernel, at, impl_->pool, w);
  Eigen::VectorXd out;
  ib::interpolate(w, field, impl_->pool, out);
  return out;
}

Eigen::Matrix3Xd IbIntegrator::interpolate(const VectorField& field, const Eigen::Matrix3Xd& at) {
  DeltaWeights w;
  compute_weights(impl_->grid, impl_->params.kernel, at, impl_->pool, w);
  Eigen::Matrix3Xd out;
  ib::interpolate(w, field, impl_->pool, out);
  return out;
}

double IbIntegrator::kinetic_energy(const IbState& s) const {
  double sum = 0.0;
  for (int d = 0; d < 3; ++d)
    for (Index c = 0; c < s.u.size(); ++c) sum += s.u[d][c] * s.u[d][c];
  return 0.5 * impl_->params.density * sum * impl_->grid.cell_volume();
}

double IbIntegrator::max_speed(const IbState& s) const {
  double m2 = 0.0;
  for (Index c = 0; c < s.u.size(); ++c)
    m2 = std::max(m2, s.u[0][c] * s.u[0][c] + s.u[1][c] * s.u[1][c] + s.u[2][c] * s.u[2][c]);
  return std::sqrt(m2);
}

double IbIntegrator::elastic_energy(const IbState& s) const {
  double e = 0.0;
  for (const ForceModel* model : impl_->forces) e += model->energy(s.X, s.t);
  return e;
}

void IbIntegrator::set_body_force(BodyForce body_force) { impl_->body_force = std::move(body_force); }
const Grid& IbIntegrator::grid() const { return impl_->grid; }
const IbParams& IbIntegrator::params() const { return impl_->params; }
const PhaseTimes& IbIntegrator::timings() const { return impl_->times; }
void IbIntegrator::reset_timings() { impl_->times = PhaseTimes{}; }

}  // namespace ib
