#pragma once
// Where the evolution meets the rest of the editor: the main loop's per-frame update, the
// viewport's body placements while an animation plays, and the --dump-state fields.

#include <vector>

#include "editor/editor_state.hpp"
#include "editor/viewport/render_list_builder.hpp"

namespace gac::editor {

class EvolutionWorkspace;
class JsonWriter;

/// The editor's evolution workspace, made on first use.
EvolutionWorkspace& evolutionWorkspace(EditorState& state);
/// Once per frame, before the script and the panels: takes the runner's newest snapshot
/// and preview, advances the playback clock by `real_seconds`, fills state.evolution.
void updateEvolution(EditorState& state, double real_seconds);
/// What the evolution needs drawn: the played animation's frames per second of real time (its
/// recording rate times the playback speed; 0 when none plays in the viewport), and whether
/// a run (or a re-simulation for the shown individual) is going.
struct EvolutionFrameNeeds {
  double animation_rate_hz = 0.0;
  bool working = false;
};
EvolutionFrameNeeds evolutionFrameNeeds(const EditorState& state);
/// Every body where the shown individual's animation has it now, while the Evolution panel
/// is open and plays one (and no pose is being edited); empty otherwise.
std::vector<BodyPlacement> evolutionPlacements(const EditorState& state);
/// The evolution fields of --dump-state besides generation, best_fitness, evolution_running.
void writeEvolutionDump(JsonWriter& json, const EditorState& state);

}  // namespace gac::editor
