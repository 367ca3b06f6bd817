# What each of our additions to the paper's method buys (docs/navigation.md, "The paper's method
# and our additions"): every addition off alone, all off (paper_strict) and all on, under daylight
# and Table 1's direct sunlight, over the three corridors, 30 trials each. Each condition is set
# beside the paper's count and, by Fisher's test, beside all-on under the same light (baseline).
# The defaults were not chosen by these results.
name: ablation
scenario: paper_trial.yaml
trials: 30
seed: 2013
worlds:
  - ../worlds/paper_corridor.yaml
  - ../worlds/narrow_doors_corridor.yaml
  - ../worlds/wide_pillars_corridor.yaml
conditions:
  - name: all_on_daylight
    lighting: lighting/daylight.yaml
    paper: {successes: 27, trials: 30}
  - name: no_nominal_mount_daylight
    lighting: lighting/daylight.yaml
    navigation: {additions: {nominal_mount_without_floor: false}}
    baseline: all_on_daylight
    paper: {successes: 27, trials: 30}
  - name: no_held_goal_daylight
    lighting: lighting/daylight.yaml
    navigation: {additions: {hold_goal_without_walls: false}}
    baseline: all_on_daylight
    paper: {successes: 27, trials: 30}
  - name: no_turn_back_daylight
    lighting: lighting/daylight.yaml
    navigation: {additions: {turn_back: false}}
    baseline: all_on_daylight
    paper: {successes: 27, trials: 30}
  - name: no_goal_side_clearance_daylight
    lighting: lighting/daylight.yaml
    navigation: {additions: {goal_side_clearance: false}}
    baseline: all_on_daylight
    paper: {successes: 27, trials: 30}
  - name: printed_velocity_daylight
    lighting: lighting/daylight.yaml
    navigation: {additions: {symmetric_velocity: false}}
    baseline: all_on_daylight
    paper: {successes: 27, trials: 30}
  - name: player_nd_daylight
    lighting: lighting/daylight.yaml
    navigation: {additions: {own_nd_choices: false}}
    baseline: all_on_daylight
    paper: {successes: 27, trials: 30}
  - name: paper_strict_daylight
    lighting: lighting/daylight.yaml
    navigation: {paper_strict: true}
    baseline: all_on_daylight
    paper: {successes: 27, trials: 30}
  - name: all_on_direct_sun
    lighting: lighting/direct_sunlight.yaml
    sun_range: {compass_azimuth_deg: [165, 195], elevation_deg: [35, 55]}
    paper: {successes: 3, trials: 30}
  - name: no_nominal_mount_direct_sun
    lighting: lighting/direct_sunlight.yaml
    sun_range: {compass_azimuth_deg: [165, 195], elevation_deg: [35, 55]}
    navigation: {additions: {nominal_mount_without_floor: false}}
    baseline: all_on_direct_sun
    paper: {successes: 3, trials: 30}
  - name: no_held_goal_direct_sun
    lighting: lighting/direct_sunlight.yaml
    sun_range: {compass_azimuth_deg: [165, 195], elevation_deg: [35, 55]}
    navigation: {additions: {hold_goal_without_walls: false}}
    baseline: all_on_direct_sun
    paper: {successes: 3, trials: 30}
  - name: no_turn_back_direct_sun
    lighting: lighting/direct_sunlight.yaml
    sun_range: {compass_azimuth_deg: [165, 195], elevation_deg: [35, 55]}
    navigation: {additions: {turn_back: false}}
    baseline: all_on_direct_sun
    paper: {successes: 3, trials: 30}
  - name: no_goal_side_clearance_direct_sun
    lighting: lighting/direct_sunlight.yaml
    sun_range: {compass_azimuth_deg: [165, 195], elevation_deg: [35, 55]}
    navigation: {additions: {goal_side_clearance: false}}
    baseline: all_on_direct_sun
    paper: {successes: 3, trials: 30}
  - name: printed_velocity_direct_sun
    lighting: lighting/direct_sunlight.yaml
    sun_range: {compass_azimuth_deg: [165, 195], elevation_deg: [35, 55]}
    navigation: {additions: {symmetric_velocity: false}}
    baseline: all_on_direct_sun
    paper: {successes: 3, trials: 30}
  - name: player_nd_direct_sun
    lighting: lighting/direct_sunlight.yaml
    sun_range: {compass_azimuth_deg: [165, 195], elevation_deg: [35, 55]}
    navigation: {additions: {own_nd_choices: false}}
    baseline: all_on_direct_sun
    paper: {successes: 3, trials: 30}
  - name: paper_strict_direct_sun
    lighting: lighting/direct_sunlight.yaml
    sun_range: {compass_azimuth_deg: [165, 195], elevation_deg: [35, 55]}
    navigation: {paper_strict: true}
    baseline: all_on_direct_sun
    paper: {successes: 3, trials: 30}
