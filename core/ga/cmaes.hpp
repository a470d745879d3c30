#pragma once
// The ask/tell core of CMA-ES, (mu/mu_w, lambda) with weighted recombination, cumulative
// step-size adaptation and the rank-one + rank-mu (active) covariance update of Hansen's
// tutorial (arXiv:1604.00772, 2016), on genes in the box [0,1]^n:
//
// - ask() samples x = m + sigma B D z, z ~ N(0, I) from the stream (seed, generation, k,
//   CmaesSample). A gene outside [0,1] is mirrored back in (x -> -x, 2 - x, ...). The mirrored
//   point is what is evaluated and what the update learns from; its step y = (x - m) / sigma
//   then is no longer N(0, C)-distributed, so its Mahalanobis length |C^-1/2 y| is capped at
//   sqrt(n) + 2n/(n + 2), the tutorial's rule for injected solutions (which use it too).
//   Every point the update uses lies in the box, so the mean stays in the box.
// - tell() ranks the samples (NaN worst) and updates mean, paths, C and sigma; B and D follow C
//   every CmaesParameters::eigen_interval generations.
// - stallReason() says when IPOP should restart (Auger & Hansen 2005): TolFun, TolX,
//   NoEffectAxis, NoEffectCoord, ConditionCov, and no improvement of the restart's best for
//   10 + ceil(30 n / lambda) generations.
//
// Eigen is used inside cmaes.cpp only; the state is plain vectors (CmaesState).

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/ga/cmaes_parameters.hpp"
#include "core/ga/cmaes_state.hpp"
#include "core/model/evolution_settings.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::ga {

/// One sample of a generation.
struct CmaesSample {
  std::vector<double> point;  // in [0,1]^n: what is evaluated (before gene locks)
  std::vector<double> step;   // y = (point - mean) / sigma as the update uses it (capped if repaired)
};

class Cmaes {
 public:
  /// A search over `dimension` genes; call beginRestart() or restore() before ask().
  Cmaes(std::size_t dimension, const CmaesSettings& settings, std::uint64_t seed);

  /// A fresh distribution for restart number `restart` with `population` samples: the mean
  /// uniform in the box from the stream (seed, restart, 0, CmaesStart), sigma = sigma0, C = I,
  /// zero paths. The run's best and the restart counters outside the distribution are kept.
  void beginRestart(int restart, std::size_t population);
  /// Continues from a saved state; errors (and no change) if it does not fit the dimension.
  Diagnostics restore(const CmaesState& state);
  /// New settings: sigma0 (and TolX, which scales with it) from the next restart on.
  void setSettings(const CmaesSettings& settings) { settings_ = settings; }

  const CmaesState& state() const { return state_; }
  /// The state for the fields the driver owns (best, converged, last_restart_reason).
  CmaesState& state() { return state_; }
  const CmaesParameters& parameters() const { return parameters_; }

  /// The samples of the run's generation `generation` (lambda of them). `injected` genomes
  /// (clamped into [0,1]; at most lambda, the first ones) take the last places.
  std::vector<CmaesSample> ask(std::uint64_t generation, std::span<const std::vector<double>> injected) const;
  /// Updates the distribution from ask()'s samples and their fitness (lower is better).
  void tell(const std::vector<CmaesSample>& samples, std::span<const double> fitness);
  /// Why this restart has stalled, or "" while it goes on.
  std::string stallReason() const;

 private:
  void decompose();

  std::size_t dimension_;
  CmaesSettings settings_;
  std::uint64_t seed_;
  CmaesParameters parameters_;
  CmaesState state_;
};

/// The IPOP window: 10 + ceil(30 n / lambda) generations.
int cmaesStallWindow(std::size_t dimension, std::size_t population);

/// x mirrored into [0,1] as often as needed (a triangle wave: 1.2 -> 0.8, -0.3 -> 0.3).
double mirrorIntoUnitInterval(double x);

}  // namespace gac::ga
