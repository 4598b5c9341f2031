// CNS against OpenCV: the Sobel sums of cv::Sobel (ksize 3, CV_16S: 4.6 has no 8U->32S path, and
// 16S is exact here) and the [1 2 1] x [1 2 1] sums of I and I^2 of cv::filter2D, fed through the
// restated g, equal the library output on the interior of random images and of every real frame,
// for every ISA.
#include <gtest/gtest.h>

#ifdef RVK_WITH_ORACLES
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "tests/cns_test_util.h"
#include "tests/support/frames.h"
#include "tests/support/isa.h"

namespace {

using namespace cns_test;

// Expected output from OpenCV's sums (interior only; borders stay 128 as in the SPEC).
std::vector<uint8_t> opencv_expected(const cv::Mat& img, int sigma) {
  cv::Mat sx, sy, s1, s2, img64;
  cv::Sobel(img, sx, CV_16S, 1, 0,
            3);  // OpenCV 4.6 has no 8U->32S Sobel; 16S is exact (|s| <= 1020)
  cv::Sobel(img, sy, CV_16S, 0, 1, 3);
  const cv::Mat w = (cv::Mat_<double>(3, 3) << 1, 2, 1, 2, 4, 2, 1, 2, 1);
  img.convertTo(img64, CV_64F);
  cv::filter2D(img64, s1, CV_64F, w);
  cv::filter2D(img64.mul(img64), s2, CV_64F, w);
  std::vector<uint8_t> out(2 * img.total(), 128);
  for (int y = 1; y + 1 < img.rows; ++y)
    for (int x = 1; x + 1 < img.cols; ++x) {
      const int64_t a = static_cast<int64_t>(s1.at<double>(y, x));
      const int64_t b = static_cast<int64_t>(s2.at<double>(y, x));
      const int64_t v = 16 * b - a * a + 256 * sigma * sigma;
      out[2 * (y * img.cols + x)] = static_cast<uint8_t>(128 + spec_g(sx.at<int16_t>(y, x), v));
      out[2 * (y * img.cols + x) + 1] = static_cast<uint8_t>(128 + spec_g(sy.at<int16_t>(y, x), v));
    }
  return out;
}

std::vector<uint8_t> library(const cv::Mat& img, int sigma) {
  std::vector<uint8_t> out(2 * img.total());
  rvk_cns_params p;
  p.struct_size = sizeof p;
  rvk_cns_params_default(&p);
  p.min_contrast = sigma;
  EXPECT_EQ(rvk_cns(img.data, static_cast<int64_t>(img.step), img.cols, img.rows, &p, out.data(),
                    2 * img.cols),
            RVK_OK);
  return out;
}

class CnsOpenCv : public rvk_test::IsaTest {};

TEST_P(CnsOpenCv, RandomImages) {
  rvk_test::ScopedIsa scoped(isa());
  for (int sigma : {0, 10, 100}) {
    cv::Mat img(61, 83, CV_8U);
    fill(img.data, static_cast<int64_t>(img.step), img.cols, img.rows, kRandom, sigma + 1);
    ASSERT_EQ(library(img, sigma), opencv_expected(img, sigma)) << "sigma=" << sigma;
  }
}

TEST_P(CnsOpenCv, RealFrames) {
  RVK_REQUIRE_SHARED_DATA();
  rvk_test::ScopedIsa scoped(isa());
  for (const auto& f : rvk_test::real_frames()) {
    cv::Mat img(f.height, f.width, CV_8U);
    for (size_t i = 0; i < img.total(); ++i) img.data[i] = f.yuyv[2 * i];
    ASSERT_EQ(library(img, 10), opencv_expected(img, 10)) << f.name;
  }
}

RVK_INSTANTIATE_FOR_ALL_ISAS(CnsOpenCv, RVK_KERNEL_CNS);

}  // namespace

#endif  // RVK_WITH_ORACLES
