#pragma once

#include <string>
#include <vector>

#include "sim/experiment/study.h"
#include "sim/experiment/trial.h"
#include "sim/render/chase_view.h"
#include "sim/render/frame_panel.h"
#include "sim/render/gl_canvas.h"
#include "sim/render/top_view.h"

namespace corridor::sim::render {

/// A trial's top view as it stands: the world now, the trajectory so far (ending at the robot),
/// footprints every second, the robot; a failed trial's end is marked. `options.title` empty:
/// a title naming the world, seed, time and outcome so far.
[[nodiscard]] RgbImage trialTopView(GlCanvas& canvas, const experiment::Trial& trial,
                                    TopViewOptions options = {});

/// A trial's chase view now (after run(): the moment it ended, e.g. the collision). `options.title`
/// empty: the time and the outcome so far.
[[nodiscard]] RgbImage trialChaseView(GlCanvas& canvas, const experiment::Trial& trial,
                                      ChaseViewOptions options = {});

/// The trial's paper stack, or for another controller a stack that never saw a frame (empty
/// maps, no lines): what a panel or a frame's record shows of a controller that has none.
[[nodiscard]] const nav::Navigator& navigatorOrNone(const experiment::Trial& trial);

/// The Fig. 8-like panel of the trial's last frame (for a controller other than the paper's,
/// its depth with empty maps). `options.title` empty: world, seed, time.
[[nodiscard]] RgbImage trialFramePanel(GlCanvas& canvas, const experiment::Trial& trial,
                                       FramePanelOptions options = {});

/// One top view of a study condition: a band per world its trials ran in (trial i in world
/// i % worlds, as trialScenario picks), stacked top to bottom, each band the world as that world's
/// first trial starts (its boxes where that trial put them) with the condition's records of that
/// world drawn over it, coloured by outcome, failure points crossed, and the outcomes counted.
/// Records of other conditions are ignored. Throws std::invalid_argument for bad options (or a
/// band too small to draw).
[[nodiscard]] RgbImage conditionTopView(GlCanvas& canvas, const spec::StudySpec& study,
                                        const spec::StudyCondition& condition,
                                        const std::vector<experiment::TrialRecord>& records,
                                        TopViewOptions options = {});

/// A file-name-safe form of a condition name: letters, digits, '-' and '_' kept, anything else
/// '_' ("" becomes "condition").
[[nodiscard]] std::string fileStem(const std::string& name);

}  // namespace corridor::sim::render
