# The paper's Table 1: 30 trials per lighting condition, spread over the three testing corridors
# (the paper's own and "two other testing corridors"), set beside the paper's counts.
name: table1
scenario: paper_trial.yaml
trials: 30
seed: 2013
worlds:
  - ../worlds/paper_corridor.yaml
  - ../worlds/narrow_doors_corridor.yaml
  - ../worlds/wide_pillars_corridor.yaml
conditions:
  - name: daylight
    lighting: lighting/daylight.yaml
    paper: {successes: 27, trials: 30}
  - name: direct_sunlight
    lighting: lighting/direct_sunlight.yaml
    sun_range: {compass_azimuth_deg: [165, 195], elevation_deg: [35, 55]}  # noon, one sky
    paper: {successes: 3, trials: 30}
  - name: night
    lighting: lighting/night.yaml
    paper: {successes: 28, trials: 30}
