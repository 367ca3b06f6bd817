#include "tools/cli_flags.h"

#include <unistd.h>
#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace corridor::tools {

const CLI::Validator& finiteNumber() {
  static const CLI::Validator validator(
      [](std::string& text) -> std::string {
        const double value = std::strtod(text.c_str(), nullptr);
        return std::isfinite(value) ? "" : "must be a finite number, got " + text;
      },
      "FINITE");
  return validator;
}

const CLI::Validator& wholeSeed() {
  static const CLI::Validator validator(
      [](std::string& text) -> std::string {
        std::uint64_t value = 0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        const bool whole = error == std::errc() && end == text.data() + text.size();
        return whole ? "" : "must be a whole number from 0 to 2^64 - 1, got " + text;
      },
      "SEED");
  return validator;
}

void addOverwriteFlag(CLI::App& command, bool& overwrite) {
  command.add_flag("--overwrite", overwrite,
                   "replace the results in --out: the files any subcommand writes there "
                   "(trials.jsonl, report.md, top_*.png, trial.json, nav.json, ...), which are "
                   "removed first; without it a folder holding any is refused (exit 2). Other "
                   "files are kept");
}

void addTrialChoiceFlags(CLI::App& command, std::string& scenario_file, std::string& condition,
                         TrialChoice& choice, const std::string& purpose) {
  command
      .add_option("scenario", scenario_file,
                  "scenario YAML, or a study YAML to " + purpose + " one of its trials")
      ->required();
  command.add_option(
      "--condition", condition,
      "with a study file: " + purpose + " that condition's trial whose seed is --seed");
  choice.seed_given =
      command.add_option("--seed", choice.seed, "trial seed (default: the scenario's)")
          ->check(wholeSeed());
}

bool stderrIsTerminal() { return isatty(STDERR_FILENO) != 0; }

void addBagPointsFlag(CLI::App& command, int& points_every) {
  command
      .add_option("--bag-points-every", points_every,
                  "a bag's point cloud every N-th frame, 0: none (default 10)")
      ->check(CLI::NonNegativeNumber);
}

}  // namespace corridor::tools
