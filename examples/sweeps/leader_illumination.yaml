# Where the leader pipelines break under an illumination random walk: both pipelines, 40 s of each
# one's scenario, seeds 1-3, the defect alone on the follower's nose camera
# (docs/sweep.md). The walk's drift rate (log gain per square-root second)
# is the axis; its sudden steps stay at the acceptance's (2 % with
# probability 0.2 per frame), so rate 0 is the steps alone and 0.1 the
# acceptance level. Run: build/bin/uavtb sweep examples/sweeps/leader_illumination.yaml -j 2
name: leader_illumination
tags: [slow, breakdown]
scenario: ../../scenarios/leader_moments.yaml
seeds: [1, 2, 3]
set:
  duration: 40
  "cameras[follower/nose].injectors": [{type: illumination_change, step_probability: 0.2, step_max: 0.02}]
variants:
  - {name: leader_moments}
  - {name: color_blob, scenario: ../../scenarios/leader_follower.yaml}
metrics:
  - {metric: formation_error_rms, max: 1.5}
  - {metric: longest_lost_s, max: 1.0}
  - {metric: range_error_rms}
axes:
  - key: cameras[follower/nose].injectors[illumination_change].rate
    label: illumination drift rate (log gain per square-root second)
    levels: [0, 0.05, 0.1, 0.2, 0.4]
