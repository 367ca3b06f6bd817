# The paper's testing corridor with its windows in the right wall, the wall the robot follows
# (paper_corridor.yaml has them in the left one): for sun_geometry_sweep_followed_wall.yaml, so
# that the sun can fall beside the skirting the robot follows. Like it, 19 m long: the walls run
# on 5 m past the exit line, beyond the Kinect's 4 m range, so that the trial is judged inside the
# walls. Frame and units as paper_corridor.
name: paper_corridor_right_windows
corridor:
  length_m: 19.0
  width_m: 2.5
  wall_height_m: 2.7
  wall_thickness_m: 0.12
bearing_deg: 90  # runs east: its right wall and windows face south, to the noon sun
skirting:
  height_m: 0.10
  thickness_m: 0.015
entrance_x_m: 1.0
exit_x_m: 14.0
windows:  # the same windows in the right wall, the one the robot follows
  - {name: window_1, wall: right, center_x_m: 2.5, width_m: 1.6, sill_height_m: 0.9, height_m: 1.4}
  - {name: window_2, wall: right, center_x_m: 5.5, width_m: 1.6, sill_height_m: 0.9, height_m: 1.4}
  - {name: window_3, wall: right, center_x_m: 8.5, width_m: 1.6, sill_height_m: 0.9, height_m: 1.4}
  - {name: window_4, wall: right, center_x_m: 11.5, width_m: 1.6, sill_height_m: 0.9, height_m: 1.4}
boxes:
  # In the robot's path, as in the paper's Fig. 7: centred where its right side runs when it keeps
  # td = 0.3 m from the right wall.
  - {name: box_on_path, size_m: [0.40, 0.40, 0.45], position_m: [6.0, -0.95], mass_kg: 4.0}
  - {name: box_left, size_m: [0.50, 0.35, 0.60], position_m: [10.0, 0.85], yaw_deg: 10, mass_kg: 6.0}
