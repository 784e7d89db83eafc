# Where the landing-spot pipeline breaks under Gaussian noise: the belly
# camera of landing_rgb_day, the defect alone, seeds 1-3 (docs/landing.md).
# Run: build/bin/uavtb sweep examples/sweeps/landing_gaussian.yaml -j 2
name: landing_gaussian
tags: [slow, breakdown]
scenario: ../../scenarios/landing_rgb_day.yaml
seeds: [1, 2, 3]
metrics:
  - {metric: landing_success, min: 1}
  - {metric: touchdown_clearance_m, min: 2}
  - {metric: time_to_decision_s, max: 8}
axes:
  - key: cameras[uav/belly].injectors[+gaussian_noise].variance
    label: Gaussian noise variance
    levels: [none, 0.001, 0.005, 0.02]
