#include "core/ga/cmaes.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include <Eigen/Dense>

#include "core/util/random.hpp"

namespace gac::ga {

namespace {

using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Vector = Eigen::VectorXd;
using MatrixMap = Eigen::Map<Matrix>;
using ConstMatrixMap = Eigen::Map<const Matrix>;
using VectorMap = Eigen::Map<Vector>;
using ConstVectorMap = Eigen::Map<const Vector>;

ConstMatrixMap matrixOf(const std::vector<double>& values, std::size_t n) {
  return ConstMatrixMap(values.data(), static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
}
MatrixMap matrixOf(std::vector<double>& values, std::size_t n) {
  return MatrixMap(values.data(), static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
}
ConstVectorMap vectorOf(const std::vector<double>& values) {
  return ConstVectorMap(values.data(), static_cast<Eigen::Index>(values.size()));
}
VectorMap vectorOf(std::vector<double>& values) {
  return VectorMap(values.data(), static_cast<Eigen::Index>(values.size()));
}

constexpr double kTolFun = 1e-12;          // fitness range below which a restart has stalled
constexpr double kTolXFactor = 1e-12;      // times sigma0: spread below which it has stalled
constexpr double kMaxCondition = 1e14;     // of C

/// Orders sample indices best first: by fitness, NaN last, ties by index.
std::vector<std::size_t> ranking(std::span<const double> fitness) {
  std::vector<std::size_t> order(fitness.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (std::isnan(fitness[a])) return false;
    if (std::isnan(fitness[b])) return true;
    return fitness[a] < fitness[b];
  });
  return order;
}

}  // namespace

int cmaesStallWindow(std::size_t dimension, std::size_t population) {
  return 10 + static_cast<int>(std::ceil(30.0 * static_cast<double>(dimension) / static_cast<double>(population)));
}

double mirrorIntoUnitInterval(double x) {
  if (x >= 0.0 && x <= 1.0) return x;
  const double folded = x - 2.0 * std::floor(x / 2.0);  // in [0, 2)
  return folded <= 1.0 ? folded : 2.0 - folded;
}

Cmaes::Cmaes(std::size_t dimension, const CmaesSettings& settings, std::uint64_t seed)
    : dimension_(dimension), settings_(settings), seed_(seed) {}

void Cmaes::beginRestart(int restart, std::size_t population) {
  const std::size_t n = dimension_;
  parameters_ = cmaesParameters(n, population);
  state_.restart = restart;
  state_.population = population;
  state_.iteration = 0;
  state_.eigen_iteration = 0;
  state_.sigma = settings_.initial_step_size;
  RandomStream random(seed_, static_cast<std::uint64_t>(restart), 0, RandomPurpose::CmaesStart);
  state_.mean.resize(n);
  for (double& gene : state_.mean) gene = random.uniform01();
  state_.sigma_path.assign(n, 0.0);
  state_.rank_one_path.assign(n, 0.0);
  state_.covariance.assign(n * n, 0.0);
  state_.axes.assign(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) state_.covariance[i * n + i] = state_.axes[i * n + i] = 1.0;
  state_.axis_lengths.assign(n, 1.0);
  state_.recent_best.clear();
  state_.restart_best = std::numeric_limits<double>::infinity();
  state_.latest_spread = std::numeric_limits<double>::infinity();
  state_.stale_iterations = 0;
}

Diagnostics Cmaes::restore(const CmaesState& state) {
  Diagnostics diagnostics;
  const std::size_t n = dimension_;
  auto check = [&](bool condition, const std::string& message) {
    if (!condition) diagnostics.error({}, "the CMA-ES state " + message);
  };
  check(state.population >= 2, "needs a population of at least 2");
  check(state.restart >= 0 && state.iteration >= 0 && state.eigen_iteration >= 0 &&
            state.eigen_iteration <= state.iteration,
        "has negative or inconsistent counters");
  check(std::isfinite(state.sigma) && state.sigma > 0, "needs a positive step size");
  check(state.mean.size() == n && state.sigma_path.size() == n && state.rank_one_path.size() == n &&
            state.axis_lengths.size() == n,
        "needs vectors of " + std::to_string(n) + " genes");
  check(state.covariance.size() == n * n && state.axes.size() == n * n,
        "needs " + std::to_string(n) + " x " + std::to_string(n) + " matrices");
  check(std::all_of(state.mean.begin(), state.mean.end(), [](double g) { return g >= 0.0 && g <= 1.0; }),
        "has a mean outside [0,1]");
  check(state.best.genome.empty() || state.best.genome.size() == n, "has a best genome of the wrong length");
  if (diagnostics.hasErrors()) return diagnostics;
  parameters_ = cmaesParameters(n, state.population);
  state_ = state;
  return diagnostics;
}

std::vector<CmaesSample> Cmaes::ask(std::uint64_t generation, std::span<const std::vector<double>> injected) const {
  const std::size_t n = dimension_;
  const std::size_t lambda = state_.population;
  const ConstMatrixMap axes = matrixOf(state_.axes, n);
  const ConstVectorMap lengths = vectorOf(state_.axis_lengths);
  const ConstVectorMap mean = vectorOf(state_.mean);
  const double sigma = state_.sigma;
  const double cap = std::sqrt(static_cast<double>(n)) + 2.0 * static_cast<double>(n) / (static_cast<double>(n) + 2.0);

  // A repaired or injected point's step, its Mahalanobis length capped (tutorial, "injection").
  auto cappedStep = [&](CmaesSample& sample) {
    Vector step = (vectorOf(sample.point) - mean) / sigma;
    const double length = (axes.transpose() * step).cwiseQuotient(lengths).norm();
    if (length > cap) step *= cap / length;
    sample.step.assign(step.data(), step.data() + n);
  };

  const std::size_t injected_count = std::min(injected.size(), lambda);
  std::vector<CmaesSample> samples(lambda);
  std::vector<double> normal(n);
  for (std::size_t k = 0; k < lambda; ++k) {
    CmaesSample& sample = samples[k];
    sample.point.resize(n);
    if (k >= lambda - injected_count) {
      const std::vector<double>& genome = injected[k - (lambda - injected_count)];
      for (std::size_t i = 0; i < n; ++i)
        sample.point[i] = i < genome.size() && !std::isnan(genome[i]) ? std::clamp(genome[i], 0.0, 1.0) : 0.0;
      cappedStep(sample);
      continue;
    }
    RandomStream random(seed_, generation, k, RandomPurpose::CmaesSample);
    fillStandardNormal(random, normal);
    const Vector step = axes * lengths.cwiseProduct(vectorOf(normal));
    bool mirrored = false;
    for (std::size_t i = 0; i < n; ++i) {
      const double x = mean[static_cast<Eigen::Index>(i)] + sigma * step[static_cast<Eigen::Index>(i)];
      sample.point[i] = mirrorIntoUnitInterval(x);
      mirrored = mirrored || sample.point[i] != x;
    }
    if (mirrored) cappedStep(sample);
    else sample.step.assign(step.data(), step.data() + n);
  }
  return samples;
}

void Cmaes::tell(const std::vector<CmaesSample>& samples, std::span<const double> fitness) {
  const CmaesParameters& p = parameters_;
  const std::size_t n = dimension_;
  const double dn = static_cast<double>(n);
  const std::vector<std::size_t> order = ranking(fitness);
  MatrixMap covariance = matrixOf(state_.covariance, n);
  const ConstMatrixMap axes = matrixOf(std::as_const(state_.axes), n);
  const ConstVectorMap lengths = vectorOf(std::as_const(state_.axis_lengths));
  VectorMap mean = vectorOf(state_.mean);
  VectorMap sigma_path = vectorOf(state_.sigma_path);
  VectorMap rank_one_path = vectorOf(state_.rank_one_path);

  // C^-1/2 v = B D^-1 B^T v with the decomposition in use.
  auto whiten = [&](const Vector& v) -> Vector { return axes * (axes.transpose() * v).cwiseQuotient(lengths); };

  // Selected steps, best first, as columns.
  Matrix steps(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(order.size()));
  for (std::size_t r = 0; r < order.size(); ++r) steps.col(static_cast<Eigen::Index>(r)) = vectorOf(samples[order[r]].step);
  Vector weighted_step = Vector::Zero(static_cast<Eigen::Index>(n));
  for (std::size_t r = 0; r < p.parents; ++r) weighted_step += p.weights[r] * steps.col(static_cast<Eigen::Index>(r));

  // Mean: a convex combination of in-box points, kept in the box against rounding.
  mean += state_.sigma * weighted_step;
  for (double& gene : state_.mean) gene = std::clamp(gene, 0.0, 1.0);

  // Step-size path and the stall indicator h_sigma.
  sigma_path = (1.0 - p.c_sigma) * sigma_path + std::sqrt(p.c_sigma * (2.0 - p.c_sigma) * p.mu_eff) * whiten(weighted_step);
  state_.iteration += 1;
  const double sigma_path_length = sigma_path.norm();
  const double correction = std::sqrt(1.0 - std::pow(1.0 - p.c_sigma, 2.0 * state_.iteration));
  const bool h_sigma = sigma_path_length / correction < (1.4 + 2.0 / (dn + 1.0)) * p.chi_n;

  // Rank-one path and the covariance: rank-one + rank-mu with negative (active) weights.
  rank_one_path = (1.0 - p.c_c) * rank_one_path +
                  (h_sigma ? std::sqrt(p.c_c * (2.0 - p.c_c) * p.mu_eff) : 0.0) * weighted_step;
  const double lost_variance = h_sigma ? 0.0 : p.c_c * (2.0 - p.c_c);
  const double weight_sum = std::accumulate(p.weights.begin(), p.weights.end(), 0.0);
  Vector rank_mu_weights(static_cast<Eigen::Index>(order.size()));
  for (std::size_t r = 0; r < order.size(); ++r) {
    double weight = p.weights[r];
    if (weight < 0) {
      const double squared = whiten(steps.col(static_cast<Eigen::Index>(r))).squaredNorm();
      weight = squared > 0 ? weight * dn / squared : 0.0;
    }
    rank_mu_weights[static_cast<Eigen::Index>(r)] = weight;
  }
  covariance = (1.0 + p.c_1 * lost_variance - p.c_1 - p.c_mu * weight_sum) * covariance +
               p.c_1 * rank_one_path * rank_one_path.transpose() +
               p.c_mu * steps * rank_mu_weights.asDiagonal() * steps.transpose();

  // Cumulative step-size adaptation (the exponent capped at 1 against a blow-up).
  state_.sigma *= std::exp(std::min(1.0, p.c_sigma / p.d_sigma * (sigma_path_length / p.chi_n - 1.0)));

  if (state_.iteration - state_.eigen_iteration >= p.eigen_interval) decompose();

  // Stall bookkeeping.
  const double generation_best = fitness[order.front()];
  double low = generation_best, high = generation_best;
  for (double value : fitness) low = std::min(low, value), high = std::max(high, value);
  state_.latest_spread = std::isnan(high - low) ? std::numeric_limits<double>::infinity() : high - low;
  state_.recent_best.push_back(generation_best);
  const auto window = static_cast<std::size_t>(cmaesStallWindow(n, state_.population));
  if (state_.recent_best.size() > window)
    state_.recent_best.erase(state_.recent_best.begin(),
                             state_.recent_best.begin() + static_cast<std::ptrdiff_t>(state_.recent_best.size() - window));
  if (generation_best < state_.restart_best) {
    state_.restart_best = generation_best;
    state_.stale_iterations = 0;
  } else {
    state_.stale_iterations += 1;
  }
}

void Cmaes::decompose() {
  const std::size_t n = dimension_;
  MatrixMap covariance = matrixOf(state_.covariance, n);
  // Exactly symmetric (the updates keep it so up to rounding).
  const Matrix symmetric = 0.5 * (covariance + covariance.transpose());
  covariance = symmetric;
  const Eigen::SelfAdjointEigenSolver<Matrix> solver(symmetric);
  MatrixMap axes = matrixOf(state_.axes, n);
  axes = solver.eigenvectors();
  for (std::size_t i = 0; i < n; ++i) {
    const double eigenvalue = solver.eigenvalues()[static_cast<Eigen::Index>(i)];
    // A non-positive eigenvalue (rounding) gets a tiny length: ConditionCov then restarts.
    state_.axis_lengths[i] = eigenvalue > 0 ? std::sqrt(eigenvalue) : 1e-300;
  }
  state_.eigen_iteration = state_.iteration;
}

std::string Cmaes::stallReason() const {
  const std::size_t n = dimension_;
  const CmaesState& s = state_;
  if (!std::isfinite(s.sigma) ||
      !std::all_of(s.covariance.begin(), s.covariance.end(), [](double c) { return std::isfinite(c); }))
    return "numerical trouble (non-finite sigma or C)";
  const int window = cmaesStallWindow(n, s.population);
  if (s.iteration >= window && !s.recent_best.empty()) {
    const auto [low, high] = std::minmax_element(s.recent_best.begin(), s.recent_best.end());
    if (std::max(*high - *low, s.latest_spread) < kTolFun) return "tolfun";
  }
  bool spread_small = true;
  for (std::size_t i = 0; i < n; ++i)
    spread_small = spread_small && s.sigma * std::max(std::abs(s.rank_one_path[i]), std::sqrt(s.covariance[i * n + i])) <
                                       kTolXFactor * settings_.initial_step_size;
  if (spread_small) return "tolx";
  const std::size_t axis = static_cast<std::size_t>(s.iteration) % n;
  bool axis_moves = false;
  for (std::size_t i = 0; i < n; ++i)
    axis_moves = axis_moves || s.mean[i] + 0.1 * s.sigma * s.axis_lengths[axis] * s.axes[i * n + axis] != s.mean[i];
  if (!axis_moves) return "noeffectaxis";
  for (std::size_t i = 0; i < n; ++i)
    if (s.mean[i] + 0.2 * s.sigma * std::sqrt(s.covariance[i * n + i]) == s.mean[i]) return "noeffectcoord";
  const auto [shortest, longest] = std::minmax_element(s.axis_lengths.begin(), s.axis_lengths.end());
  if ((*longest / *shortest) * (*longest / *shortest) > kMaxCondition) return "conditioncov";
  if (s.stale_iterations >= window) return "no improvement for " + std::to_string(window) + " generations";
  return "";
}

}  // namespace gac::ga
