#pragma once
// What the genetic algorithm optimises: a minimisation problem over genomes in [0,1]^n.
// The algorithm knows nothing else about it (thesis 4.1, GAFitnessInterface).

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace gac::ga {

/// The valuation of one genome: lower fitness is better; terms are a problem-defined
/// breakdown of it (named by Problem::termNames()).
struct FitnessResult {
  double fitness = 0;
  std::vector<double> terms;
  friend bool operator==(const FitnessResult&, const FitnessResult&) = default;
};

/// The per-thread working state of a problem (for the animation problem: its physics
/// world). Each worker thread owns one and reuses it for every evaluation; evaluate() must
/// give the same result for the same genome whatever was evaluated before.
class ProblemContext {
 public:
  virtual ~ProblemContext() = default;
  /// The valuation of one genome (every gene in [0,1]).
  virtual FitnessResult evaluate(std::span<const double> genome) = 0;
};

/// A minimisation problem: shared read-only by every thread.
class Problem {
 public:
  virtual ~Problem() = default;
  /// Number of genes of every genome.
  virtual std::size_t dimension() const = 0;
  /// Names of FitnessResult::terms, in order (empty when the problem has no breakdown).
  virtual std::vector<std::string> termNames() const { return {}; }
  /// A fresh context for one worker thread.
  virtual std::unique_ptr<ProblemContext> makeContext() const = 0;
};

}  // namespace gac::ga
