#include "core/ga/cmaes_parameters.hpp"

#include <algorithm>
#include <cmath>

namespace gac::ga {

std::size_t defaultCmaesPopulation(std::size_t dimension) {
  return 4 + static_cast<std::size_t>(std::floor(3.0 * std::log(static_cast<double>(std::max<std::size_t>(dimension, 1)))));
}

CmaesParameters cmaesParameters(std::size_t dimension, std::size_t population) {
  CmaesParameters p;
  const double n = static_cast<double>(dimension);
  const std::size_t lambda = population;
  p.dimension = dimension;
  p.population = lambda;
  p.parents = lambda / 2;

  // Preliminary weights w'_i = ln((lambda + 1) / 2) - ln i, i = 1..lambda.
  std::vector<double> raw(lambda);
  for (std::size_t i = 0; i < lambda; ++i)
    raw[i] = std::log((static_cast<double>(lambda) + 1.0) / 2.0) - std::log(static_cast<double>(i + 1));
  double positive_sum = 0, positive_squares = 0, negative_sum = 0, negative_squares = 0;
  for (std::size_t i = 0; i < lambda; ++i) {
    if (i < p.parents) {
      positive_sum += raw[i];
      positive_squares += raw[i] * raw[i];
    } else if (raw[i] < 0) {
      negative_sum -= raw[i];
      negative_squares += raw[i] * raw[i];
    }
  }
  p.mu_eff = positive_sum * positive_sum / positive_squares;
  const double mu_eff_negative = negative_squares > 0 ? negative_sum * negative_sum / negative_squares : 0.0;

  p.c_sigma = (p.mu_eff + 2.0) / (n + p.mu_eff + 5.0);
  p.d_sigma = 1.0 + 2.0 * std::max(0.0, std::sqrt((p.mu_eff - 1.0) / (n + 1.0)) - 1.0) + p.c_sigma;
  p.c_c = (4.0 + p.mu_eff / n) / (n + 4.0 + 2.0 * p.mu_eff / n);
  p.c_1 = 2.0 / ((n + 1.3) * (n + 1.3) + p.mu_eff);
  p.c_mu = std::min(1.0 - p.c_1, 2.0 * (p.mu_eff - 2.0 + 1.0 / p.mu_eff) / ((n + 2.0) * (n + 2.0) + p.mu_eff));
  p.chi_n = std::sqrt(n) * (1.0 - 1.0 / (4.0 * n) + 1.0 / (21.0 * n * n));

  // Final weights: positive ones sum to 1; negative ones are scaled so that the covariance
  // stays positive definite (the tutorial's alpha_mu^-, alpha_mu_eff^-, alpha_posdef^-).
  double negative_scale = 1.0 + 2.0 * mu_eff_negative / (p.mu_eff + 2.0);
  if (p.c_mu > 0) {
    negative_scale = std::min(negative_scale, 1.0 + p.c_1 / p.c_mu);
    negative_scale = std::min(negative_scale, (1.0 - p.c_1 - p.c_mu) / (n * p.c_mu));
  }
  p.weights.resize(lambda);
  for (std::size_t i = 0; i < lambda; ++i) {
    if (i < p.parents) p.weights[i] = raw[i] / positive_sum;
    else if (raw[i] < 0) p.weights[i] = negative_scale * raw[i] / negative_sum;
    else p.weights[i] = 0.0;
  }
  // B and D follow C lazily: the decomposition costs O(n^3), the update O(lambda n^2).
  p.eigen_interval = std::max(1, static_cast<int>(std::floor(1.0 / (10.0 * n * (p.c_1 + p.c_mu)))));
  return p;
}

}  // namespace gac::ga
