#pragma once
// The lower-case names files use for the model's enums ("box", "category", "additive", ...).

#include <optional>
#include <string_view>

#include "core/model/project.hpp"

namespace gac {

/// "box" or "sphere".
std::string_view toString(BodyShape shape);
/// "roulette" or "category".
std::string_view toString(SelectionMethod method);
/// "linear", "blend" or "fitness-proportioned".
std::string_view toString(CrossoverMethod method);
/// "static" or "dynamic".
std::string_view toString(MutationMode mode);
/// "ga" or "cmaes".
std::string_view toString(OptimiserKind kind);
/// "abort" or "additive".
std::string_view toString(PenaltyMode mode);
/// "hold" or "passive".
std::string_view toString(UncontrolledJointMode mode);
/// "thesis" or "gait".
std::string_view toString(ControllerKind kind);
/// "pitch", "pitch_rate", "speed_error", "roll" or "roll_rate".
std::string_view toString(BalanceSignal signal);

/// The enum value a file name stands for; nullopt for an unknown name.
std::optional<BodyShape> parseBodyShape(std::string_view name);
std::optional<SelectionMethod> parseSelectionMethod(std::string_view name);
std::optional<CrossoverMethod> parseCrossoverMethod(std::string_view name);
std::optional<MutationMode> parseMutationMode(std::string_view name);
std::optional<OptimiserKind> parseOptimiserKind(std::string_view name);
std::optional<PenaltyMode> parsePenaltyMode(std::string_view name);
std::optional<UncontrolledJointMode> parseUncontrolledJointMode(std::string_view name);
std::optional<ControllerKind> parseControllerKind(std::string_view name);
std::optional<BalanceSignal> parseBalanceSignal(std::string_view name);

/// The accepted names of an enum, for messages: "box, sphere".
std::string_view bodyShapeNames();
std::string_view selectionMethodNames();
std::string_view crossoverMethodNames();
std::string_view mutationModeNames();
std::string_view optimiserKindNames();
std::string_view penaltyModeNames();
std::string_view uncontrolledJointModeNames();
std::string_view controllerKindNames();
std::string_view balanceSignalNames();

}  // namespace gac
