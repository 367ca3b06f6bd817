# Table 1 for the example wall follower beside the paper's stack: the three lighting conditions
# over the three corridors, the same trials (seeds, starts, boxes, suns) for both controllers,
# and each wall-follower condition set beside the paper's by Fisher's test.
name: wall_follower_table1
scenario: ../../scenarios/paper_trial.yaml
trials: 30
seed: 2013
worlds:
  - ../../worlds/paper_corridor.yaml
  - ../../worlds/narrow_doors_corridor.yaml
  - ../../worlds/wide_pillars_corridor.yaml
conditions:
  - name: paper_daylight
    lighting: ../../scenarios/lighting/daylight.yaml
    paper: {successes: 27, trials: 30}
  - name: paper_direct_sunlight
    lighting: ../../scenarios/lighting/direct_sunlight.yaml
    sun_range: {compass_azimuth_deg: [165, 195], elevation_deg: [35, 55]}
    paper: {successes: 3, trials: 30}
  - name: paper_night
    lighting: ../../scenarios/lighting/night.yaml
    paper: {successes: 28, trials: 30}
  - name: wall_follower_daylight
    lighting: ../../scenarios/lighting/daylight.yaml
    controller: &wall_follower {python: wall_follower.py, class: WallFollower,
                                params: {target_distance_m: 0.6}}
    baseline: paper_daylight
  - name: wall_follower_direct_sunlight
    lighting: ../../scenarios/lighting/direct_sunlight.yaml
    sun_range: {compass_azimuth_deg: [165, 195], elevation_deg: [35, 55]}
    controller: *wall_follower
    baseline: paper_direct_sunlight
  - name: wall_follower_night
    lighting: ../../scenarios/lighting/night.yaml
    controller: *wall_follower
    baseline: paper_night
