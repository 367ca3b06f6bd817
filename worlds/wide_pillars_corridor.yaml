# A wider corridor with pillars standing out of both walls (the paper's "two other testing
# corridors", second of two): the skirting line breaks at every pillar. Its walls run on 5 m past
# the exit line, beyond the Kinect's 4 m range, so that the trial is judged inside the walls.
# Frames and units as in paper_corridor.yaml.
name: wide_pillars_corridor
corridor:
  length_m: 24.0
  width_m: 3.2
  wall_height_m: 3.0
  wall_thickness_m: 0.15
bearing_deg: 270  # runs west: its left wall and windows face south, to the noon sun
skirting:
  height_m: 0.12
  thickness_m: 0.02
entrance_x_m: 1.0
exit_x_m: 19.0
pillars:
  - {name: pillar_r1, wall: right, center_x_m: 4.0, width_m: 0.45, depth_m: 0.25}
  - {name: pillar_l1, wall: left, center_x_m: 4.0, width_m: 0.45, depth_m: 0.25}
  - {name: pillar_r2, wall: right, center_x_m: 10.0, width_m: 0.45, depth_m: 0.25}
  - {name: pillar_l2, wall: left, center_x_m: 10.0, width_m: 0.45, depth_m: 0.25}
  - {name: pillar_r3, wall: right, center_x_m: 16.0, width_m: 0.45, depth_m: 0.25}
  - {name: pillar_l3, wall: left, center_x_m: 16.0, width_m: 0.45, depth_m: 0.25}
windows:
  - {name: window_1, wall: left, center_x_m: 7.0, width_m: 2.4, sill_height_m: 0.8, height_m: 1.8}
  - {name: window_2, wall: left, center_x_m: 13.0, width_m: 2.4, sill_height_m: 0.8, height_m: 1.8}
boxes:
  - {name: box_1, size_m: [0.45, 0.45, 0.50], position_m: [7.0, -1.0], mass_kg: 5.0}
  - {name: box_2, size_m: [0.60, 0.40, 0.40], position_m: [13.0, 0.2], yaw_deg: 25, mass_kg: 5.0}
