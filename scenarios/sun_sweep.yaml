# Success rate against how much of the sun the window glass lets through at 830 nm: the paper's
# direct-sunlight condition (lighting/direct_sunlight.yaml, the sun through the windows around
# noon) behind glass from opaque in the near infrared (0: diffuse daylight only) to none (1).
# Clear float glass passes about 0.8; low-E coatings far less. Each condition is one point of the
# plot (sweep.png): its sweep_value is the transmission it sets. Trials cycle over the three
# testing corridors, as in table1.yaml.
name: sun_sweep
sweep_axis: window transmission at 830 nm
scenario: paper_trial.yaml
trials: 10
seed: 2013
worlds:
  - ../worlds/paper_corridor.yaml
  - ../worlds/narrow_doors_corridor.yaml
  - ../worlds/wide_pillars_corridor.yaml
conditions:
  - name: glass_0
    lighting: lighting/direct_sunlight.yaml
    lighting_overrides: {window_transmission: 0}
    sun_range: {compass_azimuth_deg: [165, 195], elevation_deg: [35, 55]}
    sweep_value: 0
  - name: glass_0.001
    lighting: lighting/direct_sunlight.yaml
    lighting_overrides: {window_transmission: 0.001}
    sun_range: {compass_azimuth_deg: [165, 195], elevation_deg: [35, 55]}
    sweep_value: 0.001
  - name: glass_0.003
    lighting: lighting/direct_sunlight.yaml
    lighting_overrides: {window_transmission: 0.003}
    sun_range: {compass_azimuth_deg: [165, 195], elevation_deg: [35, 55]}
    sweep_value: 0.003
  - name: glass_0.01
    lighting: lighting/direct_sunlight.yaml
    lighting_overrides: {window_transmission: 0.01}
    sun_range: {compass_azimuth_deg: [165, 195], elevation_deg: [35, 55]}
    sweep_value: 0.01
  - name: glass_0.03
    lighting: lighting/direct_sunlight.yaml
    lighting_overrides: {window_transmission: 0.03}
    sun_range: {compass_azimuth_deg: [165, 195], elevation_deg: [35, 55]}
    sweep_value: 0.03
  - name: glass_0.1
    lighting: lighting/direct_sunlight.yaml
    lighting_overrides: {window_transmission: 0.1}
    sun_range: {compass_azimuth_deg: [165, 195], elevation_deg: [35, 55]}
    sweep_value: 0.1
  - name: glass_0.3
    lighting: lighting/direct_sunlight.yaml
    lighting_overrides: {window_transmission: 0.3}
    sun_range: {compass_azimuth_deg: [165, 195], elevation_deg: [35, 55]}
    sweep_value: 0.3
  - name: glass_0.8
    lighting: lighting/direct_sunlight.yaml
    lighting_overrides: {window_transmission: 0.8}
    sun_range: {compass_azimuth_deg: [165, 195], elevation_deg: [35, 55]}
    sweep_value: 0.8
