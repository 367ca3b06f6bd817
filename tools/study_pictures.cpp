#include "tools/study_pictures.h"

#include <functional>
#include <map>
#include <stdexcept>

#include "sim/io/io_error.h"
#include "sim/render/gl_canvas.h"
#include "sim/render/success_map.h"
#include "sim/render/sweep_plot.h"
#include "sim/render/trial_views.h"

namespace corridor::tools {

namespace {

void append(std::vector<std::string>& to, const std::vector<std::string>& lines) {
  to.insert(to.end(), lines.begin(), lines.end());
}

// Writes one picture (or a picture's set of files) with `write` and returns whether it was
// written; one the disk refuses is listed as missing, with the report's line saying so.
bool writePicture(StudyPictures& pictures, const std::vector<std::string>& files,
                  const std::function<void()>& write) {
  try {
    write();
  } catch (const sim::io::IoError& e) {
    pictures.missing.push_back(e.what());
    append(pictures.report_lines, {std::string("Not written: ") + e.what() + "."});
    return false;
  }
  append(pictures.written, files);
  return true;
}

// A plot's files into `pictures`: the written ones linked by `link` (the PNG's line) and, when
// all three are there, the line for a paper; a file the disk refused named in its place.
void addPlot(StudyPictures& pictures, const sim::render::PlotFiles& files, const std::string& link,
             const std::string& for_a_paper) {
  for (const auto& path : files.written)
    pictures.written.push_back(std::filesystem::path(path).filename().string());
  const bool png = !files.written.empty() && files.written.front().ends_with(".png");
  if (png) append(pictures.report_lines, {link});
  if (files.failures.empty()) append(pictures.report_lines, {"", for_a_paper});
  for (const auto& failure : files.failures) {
    pictures.missing.push_back(failure);
    append(pictures.report_lines, {"", "Not written: " + failure + "."});
  }
}

// The sweep plot; whether there is one.
bool drawSweepPlot(StudyPictures& pictures, const std::filesystem::path& dir,
                   const sim::experiment::StudyDescription& description,
                   const std::vector<sim::experiment::ConditionSummary>& summaries) {
  if (description.sweep_axis.empty()) return false;
  // A shard that owns no trial of any condition has no point to draw.
  const auto points = sim::render::sweepPoints(summaries);
  if (points.empty()) return false;
  addPlot(pictures,
          sim::render::writeSweepPlot(points, description.name + ": success rate",
                                      description.sweep_axis, (dir / "sweep").string()),
          "![success rate against " + description.sweep_axis + "](sweep.png)",
          "The plot for a paper: [sweep.pdf](sweep.pdf), [sweep.svg](sweep.svg).");
  return true;
}

// A map study's success map; nothing for another study or one whose mapped conditions have no
// trials yet.
void drawSuccessMap(StudyPictures& pictures, const std::filesystem::path& dir,
                    const sim::experiment::StudyDescription& description,
                    const sim::spec::StudySpec& study,
                    const std::vector<sim::experiment::ConditionSummary>& summaries) {
  if (study.map_x_axis.empty()) return;
  std::map<std::string, sim::spec::MapPoint> points;
  for (const auto& c : study.conditions) {
    if (c.map_point) points[c.name] = *c.map_point;
  }
  const auto cells = sim::render::successMapCells(summaries, points);
  if (cells.empty()) return;
  append(pictures.report_lines, {""});
  addPlot(
      pictures,
      sim::render::writeSuccessMap(
          cells, description.name + ": success rate", study.map_x_axis, study.map_y_axis,
          sim::render::paperContourLevel(summaries, points), (dir / "success_map").string()),
      "![success rate over " + study.map_x_axis + " and " + study.map_y_axis + "](success_map.png)",
      "The map for a paper: [success_map.pdf](success_map.pdf), "
      "[success_map.svg](success_map.svg).");
}

// One top view per condition, each under its own heading. Throws std::runtime_error when
// OSMesa fails, leaving `pictures` as it was.
void drawTopViews(StudyPictures& pictures, const std::filesystem::path& dir,
                  const sim::spec::StudySpec& study,
                  const std::vector<sim::experiment::TrialRecord>& records, bool after_plot) {
  StudyPictures views;
  if (after_plot) append(views.report_lines, {""});
  append(views.report_lines, {"## Top views", ""});
  sim::render::GlCanvas canvas;
  for (const auto& condition : study.conditions) {
    const std::string file = "top_" + sim::render::fileStem(condition.name) + ".png";
    append(views.report_lines, {"### " + condition.name, ""});
    const bool written = writePicture(views, {file}, [&] {
      sim::render::conditionTopView(canvas, study, condition, records)
          .writePng((dir / file).string());
    });
    if (written) append(views.report_lines, {"![" + condition.name + "](" + file + ")"});
    append(views.report_lines, {""});
  }
  append(pictures.report_lines, views.report_lines);
  append(pictures.written, views.written);
  append(pictures.missing, views.missing);
}

}  // namespace

StudyPictures drawStudyPictures(const std::filesystem::path& dir,
                                const sim::experiment::StudyDescription& description,
                                const sim::spec::StudySpec* study,
                                const std::vector<sim::experiment::TrialRecord>& records,
                                const std::string& command, std::ostream& errors) {
  StudyPictures pictures;
  const char* what = "the plots";
  try {
    const auto summaries = sim::experiment::summariseStudy(description, records);
    const bool plot = drawSweepPlot(pictures, dir, description, summaries);
    if (study == nullptr) return pictures;
    drawSuccessMap(pictures, dir, description, *study, summaries);
    what = "the top views";
    drawTopViews(pictures, dir, *study, records, plot);
  } catch (const std::runtime_error& e) {
    errors << "corridor-sim: " << command << ": cannot draw " << what << ": " << e.what() << '\n';
    pictures.drawing_failed = true;
  }
  return pictures;
}

std::string missingPicturesText(const StudyPictures& pictures) {
  std::string text;
  for (const auto& missing : pictures.missing) text += (text.empty() ? "" : "; ") + missing;
  return text;
}

}  // namespace corridor::tools
