#pragma once
// Cheap analytic minimisation problems for testing and benchmarking the optimisers. Genes map
// to x = 10.24 g - 5.12 (so x in [-5.12, 5.12]); the minimum is f = 0, at x = 0 (g = 0.5)
// except for Rosenbrock's (x = 1, g = 0.59765625).

#include <cstddef>
#include <memory>
#include <span>
#include <string_view>

#include "core/ga/problem.hpp"

namespace gac::ga {

using AnalyticProblemFunction = double (*)(std::span<const double>);

/// x of a gene: 10.24 g - 5.12.
double analyticCoordinate(double gene);

/// Sphere: f = sum x^2.
double sphereFunction(std::span<const double> genome);
/// Rastrigin: f = 10 n + sum (x^2 - 10 cos 2 pi x).
double rastriginFunction(std::span<const double> genome);
/// Ellipsoid: f = sum 10^(6 i / (n - 1)) x_i^2, i = 0..n-1 (condition number 10^6).
double ellipsoidFunction(std::span<const double> genome);
/// Rosenbrock: f = sum_{i < n-1} 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2.
double rosenbrockFunction(std::span<const double> genome);

/// The function of a problem name (sphere, rastrigin, ellipsoid, rosenbrock); null if unknown.
AnalyticProblemFunction analyticFunction(std::string_view name);

/// A problem whose fitness is a plain function of the genome.
class AnalyticProblem : public Problem {
 public:
  using Function = AnalyticProblemFunction;
  AnalyticProblem(Function function, std::size_t dimension)
      : function_(function), dimension_(dimension) {}
  std::size_t dimension() const override { return dimension_; }
  std::unique_ptr<ProblemContext> makeContext() const override;

 private:
  Function function_;
  std::size_t dimension_;
};

}  // namespace gac::ga
