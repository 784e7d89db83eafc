// Scenario keys of the leader_moments pipeline (a camera's perception block)
// and of a formation controller's leader link (source, radio, gimbal),
// private to the loader (docs/scenarios.md). Problems go to the node's
// document, as everywhere in the loader.
#pragma once

#include <filesystem>

#include "uavtb/scenarios/config/yaml_reader.h"
#include "uavtb/scenarios/scenario.h"

namespace uavtb::scenarios {

// Keys a perception block may hold for pipeline leader_moments, beyond
// pipeline, latency_ms, target and tracker (which color_blob shares).
const yaml_reader::Keys& LeaderMomentsKeys();
// The colour-blob pipeline's own keys (besides the shared tracker and adapt).
const yaml_reader::Keys& ColorBlobKeys();
// The landing_spot pipeline's own keys (besides the stabilizer it shares
// with leader_moments).
const yaml_reader::Keys& LandingSpotKeys();

// Reads the landing_spot keys of perception block `m` into `o`; a thermal
// camera's pipeline starts with the non-uniformity correction on and the
// stabiliser on a 32 px point grid.
void ReadLandingSpot(const yaml_reader::Map& m, bool thermal, perception::LandingSpotOptions& o);

// Reads the leader_moments keys of perception block `m` into `out`. A table
// file (`db: PATH`, relative to `base_dir`) is loaded to check that its
// vectors are the kind `identify` and `pose` ask for and that it holds the
// leader's object.
void ReadLeaderMoments(const yaml_reader::Map& m, const std::filesystem::path& base_dir,
                       LeaderMomentsConfig& out);

// Block `key` of `parent` (if given) into a stabiliser's options: the
// StabilizerOptions fields by name, `corner_response: shi_tomasi | harris`
// and `fit: opencv | dlt | dlt_lm`; the result must pass Validate().
void ReadStabilizer(const yaml_reader::Map& parent, std::string_view key,
                    perception::StabilizerOptions& out);

// `source`, `radio` and `gimbal` of controller `m` (`leader` and `camera`
// are the loader's, since they name vehicles and cameras).
void ReadLeaderLink(const yaml_reader::Map& m, ControllerConfig& out);

}  // namespace uavtb::scenarios
