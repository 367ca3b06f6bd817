# 12 short trials in two conditions, for tests/tools/slurm_study_test.sh: sharded over a Slurm
# job array and merged, they must equal one unsharded run byte for byte.
name: short_study
scenario: short_trial.yaml
trials: 6
seed: 9
conditions:
  - name: daylight
  - name: direct_sunlight
    lighting: ../../../scenarios/lighting/direct_sunlight.yaml
