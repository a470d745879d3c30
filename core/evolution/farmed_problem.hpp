#pragma once
// Evaluation spread over more than this process: a Problem whose worker contexts are this
// process's own threads and, after them, remote worker slots (threads of other processes,
// e.g. MPI ranks, reached through RemoteSlots). An optimiser made on a FarmedProblem with
// workerCount() threads runs one pool thread per slot: a local slot evaluates on its thread,
// a remote slot's thread hands the genome over and sleeps until the result is back. The
// pool stores every result at its genome's index, so which slot evaluated what never
// changes a result (docs/mpi.md).

#include <cstddef>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include "core/ga/problem.hpp"

namespace gac::evolution {

/// Worker threads of other processes, count() of them, each evaluating one genome at a time.
class RemoteSlots {
 public:
  virtual ~RemoteSlots() = default;
  virtual std::size_t count() const = 0;
  /// The threads behind the slots; fewer than count() where a thread keeps genomes queued.
  virtual std::size_t threadCount() const { return count(); }
  /// Evaluates `genome` on remote slot `slot` (< count()) and blocks until its result is
  /// back; throws std::runtime_error if the remote side failed. Called from several threads
  /// at once, never twice at a time for the same slot.
  virtual ga::FitnessResult evaluate(std::size_t slot, std::span<const double> genome) = 0;
};

class FarmedProblem : public ga::Problem {
 public:
  /// Evaluates `local`'s genomes on `local_threads` slots of this process and every slot of
  /// `remote` (both must outlive this problem and the contexts it makes).
  FarmedProblem(const ga::Problem& local, std::size_t local_threads, RemoteSlots& remote);

  /// Local and remote slots together: the thread count an optimiser on this problem needs.
  std::size_t workerCount() const { return taken_.size(); }
  /// The threads that evaluate: this process's and the remote ones behind the slots.
  std::size_t threadCount() const { return local_threads_ + remote_.threadCount(); }

  std::size_t dimension() const override { return local_.dimension(); }
  std::vector<std::string> termNames() const override { return local_.termNames(); }
  /// A context on the lowest free slot (local slots come first); it frees the slot when
  /// destroyed. Throws std::logic_error when every slot is taken.
  std::unique_ptr<ga::ProblemContext> makeContext() const override;

 private:
  class LocalContext;
  class RemoteContext;
  void release(std::size_t slot) const;

  const ga::Problem& local_;
  std::size_t local_threads_;
  RemoteSlots& remote_;
  mutable std::mutex mutex_;
  mutable std::vector<bool> taken_;  // one per slot: local ones, then remote ones
};

}  // namespace gac::evolution
