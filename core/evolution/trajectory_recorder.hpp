#pragma once
// The runner's BestRecorder for animations: the best genome's trajectory at the scene's
// playback rate for the editor to play, from the run's one simulation of each new best.

#include <memory>

#include "core/evolution/evolution_runner.hpp"
#include "core/evolution/best_evaluation.hpp"

namespace gac::evolution {

/// A recorder that asks `best` (PreparedRun::best) for each new best's simulation with its trajectory.
BestRecorder makeTrajectoryRecorder(std::shared_ptr<BestEvaluation> best);

}  // namespace gac::evolution
