# The sweep the test suite runs (tag fast): the short colour-blob scenario,
# 10 s, one seed, clean against the mildest Gaussian noise.
name: fast
tags: [fast]
scenario: ../../scenarios/leader_follower_short.yaml
seeds: [1]
set: {duration: 10, metrics_after: 3}
metrics:
  - {metric: formation_error_rms, max: 1.5}
  - {metric: longest_lost_s, max: 1.0}
axes:
  - key: cameras[follower/nose].injectors[+gaussian_noise].variance
    levels: [none, 0.001]
    label: Gaussian noise variance
