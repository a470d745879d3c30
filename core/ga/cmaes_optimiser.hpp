#pragma once
// CMA-ES as an Optimiser (docs/genetic-algorithm.md, "CMA-ES"): each generation asks the
// search (Cmaes) for lambda samples, applies the gene locks to what is evaluated, evaluates
// them on the worker pool, tells the search their fitness, and restarts it with twice the
// population when it stalls (IPOP). Injected genomes take places in the next sample. The
// population is the latest sample, best first; best() is the run's best so far, which is also
// what GenerationStats::best reports and the good-solution stop compares.

#include <atomic>
#include <cstdint>
#include <span>
#include <vector>

#include "core/ga/cmaes.hpp"
#include "core/ga/optimiser.hpp"
#include "core/ga/run_progress.hpp"
#include "core/ga/worker_pool.hpp"

namespace gac::ga {

class CmaesOptimiser : public Optimiser {
 public:
  /// CMA-ES for problem (which must outlive it) with thread_count workers (0 = every core).
  /// Throws std::invalid_argument if validateGaSettings(settings) finds errors.
  CmaesOptimiser(const Problem& problem, const GaSettings& settings, int thread_count);

  void addObserver(GenerationObserver& observer) override { observers_.push_back(&observer); }
  void initialise() override;
  Diagnostics loadGeneration(const GenerationSnapshot& snapshot) override;
  void step() override;

  const Population& population() const override { return population_; }
  const Individual& best() const override;
  const GenerationStats& stats() const override { return stats_; }
  bool isFinished() const override;
  void requestStop() override { stop_requested_ = true; }

  /// Queues genome (clamped into [0,1]) for the next generation's sample.
  Diagnostics injectGenome(std::span<const double> genome) override;
  /// Locked genes are fixed in every evaluated genome; the search itself keeps sampling them
  /// freely (a neutral coordinate), so unlocking resumes from a live distribution.
  void lockGene(std::size_t index, double value) override;
  void unlockGene(std::size_t index) override { run_.locked_genes.erase(index); }
  std::vector<LockedGene> lockedGenes() const override;

  /// New settings; population and sigma0 take effect at the next restart.
  Diagnostics updateSettings(const GaSettings& settings) override;
  const GaSettings& settings() const override { return settings_; }
  std::uint64_t seed() const { return run_.seed; }

  GenerationSnapshot snapshot() const override;
  /// The search's state (the distribution and the restart bookkeeping).
  const CmaesState& searchState() const { return search_.state(); }

 private:
  std::size_t firstPopulation() const;
  void runGeneration(int generation);
  void restartIfStalled();
  void fillStats(int restart, double sigma);

  const Problem& problem_;
  GaSettings settings_;
  RunProgress run_;
  WorkerPool pool_;
  Cmaes search_;
  std::vector<GenerationObserver*> observers_;
  Population population_;
  GenerationStats stats_;
  std::vector<std::vector<double>> injected_;  // for the next generation's sample
  std::atomic<bool> stop_requested_ = false;
};

}  // namespace gac::ga
