#pragma once
// What rank 0 and the other ranks of an MPI run say to each other (docs/mpi.md), as the
// bytes of one message each. Numbers are copied as they are in memory, so every host runs
// the same build (which bit-identical results need anyway). Decoding a message that is not
// what its kind says throws std::runtime_error.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/ga/problem.hpp"

namespace gac::evolution {

/// The kind of a message (its MPI tag).
enum class FarmTag : int {
  Setup = 1,    // rank 0 -> rank: the run to evaluate for
  Dismiss = 2,  // rank 0 -> rank: nothing to run, leave
  Ready = 3,    // rank -> rank 0: compiled, its threads and probe result
  Task = 4,     // rank 0 -> rank: a genome for one of its slots
  Result = 5,   // rank -> rank 0: that slot's result
  Failure = 6,  // rank -> rank 0: setting up or an evaluation failed
  Stop = 7,     // rank 0 -> rank: the run is over, leave
};

using MessageBytes = std::vector<char>;

/// Genomes rank 0 keeps out per thread of another rank: one evaluating and the next waiting
/// on that rank, so its thread goes on at once instead of idling for a round trip of
/// messages (which costs whole scheduler time slices when the cores are busy).
inline constexpr std::size_t kGenomesOutPerThread = 2;

/// Rank 0's remote slots: for every other rank r (threads[r] threads; threads[0], rank 0's own,
/// is not used), kGenomesOutPerThread slots per thread, each naming r, in rank order.
std::vector<int> remoteSlotRanks(std::span<const std::uint64_t> threads);

struct FarmSetup {
  std::string project_json;                      // the project as run
  std::optional<std::string> start_state_text;  // the Load_environment file's content
  std::string start_state_file;                  // ... and its name, for messages
  friend bool operator==(const FarmSetup&, const FarmSetup&) = default;
};

struct FarmReady {
  std::uint64_t threads = 0;
  std::string who;  // "rank R on HOST"
  ga::FitnessResult probe;
  friend bool operator==(const FarmReady&, const FarmReady&) = default;
};

struct FarmTask {
  std::uint64_t slot = 0;
  std::vector<double> genome;
  friend bool operator==(const FarmTask&, const FarmTask&) = default;
};

struct FarmResult {
  std::uint64_t slot = 0;
  ga::FitnessResult result;
  friend bool operator==(const FarmResult&, const FarmResult&) = default;
};

/// `slot` is kSetupFailure when the rank could not set up the run.
struct FarmFailure {
  static constexpr std::uint64_t kSetupFailure = ~std::uint64_t{0};
  std::uint64_t slot = kSetupFailure;
  std::string message;
  friend bool operator==(const FarmFailure&, const FarmFailure&) = default;
};

MessageBytes encodeSetup(const FarmSetup& setup);
MessageBytes encodeReady(const FarmReady& ready);
MessageBytes encodeTask(std::uint64_t slot, std::span<const double> genome);
MessageBytes encodeResult(const FarmResult& result);
MessageBytes encodeFailure(const FarmFailure& failure);

FarmSetup decodeSetup(std::span<const char> bytes);
FarmReady decodeReady(std::span<const char> bytes);
FarmTask decodeTask(std::span<const char> bytes);
FarmResult decodeResult(std::span<const char> bytes);
FarmFailure decodeFailure(std::span<const char> bytes);

}  // namespace gac::evolution
