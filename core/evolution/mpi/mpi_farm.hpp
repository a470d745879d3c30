#pragma once
// Rank 0's side of an MPI run while it evolves: the other ranks' threads as RemoteSlots.
// One thread of its own does every MPI call: it sends each genome a pool thread hands over
// to the slot's rank, and wakes that pool thread when the rank answers.

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/evolution/farm_messages.hpp"
#include "core/evolution/farmed_problem.hpp"
#include "core/evolution/mpi/mpi_transport.hpp"

namespace gac::evolution::mpi {

class MpiFarm : public RemoteSlots {
 public:
  /// Remote slot i belongs to rank slot_ranks[i], kGenomesOutPerThread slots per thread of
  /// it; `ranks` are every rank but 0 (each is told to stop at the end). Starts the thread
  /// that talks to them.
  MpiFarm(std::vector<int> slot_ranks, std::vector<int> ranks);
  /// Tells every rank to stop and ends the thread. No evaluation may be outstanding.
  ~MpiFarm() override;
  MpiFarm(const MpiFarm&) = delete;
  MpiFarm& operator=(const MpiFarm&) = delete;

  std::size_t count() const override { return slots_.size(); }
  std::size_t threadCount() const override { return slots_.size() / kGenomesOutPerThread; }
  ga::FitnessResult evaluate(std::size_t slot, std::span<const double> genome) override;

 private:
  enum class SlotState { Idle, Queued, Sent, Answered };
  struct Slot {
    int rank = 0;
    SlotState state = SlotState::Idle;
    std::chrono::steady_clock::time_point sent;
    MessageBytes task;
    ga::FitnessResult result;
    std::string error;  // when answered with a failure
  };

  void talk();
  // Hands a rank's message to the slot it answers. Locks mutex_.
  void deliver(const Incoming& incoming);

  std::vector<int> ranks_;
  std::mutex mutex_;
  std::condition_variable work_;      // the talking thread: genomes queued, or closing
  std::condition_variable answered_;  // the pool threads: a slot answered
  std::vector<Slot> slots_;
  std::vector<std::size_t> queued_;   // slots whose task waits to be sent
  std::string failure_;               // set once the farm cannot go on: every evaluation throws it
  bool closing_ = false;
  std::chrono::microseconds answer_time_{0};  // running mean of a task's round trip (0: none yet)
  std::thread thread_;
};

}  // namespace gac::evolution::mpi
