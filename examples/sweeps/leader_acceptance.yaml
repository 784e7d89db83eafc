# The camera defects both leader pipelines must survive (issue: perception
# that survives the cameras it is tested with), each alone, at its
# acceptance level: 40 s of each pipeline's scenario, seeds 1-3.
# The axis is the nose camera's whole injector chain; `none` is the clean run.
name: leader_acceptance
tags: [slow, robustness]
scenario: ../../scenarios/leader_moments.yaml
seeds: [1, 2, 3]
set: {duration: 40}
variants:
  - {name: leader_moments}
  - {name: color_blob, scenario: ../../scenarios/leader_follower.yaml}
metrics:
  - {metric: formation_error_rms, max: 1.5}
  - {metric: longest_lost_s, max: 1.0}
  - {metric: formation_error_max}
  - {metric: time_tracked_fraction}
axes:
  - key: cameras[follower/nose].injectors
    label: camera defect
    levels:
      - none
      - [{type: gaussian_noise, variance: 0.02}]
      - [{type: speckle_noise, variance: 0.04}]
      - [{type: poisson_noise}]
      - [{type: motion_blur, length: 11, angle_deg: 0}]
      - [{type: motion_blur, length: 11, angle_deg: 45}]
      - [{type: motion_blur, length: 11, angle_deg: 90}]
      - [{type: exposure_blur, exposure_ms: 16, subframes: 5}]
      - [{type: occlusion, fraction_min: 0.05, fraction_max: 0.3, target: leader}]
      - [{type: illumination_change, rate: 0.1, step_probability: 0.2, step_max: 0.02}]
      - [{type: jpeg, quality: 30}]
      - [{type: frame_drop, probability: 0.2}]
      - [{type: gaussian_noise, variance: 0.05}]
      - [{type: motion_blur, length: 15, angle_deg: 0}]
