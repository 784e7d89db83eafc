# Where the leader pipelines break under occlusion of the leader: both pipelines, 40 s of each
# one's scenario, seeds 1-3, the defect alone on the follower's nose camera
# (docs/sweep.md). Run: build/bin/uavtb sweep examples/sweeps/leader_occlusion.yaml -j 2
name: leader_occlusion
tags: [slow, breakdown]
scenario: ../../scenarios/leader_moments.yaml
seeds: [1, 2, 3]
set: {duration: 40}
variants:
  - {name: leader_moments}
  - {name: color_blob, scenario: ../../scenarios/leader_follower.yaml}
metrics:
  - {metric: formation_error_rms, max: 1.5}
  - {metric: longest_lost_s, max: 1.0}
  - {metric: range_error_rms}
axes:
  - key: cameras[follower/nose].injectors
    label: occluded fraction of the leader
    levels:
      - none
      - [{type: occlusion, fraction_min: 0.05, fraction_max: 0.1, target: leader}]
      - [{type: occlusion, fraction_min: 0.05, fraction_max: 0.2, target: leader}]
      - [{type: occlusion, fraction_min: 0.05, fraction_max: 0.3, target: leader}]
      - [{type: occlusion, fraction_min: 0.05, fraction_max: 0.4, target: leader}]
      - [{type: occlusion, fraction_min: 0.05, fraction_max: 0.5, target: leader}]
