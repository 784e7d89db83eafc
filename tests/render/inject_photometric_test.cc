// JPEG, and the six photometric and lens injectors together: grey and dropped
// frames, chain records and reproducibility, option validation.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <utility>
#include <vector>

#include "inject_photometric_test_util.h"
#include "uavtb/render/camera_model.h"
#include "uavtb/render/inject/injector.h"
#include "uavtb/render/inject/lens_distortion.h"
#include "uavtb/render/inject/photometric.h"

namespace uavtb::render {
namespace {

// A smooth colour image: gradients and a slow ripple.
Frame SmoothFrame(int type = CV_8UC3) {
  Frame f = FlatFrame(0, CV_8UC3);
  for (int r = 0; r < kHeight; ++r) {
    for (int c = 0; c < kWidth; ++c) {
      const double ripple = 40 * std::sin(c / 40.0) * std::cos(r / 30.0);
      f.image.at<cv::Vec3b>(r, c) = cv::Vec3b(cv::saturate_cast<uchar>(c * 200 / kWidth + ripple),
                                              cv::saturate_cast<uchar>(r * 200 / kHeight + 30),
                                              cv::saturate_cast<uchar>(128 + ripple));
    }
  }
  if (type == CV_8UC1) {
    cv::Mat grey;
    cv::extractChannel(f.image, grey, 0);
    f.image = grey;
  }
  return f;
}

double RecordedBytes(const std::vector<InjectionRecord>& record) {
  EXPECT_EQ(record.back().params.at(1).name, "bytes");
  return record.back().params.at(1).value;
}

TEST(JpegTest, CloseToTheInputAndSmallerAtLowerQuality) {
  for (const int type : {CV_8UC3, CV_8UC1}) {
    SCOPED_TRACE(::testing::Message() << "channels " << CV_MAT_CN(type));
    const Frame in = SmoothFrame(type);
    std::vector<InjectionRecord> record;
    const auto q90 = CreateJpeg({.quality = 90});
    const cv::Mat out90 = ApplyTo(*q90, in, &record).image;
    ASSERT_EQ(out90.type(), type);
    EXPECT_GT(cv::PSNR(out90, in.image), 30);
    const double bytes90 = RecordedBytes(record);
    const auto q20 = CreateJpeg({.quality = 20});
    const cv::Mat out20 = ApplyTo(*q20, in, &record).image;
    EXPECT_LT(RecordedBytes(record), bytes90);
    EXPECT_GT(bytes90, 1000);
    EXPECT_FALSE(SameImage(out20, in.image));
    EXPECT_LT(cv::PSNR(out20, in.image), cv::PSNR(out90, in.image));
    EXPECT_EQ(record.back().injector, "jpeg");
    EXPECT_EQ(record.back().params.at(0).name, "quality");
    EXPECT_EQ(record.back().params.at(0).value, 20);
  }
}

std::vector<std::unique_ptr<Injector>> AllSix() {
  std::vector<std::unique_ptr<Injector>> v;
  v.push_back(CreateDefocus({}));
  v.push_back(CreateVignetting({}));
  v.push_back(CreateGammaExposure({.gain = 1.3, .gamma = 0.7}));
  v.push_back(CreateIlluminationChange({}));
  v.push_back(CreateJpeg({}));
  v.push_back(CreateLensDistortion({}));
  return v;
}

TEST(PhotometricInjectorsTest, GreyStaysGreyAndEmptyFramesAreLeftAlone) {
  for (const auto& injector : AllSix()) {
    SCOPED_TRACE(injector->name());
    const Frame in = SmoothFrame(CV_8UC1);
    const cv::Mat out = Apply(*injector, in);
    EXPECT_EQ(out.type(), CV_8UC1);
    EXPECT_EQ(out.size(), in.image.size());
    std::vector<InjectionRecord> record;
    Frame dropped;
    dropped.valid = false;
    const Frame after = ApplyTo(*injector, dropped, &record);
    EXPECT_TRUE(after.image.empty());
    EXPECT_TRUE(record.empty());
  }
}

TEST(PhotometricInjectorsTest, ChainRecordsOnePerMemberAndIsReproducible) {
  const auto run = [] {
    InjectorChain chain(AllSix(), 42, "follower/nose");
    Frame f = SmoothFrame();
    std::vector<InjectionRecord> record;
    EXPECT_TRUE(chain.Apply(f, nullptr, &record).ok());
    return std::pair(f.image, record);
  };
  const auto [image, record] = run();
  const auto [image2, record2] = run();
  EXPECT_TRUE(SameImage(image, image2));
  EXPECT_EQ(record, record2);
  std::vector<std::string> names;
  for (const InjectionRecord& r : record) names.push_back(r.injector);
  EXPECT_EQ(names, (std::vector<std::string>{"defocus", "vignetting", "gamma_exposure",
                                             "illumination_change", "jpeg", "lens_distortion"}));
}

TEST(PhotometricOptionsTest, ValidateNamesTheOption) {
  EXPECT_TRUE(DefocusOptions{}.Validate().ok());
  EXPECT_TRUE(VignettingOptions{}.Validate().ok());
  EXPECT_TRUE(GammaExposureOptions{}.Validate().ok());
  EXPECT_TRUE(IlluminationChangeOptions{}.Validate().ok());
  EXPECT_TRUE(JpegOptions{}.Validate().ok());
  EXPECT_TRUE(LensDistortionOptions{}.Validate().ok());
  EXPECT_TRUE(VignettingOptions{.strength = 1}.Validate().ok());
  EXPECT_TRUE(JpegOptions{.quality = 100}.Validate().ok());
  EXPECT_TRUE(JpegOptions{.quality = 1}.Validate().ok());

  EXPECT_EQ(DefocusOptions{.radius = -1}.Validate().message(),
            "defocus: radius must be in [0, 255], got -1");
  EXPECT_EQ(DefocusOptions{.radius = NAN}.Validate().message(),
            "defocus: radius must be finite, got nan");
  EXPECT_EQ(VignettingOptions{.strength = 1.5}.Validate().message(),
            "vignetting: strength must be in [0, 1], got 1.5");
  EXPECT_EQ(VignettingOptions{.strength = NAN}.Validate().message(),
            "vignetting: strength must be in [0, 1], got nan");
  EXPECT_EQ(GammaExposureOptions{.gamma = 0}.Validate().message(),
            "gamma_exposure: gamma must be > 0, got 0");
  EXPECT_EQ(GammaExposureOptions{.gain = -0.5}.Validate().message(),
            "gamma_exposure: gain must be > 0, got -0.5");
  EXPECT_EQ(GammaExposureOptions{.gamma = INFINITY}.Validate().message(),
            "gamma_exposure: gamma must be finite, got inf");
  EXPECT_EQ(JpegOptions{.quality = 0}.Validate().message(),
            "jpeg: quality must be in [1, 100], got 0");
  EXPECT_EQ(JpegOptions{.quality = 101}.Validate().message(),
            "jpeg: quality must be in [1, 100], got 101");
  EXPECT_EQ(IlluminationChangeOptions{.rate = -0.1}.Validate().message(),
            "illumination_change: rate must be >= 0, got -0.1");
  EXPECT_EQ(IlluminationChangeOptions{.step_probability = 1.2}.Validate().message(),
            "illumination_change: step_probability must be in [0, 1], got 1.2");
  EXPECT_EQ(IlluminationChangeOptions{.step_max = NAN}.Validate().message(),
            "illumination_change: step_max must be finite, got nan");
  EXPECT_EQ(IlluminationChangeOptions{.min_gain = 0}.Validate().message(),
            "illumination_change: min_gain must be > 0, got 0");
  EXPECT_EQ((IlluminationChangeOptions{.min_gain = 2, .max_gain = 1}.Validate().message()),
            "illumination_change: max_gain must be >= min_gain, got 1");
  EXPECT_EQ(IlluminationChangeOptions{.initial_gain = 5}.Validate().message(),
            "illumination_change: initial_gain must be in [min_gain, max_gain], got 5");
  EXPECT_EQ(LensDistortionOptions{.k2 = NAN}.Validate().message(),
            "lens_distortion: k2 must be finite, got nan");
  EXPECT_EQ(LensDistortionOptions{.p1 = -INFINITY}
                .ValidateFor(CameraModel::FromFovy(60, kWidth, kHeight))
                .message(),
            "lens_distortion: p1 must be finite, got -inf");
}

}  // namespace
}  // namespace uavtb::render
