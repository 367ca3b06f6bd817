# The golden study: three trials per Table 1 condition and the paper's method in daylight, one in
# each corridor, whose trials.jsonl (as its SHA-256) and summary.csv are committed beside this
# file. tests/golden/golden_study_test.sh runs it again and compares the bytes: any change to any
# result, on purpose or not, shows here. On purpose: run tests/golden/update.sh and say why in the
# commit.
name: golden
scenario: ../../scenarios/paper_trial.yaml
trials: 3
seed: 1  # one trial fails with it (the paper's method, stuck without a skirting line)
worlds:
  - ../../worlds/paper_corridor.yaml
  - ../../worlds/narrow_doors_corridor.yaml
  - ../../worlds/wide_pillars_corridor.yaml
conditions:
  - name: daylight
    lighting: ../../scenarios/lighting/daylight.yaml
    paper: {successes: 27, trials: 30}
  - name: direct_sunlight
    lighting: ../../scenarios/lighting/direct_sunlight.yaml
    sun_range: {compass_azimuth_deg: [165, 195], elevation_deg: [35, 55]}
    paper: {successes: 3, trials: 30}
  - name: night
    lighting: ../../scenarios/lighting/night.yaml
    paper: {successes: 28, trials: 30}
  - name: paper_strict_daylight  # the paper's method: Player's nd where the paper is silent
    lighting: ../../scenarios/lighting/daylight.yaml
    navigation: {paper_strict: true}
    paper: {successes: 27, trials: 30}
