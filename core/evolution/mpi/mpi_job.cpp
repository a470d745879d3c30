#include "core/evolution/mpi/mpi_job.hpp"

#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <mpi.h>

#include "core/evolution/farm_messages.hpp"
#include "core/evolution/mpi/mpi_farm.hpp"
#include "core/evolution/mpi/mpi_transport.hpp"
#include "core/evolution/mpi/mpi_worker.hpp"
#include "core/fitness/animation_problem.hpp"
#include "core/io/environment_state_file.hpp"
#include "core/io/project_files.hpp"
#include "core/util/same_bits.hpp"

namespace gac::evolution::mpi {

namespace {

// Every rank evaluates this genome before the run, so that a host whose build or libraries
// evaluate differently is found before it can change a result.
std::vector<double> probeGenome(std::size_t dimension) { return std::vector<double>(dimension, 0.5); }

bool sameBits(const ga::FitnessResult& a, const ga::FitnessResult& b) {
  return gac::sameBits(a.fitness, b.fitness) && gac::sameBits(a.terms, b.terms);
}

std::string describe(const ga::FitnessResult& result) {
  std::ostringstream text;
  text.precision(17);
  text << result.fitness;
  return text.str();
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read the start state");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

FarmSetup setupFor(const PreparedRun& run) {
  FarmSetup setup;
  setup.project_json = io::projectToJson(run.project);
  if (run.project.evolution.load_environment) {
    setup.start_state_file = run.project.evolution.load_environment_file;
    setup.start_state_text = readFile(setup.start_state_file);
  }
  return setup;
}

struct CompiledSetup {
  std::shared_ptr<const fitness::AnimationProblem> problem;
  int threads = 0;  // the project's evolution.threads
};

// The run rank 0 sent, as a rank other than 0 compiles it.
CompiledSetup compileSetup(const FarmSetup& setup) {
  auto project = io::parseProjectJson(setup.project_json, "the project rank 0 sent");
  if (!project) throw std::runtime_error(project.diagnostics().toString());
  std::optional<fitness::StartState> start;
  if (setup.start_state_text) {
    auto state = io::parseEnvironmentState(*setup.start_state_text, setup.start_state_file);
    if (!state) throw std::runtime_error(state.diagnostics().toString());
    start = fitness::StartState{std::move(state).value(), setup.start_state_file};
  }
  auto problem = fitness::AnimationProblem::create(project.value(), std::move(start));
  if (!problem) throw std::runtime_error(problem.diagnostics().toString());
  return {std::move(problem).value(), project->evolution.ga.threads};
}

class MpiJob : public Job {
 public:
  MpiJob() {
    int provided = 0;
    if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided) != MPI_SUCCESS)
      throw std::runtime_error("MPI could not start");
    if (provided < MPI_THREAD_SERIALIZED) {
      MPI_Finalize();
      throw std::runtime_error("this MPI library does not allow MPI calls from more than one thread");
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    char host[MPI_MAX_PROCESSOR_NAME];
    int length = 0;
    MPI_Get_processor_name(host, &length);
    who_ = "rank " + std::to_string(rank_) + " on " + std::string(host, static_cast<std::size_t>(length));
  }
  ~MpiJob() override { MPI_Finalize(); }

  int rank() const override { return rank_; }
  int size() const override { return size_; }

  std::unique_ptr<RemoteSlots> openFarm(const PreparedRun& run, const ga::Problem& local) override {
    Outbox outbox;
    const MessageBytes setup = encodeSetup(setupFor(run));
    for (int rank = 1; rank < size_; ++rank) outbox.send(rank, FarmTag::Setup, setup);
    const ga::FitnessResult probe = local.makeContext()->evaluate(probeGenome(local.dimension()));

    std::vector<std::uint64_t> threads(static_cast<std::size_t>(size_), 0);
    std::string errors;
    for (int answers = 1; answers < size_; ++answers) {
      const Incoming incoming = receive(MPI_ANY_SOURCE);
      if (incoming.tag == FarmTag::Ready) {
        const FarmReady ready = decodeReady(incoming.bytes);
        threads[static_cast<std::size_t>(incoming.source)] = ready.threads;
        if (!sameBits(ready.probe, probe))
          errors += ready.who + " evaluates a probe genome to " + describe(ready.probe) + ", rank 0 to " +
                    describe(probe) + ": every host needs the same gac build and libraries\n";
      } else if (incoming.tag == FarmTag::Failure) {
        errors += decodeFailure(incoming.bytes).message + "\n";
      } else {
        errors += "rank " + std::to_string(incoming.source) + " answered the set-up with message " +
                  std::to_string(static_cast<int>(incoming.tag)) + "\n";
      }
    }
    if (!errors.empty()) {
      for (int rank = 1; rank < size_; ++rank) outbox.send(rank, FarmTag::Stop, {});
      throw std::runtime_error(errors);
    }
    std::vector<int> ranks;
    for (int rank = 1; rank < size_; ++rank) ranks.push_back(rank);
    outbox.drain();  // before the farm's thread takes over every MPI call
    return std::make_unique<MpiFarm>(remoteSlotRanks(threads), std::move(ranks));
  }

  void dismiss() override {
    Outbox outbox;
    for (int rank = 1; rank < size_; ++rank) outbox.send(rank, FarmTag::Dismiss, {});
  }

  int serve(std::optional<int> threads) override {
    const Incoming first = receive(0);
    if (first.tag == FarmTag::Dismiss) return 0;
    std::shared_ptr<const fitness::AnimationProblem> problem;  // outlives its contexts
    std::vector<std::unique_ptr<ga::ProblemContext>> contexts;
    {
      Outbox outbox;
      try {
        if (first.tag != FarmTag::Setup)
          throw std::runtime_error("expected the run's set-up, got message " +
                                   std::to_string(static_cast<int>(first.tag)));
        const CompiledSetup compiled = compileSetup(decodeSetup(first.bytes));
        problem = compiled.problem;
        const int count = resolvedThreadCount(threads.value_or(compiled.threads));
        for (int i = 0; i < count; ++i) contexts.push_back(problem->makeContext());
        FarmReady ready;
        ready.threads = contexts.size();
        ready.who = who_;
        ready.probe = contexts.front()->evaluate(probeGenome(problem->dimension()));
        outbox.send(0, FarmTag::Ready, encodeReady(ready));
      } catch (const std::exception& error) {
        outbox.send(0, FarmTag::Failure, encodeFailure({FarmFailure::kSetupFailure, who_ + ": " + error.what()}));
        contexts.clear();
      }
    }
    if (contexts.empty()) {
      receive(0);  // rank 0's Stop
      return 1;
    }
    serveTasks(contexts, who_);
    return 0;
  }

 private:
  int rank_ = 0;
  int size_ = 1;
  std::string who_;  // "rank R on HOST"
};

}  // namespace

std::unique_ptr<Job> joinJob() { return std::make_unique<MpiJob>(); }

}  // namespace gac::evolution::mpi
