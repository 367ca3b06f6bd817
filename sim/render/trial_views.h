#pragma once

#include <string>
#include <vector>

#include "sim/render/chase_view.h"
#include "sim/render/frame_panel.h"
#include "sim/render/gl_canvas.h"
#include "sim/render/top_view.h"
#include "sim/study.h"
#include "sim/trial.h"

namespace corridor::sim::render {

/// A trial's top view as it stands: the world now, the trajectory so far (ending at the robot),
/// footprints every second, the robot; a failed trial's end is marked. `options.title` empty:
/// a title naming the world, seed, time and outcome so far.
[[nodiscard]] RgbImage trialTopView(GlCanvas& canvas, const Trial& trial,
                                    TopViewOptions options = {});

/// A trial's chase view now (after run(): the moment it ended, e.g. the collision). `options.title`
/// empty: the time and the outcome so far.
[[nodiscard]] RgbImage trialChaseView(GlCanvas& canvas, const Trial& trial,
                                      ChaseViewOptions options = {});

/// The Fig. 8-like panel of the trial's last frame. `options.title` empty: world, seed, time.
[[nodiscard]] RgbImage trialFramePanel(GlCanvas& canvas, const Trial& trial,
                                       FramePanelOptions options = {});

/// One top view of a study condition: the world of its trial 0 as that trial starts (its boxes
/// where trial 0 put them), every record of the condition drawn over it coloured by outcome with
/// failure points crossed, and a legend counting the outcomes. Records of other conditions are
/// ignored. When the study spreads trials over several worlds the title says that trial 0's is
/// drawn.
[[nodiscard]] RgbImage conditionTopView(GlCanvas& canvas, const StudySpec& study,
                                        const StudyCondition& condition,
                                        const std::vector<TrialRecord>& records,
                                        TopViewOptions options = {});

/// A file-name-safe form of a condition name: letters, digits, '-' and '_' kept, anything else
/// '_' ("" becomes "condition").
[[nodiscard]] std::string fileStem(const std::string& name);

}  // namespace corridor::sim::render
