#pragma once
// The few MPI calls an MPI run makes, on MPI_COMM_WORLD. Nothing here blocks inside MPI:
// Open MPI's blocking calls spin on a core while they wait, which would take it from the
// evaluations, so waiting is MPI_Improbe (and MPI_Test for sends) between short sleeps
// that grow while nothing happens (IdleWait). Only one thread at a time may call these
// (MPI_THREAD_SERIALIZED).

#include <chrono>
#include <list>
#include <optional>

#include <mpi.h>

#include "core/evolution/farm_messages.hpp"

namespace gac::evolution::mpi {

struct Incoming {
  int source = 0;
  FarmTag tag = FarmTag::Stop;
  MessageBytes bytes;
};

/// The next message from `source` (MPI_ANY_SOURCE: anyone), if one has arrived.
std::optional<Incoming> tryReceive(int source);

/// Sends without blocking: keeps each message until MPI is done with it.
class Outbox {
 public:
  Outbox() = default;
  Outbox(const Outbox&) = delete;
  Outbox& operator=(const Outbox&) = delete;
  /// Waits until every message has gone.
  ~Outbox() { drain(); }

  void send(int destination, FarmTag tag, MessageBytes bytes);
  /// Forgets the messages MPI has sent; true if any.
  bool progress();
  bool empty() const { return messages_.empty(); }
  /// Waits (sleeping) until every message has gone.
  void drain();

 private:
  struct Message {
    MessageBytes bytes;
    MPI_Request request = MPI_REQUEST_NULL;
  };
  std::list<Message> messages_;  // a list: MPI holds pointers into each message's bytes
};

/// How long to sleep between polls: short right after something happened (an answer is
/// likely soon), doubling while nothing does, up to a bound that keeps an idle poller's
/// cost and the delay it adds to an answer small against one evaluation.
class IdleWait {
 public:
  static constexpr std::chrono::microseconds kShortest{16};
  static constexpr std::chrono::microseconds kLongest{512};  // unless told otherwise
  static constexpr std::chrono::microseconds kLongestEver{8000};

  void reset() { next_ = kShortest; }
  /// The bound for a wait on answers that take about `answer_time`: a 64th of it (so an
  /// answer waits on average 1/128 of its time to be noticed, for about 64 polls), within
  /// [kShortest, kLongestEver].
  void boundBy(std::chrono::microseconds answer_time);
  /// The next sleep, and the one after it twice as long.
  std::chrono::microseconds next();
  /// Sleeps for next().
  void sleep();

 private:
  std::chrono::microseconds next_ = kShortest;
  std::chrono::microseconds longest_ = kLongest;
};

/// Waits for the next message from `source`, polling with IdleWait.
Incoming receive(int source);

}  // namespace gac::evolution::mpi
