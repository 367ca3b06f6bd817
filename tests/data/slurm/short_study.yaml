# 12 short trials in two conditions, for tests/tools/slurm_study_test.sh: sharded over a Slurm
# job array and merged, they must equal one unsharded run byte for byte. A two-point sweep, so
# that the merge's sweep.png is compared too.
name: short_study
sweep_axis: sun irradiance, W/m^2
scenario: short_trial.yaml
trials: 6
seed: 9
conditions:
  - name: daylight
    sweep_value: 0
  - name: direct_sunlight
    lighting: ../../../scenarios/lighting/direct_sunlight.yaml
    sweep_value: 25
