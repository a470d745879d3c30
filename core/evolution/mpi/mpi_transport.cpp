#include "core/evolution/mpi/mpi_transport.hpp"

#include <algorithm>
#include <thread>
#include <utility>

namespace gac::evolution::mpi {

std::optional<Incoming> tryReceive(int source) {
  int found = 0;
  MPI_Message message;
  MPI_Status status;
  MPI_Improbe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &found, &message, &status);
  if (!found) return std::nullopt;
  int size = 0;
  MPI_Get_count(&status, MPI_BYTE, &size);
  Incoming incoming;
  incoming.source = status.MPI_SOURCE;
  incoming.tag = static_cast<FarmTag>(status.MPI_TAG);
  incoming.bytes.resize(static_cast<std::size_t>(size));
  MPI_Mrecv(incoming.bytes.data(), size, MPI_BYTE, &message, MPI_STATUS_IGNORE);
  return incoming;
}

void Outbox::send(int destination, FarmTag tag, MessageBytes bytes) {
  Message& message = messages_.emplace_back();
  message.bytes = std::move(bytes);
  MPI_Isend(message.bytes.data(), static_cast<int>(message.bytes.size()), MPI_BYTE, destination,
            static_cast<int>(tag), MPI_COMM_WORLD, &message.request);
}

bool Outbox::progress() {
  const std::size_t before = messages_.size();
  messages_.remove_if([](Message& message) {
    int done = 0;
    MPI_Test(&message.request, &done, MPI_STATUS_IGNORE);
    return done != 0;
  });
  return messages_.size() != before;
}

void Outbox::drain() {
  IdleWait wait;
  while (!messages_.empty()) {
    if (!progress()) wait.sleep();
  }
}

void IdleWait::boundBy(std::chrono::microseconds answer_time) {
  longest_ = std::clamp(answer_time / 64, kShortest, kLongestEver);
}

std::chrono::microseconds IdleWait::next() {
  const std::chrono::microseconds now = std::min(next_, longest_);
  next_ = std::min(next_ * 2, longest_);
  return now;
}

void IdleWait::sleep() { std::this_thread::sleep_for(next()); }

Incoming receive(int source) {
  IdleWait wait;
  for (;;) {
    if (auto incoming = tryReceive(source)) return std::move(*incoming);
    wait.sleep();
  }
}

}  // namespace gac::evolution::mpi
