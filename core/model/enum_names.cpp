#include "core/model/enum_names.hpp"

#include <array>
#include <string>
#include <utility>

namespace gac {

namespace {

template <typename Enum, std::size_t N>
using NameTable = std::array<std::pair<Enum, std::string_view>, N>;

constexpr NameTable<BodyShape, 2> kBodyShapes{{{BodyShape::Box, "box"}, {BodyShape::Sphere, "sphere"}}};
constexpr NameTable<SelectionMethod, 2> kSelections{
    {{SelectionMethod::Roulette, "roulette"}, {SelectionMethod::Category, "category"}}};
constexpr NameTable<CrossoverMethod, 3> kCrossovers{{{CrossoverMethod::Linear, "linear"},
                                                    {CrossoverMethod::Blend, "blend"},
                                                    {CrossoverMethod::FitnessProportioned, "fitness-proportioned"}}};
constexpr NameTable<MutationMode, 2> kMutationModes{{{MutationMode::Static, "static"}, {MutationMode::Dynamic, "dynamic"}}};
constexpr NameTable<OptimiserKind, 2> kOptimisers{{{OptimiserKind::Ga, "ga"}, {OptimiserKind::Cmaes, "cmaes"}}};
constexpr NameTable<PenaltyMode, 2> kPenaltyModes{{{PenaltyMode::Abort, "abort"}, {PenaltyMode::Additive, "additive"}}};
constexpr NameTable<UncontrolledJointMode, 2> kUncontrolledModes{
    {{UncontrolledJointMode::Hold, "hold"}, {UncontrolledJointMode::Passive, "passive"}}};
constexpr NameTable<ControllerKind, 2> kControllerKinds{{{ControllerKind::Thesis, "thesis"}, {ControllerKind::Gait, "gait"}}};
constexpr NameTable<BalanceSignal, kBalanceSignalCount> kBalanceSignals{
    {{BalanceSignal::Pitch, "pitch"},
     {BalanceSignal::PitchRate, "pitch_rate"},
     {BalanceSignal::SpeedError, "speed_error"},
     {BalanceSignal::Roll, "roll"},
     {BalanceSignal::RollRate, "roll_rate"},
     {BalanceSignal::ComOffset, "com_offset"},
     {BalanceSignal::DistanceError, "distance_error"},
     {BalanceSignal::HeightError, "height_error"},
     {BalanceSignal::Heading, "heading"},
     {BalanceSignal::LateralError, "lateral_error"}}};

template <typename Enum, std::size_t N>
std::string_view nameOf(const NameTable<Enum, N>& table, Enum value) {
  for (const auto& [entry, name] : table)
    if (entry == value) return name;
  return "?";
}

template <typename Enum, std::size_t N>
std::optional<Enum> valueOf(const NameTable<Enum, N>& table, std::string_view name) {
  for (const auto& [entry, entry_name] : table)
    if (entry_name == name) return entry;
  return std::nullopt;
}

/// The table's names in its order, ", " between them, for messages listing what is allowed.
/// Each table's list is joined once and kept (the tables are constants).
template <const auto& table>
std::string_view namesOf() {
  static const std::string joined = [] {
    std::string names;
    for (const auto& [entry, name] : table) names += (names.empty() ? "" : ", ") + std::string(name);
    return names;
  }();
  return joined;
}

}  // namespace

std::string_view toString(BodyShape shape) { return nameOf(kBodyShapes, shape); }
std::string_view toString(SelectionMethod method) { return nameOf(kSelections, method); }
std::string_view toString(CrossoverMethod method) { return nameOf(kCrossovers, method); }
std::string_view toString(MutationMode mode) { return nameOf(kMutationModes, mode); }
std::string_view toString(OptimiserKind kind) { return nameOf(kOptimisers, kind); }
std::string_view toString(PenaltyMode mode) { return nameOf(kPenaltyModes, mode); }
std::string_view toString(UncontrolledJointMode mode) { return nameOf(kUncontrolledModes, mode); }

std::string_view toString(ControllerKind kind) { return nameOf(kControllerKinds, kind); }
std::string_view toString(BalanceSignal signal) { return nameOf(kBalanceSignals, signal); }

std::optional<BodyShape> parseBodyShape(std::string_view name) { return valueOf(kBodyShapes, name); }
std::optional<SelectionMethod> parseSelectionMethod(std::string_view name) { return valueOf(kSelections, name); }
std::optional<CrossoverMethod> parseCrossoverMethod(std::string_view name) { return valueOf(kCrossovers, name); }
std::optional<MutationMode> parseMutationMode(std::string_view name) { return valueOf(kMutationModes, name); }
std::optional<OptimiserKind> parseOptimiserKind(std::string_view name) { return valueOf(kOptimisers, name); }
std::optional<PenaltyMode> parsePenaltyMode(std::string_view name) { return valueOf(kPenaltyModes, name); }
std::optional<UncontrolledJointMode> parseUncontrolledJointMode(std::string_view name) {
  return valueOf(kUncontrolledModes, name);
}

std::optional<ControllerKind> parseControllerKind(std::string_view name) { return valueOf(kControllerKinds, name); }
std::optional<BalanceSignal> parseBalanceSignal(std::string_view name) { return valueOf(kBalanceSignals, name); }

std::string_view bodyShapeNames() { return namesOf<kBodyShapes>(); }
std::string_view selectionMethodNames() { return namesOf<kSelections>(); }
std::string_view crossoverMethodNames() { return namesOf<kCrossovers>(); }
std::string_view mutationModeNames() { return namesOf<kMutationModes>(); }
std::string_view optimiserKindNames() { return namesOf<kOptimisers>(); }
std::string_view penaltyModeNames() { return namesOf<kPenaltyModes>(); }
std::string_view uncontrolledJointModeNames() { return namesOf<kUncontrolledModes>(); }

std::string_view controllerKindNames() { return namesOf<kControllerKinds>(); }
std::string_view balanceSignalNames() { return namesOf<kBalanceSignals>(); }

}  // namespace gac
