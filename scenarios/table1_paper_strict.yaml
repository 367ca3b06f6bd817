# The paper's Table 1 run with the paper's method as its authors could have run it: every one of
# our additions off (paper_strict), so that where the paper is silent on Nearness Diagram the
# stack takes Player's nd driver as it ships (avoid_dist 0.5 m, max_rot_speed 45 deg/s, its
# security zone, rectangle guards and emergency stop) under Eqs. 9-10 as printed. The same
# corridors, conditions and seeds as table1.yaml, the paper's counts beside each condition.
name: table1_paper_strict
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
    navigation: {paper_strict: true}
    paper: {successes: 27, trials: 30}
  - name: direct_sunlight
    lighting: lighting/direct_sunlight.yaml
    sun_range: {compass_azimuth_deg: [165, 195], elevation_deg: [35, 55]}  # noon, one sky
    navigation: {paper_strict: true}
    paper: {successes: 3, trials: 30}
  - name: night
    lighting: lighting/night.yaml
    navigation: {paper_strict: true}
    paper: {successes: 28, trials: 30}
