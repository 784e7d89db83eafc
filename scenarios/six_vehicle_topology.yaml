# The six-vehicle topology of Mandava, Regentova and Selvaraj (their Fig. 1):
# vehicle 1 leads; 2 and 3 follow 1, 4 follows 2, 5 and 6 follow 3, each
# watching its own leader through a gimballed camera and the leader_moments
# pipeline (approximate median, Zernike identification against a table of
# its own leader's airframe, mean shift, Zernike pose look-up), 18 m behind
# it, 6 to 12 m to the side and 3 to 6 m below. Every vehicle is a
# different multirotor class with its own livery, so a follower's table
# knows only its own leader. Vehicle 1 flies east, turns 45 degrees left
# at 28 s (10.5 s on the arc) and 31 s later 45 degrees right again, on an
# 80 m radius, over 120 s.
#
# The turn radius: every offset is in the course frame of the follower's
# own leader, so a second-row follower's point swings with the course of a
# first-row follower, and that course swings against each turn by about
# atan(18 / (R -/+ 12)) at its entry and back at its exit (a follower 18 m
# behind its leader flies round the same centre). With R = 40 m (a turn
# radius about the formation's 36 m depth) that is 19 to 33 degrees, 6 to
# 11 m of the second row's point within 1 to 2 s, and the second row was
# 4 to 10 m off for 10 s in every turn (with everything below, worst RMS
# 2.61 m, v5, over the 120 s); R = 80 m takes it to 11 to 15 degrees
# (1.62 m).
#
# Geometry: a follower whose line of sight to its leader passes near
# vehicle 1 sees the two merge (the range from a merged blob is 30 %
# short). Seen from 18 m behind and 12 m to the right of vehicle 3,
# vehicle 1 is exactly behind 3 (as from left of 2, behind 2), so the second
# row flies inside the first row's tracks: 4 right of 2, 5 and 6 left of
# 3, each leader 28 to 34 degrees from vehicle 1 in its follower's view.
# (6 m right of 3, where vehicle 6 first flew, they were 8 degrees apart
# and merged whenever the formation was 2 m off.) 5 flies 3 m below the
# others of its row.
#
# The second row keys its offset on the course of a follower, which noise
# in that follower's commands swings by degrees (18 m behind, a degree is
# 0.3 m): the trackers trust the range from area less (size_sigma_px 2;
# vehicle 5 sees vehicle 3 nearly edge-on, 3) and the leader's
# acceleration less (accel_sigma 1.5), a blob no table entry matches gives
# a bearing only (range_from_width: false), and the first row's heading
# tracker averages over 1 s and turns at most 20 deg/s (vehicle 1 turns at
# 4.3 deg/s). Nobody keys on the second row, so it may pass more noise for
# less lag: its trackers take accel_sigma 3 and its heading trackers 0.5 s
# and 34 deg/s (the course it follows turns at up to 15 deg/s, and with
# 1 s, 20 deg/s and accel_sigma 1.5 the frame lagged it by 6 to 20
# degrees: first turn at R = 40 m, worst RMS 2.50 -> 2.30 m, v4 2.32 ->
# 1.69 m). Every follower flies nose along its own course (beside its
# leader's track: control/formation_controller.h, YawMode), so the second
# row sees its leader's nose turn with the course it estimates.
# Keys: docs/scenarios.md.
name: six_vehicle_topology
description: the paper's Fig. 1 topology (2,3 follow 1; 4 follows 2; 5,6 follow 3) from cameras alone, 120 s, two turns
tags: [slow]
seed: 1
duration: 120
physics_dt: 0.002
metrics_after: 10
world: open_field.xml
vehicle_template: quadrotor.xml

vehicles:
  - name: v1
    start: {position: [0, 0, 36], yaw_deg: 0}
    livery: [1.0, 0.35, 0.0]
    airframe: {class: octo_1000, size_m: 2.0}
    autopilot: {turn_radius_m: 80}   # see above
    path:
      - {position: [200, 0, 36], speed: 6}
      - {position: [380, 180, 36], speed: 6}
      - {position: [900, 180, 36], speed: 6}   # beyond the run: v1 never stops
  - name: v2
    start: {position: [-18, 12, 33], yaw_deg: 0}
    livery: [0.85, 0.1, 0.1]
    airframe: {class: hexa_550, size_m: 2.0}
  - name: v3
    start: {position: [-18, -12, 33], yaw_deg: 0}
    livery: [0.55, 0.1, 0.75]
    airframe: {class: quad_h_cine, size_m: 2.0}
  - name: v4
    start: {position: [-36, 6, 30], yaw_deg: 0}
    livery: [0.1, 0.45, 0.15]
    airframe: {class: hexa_y6_coax, size_m: 2.0}
  - name: v5
    start: {position: [-36, 0, 27], yaw_deg: 0}
    livery: [0.5, 0.25, 0.05]
    airframe: {class: octo_x8_coax, size_m: 2.0}
  - name: v6
    start: {position: [-36, -6, 30], yaw_deg: 0}
    livery: [0.6, 0.05, 0.25]
    airframe: {class: quad_x_450, size_m: 2.0}

