#pragma once
// The runner's BestRecorder for animations: simulates the best genome again, recording its
// trajectory at the scene's playback rate for the editor to play.

#include <memory>

#include "core/evolution/evolution_runner.hpp"
#include "core/fitness/animation_problem.hpp"

namespace gac::evolution {

/// A recorder with its own physics world (used on the runner thread only).
BestRecorder makeTrajectoryRecorder(std::shared_ptr<const fitness::AnimationProblem> problem);

}  // namespace gac::evolution
