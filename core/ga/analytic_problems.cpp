#include "core/ga/analytic_problems.hpp"

#include <cmath>
#include <numbers>

namespace gac::ga {

namespace {

class AnalyticContext : public ProblemContext {
 public:
  explicit AnalyticContext(AnalyticProblem::Function function) : function_(function) {}
  FitnessResult evaluate(std::span<const double> genome) override {
    return FitnessResult{function_(genome), {}};
  }

 private:
  AnalyticProblem::Function function_;
};

}  // namespace

double analyticCoordinate(double gene) { return 10.24 * gene - 5.12; }

double sphereFunction(std::span<const double> genome) {
  double sum = 0.0;
  for (double gene : genome) {
    const double x = analyticCoordinate(gene);
    sum += x * x;
  }
  return sum;
}

double rastriginFunction(std::span<const double> genome) {
  double sum = 10.0 * static_cast<double>(genome.size());
  for (double gene : genome) {
    const double x = analyticCoordinate(gene);
    sum += x * x - 10.0 * std::cos(2.0 * std::numbers::pi * x);
  }
  return sum;
}

double ellipsoidFunction(std::span<const double> genome) {
  const std::size_t n = genome.size();
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = analyticCoordinate(genome[i]);
    const double exponent = n > 1 ? 6.0 * static_cast<double>(i) / static_cast<double>(n - 1) : 0.0;
    sum += std::pow(10.0, exponent) * x * x;
  }
  return sum;
}

double rosenbrockFunction(std::span<const double> genome) {
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < genome.size(); ++i) {
    const double x = analyticCoordinate(genome[i]);
    const double next = analyticCoordinate(genome[i + 1]);
    sum += 100.0 * (next - x * x) * (next - x * x) + (1.0 - x) * (1.0 - x);
  }
  return sum;
}

AnalyticProblemFunction analyticFunction(std::string_view name) {
  if (name == "sphere") return sphereFunction;
  if (name == "rastrigin") return rastriginFunction;
  if (name == "ellipsoid") return ellipsoidFunction;
  if (name == "rosenbrock") return rosenbrockFunction;
  return nullptr;
}

std::unique_ptr<ProblemContext> AnalyticProblem::makeContext() const {
  return std::make_unique<AnalyticContext>(function_);
}

}  // namespace gac::ga
