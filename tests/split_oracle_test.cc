// Gray output of the split against independent oracles: OpenCV cvtColor(COLOR_YUV2GRAY_YUY2 /
// _UYVY) and libyuv YUY2ToY / UYVYToY, on the real frames and on random frames, for every ISA.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "tests/support/frames.h"
#include "tests/support/isa.h"

#if defined(RVK_WITH_ORACLES)
#include <libyuv.h>

#include <opencv2/imgproc.hpp>

namespace rvk_test {
namespace {

// Converts YUYV to UYVY by swapping the bytes of each pair (Y0 U Y1 V -> U Y0 V Y1).
std::vector<uint8_t> to_uyvy(const std::vector<uint8_t>& yuyv) {
  std::vector<uint8_t> out(yuyv.size());
  for (size_t i = 0; i + 1 < yuyv.size(); i += 2) {
    out[i] = yuyv[i + 1];
    out[i + 1] = yuyv[i];
  }
  return out;
}

void check_gray_against_oracles(int32_t isa, const std::vector<uint8_t>& yuyv, int w, int h,
                                const std::string& what) {
  ScopedIsa scope(isa);
  const std::vector<uint8_t> uyvy = to_uyvy(yuyv);
  for (int32_t fmt : {RVK_FORMAT_YUYV, RVK_FORMAT_UYVY}) {
    const std::vector<uint8_t>& src = fmt == RVK_FORMAT_YUYV ? yuyv : uyvy;
    std::vector<uint8_t> gray(static_cast<size_t>(w) * h), cls(gray.size());
    // Gray alone, and gray beside the class (a different code path in SIMD kernels).
    for (bool with_class : {false, true}) {
      ASSERT_EQ(rvk_yuv422_split(src.data(), 2 * w, w, h, fmt, nullptr, gray.data(), w,
                                 with_class ? cls.data() : nullptr, w, nullptr, 0, nullptr, 0),
                RVK_OK);
      cv::Mat in(h, w, CV_8UC2, const_cast<uint8_t*>(src.data())), cv_gray;
      cv::cvtColor(in, cv_gray,
                   fmt == RVK_FORMAT_YUYV ? cv::COLOR_YUV2GRAY_YUY2 : cv::COLOR_YUV2GRAY_UYVY);
      ASSERT_TRUE(cv_gray.isContinuous());
      EXPECT_EQ(0, std::memcmp(cv_gray.data, gray.data(), gray.size()))
          << what << " OpenCV fmt " << fmt;
      std::vector<uint8_t> yuv_gray(gray.size());
      if (fmt == RVK_FORMAT_YUYV) libyuv::YUY2ToY(src.data(), 2 * w, yuv_gray.data(), w, w, h);
      else libyuv::UYVYToY(src.data(), 2 * w, yuv_gray.data(), w, w, h);
      EXPECT_EQ(yuv_gray, gray) << what << " libyuv fmt " << fmt;
    }
  }
}

class SplitOracle : public IsaTest {};

TEST_P(SplitOracle, GrayEqualsOpenCvAndLibyuvOnRealFrames) {
  RVK_REQUIRE_SHARED_DATA();
  const std::vector<Frame> frames = real_frames();
  ASSERT_FALSE(frames.empty());
  for (const Frame& f : frames)
    check_gray_against_oracles(isa(), f.yuyv, f.width, f.height, f.name);
}

TEST_P(SplitOracle, GrayEqualsOpenCvAndLibyuvOnRandomFrames) {
  std::mt19937 rng(1234);
  for (int w : {2, 14, 30, 64, 98, 322}) {
    for (int h : {1, 3, 17}) {
      std::vector<uint8_t> frame(static_cast<size_t>(w) * h * 2);
      for (uint8_t& b : frame) b = static_cast<uint8_t>(rng());
      check_gray_against_oracles(isa(), frame, w, h, std::to_string(w) + "x" + std::to_string(h));
    }
  }
}

RVK_INSTANTIATE_FOR_ALL_ISAS(SplitOracle, RVK_KERNEL_SPLIT);

}  // namespace
}  // namespace rvk_test
#endif
