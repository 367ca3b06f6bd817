# A short piece of the paper's corridor for the Slurm test: a trial takes a few simulated seconds,
# so a 12-trial study runs in seconds of CPU. One window for the sun, one box near the path. The
# exit line is at 3.5 m; the walls run on 5 m past it, beyond the Kinect's 4 m range.
name: short_corridor
corridor:
  length_m: 8.5
  width_m: 2.5
  wall_height_m: 2.7
  wall_thickness_m: 0.12
skirting:
  height_m: 0.10
  thickness_m: 0.015
entrance_x_m: 1.0
exit_x_m: 3.5
windows:
  - {name: window_1, wall: left, center_x_m: 2.5, width_m: 1.6, sill_height_m: 0.9, height_m: 1.4}
boxes:
  - {name: box_left, size_m: [0.40, 0.40, 0.45], position_m: [3.0, 0.8], mass_kg: 4.0}
