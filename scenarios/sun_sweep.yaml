# Success rate against the sun's in-band irradiance: the paper's direct-sunlight condition
# (lighting/direct_sunlight.yaml, the sun through the windows around noon) with its sun made
# weaker or stronger, from none (diffuse daylight only) to well past the preset's 25 W/m^2.
# Each condition is one point of the plot (sweep.png): its sweep_value is the irradiance it sets.
# Trials cycle over the three testing corridors, as in table1.yaml.
name: sun_sweep
sweep_axis: sun irradiance in the Kinect band, W/m^2
scenario: paper_trial.yaml
trials: 10
seed: 2013
worlds:
  - ../worlds/paper_corridor.yaml
  - ../worlds/narrow_doors_corridor.yaml
  - ../worlds/wide_pillars_corridor.yaml
conditions:
  - name: sun_0
    lighting: lighting/direct_sunlight.yaml
    lighting_overrides: {sun_irradiance_w_m2: 0}
    sun_range: {azimuth_deg: [95, 125], elevation_deg: [35, 55]}
    sweep_value: 0
  - name: sun_2.5
    lighting: lighting/direct_sunlight.yaml
    lighting_overrides: {sun_irradiance_w_m2: 2.5}
    sun_range: {azimuth_deg: [95, 125], elevation_deg: [35, 55]}
    sweep_value: 2.5
  - name: sun_5
    lighting: lighting/direct_sunlight.yaml
    lighting_overrides: {sun_irradiance_w_m2: 5}
    sun_range: {azimuth_deg: [95, 125], elevation_deg: [35, 55]}
    sweep_value: 5
  - name: sun_10
    lighting: lighting/direct_sunlight.yaml
    lighting_overrides: {sun_irradiance_w_m2: 10}
    sun_range: {azimuth_deg: [95, 125], elevation_deg: [35, 55]}
    sweep_value: 10
  - name: sun_15
    lighting: lighting/direct_sunlight.yaml
    lighting_overrides: {sun_irradiance_w_m2: 15}
    sun_range: {azimuth_deg: [95, 125], elevation_deg: [35, 55]}
    sweep_value: 15
  - name: sun_25
    lighting: lighting/direct_sunlight.yaml
    sun_range: {azimuth_deg: [95, 125], elevation_deg: [35, 55]}
    sweep_value: 25  # the preset's own irradiance
  - name: sun_40
    lighting: lighting/direct_sunlight.yaml
    lighting_overrides: {sun_irradiance_w_m2: 40}
    sun_range: {azimuth_deg: [95, 125], elevation_deg: [35, 55]}
    sweep_value: 40
