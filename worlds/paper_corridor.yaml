# The paper's testing corridor (Section V): about 15 m long and 2.5 m wide, windows along one
# side; its walls run on 5 m past the exit line (19 m in all), beyond the Kinect's 4 m range, so
# that the trial is judged inside the walls. World frame: x from the entrance end along the
# corridor, y to the left (y = 0 on the centre line), z up. Lengths in metres, angles in degrees.
name: paper_corridor
corridor:
  length_m: 19.0
  width_m: 2.5
  wall_height_m: 2.7
  wall_thickness_m: 0.12
bearing_deg: 270  # runs west: its left wall and windows face south, to the noon sun
skirting:
  height_m: 0.10
  thickness_m: 0.015
entrance_x_m: 1.0
exit_x_m: 14.0
windows:  # office windows on the left wall; the sun comes in through them
  - {name: window_1, wall: left, center_x_m: 2.5, width_m: 1.6, sill_height_m: 0.9, height_m: 1.4}
  - {name: window_2, wall: left, center_x_m: 5.5, width_m: 1.6, sill_height_m: 0.9, height_m: 1.4}
  - {name: window_3, wall: left, center_x_m: 8.5, width_m: 1.6, sill_height_m: 0.9, height_m: 1.4}
  - {name: window_4, wall: left, center_x_m: 11.5, width_m: 1.6, sill_height_m: 0.9, height_m: 1.4}
boxes:
  # In the robot's path, as in the paper's Fig. 7: centred where its right side runs when it keeps
  # td = 0.3 m from the right wall.
  - {name: box_on_path, size_m: [0.40, 0.40, 0.45], position_m: [6.0, -0.95], mass_kg: 4.0}
  - {name: box_left, size_m: [0.50, 0.35, 0.60], position_m: [10.0, 0.85], yaw_deg: 10, mass_kg: 6.0}
