#include "core/evolution/farmed_problem.hpp"

#include <algorithm>
#include <stdexcept>

namespace gac::evolution {

// Both kinds of context hold their slot while they live.
class FarmedProblem::LocalContext : public ga::ProblemContext {
 public:
  LocalContext(const FarmedProblem& owner, std::size_t slot)
      : owner_(owner), slot_(slot), context_(owner.local_.makeContext()) {}
  ~LocalContext() override { owner_.release(slot_); }
  ga::FitnessResult evaluate(std::span<const double> genome) override { return context_->evaluate(genome); }

 private:
  const FarmedProblem& owner_;
  std::size_t slot_;
  std::unique_ptr<ga::ProblemContext> context_;
};

class FarmedProblem::RemoteContext : public ga::ProblemContext {
 public:
  RemoteContext(const FarmedProblem& owner, std::size_t slot) : owner_(owner), slot_(slot) {}
  ~RemoteContext() override { owner_.release(slot_); }
  ga::FitnessResult evaluate(std::span<const double> genome) override {
    return owner_.remote_.evaluate(slot_ - owner_.local_threads_, genome);
  }

 private:
  const FarmedProblem& owner_;
  std::size_t slot_;
};

FarmedProblem::FarmedProblem(const ga::Problem& local, std::size_t local_threads, RemoteSlots& remote)
    : local_(local), local_threads_(local_threads), remote_(remote), taken_(local_threads + remote.count(), false) {}

std::unique_ptr<ga::ProblemContext> FarmedProblem::makeContext() const {
  std::size_t slot;
  {
    std::lock_guard lock(mutex_);
    const auto free = std::find(taken_.begin(), taken_.end(), false);
    if (free == taken_.end())
      throw std::logic_error("FarmedProblem: more contexts asked for than its " + std::to_string(taken_.size()) +
                             " worker slots");
    *free = true;
    slot = static_cast<std::size_t>(free - taken_.begin());
  }
  try {
    if (slot < local_threads_) return std::make_unique<LocalContext>(*this, slot);
    return std::make_unique<RemoteContext>(*this, slot);
  } catch (...) {
    release(slot);
    throw;
  }
}

void FarmedProblem::release(std::size_t slot) const {
  std::lock_guard lock(mutex_);
  taken_[slot] = false;
}

}  // namespace gac::evolution
