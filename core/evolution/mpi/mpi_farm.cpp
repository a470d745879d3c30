#include "core/evolution/mpi/mpi_farm.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace gac::evolution::mpi {

MpiFarm::MpiFarm(std::vector<int> slot_ranks, std::vector<int> ranks) : ranks_(std::move(ranks)) {
  slots_.resize(slot_ranks.size());
  for (std::size_t i = 0; i < slots_.size(); ++i) slots_[i].rank = slot_ranks[i];
  thread_ = std::thread([this] { talk(); });
}

MpiFarm::~MpiFarm() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  work_.notify_one();
  thread_.join();
}

ga::FitnessResult MpiFarm::evaluate(std::size_t slot, std::span<const double> genome) {
  MessageBytes task = encodeTask(slot, genome);
  std::unique_lock lock(mutex_);
  if (!failure_.empty()) throw std::runtime_error(failure_);
  Slot& target = slots_.at(slot);
  target.state = SlotState::Queued;
  target.task = std::move(task);
  queued_.push_back(slot);
  work_.notify_one();
  answered_.wait(lock, [&] { return target.state == SlotState::Answered || !failure_.empty(); });
  target.state = SlotState::Idle;
  if (!failure_.empty()) throw std::runtime_error(failure_);
  if (!target.error.empty()) throw std::runtime_error(std::exchange(target.error, {}));
  return std::move(target.result);
}

void MpiFarm::talk() {
  Outbox outbox;
  IdleWait wait;
  std::unique_lock lock(mutex_);
  while (!closing_) {
    std::vector<std::pair<int, MessageBytes>> tasks;
    const auto now = std::chrono::steady_clock::now();
    for (std::size_t slot : std::exchange(queued_, {})) {
      slots_[slot].state = SlotState::Sent;
      slots_[slot].sent = now;
      tasks.emplace_back(slots_[slot].rank, std::move(slots_[slot].task));
    }
    lock.unlock();
    bool active = !tasks.empty();
    for (auto& [rank, bytes] : tasks) outbox.send(rank, FarmTag::Task, std::move(bytes));
    outbox.progress();
    while (auto incoming = tryReceive(MPI_ANY_SOURCE)) {
      active = true;
      deliver(*incoming);
    }
    lock.lock();
    if (active) wait.reset();
    if (answer_time_.count() > 0) wait.boundBy(answer_time_);
    const auto more_to_send = [&] { return !queued_.empty() || closing_; };
    // Answers can only come while a task is out; otherwise sleep until there is one to send.
    const bool awaiting = std::any_of(slots_.begin(), slots_.end(),
                                      [](const Slot& slot) { return slot.state == SlotState::Sent; });
    if (awaiting) work_.wait_for(lock, wait.next(), more_to_send);
    else work_.wait(lock, more_to_send);
  }
  lock.unlock();
  for (int rank : ranks_) outbox.send(rank, FarmTag::Stop, {});
}

void MpiFarm::deliver(const Incoming& incoming) {
  std::lock_guard lock(mutex_);
  try {
    std::uint64_t slot;
    FarmResult result;
    FarmFailure failure;
    if (incoming.tag == FarmTag::Result) {
      result = decodeResult(incoming.bytes);
      slot = result.slot;
    } else if (incoming.tag == FarmTag::Failure) {
      failure = decodeFailure(incoming.bytes);
      slot = failure.slot;
    } else {
      throw std::runtime_error("unexpected message " + std::to_string(static_cast<int>(incoming.tag)));
    }
    if (slot >= slots_.size() || slots_[slot].rank != incoming.source || slots_[slot].state != SlotState::Sent)
      throw std::runtime_error("an answer for slot " + std::to_string(slot) + ", which is not waiting for it");
    Slot& target = slots_[slot];
    target.state = SlotState::Answered;
    const auto took = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - target.sent);
    answer_time_ = answer_time_.count() == 0 ? took : (3 * answer_time_ + took) / 4;
    if (incoming.tag == FarmTag::Result) target.result = std::move(result.result);
    else target.error = std::move(failure.message);
  } catch (const std::runtime_error& error) {
    if (failure_.empty())
      failure_ = "rank " + std::to_string(incoming.source) + " broke the protocol: " + error.what();
  }
  answered_.notify_all();
}

}  // namespace gac::evolution::mpi
