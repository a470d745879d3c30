#pragma once
// A generation of individuals: genomes in [0,1]^n and their valuations.

#include <cstdint>
#include <vector>

#include "core/ga/problem.hpp"

namespace gac::ga {

struct Individual {
  std::vector<double> genome;  // every gene in [0,1]
  FitnessResult result;        // valid once evaluated
  friend bool operator==(const Individual&, const Individual&) = default;
};

struct Population {
  std::vector<Individual> individuals;  // best (lowest fitness) first after evaluation
  int generation = 0;                   // 1 = the first generation of a run; 0 = none yet
  friend bool operator==(const Population&, const Population&) = default;

  bool empty() const { return individuals.empty(); }
  /// The best individual (the population must not be empty).
  const Individual& best() const { return individuals.front(); }
};

/// Orders best first; equal fitness keeps the earlier index first (stable), so the order
/// depends on nothing but the values. NaN sorts last.
void sortBestFirst(Population& population);

/// Mean fitness of the population (0 if empty).
double meanFitness(const Population& population);

/// Genetic diversity: the mean over genes of the standard deviation of that gene across
/// the population (0 = every individual identical; about 0.29 for uniform random genes).
double diversity(const Population& population);

/// Root-mean-square distance between two genomes of equal length, in gene units:
/// sqrt(mean_i (a_i - b_i)^2), so thresholds do not depend on the genome length.
double genomeDistance(const std::vector<double>& a, const std::vector<double>& b);

/// FNV-1a 64 hash of the population's genomes and fitness values (their exact bits), in
/// order: equal hashes mean bit-identical populations.
std::uint64_t populationHash(const Population& population);

}  // namespace gac::ga
