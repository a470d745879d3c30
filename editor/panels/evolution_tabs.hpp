#pragma once
// The tabs of the Evolution panel (evolution_panel.cpp draws the tab bar around them).

#include "editor/editor_state.hpp"
#include "editor/evolution/evolution_workspace.hpp"

#include <string>

namespace gac::editor {

/// The individual the viewport plays, in words: "the best", "population row 3",
/// "the tweaked genome" or what was loaded ("the kept animation").
std::string shownIndividualName(const EvolutionWorkspace& workspace);

/// Start/Pause/Resume/Stop, live numbers, playback controls and the progress plots.
void drawEvolutionRunTab(EditorState& state, EvolutionWorkspace& workspace);
/// Best/mean fitness and mutation probability per generation; each gene of the best over
/// generations (thesis figure 5.13).
void drawEvolutionPlots(const EvolutionWorkspace& workspace);
/// The current generation, best first; a click plays that individual.
void drawEvolutionPopulationTab(EvolutionWorkspace& workspace);
/// Sliders for every gene of the shown individual, in real units, with a lock each.
void drawEvolutionGenesTab(EvolutionWorkspace& workspace);
/// Every GaSettings field and the gene ranges; changes reach a running evolution at once.
void drawEvolutionSettingsTab(EditorState& state, EvolutionWorkspace& workspace);

}  // namespace gac::editor
