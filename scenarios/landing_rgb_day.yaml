# Emergency landing-spot selection (Eendebak, van Eekeren and den Hollander,
# SPIE 8741): a quadrotor hovering 30 m over a landing area looks straight
# down through its belly camera, finds the largest disc of ground free of
# people and structure, flies over it and lands. The area (lawns, paths,
# buildings, trees, fences, cars) and its crowd are drawn per seed.
# Keys: docs/scenarios.md; the method and its constants: docs/landing.md.
name: landing_rgb_day
description: a hovering quadrotor chooses a landing spot free of people and structure from its downward camera and lands there
tags: [slow, landing]
seed: 1
duration: 120
physics_dt: 0.002
world: landing_area.xml
vehicle_template: quadrotor.xml
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50]
wind: {mean: [1.5, 0, 0], gust_sigma_xy: 1.0, gust_tau_s: 2}

vehicles:
  - name: uav
    start: {position: [0, 0, 30], yaw_deg: 0}
    livery: [0.2, 0.4, 0.85]

# 120 m x 120 m around the vehicle, every structure kind at its defaults,
# 40 % of them within 20 m of the point below (a built-up centre, so the
# point below is often taken); 10 people within 30 m of it (2.8 per
# 1000 m2), a fifth of them standing.
layout: {cluster_fraction: 0.4}
crowd: {people: 10, half_extent_m: 30}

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
      # sigma0 90 keeps the parallax of structure the wander shows
      # (the default 30 damps every persistent difference; docs/landing.md).
      evidence: {sigma0: 90}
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
