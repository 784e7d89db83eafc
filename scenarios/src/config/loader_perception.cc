#include "loader_perception.h"

#include <string>

#include "uavtb/perception/dm642/leader_kernels.h"
#include "uavtb/perception/pose/pose_table.h"
#include "uavtb/scenarios/config/option_fields.h"

namespace uavtb::scenarios {
namespace {

namespace fs = std::filesystem;
using yaml_reader::AtLeast;
using yaml_reader::Closed;
using yaml_reader::Field;
using yaml_reader::Keys;
using yaml_reader::Map;
using yaml_reader::ReadFields;
using yaml_reader::Value;
using namespace option_fields;  // NOLINT: the tables and ranges read as a schema

using perception::StabilizerOptions;
constexpr Field<StabilizerOptions> kStabilizerFields[] = {
    {"downscale", &StabilizerOptions::downscale, Closed(1, 16)},
    {"max_corners", &StabilizerOptions::max_corners, Closed(4, 100000)},
    {"quality_level", &StabilizerOptions::quality_level, kPositive},
    {"min_distance_px", &StabilizerOptions::min_distance_px, kNonNegative},
    {"corner_block_size", &StabilizerOptions::corner_block_size, Closed(1, 31)},
    {"corner_level", &StabilizerOptions::corner_level, Closed(0, 8)},
    {"lk_window_px", &StabilizerOptions::lk_window_px, Closed(3, 101)},
    {"pyramid_levels", &StabilizerOptions::pyramid_levels, Closed(0, 8)},
    {"lk_max_iterations", &StabilizerOptions::lk_max_iterations, Closed(1, 1000)},
    {"lk_epsilon_px", &StabilizerOptions::lk_epsilon_px, kPositive},
    {"ransac_reproj_threshold_px", &StabilizerOptions::ransac_reproj_threshold_px, kPositive},
    {"min_inliers", &StabilizerOptions::min_inliers, Closed(4, 100000)},
    {"max_area_change", &StabilizerOptions::max_area_change, kPositive},
    {"harris_k", &StabilizerOptions::harris_k, kPositive},
    {"keep_tracks", &StabilizerOptions::keep_tracks},
    {"redetect_below_tracks", &StabilizerOptions::redetect_below_tracks, Closed(0, 10000)},
    {"redetect_every_frames", &StabilizerOptions::redetect_every_frames, Closed(1, 100000)},
    {"grid_step_px", &StabilizerOptions::grid_step_px, kNonNegative},
};

using perception::FrameDifferenceOptions;
constexpr Field<FrameDifferenceOptions> kFrameDifferenceFields[] = {
    {"threshold", &FrameDifferenceOptions::threshold, Closed(0, 254)},
    {"open_kernel_px", &FrameDifferenceOptions::open_kernel_px, Closed(0, 15)},
};
using perception::ApproxMedianOptions;
constexpr Field<ApproxMedianOptions> kApproxMedianFields[] = {
    {"threshold", &ApproxMedianOptions::threshold, Closed(0, 254)},
    {"update_every_n_frames", &ApproxMedianOptions::update_every_n_frames, Closed(1, 10000)},
    {"open_kernel_px", &ApproxMedianOptions::open_kernel_px, Closed(0, 15)},
};
using perception::MixtureOfGaussiansOptions;
constexpr Field<MixtureOfGaussiansOptions> kMogFields[] = {
    {"history", &MixtureOfGaussiansOptions::history, Closed(1, 1000000)},
    {"learning_rate", &MixtureOfGaussiansOptions::learning_rate, Closed(-1, 1)},
    {"var_threshold", &MixtureOfGaussiansOptions::var_threshold, kPositive},
    {"var_threshold_gen", &MixtureOfGaussiansOptions::var_threshold_gen, kPositive},
    {"n_mixtures", &MixtureOfGaussiansOptions::n_mixtures, Closed(1, 8)},
    {"background_ratio", &MixtureOfGaussiansOptions::background_ratio, kUnit},
    {"var_init", &MixtureOfGaussiansOptions::var_init, kPositive},
    {"var_min", &MixtureOfGaussiansOptions::var_min, kPositive},
    {"var_max", &MixtureOfGaussiansOptions::var_max, kPositive},
    {"complexity_reduction", &MixtureOfGaussiansOptions::complexity_reduction, kNonNegative},
    {"open_kernel_px", &MixtureOfGaussiansOptions::open_kernel_px, Closed(0, 15)},
};

using perception::RunningGaussianOptions;
constexpr Field<RunningGaussianOptions> kBackgroundFields[] = {
    {"alpha", &RunningGaussianOptions::alpha, yaml_reader::AboveUpTo(0, 1)},
    {"variance_max", &RunningGaussianOptions::variance_max, kPositive},
};
using perception::ObstacleEvidenceOptions;
constexpr Field<ObstacleEvidenceOptions> kEvidenceFields[] = {
    {"weight_by_variance", &ObstacleEvidenceOptions::weight_by_variance},
    {"sigma0", &ObstacleEvidenceOptions::sigma0, kPositive},
    {"box_px", &ObstacleEvidenceOptions::box_px, Closed(1, 15)},
};
using perception::ObstacleCutOptions;
constexpr Field<ObstacleCutOptions> kCutFields[] = {
    {"scale", &ObstacleCutOptions::scale, Closed(1, 16)},
    {"tau", &ObstacleCutOptions::tau, kNonNegative},
    {"lambda", &ObstacleCutOptions::lambda, kNonNegative},
};
using perception::SpotSelectionOptions;
constexpr Field<SpotSelectionOptions> kSelectionFields[] = {
    {"history", &SpotSelectionOptions::history, Closed(1, 1000)},
    {"lambda_c", &SpotSelectionOptions::lambda_c, kNonNegative},
};
using perception::LandingSpotOptions;
constexpr Field<LandingSpotOptions> kLandingSpotFields[] = {
    {"required_radius_m", &LandingSpotOptions::required_radius_m, kPositive},
    {"ground_height_m", &LandingSpotOptions::ground_height_m},
    {"centre_at_nadir", &LandingSpotOptions::centre_at_nadir},
    {"warmup_frames", &LandingSpotOptions::warmup_frames, Closed(0, 10000)},
};
struct NucBlock {
  bool enabled = false;
  double mu = 0, gate = 0;
};
constexpr Field<NucBlock> kNucFields[] = {
    {"enabled", &NucBlock::enabled},
    {"mu", &NucBlock::mu, kPositive},
    {"gate", &NucBlock::gate, kPositive},
};

using Dm642Model = LeaderMomentsConfig::Dm642Model;
constexpr Field<Dm642Model> kDm642ModelFields[] = {
    {"cpu_clock_mhz", &Dm642Model::cpu_clock_mhz, kPositive},
    {"emif_efficiency", &Dm642Model::emif_efficiency, kPositive},
    {"extra_ms", &Dm642Model::extra_ms, kNonNegative},
};

using perception::LeaderMomentsOptions;
constexpr Field<LeaderMomentsOptions> kSegmentFields[] = {
    {"threshold", &LeaderMomentsOptions::threshold, Closed(0, 254)},
    {"close_kernel_px", &LeaderMomentsOptions::close_kernel_px, Closed(0, 15)},
    {"min_area_px", &LeaderMomentsOptions::min_area_px, AtLeast(1)},
    {"merge_gap_px", &LeaderMomentsOptions::merge_gap_px, Closed(0, 100)},
    {"window_growth", &LeaderMomentsOptions::window_growth, Closed(0, 5)},
    {"window_pad_px", &LeaderMomentsOptions::window_pad_px, Closed(0, 100)},
    {"search_margin_m", &LeaderMomentsOptions::search_margin_m, kNonNegative},
    {"max_missed_frames", &LeaderMomentsOptions::max_missed_frames, Closed(0, 1000)},
    {"compensate_gain", &LeaderMomentsOptions::compensate_gain},
};
constexpr Field<LeaderMomentsOptions> kIdentificationFields[] = {
    {"max_distance", &LeaderMomentsOptions::max_identify_distance, kPositive},
    {"max_pose_distance", &LeaderMomentsOptions::max_pose_distance, kPositive},
    {"range_from_width", &LeaderMomentsOptions::range_from_width},
    {"every_n_frames", &LeaderMomentsOptions::identify_every_n_frames, Closed(1, 1000)},
    {"object", &LeaderMomentsOptions::leader_object, AtLeast(0)},
};

using perception::MeanShiftTrackerOptions;
constexpr Field<MeanShiftTrackerOptions> kMeanShiftFields[] = {
    {"bins", &MeanShiftTrackerOptions::bins, Closed(2, 256)},
    {"min_saturation", &MeanShiftTrackerOptions::min_saturation, Closed(0, 255)},
    {"min_value", &MeanShiftTrackerOptions::min_value, Closed(0, 255)},
    {"max_value", &MeanShiftTrackerOptions::max_value, Closed(0, 255)},
    {"max_iterations", &MeanShiftTrackerOptions::max_iterations, Closed(1, 1000)},
    {"epsilon_px", &MeanShiftTrackerOptions::epsilon_px, Closed(0, 100)},
    {"lost_similarity", &MeanShiftTrackerOptions::lost_similarity, kUnit},
};

using control::RadioOptions;
constexpr Field<RadioOptions> kRadioFields[] = {
    {"rate_hz", &RadioOptions::rate_hz, kRate},
    {"latency_ms", &RadioOptions::latency_ms, kNonNegative},
    {"position_sigma_m", &RadioOptions::position_sigma_m, kNonNegative},
    {"bias_sigma_m", &RadioOptions::bias_sigma_m, kNonNegative},
    {"bias_tau_s", &RadioOptions::bias_tau_s, kPositive},
    {"velocity_sigma", &RadioOptions::velocity_sigma, kNonNegative},
    {"dropout_every_s", &RadioOptions::dropout_every_s, kNonNegative},
    {"dropout_s", &RadioOptions::dropout_s, kNonNegative},
    {"dropout_start_s", &RadioOptions::dropout_start_s, kNonNegative},
    {"fresh_s", &RadioOptions::fresh_s, kPositive},
    {"coast_s", &RadioOptions::coast_s, kNonNegative},
};
using control::GimbalOptions;
constexpr Field<GimbalOptions> kGimbalFields[] = {
    {"max_rate_deg_s", &GimbalOptions::max_rate_deg_s, kPositive},
    {"pan_limit_deg", &GimbalOptions::pan_limit_deg, yaml_reader::AboveUpTo(0, 180)},
    {"tilt_limit_deg", &GimbalOptions::tilt_limit_deg, yaml_reader::AboveUpTo(0, 90)},
};

// An options struct's own Validate(), reported at its block, or at the
// mapping that would hold it when the block is absent.
void Check(const Map& parent, std::string_view key, const Status& status) {
  if (parent.self().failed() || status.ok()) return;
  if (auto block = parent.Get(key)) {
    block->Fail(status.message());
  } else {
    parent.self().doc().Fail(parent.self().line(), parent.self().path() + "." + std::string(key),
                             status.message());
  }
}

// Block `key` into `out` by its field table, then out.Validate() reported
// at the block.
template <class Options, std::size_t N>
void ReadValidated(const Map& m, std::string_view key, const Field<Options> (&fields)[N],
                   Options& out) {
  ReadFields(m, key, fields, out);
  Check(m, key, out.Validate());
}

perception::MomentKind KindOf(const std::string& name) {
  if (name == "hu" || name == "hu_lut") return perception::MomentKind::kHu;
  if (name == "crm" || name == "crm_lut") return perception::MomentKind::kComplexRadial;
  return perception::MomentKind::kZernike;
}

const char* KindName(perception::MomentKind kind) {
  switch (kind) {
    case perception::MomentKind::kHu:
      return "hu";
    case perception::MomentKind::kComplexRadial:
      return "crm";
    case perception::MomentKind::kZernike:
      break;
  }
  return "zernike";
}

// `db: 1 | 2 | PATH`: a plain 1 or 2 is a grid rendered at build time;
// anything else names a PoseTable file, loaded here to check it.
void ReadDb(const Map& m, const fs::path& base_dir, LeaderMomentsConfig& out) {
  const std::optional<Value> db = m.Get("db");
  if (!db || db->failed()) {
    if (!db && out.needs_table() && !m.self().failed()) out.db_grid = 2;
    return;
  }
  const YAML::Node& node = db->node();
  const bool plain_number = node.IsScalar() && node.Tag() != "!" &&
                            node.Scalar().find_first_not_of("0123456789") == std::string::npos;
  if (plain_number) {
    const std::optional<int> grid = db->AsInt(Closed(1, 2));
    if (grid) out.db_grid = *grid;
    return;
  }
  const std::optional<std::string> file = db->AsString();
  if (!file) return;
  const fs::path p = fs::path(*file).is_absolute() ? fs::path(*file) : base_dir / *file;
  StatusOr<std::unique_ptr<perception::PoseTable>> table = perception::LoadPoseTable(p);
  if (!table.ok()) {
    db->Fail(table.status().message());
    return;
  }
  out.db_grid = 0;
  out.db_file = p.lexically_normal();
  const perception::MomentKind kind = table.value()->options().signature.kind;
  for (const auto& [key, choice] : {std::pair{"identify", out.identify}, {"pose", out.pose}}) {
    if (choice == "none" || KindOf(choice) == kind || m.self().failed()) continue;
    const Value at = m.Get(key).value_or(*db);
    at.Fail(std::string(key) + " " + choice + " needs a table of " + KindName(KindOf(choice)) +
            " vectors; '" + p.string() + "' holds " + KindName(kind) + " vectors");
  }
  bool has_leader = false;
  for (const perception::PoseEntry& e : table.value()->entries()) {
    has_leader |= e.object_index == out.options.leader_object;
  }
  if (!has_leader && !m.self().failed()) {
    std::string what = "'";
    what += p.string();
    what += "' has no entry of object " + std::to_string(out.options.leader_object);
    db->Fail(what + " (identification.object)");
  }
}

}  // namespace

void ReadStabilizer(const Map& parent, std::string_view key, perception::StabilizerOptions& out) {
  const std::optional<Value> block = parent.Get(key);
  if (!block) return;
  Keys keys = {"corner_response", "fit"};
  for (const auto& f : kStabilizerFields) keys.push_back(f.key);
  const std::optional<Map> m = Map::Open(*block, keys);
  if (!m) return;
  ReadFieldValues(*m, std::span<const Field<StabilizerOptions>>(kStabilizerFields), out);
  std::string response = perception::CornerResponseName(out.corner_response);
  m->ReadChoice("corner_response", response, {"shi_tomasi", "harris"}, "corner response");
  out.corner_response = response == "harris" ? perception::CornerResponse::kHarris
                                             : perception::CornerResponse::kShiTomasi;
  std::string fit = perception::HomographyFitName(out.fit);
  m->ReadChoice("fit", fit, {"opencv", "dlt", "dlt_lm"}, "homography fit");
  out.fit = fit == "dlt"      ? perception::HomographyFit::kDlt
            : fit == "dlt_lm" ? perception::HomographyFit::kDltLm
                              : perception::HomographyFit::kOpenCv;
  Check(parent, std::string(key), out.Validate());
}

namespace {

// `arithmetic`, `latency` and `dm642_model`, and what the dm642 kernels can
// run: approximated median or frame differencing, Zernike identification
// and pose, a power-of-two histogram for mean shift, a Zernike table file of
// the kernel's layout.
void ReadArithmetic(const Map& m, LeaderMomentsConfig& out) {
  m.ReadChoice("arithmetic", out.arithmetic, {"float", "dm642"}, "arithmetic");
  m.ReadChoice("latency", out.latency, {"fixed", "dm642_model"}, "latency model");
  if (m.Has("dm642_model")) {
    ReadFields(m, "dm642_model", kDm642ModelFields, out.dm642_model);
    if (out.dm642_model.emif_efficiency > 1 && !m.self().failed()) {
      m.Get("dm642_model")->Fail("dm642_model.emif_efficiency must be in (0, 1]");
    }
    if (out.latency != "dm642_model" && !m.self().failed()) {
      m.Get("dm642_model")->Fail("dm642_model is used by latency: dm642_model");
    }
  }
  if (m.self().failed()) return;
  if (out.latency == "dm642_model") {
    if (out.arithmetic != "dm642") {
      m.Get("latency")->Fail("latency dm642_model models the dm642 kernels: set arithmetic: dm642");
      return;
    }
    if (m.Has("latency_ms")) {
      m.Get("latency_ms")
          ->Fail(
              "latency_ms and latency: dm642_model exclude each other (the "
              "model gives the latency)");
      return;
    }
  }
  if (out.arithmetic != "dm642") return;
  const auto fail = [&](std::string_view key, const std::string& what) {
    (m.Has(key) ? *m.Get(key) : *m.Get("arithmetic")).Fail(what);
  };
  if (out.options.bgsub == perception::BgsubMethod::kMixtureOfGaussians) {
    return fail("bgsub",
                "arithmetic dm642 has no mixture of Gaussians (frame_difference or "
                "approx_median)");
  }
  if (out.identify != "none" && out.identify != "zernike") {
    return fail("identify",
                "arithmetic dm642 identifies by Zernike moments only (zernike or none)");
  }
  if (out.pose != "none" && out.pose != "zernike_lut") {
    return fail("pose",
                "arithmetic dm642 looks poses up by Zernike moments only (zernike_lut or "
                "none)");
  }
  if (out.options.use_mean_shift) {
    if (auto ms = perception::CreateDm642MeanShiftTracker(out.options.mean_shift); !ms.ok()) {
      return fail("mean_shift", ms.status().message());
    }
  }
  if (!out.db_file.empty()) {
    auto table = perception::LoadPoseTable(out.db_file);
    if (!table.ok()) return;  // ReadDb reported it
    std::shared_ptr<const perception::PoseTable> shared = std::move(table).value();
    if (auto fixed = perception::CreateDm642PoseTable(shared); !fixed.ok()) {
      return fail("db", fixed.status().message());
    }
  }
}

}  // namespace

const Keys& LeaderMomentsKeys() {
  static const Keys kKeys = {"bgsub",          "identify",   "track",
                             "pose",           "db",         "db_range_m",
                             "db_fx_px",       "stabilizer", "frame_difference",
                             "approx_median",  "mog",        "segment",
                             "identification", "mean_shift", "arithmetic",
                             "latency",        "dm642_model"};
  return kKeys;
}

const Keys& LandingSpotKeys() {
  static const Keys kKeys = {
      "background",      "evidence",        "cut",          "selection", "nuc", "required_radius_m",
      "ground_height_m", "centre_at_nadir", "warmup_frames"};
  return kKeys;
}

void ReadLandingSpot(const Map& m, bool thermal, perception::LandingSpotOptions& o) {
  // A thermal camera corrects its fixed pattern and tracks a point grid.
  if (thermal) {
    o.nuc = true;
    o.stabilizer.grid_step_px = 32;
  }
  ReadStabilizer(m, "stabilizer", o.stabilizer);
  NucBlock nuc{o.nuc, o.nuc_options.mu, o.nuc_options.gate};
  ReadFields(m, "nuc", kNucFields, nuc);
  o.nuc = nuc.enabled;
  o.nuc_options.mu = nuc.mu;
  o.nuc_options.gate = nuc.gate;
  Check(m, "nuc", o.nuc_options.Validate());
  ReadValidated(m, "background", kBackgroundFields, o.background);
  ReadValidated(m, "evidence", kEvidenceFields, o.evidence);
  ReadValidated(m, "cut", kCutFields, o.cut);
  ReadValidated(m, "selection", kSelectionFields, o.selection);
  ReadFieldValues(m, std::span<const Field<LandingSpotOptions>>(kLandingSpotFields), o);
  if (!m.self().failed() && !o.Validate().ok()) m.self().Fail(o.Validate().message());
}

const Keys& ColorBlobKeys() {
  static const Keys kKeys = {"detector", "figure_ground", "confirm_frames", "partial_width"};
  return kKeys;
}

void ReadLeaderMoments(const Map& m, const fs::path& base_dir, LeaderMomentsConfig& out) {
  LeaderMomentsOptions& o = out.options;
  std::string bgsub = perception::BgsubMethodName(o.bgsub);
  m.ReadChoice("bgsub", bgsub, {"frame_difference", "approx_median", "mog"},
               "background subtraction");
  o.bgsub = bgsub == "frame_difference" ? perception::BgsubMethod::kFrameDifference
            : bgsub == "mog"            ? perception::BgsubMethod::kMixtureOfGaussians
                                        : perception::BgsubMethod::kApproxMedian;
  m.ReadChoice("identify", out.identify, {"none", "hu", "crm", "zernike"}, "identification");
  std::string track = o.use_mean_shift ? "meanshift" : "none";
  m.ReadChoice("track", track, {"none", "meanshift"}, "tracker");
  o.use_mean_shift = track == "meanshift";
  m.ReadChoice("pose", out.pose, {"none", "hu_lut", "crm_lut", "zernike_lut"}, "pose look-up");
  m.Read("db_range_m", out.db_range_m, kNonNegative);
  m.Read("db_fx_px", o.table_fx_px, kNonNegative);

  ReadStabilizer(m, "stabilizer", o.stabilizer);
  ReadValidated(m, "frame_difference", kFrameDifferenceFields, o.frame_difference);
  ReadValidated(m, "approx_median", kApproxMedianFields, o.approx_median);
  ReadValidated(m, "mog", kMogFields, o.mixture);
  ReadValidated(m, "adapt", kAdaptFields, o.adapt);
  ReadFields(m, "segment", kSegmentFields, o);
  ReadFields(m, "identification", kIdentificationFields, o);
  ReadValidated(m, "mean_shift", kMeanShiftFields, o.mean_shift);
  ReadValidated(m, "tracker", kTrackerFields, o.tracker);
  if (!m.self().failed()) {
    if (const Status s = o.Validate(); !s.ok()) m.self().Fail(s.message());
  }
  if (!out.needs_table()) {
    if (m.Has("db") && !m.self().failed()) {
      m.Get("db")->Fail("db is used by identify and pose; both are none");
    }
    out.db_grid = 0;
    ReadArithmetic(m, out);
    return;
  }
  ReadDb(m, base_dir, out);
  if (out.db_grid == 0 && out.db_file.empty()) out.db_grid = 2;
  ReadArithmetic(m, out);
}

void ReadLeaderLink(const Map& m, ControllerConfig& out) {
  std::string source = control::LeaderSourceName(out.source);
  m.ReadChoice("source", source, {"vision", "radio", "both"}, "leader source");
  out.source = source == "radio"  ? control::LeaderSource::kRadio
               : source == "both" ? control::LeaderSource::kBoth
                                  : control::LeaderSource::kVision;
  if (m.Has("radio")) {
    control::RadioOptions radio;
    ReadFields(m, "radio", kRadioFields, radio);
    Check(m, "radio", radio.Validate());
    out.radio = radio;
    if (out.source == control::LeaderSource::kVision && !m.self().failed()) {
      m.Get("radio")->Fail("a radio link needs source: radio or both");
    }
  } else if (out.source != control::LeaderSource::kVision && !m.self().failed()) {
    m.self().doc().Fail(m.self().line(), m.self().path() + ".radio",
                        "source " + source + " needs a radio block");
  }
  if (m.Has("gimbal")) {
    control::GimbalOptions gimbal;
    ReadFields(m, "gimbal", kGimbalFields, gimbal);
    Check(m, "gimbal", gimbal.Validate());
    out.gimbal = gimbal;
  }
}

}  // namespace uavtb::scenarios
