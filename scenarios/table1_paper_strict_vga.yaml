# table1_paper_strict.yaml with the Kinect at its native 640x480 instead of QVGA: the same
# conditions, corridors and seeds, so the two studies differ only in the depth resolution.
name: table1_paper_strict_vga
scenario: paper_trial.yaml
kinect: {resolution: vga}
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
