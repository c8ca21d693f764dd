#include "integrators/ib_integrator.hpp"

#include "coupling/delta_weights.hpp"
#include "coupling/spread_interpolate.hpp"
#include "fluid/navier_stokes_fft.hpp"
#include "grid/field_ops.hpp"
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

// Above this many moving points per grid node the step forms the midpoint velocity on the
// grid (see Impl::mean_on_grid). Measured crossovers at 64x32x32 (bench_coupling
// BM_midpoint_velocity, 2026-12-20): 0.03 on one thread, 0.15-0.3 on two, where the grid
// pass scales worse than the point loop.
constexpr double mean_on_grid_points_per_node[2] = {0.03, 0.2};  // one thread, more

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
  // Direct forcing (IbParams::direct_forcing): r_q = (J S 1)_q of the fixed points [1/m^3],
  // computed with their weights, and their last no-slip forces F_q [N] (for pressure()).
  Eigen::VectorXd fixed_overlap;
  double overlap_dt = 0.0;  // the dt fixed_overlap was computed for (0: none)
  Eigen::Matrix3Xd F_fixed, U_fixed;
  // Semi-implicit stiff springs (IbParams::stiff_springs; null: none), and the dt of the
  // last step, with which pressure() evaluates the forces the fluid was given.
  std::unique_ptr<StiffSpringStep> stiff;
  double last_dt = 0.0;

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

  // The midpoint velocity J (u^n + u^{n+1}) / 2 costs either a second interpolation per
  // point (interpolate_mean) or one pass over the grid (average_in_place) and a plain
  // interpolation; the grid pass wins above mean_on_grid_points_per_node moving points per
  // grid node (bench_coupling BM_midpoint_velocity, docs/benchmarks.md).
  bool mean_on_grid() const {
    const double moving_points = double(all_move() ? split_points : Index(moving.size()));
    return moving_points > mean_on_grid_points_per_node[pool.size() > 1] * double(grid.size());
  }
  bool holds_fixed() const { return params.direct_forcing && !fixed.empty(); }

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
    stiff.reset();
    if (!params.stiff_springs.empty()) stiff = std::make_unique<StiffSpringStep>(params.stiff_springs, is_fixed);
  }

  static void gather(const Eigen::Matrix3Xd& A, const std::vector<Index>& ids, Eigen::Matrix3Xd& out) {
    out.resize(3, Index(ids.size()));
    for (std::size_t q = 0; q < ids.size(); ++q) out.col(Index(q)) = A.col(ids[q]);
  }

  // The moving points of X: X itself when every point moves, else gathered into X_gather.
  const Eigen::Matrix3Xd& moving_points(const Eigen::Matrix3Xd& X) {
    if (all_move()) return X;
    gather(X, moving, X_gather);
    return X_gather;
  }

  // Weights of the moving points of X, with the spreading schedule.
  void moving_weights(const Eigen::Matrix3Xd& X, DeltaWeights& w) {
    PhaseTimer timer(times.weights);
    compute_weights(grid, params.kernel, moving_points(X), pool, w);
  }

  void ensure_fixed_weights(const Eigen::Matrix3Xd& X) {
    if (all_move() || have_fixed_weights) return;
    PhaseTimer timer(times.weights);
    gather(X, fixed, X_gather);
    compute_weights(grid, params.kernel, X_gather, pool, w_fixed);
    have_fixed_weights = true;
    overlap_dt = 0.0;
    if (params.direct_forcing) F_fixed.setZero(3, Index(fixed.size()));
  }

  // r = J (I - aL)^{-1} S 1 at the fixed points for the step dt: a unit force on every
  // fixed point, spread (the 1/(hx hy hz) included), diffused by the implicit viscosity of
  // one step and interpolated back. Why this gain: M = J P (I-aL)^{-1} S (the velocity
  // the forces F give at the fixed points, per dt/rho) is symmetric positive semidefinite
  // and, since the projector P <= I commutes with (I-aL)^{-1}, M <= J (I-aL)^{-1} S, whose
  // entries are >= 0 (the kernels and (I-aL)^{-1} are) and whose row sums are r. So the
  // eigenvalues of diag(r)^{-1} M lie in [0, 1] (Gershgorin), and the correction
  // slip <- (I - diag(r)^{-1} M) slip never amplifies it: stable for any dt and density
  // of fixed points. Recomputed only when dt changes. Uses f, free after the fluid step.
  void update_overlap(double dt) {
    if (dt == overlap_dt) return;
    f.fill(0.0);
    spread(w_fixed, Eigen::Matrix3Xd::Ones(3, Index(fixed.size())), grid, pool, f, spread_scratch);
    fluid.viscous_inverse(f, dt);
    Eigen::Matrix3Xd r;
    ib::interpolate(w_fixed, f, pool, r);
    fixed_overlap = r.row(0).transpose();
    overlap_dt = dt;
  }

  // Direct forcing on u_next = u^{n+1} (IbParams::direct_forcing): F_q = -(rho/dt) U_q / r_q
  // at the fixed points, and u_next += P (I - aL)^{-1} dt S F / rho, repeated
  // direct_forcing_iterations times (F_fixed: their sum).
  void hold_fixed_points(double dt) {
    const auto start = Clock::now();
    const double fft_before = fluid.fft_seconds();
    update_overlap(dt);
    const double rho = params.density;
    F_fixed.setZero(3, Index(fixed.size()));
    for (int it = 0; it < std::max(1, params.direct_forcing_iterations); ++it) {
      ib::interpolate(w_fixed, u_next, pool, U_fixed);
      for (Index q = 0; q < U_fixed.cols(); ++q) U_fixed.col(q) *= -rho / (dt * fixed_overlap[q]);
      F_fixed += U_fixed;
      f.fill(0.0);
      spread(w_fixed, U_fixed, grid, pool, f, spread_scratch, 1.0 / rho);
      fluid.add_forced_response(f, dt, u_next);
    }
    times.direct_forcing += seconds_since(start) - (fluid.fft_seconds() - fft_before);
  }

  // U = J(X) u at the moving points of X (3 x #moving), the weights made and used at once
  // (interpolate_at: they are needed for nothing else). Timed as interpolation.
  void interpolate_moving(const Eigen::Matrix3Xd& X, const VectorField& u, Eigen::Matrix3Xd& out) {
    PhaseTimer timer(times.interpolate);
    interpolate_at(grid, params.kernel, moving_points(X), u, pool, out);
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

  // F = the sum of the force models at (X, t), the stiff springs' points' share made
  // semi-implicit for the step dt (dt = 0: explicit).
  void total_force(const Eigen::Matrix3Xd& X, double t, double dt) {
    {
      PhaseTimer timer(times.forces);
      F.setZero(3, X.cols());
      for (const ForceModel* model : forces) model->add_forces(X, t, F);
    }
    if (stiff && dt > 0.0) {
      PhaseTimer timer(times.stiff_springs);
      stiff->apply(grid, params.kernel, pool, X, dt, params.density, F);
    }
  }

  // target += scale S F over moving and fixed points, + scale body force: scale = 1/rho gives
  // the acceleration field, dt/rho the step's forcing term added straight into the fluid's
  // right-hand side.
  void spread_force(VectorField& target, double scale, const DeltaWeights& w_move, double t, const VectorField& u) {
    {
      PhaseTimer timer(times.spread);
      if (all_move()) {
        spread(w_move, F, grid, pool, target, spread_scratch, scale);
      } else {
        gather(F, moving, F_gather);
        spread(w_move, F_gather, grid, pool, target, spread_scratch, scale);
        if (!holds_fixed()) {  // held points' model forces go to the ground (IbParams)
          gather(F, fixed, F_gather);
          spread(w_fixed, F_gather, grid, pool, target, spread_scratch, scale);
        }
      }
    }
    if (body_force) body_force(t, u, scale, target);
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

  // U^n = J(X^n) u^n (or U^{n-1/2}, or J(X^{n-1/2}) u^n);  X^{n+1/2} = X^n + dt/2 U^n.
  // The first step, and one whose stored velocity does not fit, interpolates.
  const Predictor predictor = m.params.predictor;
  const bool stored = predictor != Predictor::interpolate &&
                      s.velocity_prev.cols() == Index(m.all_move() ? s.X.cols() : Index(m.moving.size()));
  if (!stored) m.interpolate_moving(s.X, s.u, m.U);
  m.move(s.X, 0.5 * dt, stored ? s.velocity_prev : m.U, m.X_half);

  // F^{n+1/2} = F(X^{n+1/2}, t^{n+1/2});  g = S(X^{n+1/2}) F / rho (+ body force / rho)
  //   - (3/2 N(u^n) - 1/2 N(u^{n-1}));  u^{n+1} = P (I - aL)^{-1} [(I + aL) u^n + dt g],
  // with dt S F / rho spread straight into the fluid's right-hand side (no force field)
  m.total_force(m.X_half, t_half, dt);
  m.last_dt = dt;
  m.moving_weights(m.X_half, m.w_moving);
  VectorField& rhs = m.params.convection ? m.fluid.begin_step(s.u, &s.convection_prev, &m.N, dt)
                                         : m.fluid.begin_step(s.u, nullptr, nullptr, dt);
  m.spread_force(rhs, dt / m.params.density, m.w_moving, t_half, s.u);
  m.fluid.finish_step(dt, m.u_next);
  if (m.holds_fixed()) m.hold_fixed_points(dt);

  // X^{n+1} = X^n + dt J(X^{n+1/2}) (u^n + u^{n+1}) / 2
  std::swap(s.u, m.u_next);  // s.u = u^{n+1}, u_next = u^n (free after this)
  {
    PhaseTimer timer(m.times.interpolate);
    if (predictor == Predictor::previous_weights) {  // and J(X^{n+1/2}) u^{n+1} for the next step
      ib::interpolate_mean(m.w_moving, m.u_next, s.u, m.pool, m.U, &s.velocity_prev);
    } else if (m.mean_on_grid()) {
      average_in_place(m.u_next, s.u, m.pool);
      ib::interpolate(m.w_moving, m.u_next, m.pool, m.U);
    } else {
      ib::interpolate_mean(m.w_moving, m.u_next, s.u, m.pool, m.U);
    }
  }
  m.move(s.X, dt, m.U, m.X_half);
  std::swap(s.X, m.X_half);

  if (predictor == Predictor::extrapolate) std::swap(s.velocity_prev, m.U);  // m.U is scratch
  if (m.params.convection) std::swap(s.convection_prev, m.N);
  s.t += dt;
  ++s.step;

  m.times.fft += m.fluid.fft_seconds() - fft_before;
  m.times.total += seconds_since(start);
  ++m.times.steps;
  const PhaseTimes& T = m.times;
  m.times.rest = T.total - T.fft - T.spread - T.interpolate - T.weights - T.forces - T.direct_forcing - T.stiff_springs;
}

ScalarField IbIntegrator::pressure(const IbState& s) {
  Impl& m = *impl_;
  m.prepare_split(s.X);
  m.ensure_fixed_weights(s.X);
  m.total_force(s.X, s.t, m.last_dt);
  m.moving_weights(s.X, m.w_moving);
  m.f.fill(0.0);
  m.spread_force(m.f, 1.0 / m.params.density, m.w_moving, s.t, s.u);
  if (m.holds_fixed()) {  // the fixed points' last no-slip forces
    spread(m.w_fixed, m.F_fixed, m.grid, m.pool, m.f, m.spread_scratch, 1.0 / m.params.density);
  }
  if (m.params.convection) {
    m.fluid.convection(s.u, m.N);
    for (int d = 0; d < 3; ++d)
      for (Index c = 0; c < m.grid.size(); ++c) m.f[d][c] -= m.N[d][c];
  }
  ScalarField p(m.grid);
  m.fluid.pressure(m.f, p);
  return p;
}

double IbIntegrator::max_fixed_point_speed(const IbState& s) {
  Impl& m = *impl_;
  m.prepare_split(s.X);
  if (m.all_move()) return 0.0;
  m.ensure_fixed_weights(s.X);
  Eigen::Matrix3Xd U;
  ib::interpolate(m.w_fixed, s.u, m.pool, U);
  return U.colwise().norm().maxCoeff();
}

const Eigen::Matrix3Xd& IbIntegrator::fixed_point_forces() const { return impl_->F_fixed; }

Eigen::VectorXd IbIntegrator::interpolate(const ScalarField& field, const Eigen::Matrix3Xd& at) {
  Eigen::VectorXd out;
  interpolate_at(impl_->grid, impl_->params.kernel, at, field, impl_->pool, out);
  return out;
}

Eigen::Matrix3Xd IbIntegrator::interpolate(const VectorField& field, const Eigen::Matrix3Xd& at) {
  Eigen::Matrix3Xd out;
  interpolate_at(impl_->grid, impl_->params.kernel, at, field, impl_->pool, out);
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
