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

std::unique_ptr<ProblemContext> AnalyticProblem::makeContext() const {
  return std::make_unique<AnalyticContext>(function_);
}

}  // namespace gac::ga
