#pragma once
// Cheap analytic minimisation problems for testing and benchmarking the GA. Genes map to
// x = 10.24 g - 5.12 (so x in [-5.12, 5.12]); the minimum is f = 0 at x = 0 (g = 0.5).

#include <cstddef>
#include <memory>
#include <span>

#include "core/ga/problem.hpp"

namespace gac::ga {

/// x of a gene: 10.24 g - 5.12.
double analyticCoordinate(double gene);

/// Sphere: f = sum x^2.
double sphereFunction(std::span<const double> genome);
/// Rastrigin: f = 10 n + sum (x^2 - 10 cos 2 pi x).
double rastriginFunction(std::span<const double> genome);

/// A problem whose fitness is a plain function of the genome.
class AnalyticProblem : public Problem {
 public:
  using Function = double (*)(std::span<const double>);
  AnalyticProblem(Function function, std::size_t dimension)
      : function_(function), dimension_(dimension) {}
  std::size_t dimension() const override { return dimension_; }
  std::unique_ptr<ProblemContext> makeContext() const override;

 private:
  Function function_;
  std::size_t dimension_;
};

}  // namespace gac::ga
