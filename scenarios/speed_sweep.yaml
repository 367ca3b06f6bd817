# Success rate against the robot's top speed (v_max of the paper's Eq. 9) in daylight: the paper
# drove its Pioneer 2-AT at its maximum, 0.75 m/s; does the stack do better slower? Each
# condition lowers navigation.velocity.max_linear_mps (the robot's own limit caps it) and is one
# point of the plot (sweep.png). Only the paper's corridor (13 m from entrance to exit): the
# scenario's 60 s time limit leaves the slowest point room there (about 40 s), but not in the
# other corridors (22 m and 18 m from entrance to exit), where a slow robot would fail by the
# clock, not by its navigation.
name: speed_sweep
sweep_axis: top speed v_max, m/s
scenario: paper_trial.yaml
trials: 10
seed: 2013
conditions:
  - name: v_0.35
    navigation: {velocity: {max_linear_mps: 0.35}}
    sweep_value: 0.35
  - name: v_0.45
    navigation: {velocity: {max_linear_mps: 0.45}}
    sweep_value: 0.45
  - name: v_0.55
    navigation: {velocity: {max_linear_mps: 0.55}}
    sweep_value: 0.55
  - name: v_0.65
    navigation: {velocity: {max_linear_mps: 0.65}}
    sweep_value: 0.65
  - name: v_0.75
    navigation: {velocity: {max_linear_mps: 0.75}}
    sweep_value: 0.75
