// The navigation block: the default model, the scenario's block, a vehicle's
// own block over it, and its errors.
#include <gtest/gtest.h>

#include "loader_fixture.h"

namespace uavtb::scenarios {
namespace {

using Model = sim::NavigationOptions::Model;

TEST_F(LoaderTest, NavigationIsGnssInsByDefault) {
  const StatusOr<Scenario> s = Load(kValid);
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_EQ(s->navigation.model, Model::kGnssIns);
  EXPECT_EQ(s->navigation.position_bias_sigma_m, sim::NavigationOptions{}.position_bias_sigma_m);
  EXPECT_FALSE(s->vehicles[0].navigation.has_value());
}

TEST_F(LoaderTest, NavigationOfTheScenarioAndOfAVehicle) {
  std::string text = Valid("vehicles:\n",
                           "navigation: {position_bias_sigma_m: 1.5, rate_hz: 10}\n"
                           "vehicles:\n");
  Replace(text, "  - name: follower\n",
          "  - name: follower\n    navigation: {dropout_every_s: 30, dropout_s: 4}\n");
  Replace(text, "  - name: leader\n", "  - name: leader\n    navigation: {model: truth}\n");
  const StatusOr<Scenario> s = Load(text);
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_EQ(s->navigation.position_bias_sigma_m, 1.5);
  EXPECT_EQ(s->navigation.rate_hz, 10);
  ASSERT_TRUE(s->vehicles[0].navigation.has_value());
  EXPECT_EQ(s->vehicles[0].navigation->model, Model::kTruth);
  // The follower's block changes keys of the scenario's.
  ASSERT_TRUE(s->vehicles[1].navigation.has_value());
  EXPECT_EQ(s->vehicles[1].navigation->model, Model::kGnssIns);
  EXPECT_EQ(s->vehicles[1].navigation->position_bias_sigma_m, 1.5);
  EXPECT_EQ(s->vehicles[1].navigation->dropout_every_s, 30);
  EXPECT_EQ(s->vehicles[1].navigation->dropout_s, 4);
}

TEST_F(LoaderTest, ATruthScenarioVehicleMayModelItsNavigationFromTheDefaults) {
  std::string text = Valid("vehicles:\n", "navigation: {model: truth}\nvehicles:\n");
  Replace(text, "  - name: follower\n",
          "  - name: follower\n    navigation: {model: gnss_ins, heading_bias_sigma_deg: 2}\n");
  const StatusOr<Scenario> s = Load(text);
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_EQ(s->navigation.model, Model::kTruth);
  EXPECT_EQ(s->vehicles[1].navigation->model, Model::kGnssIns);
  EXPECT_EQ(s->vehicles[1].navigation->heading_bias_sigma_deg, 2);
  EXPECT_EQ(s->vehicles[1].navigation->position_bias_sigma_m,
            sim::NavigationOptions{}.position_bias_sigma_m);
}

TEST_F(LoaderTest, NavigationErrorsNameTheirKey) {
  EXPECT_EQ(Error(Valid("vehicles:\n", "navigation: {model: rtk}\nvehicles:\n")),
            "s.yaml:5: key 'navigation.model': unknown navigation model 'rtk' (known: truth, "
            "gnss_ins)");
  EXPECT_EQ(Error(Valid("vehicles:\n", "navigation: {model: truth, rate_hz: 5}\nvehicles:\n")),
            "s.yaml:5: key 'navigation.rate_hz': key 'rate_hz' is not used by navigation model "
            "truth (the vehicle knows its state exactly)");
  EXPECT_EQ(Error(Valid("vehicles:\n", "navigation: {position_bias_tau_s: 0}\nvehicles:\n")),
            "s.yaml:5: key 'navigation.position_bias_tau_s': position_bias_tau_s must be > 0, "
            "got 0");
  EXPECT_EQ(
      Error(Valid("vehicles:\n", "navigation: {dropout_every_s: 5, dropout_s: 5}\nvehicles:\n")),
      "s.yaml:5: key 'navigation': navigation: dropout_s (5) must be < dropout_every_s (5)");
  EXPECT_EQ(Error(Valid("  - name: follower\n", "  - name: follower\n    navigation: {bias: 1}\n")),
            "s.yaml:11: key 'vehicles[1].navigation.bias': unknown key 'bias' (known: model, "
            "rate_hz, latency_ms, position_sigma_m, vertical_sigma_m, position_bias_sigma_m, "
            "vertical_bias_sigma_m, position_bias_tau_s, velocity_sigma, attitude_sigma_deg, "
            "attitude_bias_sigma_deg, heading_bias_sigma_deg, attitude_bias_tau_s, "
            "rate_sigma_deg_s, dropout_every_s, dropout_s, dropout_start_s, dropout_drift_mps)");
}

}  // namespace
}  // namespace uavtb::scenarios