cameras:
  - name: nose
    vehicle: v2
    mount: {position: [1.2, 0, 0], rpy_deg: [0, 3, 0]}   # ahead of its own 2 m airframe
    rate_hz: 15
    perception:
      pipeline: leader_moments
      latency_ms: 30
      target: v1
      bgsub: approx_median
      identify: zernike
      track: meanshift
      pose: zernike_lut
      db: 2
      identification: {range_from_width: false}
      tracker: {leader_span_m: 2.0, accel_sigma: 1.5, size_sigma_px: 2.0}
  - name: nose
    vehicle: v3
    mount: {position: [1.2, 0, 0], rpy_deg: [0, 3, 0]}   # ahead of its own 2 m airframe
    rate_hz: 15
    perception:
      pipeline: leader_moments
      latency_ms: 30
      target: v1
      bgsub: approx_median
      identify: zernike
      track: meanshift
      pose: zernike_lut
      db: 2
      identification: {range_from_width: false}
      tracker: {leader_span_m: 2.0, accel_sigma: 1.5, size_sigma_px: 2.0}
  - name: nose
    vehicle: v4
    mount: {position: [1.2, 0, 0], rpy_deg: [0, 3, 0]}   # ahead of its own 2 m airframe
    rate_hz: 15
    perception:
      pipeline: leader_moments
      latency_ms: 30
      target: v2
      bgsub: approx_median
      identify: zernike
      track: meanshift
      pose: zernike_lut
      db: 2
      identification: {range_from_width: false}
      tracker: {leader_span_m: 2.0, accel_sigma: 3.0, size_sigma_px: 2.0}
  - name: nose
    vehicle: v5
    mount: {position: [1.2, 0, 0], rpy_deg: [0, 3, 0]}   # ahead of its own 2 m airframe
    rate_hz: 15
    perception:
      pipeline: leader_moments
      latency_ms: 30
      target: v3
      bgsub: approx_median
      identify: zernike
      track: meanshift
      pose: zernike_lut
      db: 2
      identification: {range_from_width: false}
      tracker: {leader_span_m: 2.0, accel_sigma: 3.0, size_sigma_px: 3.0}
  - name: nose
    vehicle: v6
    mount: {position: [1.2, 0, 0], rpy_deg: [0, 3, 0]}   # ahead of its own 2 m airframe
    rate_hz: 15
    perception:
      pipeline: leader_moments
      latency_ms: 30
      target: v3
      bgsub: approx_median
      identify: zernike
      track: meanshift
      pose: zernike_lut
      db: 2
      identification: {range_from_width: false}
      tracker: {leader_span_m: 2.0, accel_sigma: 3.0, size_sigma_px: 2.0}

controllers:
  - {type: formation, vehicle: v2, camera: nose, offset: [-18, 12, -3],
     gains: {heading_rate_tau_s: 1.0, max_heading_rate: 0.35},
     gimbal: {max_rate_deg_s: 60, pan_limit_deg: 90, tilt_limit_deg: 45}}
  - {type: formation, vehicle: v3, camera: nose, offset: [-18, -12, -3],
     gains: {heading_rate_tau_s: 1.0, max_heading_rate: 0.35},
     gimbal: {max_rate_deg_s: 60, pan_limit_deg: 90, tilt_limit_deg: 45}}
  - {type: formation, vehicle: v4, camera: nose, offset: [-18, -6, -3],
     gains: {heading_rate_tau_s: 0.5, max_heading_rate: 0.6},
     gimbal: {max_rate_deg_s: 60, pan_limit_deg: 90, tilt_limit_deg: 45}}
  - {type: formation, vehicle: v5, camera: nose, offset: [-18, 12, -6],
     gains: {heading_rate_tau_s: 0.5, max_heading_rate: 0.6},
     gimbal: {max_rate_deg_s: 60, pan_limit_deg: 90, tilt_limit_deg: 45}}
  - {type: formation, vehicle: v6, camera: nose, offset: [-18, 6, -3],
     gains: {heading_rate_tau_s: 0.5, max_heading_rate: 0.6},
     gimbal: {max_rate_deg_s: 60, pan_limit_deg: 90, tilt_limit_deg: 45}}

expectations:
  - {metric: formation_error_rms, max: 2.0}     # the worst follower
  - {metric: turn_detection_delay_s, max: 1.0}  # the worst follower and turn
  - {metric: longest_lost_s, max: 1.0}

output: {video: true, record_rate_hz: 25, video_camera: v4/nose}
