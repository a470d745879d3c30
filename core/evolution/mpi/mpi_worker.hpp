#pragma once
// A rank other than 0 during an MPI run: evaluates the genomes rank 0 sends, one thread per
// context, and sends each result back to the slot it came for.

#include <memory>
#include <string>
#include <vector>

#include "core/ga/problem.hpp"

namespace gac::evolution::mpi {

/// Serves rank 0's tasks until it says Stop. The calling thread does every MPI call;
/// `who` ("rank 2 on HOST") starts every failure message sent back.
void serveTasks(const std::vector<std::unique_ptr<ga::ProblemContext>>& contexts, const std::string& who);

}  // namespace gac::evolution::mpi
