# The example wall follower beside the paper's stack, in daylight in the three corridors: the
# same trials (seeds, starts, boxes) for both, and Fisher's p of one against the other.
name: wall_follower_vs_paper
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
  - name: wall_follower
    lighting: ../../scenarios/lighting/daylight.yaml
    controller: {python: wall_follower.py, class: WallFollower, params: {target_distance_m: 0.6}}
    baseline: paper
