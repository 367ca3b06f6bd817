# The example's controller beside the paper's stack in daylight, over the three corridors; the
# program registers the controller as `gap_seeker`.
name: gap_seeker_vs_paper
scenario: ../../scenarios/paper_trial.yaml
trials: 30
seed: 2013
worlds:
  - ../../worlds/paper_corridor.yaml
  - ../../worlds/narrow_doors_corridor.yaml
  - ../../worlds/wide_pillars_corridor.yaml
conditions:
  - name: paper
    lighting: ../../scenarios/lighting/daylight.yaml
  - name: gap_seeker
    lighting: ../../scenarios/lighting/daylight.yaml
    controller: {cpp: gap_seeker, params: {speed_mps: 0.4}}
    baseline: paper
