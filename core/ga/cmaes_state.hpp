#pragma once
// Everything CMA-ES carries from one generation to the next (the generation file's "cmaes"
// member): the search distribution N(mean, sigma^2 C) with its evolution paths and the
// decomposition C = B D^2 B^T in use, the IPOP restart bookkeeping and the run's best so far.
// Random numbers need no state: every draw is derived from (seed, generation, sample).

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "core/ga/population.hpp"

namespace gac::ga {

struct CmaesState {
  // The restart in progress.
  int restart = 0;                  // 0 = the first search, then one per IPOP restart
  std::size_t population = 0;       // lambda of this restart
  int iteration = 0;                // generations (updates) done in this restart
  int eigen_iteration = 0;          // `iteration` when B and D were last computed from C
  double sigma = 0;                 // step size, gene units
  std::vector<double> mean;         // n genes, inside [0,1]
  std::vector<double> sigma_path;   // p_sigma, n
  std::vector<double> rank_one_path;  // p_c, n
  std::vector<double> covariance;   // C, n x n, row-major
  std::vector<double> axes;         // B, n x n, row-major; column i is the i-th principal axis
  std::vector<double> axis_lengths; // D, n: square roots of C's eigenvalues
  // Stall detection for IPOP (Auger & Hansen 2005).
  std::vector<double> recent_best;  // best fitness of the latest generations of this restart, oldest first
  double restart_best = std::numeric_limits<double>::infinity();  // best fitness of this restart
  double latest_spread = std::numeric_limits<double>::infinity(); // max - min fitness of the latest generation
  int stale_iterations = 0;         // generations since restart_best last improved
  std::string last_restart_reason;  // why the latest restart happened ("" before any)
  bool converged = false;           // stalled with no restart left: the run is over
  // The run's best individual so far (over every generation and restart).
  Individual best;
  int best_generation = 0;
  friend bool operator==(const CmaesState&, const CmaesState&) = default;
};

}  // namespace gac::ga
