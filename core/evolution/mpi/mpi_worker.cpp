#include "core/evolution/mpi/mpi_worker.hpp"

#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>
#include <utility>

#include "core/evolution/farm_messages.hpp"
#include "core/evolution/mpi/mpi_transport.hpp"

namespace gac::evolution::mpi {

namespace {

struct Answer {
  FarmTag tag;
  MessageBytes bytes;
};

// Tasks in, answers out, between the MPI thread and the evaluating threads.
class TaskQueue {
 public:
  void push(FarmTask task) {
    {
      std::lock_guard lock(mutex_);
      tasks_.push_back(std::move(task));
    }
    task_ready_.notify_one();
  }
  // The next task for an evaluating thread; false once closed.
  bool pop(FarmTask& task) {
    std::unique_lock lock(mutex_);
    task_ready_.wait(lock, [&] { return !tasks_.empty() || closed_; });
    if (tasks_.empty()) return false;
    task = std::move(tasks_.front());
    tasks_.pop_front();
    return true;
  }
  void answer(Answer answer) {
    {
      std::lock_guard lock(mutex_);
      answers_.push_back(std::move(answer));
    }
    answered_.notify_one();
  }
  // The answers so far, after waiting at most `timeout` for one (none: as long as it takes).
  std::deque<Answer> takeAnswers(std::optional<std::chrono::microseconds> timeout) {
    std::unique_lock lock(mutex_);
    const auto answered = [&] { return !answers_.empty(); };
    if (timeout) answered_.wait_for(lock, *timeout, answered);
    else answered_.wait(lock, answered);
    return std::exchange(answers_, {});
  }
  void close() {
    {
      std::lock_guard lock(mutex_);
      closed_ = true;
    }
    task_ready_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable task_ready_;
  std::condition_variable answered_;
  std::deque<FarmTask> tasks_;
  std::deque<Answer> answers_;
  bool closed_ = false;
};

void evaluateTasks(ga::ProblemContext& context, TaskQueue& queue, const std::string& who) {
  FarmTask task;
  while (queue.pop(task)) {
    try {
      queue.answer({FarmTag::Result, encodeResult({task.slot, context.evaluate(task.genome)})});
    } catch (const std::exception& error) {
      queue.answer({FarmTag::Failure, encodeFailure({task.slot, who + ": the evaluation failed: " + error.what()})});
    }
  }
}

}  // namespace

void serveTasks(const std::vector<std::unique_ptr<ga::ProblemContext>>& contexts, const std::string& who) {
  TaskQueue queue;
  std::vector<std::thread> threads;
  threads.reserve(contexts.size());
  for (auto& context : contexts) threads.emplace_back([&, context = context.get()] { evaluateTasks(*context, queue, who); });

  Outbox outbox;
  IdleWait wait;
  std::size_t busy = 0;  // tasks taken and not answered yet
  bool stop = false;
  while (!stop) {
    bool active = false;
    while (auto incoming = tryReceive(0)) {
      active = true;
      if (incoming->tag == FarmTag::Stop) {
        stop = true;
        break;
      }
      try {
        if (incoming->tag != FarmTag::Task)
          throw std::runtime_error("unexpected message " + std::to_string(static_cast<int>(incoming->tag)));
        queue.push(decodeTask(incoming->bytes));
        ++busy;
      } catch (const std::runtime_error& error) {
        // Not a slot's answer: rank 0 takes it as the end of the run.
        outbox.send(0, FarmTag::Failure, encodeFailure({FarmFailure::kSetupFailure, who + ": " + error.what()}));
      }
    }
    if (active) wait.reset();
    // With every thread's genomes here rank 0 sends nothing before an answer: no need to poll.
    std::optional<std::chrono::microseconds> timeout = wait.next();
    if (stop) timeout = std::chrono::microseconds(0);
    else if (busy == kGenomesOutPerThread * threads.size() && outbox.empty()) timeout.reset();
    for (Answer& answer : queue.takeAnswers(timeout)) {
      outbox.send(0, answer.tag, std::move(answer.bytes));
      --busy;
      wait.reset();
    }
    outbox.progress();
  }
  queue.close();
  for (std::thread& thread : threads) thread.join();
}

}  // namespace gac::evolution::mpi
