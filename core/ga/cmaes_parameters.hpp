#pragma once
// The strategy parameters of CMA-ES for a dimension n and a population lambda: recombination
// weights (negative ones for the active covariance update), learning rates and damping,
// as in Table 1 of Hansen, "The CMA Evolution Strategy: A Tutorial" (arXiv:1604.00772, 2016).

#include <cstddef>
#include <vector>

namespace gac::ga {

struct CmaesParameters {
  std::size_t dimension = 0;   // n
  std::size_t population = 0;  // lambda
  std::size_t parents = 0;     // mu = floor(lambda / 2): the samples with positive weights
  std::vector<double> weights; // lambda of them, best first: mu positive (sum 1), the rest <= 0
  double mu_eff = 0;           // variance-effective selection mass of the positive weights
  double c_sigma = 0;          // cumulation for the step-size path
  double d_sigma = 0;          // step-size damping
  double c_c = 0;              // cumulation for the rank-one path
  double c_1 = 0;              // rank-one learning rate
  double c_mu = 0;             // rank-mu learning rate
  double chi_n = 0;            // E||N(0, I)||
  int eigen_interval = 1;      // generations between eigendecompositions of C
};

/// lambda's default for n genes: 4 + floor(3 ln n) (4 for n = 1).
std::size_t defaultCmaesPopulation(std::size_t dimension);

/// The tutorial's default parameters for n = dimension >= 1 and lambda = population >= 2.
CmaesParameters cmaesParameters(std::size_t dimension, std::size_t population);

}  // namespace gac::ga
