#pragma once
// `mpirun -np N gac evolve PROJECT --out DIR --mpi`: this process's part of the MPI job
// (docs/mpi.md). Rank 0 prepares the run, runs the optimiser and writes the run directory;
// it sends the project as run to every other rank, and those ranks evaluate genomes for it
// on their own threads until it is done. No MPI type shows here: a gac built without MPI
// has joinJob() alone, which says so.

#include <memory>
#include <optional>

#include "core/evolution/farmed_problem.hpp"
#include "core/evolution/run_session.hpp"

namespace gac::evolution::mpi {

class Job {
 public:
  /// Leaves the job (MPI_Finalize).
  virtual ~Job() = default;
  virtual int rank() const = 0;
  /// Number of processes in the job.
  virtual int size() const = 0;

  /// Rank 0: sends `run` to every other rank and waits until each has compiled it and
  /// evaluated a probe genome to the same bits as `local` (this process's problem of the
  /// run); then their threads are remote slots, until the returned object is destroyed
  /// (which tells the other ranks to leave). Throws std::runtime_error naming the rank and
  /// host that failed.
  virtual std::unique_ptr<RemoteSlots> openFarm(const PreparedRun& run, const ga::Problem& local) = 0;
  /// Rank 0 with nothing to run (bad input, already reported): lets the other ranks leave.
  virtual void dismiss() = 0;
  /// Every other rank: evaluates rank 0's genomes on `threads` threads (unset: the project's
  /// evolution.threads; 0 = every core of this host) until rank 0 is done. Returns the
  /// process's exit code; what went wrong is reported to rank 0, which prints it.
  virtual int serve(std::optional<int> threads) = 0;
};

/// Joins the MPI job that mpirun started (MPI_Init_thread). Throws std::runtime_error when
/// this gac was built without MPI or MPI cannot start.
std::unique_ptr<Job> joinJob();

}  // namespace gac::evolution::mpi
