# The robustness guard the test suite runs (tag fast, CTest
# regress_robustness_fast): the acceptance's noise and compression levels
# that both leader pipelines hold today, 15 s of each, seed 1. The full
# acceptance is leader_acceptance.yaml (docs/sweep.md).
name: robustness_fast
tags: [fast]
scenario: ../../scenarios/leader_follower_short.yaml
seeds: [1]
set: {duration: 15, metrics_after: 5}
variants:
  - {name: color_blob}
  - {name: leader_moments, scenario: ../../scenarios/leader_moments.yaml}
metrics:
  - {metric: formation_error_rms, max: 1.5}
  - {metric: longest_lost_s, max: 1.0}
axes:
  - key: cameras[follower/nose].injectors
    label: camera defect
    levels:
      - [{type: gaussian_noise, variance: 0.02}]
      - [{type: speckle_noise, variance: 0.04}]
      - [{type: poisson_noise}]
      - [{type: jpeg, quality: 30}]
      - [{type: frame_drop, probability: 0.2}]
