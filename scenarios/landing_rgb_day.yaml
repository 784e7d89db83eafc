# Emergency landing-spot selection (Eendebak, van Eekeren and den Hollander,
# SPIE 8741): a quadrotor hovering 30 m over the field looks straight down
# through its belly camera, finds the largest disc of ground free of people
# and structure, flies over it and lands. Below it: a house, a tree and a
# shed, and people walking across; straight down is the tree.
# Keys: docs/scenarios.md; the method and its constants: docs/landing.md.
name: landing_rgb_day
description: a hovering quadrotor chooses a landing spot free of people and structure from its downward camera and lands there
tags: [slow, landing]
seed: 1
duration: 75
physics_dt: 0.002
world: open_field.xml
vehicle_template: quadrotor.xml
# Gusts make the hover wander, and only the camera's translation gives the
# parallax that shows structure (docs/landing.md).
wind: {mean: [1.5, 0, 0], gust_sigma_xy: 1.0, gust_tau_s: 2}

vehicles:
  - name: uav
    start: {position: [0, 0, 30], yaw_deg: 0}
    livery: [0.2, 0.4, 0.85]

actors:
  # 3-D structure: a 10 m house, a tree (crown and trunk) beside the
  # vehicle, a 4 m shed; parallax from the hover's wander shows them.
  - {name: house, shape: box, size: [3, 4, 5], rgb: [0.70, 0.62, 0.55],
     path: [{t: 0, position: [-11, -4, 5]}]}
  - {name: tree_crown, shape: sphere, size: [2.5, 2.5, 2.5], rgb: [0.16, 0.30, 0.12],
     path: [{t: 0, position: [2, 1, 7.5]}]}
  - {name: tree_trunk, shape: cylinder, size: [0.3, 2.5, 0.3], rgb: [0.30, 0.22, 0.14],
     path: [{t: 0, position: [2, 1, 2.5]}]}
  - {name: shed, shape: box, size: [2, 2.5, 2], rgb: [0.45, 0.30, 0.20],
     path: [{t: 0, position: [7, -8, 2]}]}
  # People walking at 1.1 to 1.4 m/s across the ground below.
  - {name: walker_1, shape: capsule, size: [0.3, 0.6, 0.3], rgb: [0.15, 0.15, 0.6],
     path: [{t: 0, position: [-14, 2, 0.9]}, {t: 20, position: [12, 4, 0.9]}, {t: 40, position: [-14, 2, 0.9]},
            {t: 60, position: [12, 4, 0.9]}, {t: 80, position: [-14, 2, 0.9]}]}
  - {name: walker_2, shape: capsule, size: [0.3, 0.6, 0.3], rgb: [0.8, 0.8, 0.2],
     path: [{t: 0, position: [-2, 12, 0.9]}, {t: 20, position: [0, -14, 0.9]}, {t: 40, position: [-2, 12, 0.9]},
            {t: 60, position: [0, -14, 0.9]}, {t: 80, position: [-2, 12, 0.9]}]}
  - {name: walker_3, shape: capsule, size: [0.3, 0.6, 0.3], rgb: [0.9, 0.9, 0.9],
     path: [{t: 0, position: [8, 10, 0.9]}, {t: 15, position: [-6, -4, 0.9]}, {t: 30, position: [8, 10, 0.9]},
            {t: 45, position: [-6, -4, 0.9]}, {t: 60, position: [8, 10, 0.9]}, {t: 75, position: [-6, -4, 0.9]}]}

cameras:
  - name: belly
    vehicle: uav
    mount: {position: [0, 0, -0.05], rpy_deg: [0, -90, 0]}
    fovy_deg: 60
    width: 640
    height: 480
    rate_hz: 10
    perception:
      pipeline: landing_spot
      latency_ms: 50

controllers:
  - type: landing
    vehicle: uav
    camera: belly
    rate_hz: 50

expectations:
  - {metric: landing_success, min: 1}
  - {metric: touchdown_clearance_m, min: 2}
  - {metric: time_to_decision_s, max: 8}

output: {video: true, record_rate_hz: 20, video_camera: uav/belly}
