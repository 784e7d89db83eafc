// Options fields a scenario may override, one table per options struct:
// YAML key, struct member and allowed range (docs/scenarios.md lists them).
// loader_test's OptionTablesTest trips when a struct gains a field that is
// not here.
#pragma once

#include "uavtb/control/formation_controller.h"
#include "uavtb/control/landing_controller.h"
#include "uavtb/perception/pipeline/pipeline.h"
#include "uavtb/render/inject/lens_distortion.h"
#include "uavtb/render/inject/motion_blur.h"
#include "uavtb/render/inject/noise.h"
#include "uavtb/render/inject/occlusion.h"
#include "uavtb/render/inject/photometric.h"
#include "uavtb/render/inject/sensor.h"
#include "uavtb/render/inject/subframe_blur.h"
#include "uavtb/render/inject/timing.h"
#include "uavtb/render/renderer.h"
#include "uavtb/scenarios/config/yaml_reader.h"
#include "uavtb/sim/autopilot.h"
#include "uavtb/sim/layout.h"
#include "uavtb/sim/navigation.h"
#include "uavtb/sim/wind.h"

namespace uavtb::scenarios::option_fields {

using yaml_reader::Above;
using yaml_reader::AboveUpTo;
using yaml_reader::AtLeast;
using yaml_reader::Closed;
using yaml_reader::Exclusive;
using yaml_reader::Field;
using yaml_reader::kAnyNumber;
using yaml_reader::Range;

inline constexpr Range kPositive = Above(0);
inline constexpr Range kNonNegative = AtLeast(0);
inline constexpr Range kUnit = Closed(0, 1);
inline constexpr Range kRate = AboveUpTo(0, 1000);

// Gains may be zero (kd_vel_z is by default); limits, speeds and radii may not.
using sim::AutopilotOptions;
inline constexpr Field<AutopilotOptions> kAutopilotFields[] = {
    {"kp_pos", &AutopilotOptions::kp_pos, kPositive},
    {"max_speed_xy", &AutopilotOptions::max_speed_xy, kPositive},
    {"max_speed_z", &AutopilotOptions::max_speed_z, kPositive},
    {"kp_vel_xy", &AutopilotOptions::kp_vel_xy, kPositive},
    {"ki_vel_xy", &AutopilotOptions::ki_vel_xy, kNonNegative},
    {"kd_vel_xy", &AutopilotOptions::kd_vel_xy, kNonNegative},
    {"kp_vel_z", &AutopilotOptions::kp_vel_z, kPositive},
    {"ki_vel_z", &AutopilotOptions::ki_vel_z, kNonNegative},
    {"kd_vel_z", &AutopilotOptions::kd_vel_z, kNonNegative},
    {"max_accel_xy", &AutopilotOptions::max_accel_xy, kPositive},
    {"max_accel_z", &AutopilotOptions::max_accel_z, kPositive},
    {"max_tilt_deg", &AutopilotOptions::max_tilt_deg, Exclusive(0, 80)},
    {"integrator_limit", &AutopilotOptions::integrator_limit, kNonNegative},
    {"drag_feedforward", &AutopilotOptions::drag_feedforward},
    {"kp_att_rp", &AutopilotOptions::kp_att_rp, kPositive},
    {"kp_att_yaw", &AutopilotOptions::kp_att_yaw, kPositive},
    {"max_rate_rp", &AutopilotOptions::max_rate_rp, kPositive},
    {"max_rate_yaw", &AutopilotOptions::max_rate_yaw, kPositive},
    {"kp_rate_rp", &AutopilotOptions::kp_rate_rp, kPositive},
    {"ki_rate_rp", &AutopilotOptions::ki_rate_rp, kNonNegative},
    {"kd_rate_rp", &AutopilotOptions::kd_rate_rp, kNonNegative},
    {"kp_rate_yaw", &AutopilotOptions::kp_rate_yaw, kPositive},
    {"ki_rate_yaw", &AutopilotOptions::ki_rate_yaw, kNonNegative},
    {"rate_integrator_limit", &AutopilotOptions::rate_integrator_limit, kNonNegative},
    {"acceptance_radius_m", &AutopilotOptions::acceptance_radius_m, kPositive},
    {"lookahead_s", &AutopilotOptions::lookahead_s, kPositive},
    {"path_yaw_rate", &AutopilotOptions::path_yaw_rate, kPositive},
    {"path_decel", &AutopilotOptions::path_decel, kPositive},
    {"turn_radius_m", &AutopilotOptions::turn_radius_m, kNonNegative},
};

using perception::ColorBlobOptions;
inline constexpr Field<ColorBlobOptions> kDetectorFields[] = {
    {"h_min", &ColorBlobOptions::h_min, Closed(0, 179)},
    {"h_max", &ColorBlobOptions::h_max, Closed(0, 179)},
    {"s_min", &ColorBlobOptions::s_min, Closed(0, 255)},
    {"s_max", &ColorBlobOptions::s_max, Closed(0, 255)},
    {"v_min", &ColorBlobOptions::v_min, Closed(0, 255)},
    {"v_max", &ColorBlobOptions::v_max, Closed(0, 255)},
    {"min_area_px", &ColorBlobOptions::min_area_px, AtLeast(1)},
    {"morph_kernel_px", &ColorBlobOptions::morph_kernel_px, Closed(0, 31)},
    {"merge_gap_px", &ColorBlobOptions::merge_gap_px, Closed(0, 100)},
    {"subpixel_edges", &ColorBlobOptions::subpixel_edges},
    {"edge_level", &ColorBlobOptions::edge_level, Exclusive(0, 1)},
};

// The noise-aware front end of both leader pipelines (segment/noise.h).
using perception::NoiseAdaptOptions;
inline constexpr Field<NoiseAdaptOptions> kAdaptFields[] = {
    {"enabled", &NoiseAdaptOptions::enabled},
    {"noise_floor", &NoiseAdaptOptions::noise_floor, kNonNegative},
    {"blur_ratio", &NoiseAdaptOptions::blur_ratio, kPositive},
    {"max_blur_px", &NoiseAdaptOptions::max_blur_px, Closed(0.8, 10)},
    {"threshold_k", &NoiseAdaptOptions::threshold_k, kNonNegative},
};

using perception::FigureGroundOptions;
inline constexpr Field<FigureGroundOptions> kFigureGroundFields[] = {
    {"threshold_min", &FigureGroundOptions::threshold_min, kNonNegative},
    {"window_widths_x", &FigureGroundOptions::window_widths_x, kPositive},
    {"window_widths_y", &FigureGroundOptions::window_widths_y, kPositive},
    {"window_min_px", &FigureGroundOptions::window_min_px, AtLeast(8)},
    {"background_widths", &FigureGroundOptions::background_widths, kPositive},
    {"min_area_fraction", &FigureGroundOptions::min_area_fraction, kNonNegative},
    {"max_area_fraction", &FigureGroundOptions::max_area_fraction, kPositive},
    {"colour_margin", &FigureGroundOptions::colour_margin, kNonNegative},
    {"colour_k", &FigureGroundOptions::colour_k, kNonNegative},
    {"edge_level", &FigureGroundOptions::edge_level, Exclusive(0, 1)},
};

using perception::LeaderTrackerOptions;
inline constexpr Field<LeaderTrackerOptions> kTrackerFields[] = {
    {"leader_span_m", &LeaderTrackerOptions::leader_span_m, kPositive},
    {"quad_x_aspect", &LeaderTrackerOptions::quad_x_aspect},
    {"leader_rotor_radius_m", &LeaderTrackerOptions::leader_rotor_radius_m, kNonNegative},
    {"width_correction_px", &LeaderTrackerOptions::width_correction_px, Closed(-2, 2)},
    {"min_width_px", &LeaderTrackerOptions::min_width_px, AtLeast(0.5)},
    {"bearing_sigma_px", &LeaderTrackerOptions::bearing_sigma_px, kPositive},
    {"size_sigma_px", &LeaderTrackerOptions::size_sigma_px, kPositive},
    {"accel_sigma", &LeaderTrackerOptions::accel_sigma, kPositive},
    {"init_speed_sigma", &LeaderTrackerOptions::init_speed_sigma, kPositive},
    {"coast_s", &LeaderTrackerOptions::coast_s, kNonNegative},
    {"gate_sigma", &LeaderTrackerOptions::gate_sigma, kPositive},
    {"min_heading_speed", &LeaderTrackerOptions::min_heading_speed, kNonNegative},
};

using sim::WindOptions;
inline constexpr Field<WindOptions> kWindFields[] = {
    {"mean", &WindOptions::mean_world},
    {"gust_sigma_xy", &WindOptions::gust_sigma_xy, kNonNegative},
    {"gust_sigma_z", &WindOptions::gust_sigma_z, kNonNegative},
    {"gust_tau_s", &WindOptions::gust_tau_s, kPositive},
};

// layout: the landing area's seeded structure (sim/layout.h).
using sim::LandingAreaOptions;
inline constexpr Field<LandingAreaOptions> kLandingAreaFields[] = {
    {"half_extent_m", &LandingAreaOptions::half_extent_m, kPositive},
    {"centre_x_m", &LandingAreaOptions::centre_x_m},
    {"centre_y_m", &LandingAreaOptions::centre_y_m},
    {"lawns", &LandingAreaOptions::lawns, Closed(0, 500)},
    {"paths", &LandingAreaOptions::paths, Closed(0, 500)},
    {"buildings", &LandingAreaOptions::buildings, Closed(0, 500)},
    {"building_height_m", &LandingAreaOptions::building_height_m, kPositive},
    {"building_half_size_m", &LandingAreaOptions::building_half_size_m, kPositive},
    {"trees", &LandingAreaOptions::trees, Closed(0, 500)},
    {"tree_height_m", &LandingAreaOptions::tree_height_m, kPositive},
    {"fences", &LandingAreaOptions::fences, Closed(0, 500)},
    {"fence_height_m", &LandingAreaOptions::fence_height_m, kPositive},
    {"fence_length_m", &LandingAreaOptions::fence_length_m, kPositive},
    {"parked_cars", &LandingAreaOptions::parked_cars, Closed(0, 500)},
    {"driving_cars", &LandingAreaOptions::driving_cars, Closed(0, 500)},
    {"car_speed_mps", &LandingAreaOptions::car_speed_mps, kPositive},
    {"gap_m", &LandingAreaOptions::gap_m, kNonNegative},
    {"keep_clear_radius_m", &LandingAreaOptions::keep_clear_radius_m, kNonNegative},
    {"cluster_fraction", &LandingAreaOptions::cluster_fraction, kUnit},
    {"cluster_radius_m", &LandingAreaOptions::cluster_radius_m, kPositive},
};

// crowd: people on seeded correlated random walks (sim/layout.h).
using sim::CrowdOptions;
inline constexpr Field<CrowdOptions> kCrowdFields[] = {
    {"people", &CrowdOptions::people, Closed(0, 1000)},
    {"half_extent_m", &CrowdOptions::half_extent_m, kPositive},
    {"centre_x_m", &CrowdOptions::centre_x_m},
    {"centre_y_m", &CrowdOptions::centre_y_m},
    {"speed_mps", &CrowdOptions::speed_mps, kPositive},
    {"standing_fraction", &CrowdOptions::standing_fraction, kUnit},
    {"heading_sigma_rad", &CrowdOptions::heading_sigma_rad, kNonNegative},
    {"step_s", &CrowdOptions::step_s, AboveUpTo(0, 10)},
    {"temperature_k", &CrowdOptions::temperature_k, kPositive},
};

// navigation: every key but `model` (docs/scenarios.md, navigation).
using sim::NavigationOptions;
inline constexpr Field<NavigationOptions> kNavigationFields[] = {
    {"rate_hz", &NavigationOptions::rate_hz, kRate},
    {"latency_ms", &NavigationOptions::latency_ms, Closed(0, 1000)},
    {"position_sigma_m", &NavigationOptions::position_sigma_m, kNonNegative},
    {"vertical_sigma_m", &NavigationOptions::vertical_sigma_m, kNonNegative},
    {"position_bias_sigma_m", &NavigationOptions::position_bias_sigma_m, kNonNegative},
    {"vertical_bias_sigma_m", &NavigationOptions::vertical_bias_sigma_m, kNonNegative},
    {"position_bias_tau_s", &NavigationOptions::position_bias_tau_s, kPositive},
    {"velocity_sigma", &NavigationOptions::velocity_sigma, kNonNegative},
    {"attitude_sigma_deg", &NavigationOptions::attitude_sigma_deg, kNonNegative},
    {"attitude_bias_sigma_deg", &NavigationOptions::attitude_bias_sigma_deg, kNonNegative},
    {"heading_bias_sigma_deg", &NavigationOptions::heading_bias_sigma_deg, kNonNegative},
    {"attitude_bias_tau_s", &NavigationOptions::attitude_bias_tau_s, kPositive},
    {"rate_sigma_deg_s", &NavigationOptions::rate_sigma_deg_s, kNonNegative},
    {"dropout_every_s", &NavigationOptions::dropout_every_s, kNonNegative},
    {"dropout_s", &NavigationOptions::dropout_s, kNonNegative},
    {"dropout_start_s", &NavigationOptions::dropout_start_s, kNonNegative},
    {"dropout_drift_mps", &NavigationOptions::dropout_drift_mps, kNonNegative},
};

using control::FormationOptions;
inline constexpr Field<FormationOptions> kGainFields[] = {
    {"kp", &FormationOptions::kp, kPositive},
    {"ki", &FormationOptions::ki, kNonNegative},
    {"kd", &FormationOptions::kd, kNonNegative},
    {"kff", &FormationOptions::kff, kNonNegative},
    {"heading_rate_ff", &FormationOptions::heading_rate_ff, kNonNegative},
    {"heading_rate_tau_s", &FormationOptions::heading_rate_tau_s, kNonNegative},
    {"max_heading_rate", &FormationOptions::max_heading_rate, kPositive},
    {"heading_rate_min_speed", &FormationOptions::heading_rate_min_speed, kNonNegative},
};
inline constexpr Field<FormationOptions> kLimitFields[] = {
    {"integrator", &FormationOptions::integrator_limit, kNonNegative},
    {"max_speed", &FormationOptions::max_speed, kPositive},
    {"max_climb", &FormationOptions::max_climb, kPositive},
    {"max_extrapolation_s", &FormationOptions::max_extrapolation_s, kNonNegative},
};
inline constexpr Field<FormationOptions> kLostFields[] = {
    {"hold_s", &FormationOptions::lost_hold_s, kNonNegative},
};

using control::LandingOptions;
inline constexpr Field<LandingOptions> kLandingFields[] = {
    {"min_eval_s", &LandingOptions::min_eval_s, kNonNegative},
    {"wander_radius_m", &LandingOptions::wander_radius_m, kNonNegative},
    {"wander_speed", &LandingOptions::wander_speed, Closed(0, 10)},
    {"accept_frames", &LandingOptions::accept_frames, Closed(1, 1000)},
    {"stable_m", &LandingOptions::stable_m, kNonNegative},
    {"search_after_s", &LandingOptions::search_after_s, kNonNegative},
    {"translate_speed", &LandingOptions::translate_speed, kPositive},
    {"arrive_m", &LandingOptions::arrive_m, kPositive},
    {"descend_speed", &LandingOptions::descend_speed, kPositive},
    {"abort_radius_m", &LandingOptions::abort_radius_m, kNonNegative},
    {"abort_frames", &LandingOptions::abort_frames, Closed(1, 1000)},
    {"relocate_below_m", &LandingOptions::relocate_below_m, kNonNegative},
    {"relocate_climb_m", &LandingOptions::relocate_climb_m, kNonNegative},
    {"commit_height_m", &LandingOptions::commit_height_m, kNonNegative},
    {"touchdown_height_m", &LandingOptions::touchdown_height_m, kNonNegative},
    {"landed_speed", &LandingOptions::landed_speed, kNonNegative},
    {"landed_s", &LandingOptions::landed_s, kNonNegative},
    {"search_legs", &LandingOptions::search_legs, Closed(0, 1000)},
    {"search_leg_m", &LandingOptions::search_leg_m, kPositive},
    {"forced_speed", &LandingOptions::forced_speed, kPositive},
    {"kp", &LandingOptions::kp, kPositive},
    {"ground_height_m", &LandingOptions::ground_height_m},
};

using render::GaussianNoiseOptions;
inline constexpr Field<GaussianNoiseOptions> kGaussianNoiseFields[] = {
    {"mean", &GaussianNoiseOptions::mean, Closed(-1, 1)},
    {"variance", &GaussianNoiseOptions::variance, kNonNegative},
};
using render::SpeckleNoiseOptions;
inline constexpr Field<SpeckleNoiseOptions> kSpeckleNoiseFields[] = {
    {"variance", &SpeckleNoiseOptions::variance, kNonNegative},
};
using render::MotionBlurOptions;
inline constexpr Field<MotionBlurOptions> kMotionBlurFields[] = {
    {"length", &MotionBlurOptions::length, Closed(1, 255)},
    {"angle_deg", &MotionBlurOptions::angle_deg, kAnyNumber},
};
using render::IrOptions;
inline constexpr Field<IrOptions> kIrFields[] = {
    {"default_temperature_k", &IrOptions::default_temperature_k, kPositive},
    {"sky_temperature_k", &IrOptions::sky_temperature_k, kPositive},
    {"range_min_k", &IrOptions::range_min_k, kPositive},
    {"range_max_k", &IrOptions::range_max_k, kPositive},
    {"gain", &IrOptions::gain, kPositive},
    {"agc_low_percent", &IrOptions::agc_low_percent, Closed(0, 100)},
    {"agc_high_percent", &IrOptions::agc_high_percent, Closed(0, 100)},
};  // and `agc: linear | fixed`, read by the loader

using render::DefocusOptions;
inline constexpr Field<DefocusOptions> kDefocusFields[] = {
    {"radius", &DefocusOptions::radius, Closed(0, 255)},
};
using render::LensDistortionOptions;
inline constexpr Field<LensDistortionOptions> kLensDistortionFields[] = {
    {"k1", &LensDistortionOptions::k1, Closed(-10, 10)},
    {"k2", &LensDistortionOptions::k2, Closed(-10, 10)},
    {"p1", &LensDistortionOptions::p1, Closed(-1, 1)},
    {"p2", &LensDistortionOptions::p2, Closed(-1, 1)},
};
using render::VignettingOptions;
inline constexpr Field<VignettingOptions> kVignettingFields[] = {
    {"strength", &VignettingOptions::strength, kUnit},
};
using render::GammaExposureOptions;
inline constexpr Field<GammaExposureOptions> kGammaExposureFields[] = {
    {"gain", &GammaExposureOptions::gain, Exclusive(0, 100)},
    {"gamma", &GammaExposureOptions::gamma, Exclusive(0, 10)},
};
using render::IlluminationChangeOptions;
inline constexpr Field<IlluminationChangeOptions> kIlluminationChangeFields[] = {
    {"rate", &IlluminationChangeOptions::rate, kNonNegative},
    {"step_probability", &IlluminationChangeOptions::step_probability, kUnit},
    {"step_max", &IlluminationChangeOptions::step_max, kNonNegative},
    {"initial_gain", &IlluminationChangeOptions::initial_gain, kPositive},
    {"min_gain", &IlluminationChangeOptions::min_gain, kPositive},
    {"max_gain", &IlluminationChangeOptions::max_gain, kPositive},
};
using render::JpegOptions;
inline constexpr Field<JpegOptions> kJpegFields[] = {
    {"quality", &JpegOptions::quality, Closed(1, 100)},
};
using render::DeadPixelsOptions;
inline constexpr Field<DeadPixelsOptions> kDeadPixelsFields[] = {
    {"fraction", &DeadPixelsOptions::fraction, kUnit},
    {"hot_fraction", &DeadPixelsOptions::hot_fraction, kUnit},
};
using render::FixedPatternNoiseOptions;
inline constexpr Field<FixedPatternNoiseOptions> kFixedPatternNoiseFields[] = {
    {"gain_sigma", &FixedPatternNoiseOptions::gain_sigma, kNonNegative},
    {"offset_sigma", &FixedPatternNoiseOptions::offset_sigma, kNonNegative},
    {"column_sigma", &FixedPatternNoiseOptions::column_sigma, kNonNegative},
};
using render::OcclusionOptions;
inline constexpr Field<OcclusionOptions> kOcclusionFields[] = {
    {"fraction_min", &OcclusionOptions::fraction_min, kUnit},
    {"fraction_max", &OcclusionOptions::fraction_max, kUnit},
    {"target", &OcclusionOptions::target},
    {"value", &OcclusionOptions::value, Closed(0, 255)},
};
using render::FrameDropOptions;
inline constexpr Field<FrameDropOptions> kFrameDropFields[] = {
    {"probability", &FrameDropOptions::probability, kUnit},
};
using render::FrameFreezeOptions;
inline constexpr Field<FrameFreezeOptions> kFrameFreezeFields[] = {
    {"probability", &FrameFreezeOptions::probability, kUnit},
    {"max_frames", &FrameFreezeOptions::max_frames, Closed(1, 10000)},
};
using render::LatencyJitterOptions;
inline constexpr Field<LatencyJitterOptions> kLatencyJitterFields[] = {
    {"sigma_ms", &LatencyJitterOptions::sigma_ms, Closed(0, 10000)},
};
using render::ExposureBlurOptions;
inline constexpr Field<ExposureBlurOptions> kExposureBlurFields[] = {
    {"exposure_ms", &ExposureBlurOptions::exposure_ms, AboveUpTo(0, 1000)},
    {"subframes", &ExposureBlurOptions::subframes, Closed(2, 64)},
};
using render::RollingShutterOptions;
inline constexpr Field<RollingShutterOptions> kRollingShutterFields[] = {
    {"readout_ms", &RollingShutterOptions::readout_ms, AboveUpTo(0, 1000)},
    {"bands", &RollingShutterOptions::bands, Closed(2, 256)},
};

}  // namespace uavtb::scenarios::option_fields
