#include "core/evolution/farm_messages.hpp"

#include <cstring>
#include <stdexcept>
#include <type_traits>

namespace gac::evolution {

namespace {

class Writer {
 public:
  template <typename T>
  void number(T value) {
    static_assert(std::is_arithmetic_v<T>);
    const auto* first = reinterpret_cast<const char*>(&value);
    bytes_.insert(bytes_.end(), first, first + sizeof value);
  }
  void numbers(std::span<const double> values) {
    number<std::uint64_t>(values.size());
    for (double value : values) number(value);
  }
  void text(const std::string& value) {
    number<std::uint64_t>(value.size());
    bytes_.insert(bytes_.end(), value.begin(), value.end());
  }
  void fitness(const ga::FitnessResult& result) {
    number(result.fitness);
    numbers(result.terms);
  }
  MessageBytes take() { return std::move(bytes_); }

 private:
  MessageBytes bytes_;
};

class Reader {
 public:
  Reader(std::span<const char> bytes, const char* kind) : bytes_(bytes), kind_(kind) {}

  template <typename T>
  T number() {
    T value;
    std::memcpy(&value, take(sizeof value).data(), sizeof value);
    return value;
  }
  std::vector<double> numbers() {
    const auto count = number<std::uint64_t>();
    if (count > bytes_.size() / sizeof(double)) malformed();
    std::vector<double> values(count);
    for (double& value : values) value = number<double>();
    return values;
  }
  std::string text() {
    const auto size = number<std::uint64_t>();
    const std::span<const char> characters = take(size);
    return std::string(characters.begin(), characters.end());
  }
  ga::FitnessResult fitness() {
    ga::FitnessResult result;
    result.fitness = number<double>();
    result.terms = numbers();
    return result;
  }
  /// Ends the message: throws if bytes are left over.
  void end() const {
    if (!bytes_.empty()) malformed();
  }

 private:
  std::span<const char> take(std::size_t size) {
    if (size > bytes_.size()) malformed();
    const std::span<const char> taken = bytes_.first(size);
    bytes_ = bytes_.subspan(size);
    return taken;
  }
  [[noreturn]] void malformed() const {
    throw std::runtime_error(std::string("malformed ") + kind_ + " message (every host must run the same gac build)");
  }

  std::span<const char> bytes_;
  const char* kind_;
};

}  // namespace

MessageBytes encodeSetup(const FarmSetup& setup) {
  Writer writer;
  writer.text(setup.project_json);
  writer.number<std::uint8_t>(setup.start_state_text ? 1 : 0);
  writer.text(setup.start_state_text.value_or(""));
  writer.text(setup.start_state_file);
  return writer.take();
}

FarmSetup decodeSetup(std::span<const char> bytes) {
  Reader reader(bytes, "setup");
  FarmSetup setup;
  setup.project_json = reader.text();
  const bool has_start_state = reader.number<std::uint8_t>() != 0;
  std::string start_state = reader.text();
  if (has_start_state) setup.start_state_text = std::move(start_state);
  setup.start_state_file = reader.text();
  reader.end();
  return setup;
}

MessageBytes encodeReady(const FarmReady& ready) {
  Writer writer;
  writer.number(ready.threads);
  writer.text(ready.who);
  writer.fitness(ready.probe);
  return writer.take();
}

FarmReady decodeReady(std::span<const char> bytes) {
  Reader reader(bytes, "ready");
  FarmReady ready;
  ready.threads = reader.number<std::uint64_t>();
  ready.who = reader.text();
  ready.probe = reader.fitness();
  reader.end();
  return ready;
}

MessageBytes encodeTask(std::uint64_t slot, std::span<const double> genome) {
  Writer writer;
  writer.number(slot);
  writer.numbers(genome);
  return writer.take();
}

FarmTask decodeTask(std::span<const char> bytes) {
  Reader reader(bytes, "task");
  FarmTask task;
  task.slot = reader.number<std::uint64_t>();
  task.genome = reader.numbers();
  reader.end();
  return task;
}

MessageBytes encodeResult(const FarmResult& result) {
  Writer writer;
  writer.number(result.slot);
  writer.fitness(result.result);
  return writer.take();
}

FarmResult decodeResult(std::span<const char> bytes) {
  Reader reader(bytes, "result");
  FarmResult result;
  result.slot = reader.number<std::uint64_t>();
  result.result = reader.fitness();
  reader.end();
  return result;
}

MessageBytes encodeFailure(const FarmFailure& failure) {
  Writer writer;
  writer.number(failure.slot);
  writer.text(failure.message);
  return writer.take();
}

FarmFailure decodeFailure(std::span<const char> bytes) {
  Reader reader(bytes, "failure");
  FarmFailure failure;
  failure.slot = reader.number<std::uint64_t>();
  failure.message = reader.text();
  reader.end();
  return failure;
}

std::vector<int> remoteSlotRanks(std::span<const std::uint64_t> threads) {
  std::vector<int> slot_ranks;
  for (std::size_t rank = 1; rank < threads.size(); ++rank)
    slot_ranks.insert(slot_ranks.end(), kGenomesOutPerThread * threads[rank], static_cast<int>(rank));
  return slot_ranks;
}

}  // namespace gac::evolution
