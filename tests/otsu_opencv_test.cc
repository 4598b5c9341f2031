// Otsu against OpenCV's cv::threshold(THRESH_BINARY | THRESH_OTSU) (same rule: dark <= t,
// lowest t on ties, computed in double): the binary images must be equal on every real frame's
// Y plane and on random images, and the two thresholds must give the same split (they may
// differ only across a gap of empty bins, where every t gives the same split; OpenCV's
// recomputed means there can differ in the last bit and pick a later t of the gap), or on an
// EXACT tie between two different splits, where OpenCV's rounding can make the later one look
// larger by an ulp and pick it, while SPEC §4 says the lowest t wins. That case is verified
// here to be an exact tie (integer arithmetic) with rvk's t the lower one, and counted.
#include <gtest/gtest.h>

#ifdef RVK_WITH_ORACLES
#include <opencv2/imgproc.hpp>

#include <random>
#include <string>
#include <vector>

#include "rvk/rvk.h"
#include "tests/support/frames.h"

namespace {

struct Outcome {
  bool same_split;
  bool same_t;
  bool opencv_tie_break;  // an exact tie between two splits that OpenCV broke upwards
};

// S_d^2/n_d + S_b^2/n_b of split t as the fraction A / D (N <= 2^21 keeps A * D' < 2^128).
void score(const uint32_t* hist, int t, unsigned __int128* a, unsigned __int128* d) {
  uint64_t nd = 0, sd = 0, nb = 0, sb = 0;
  for (int v = 0; v < 256; ++v) {
    (v <= t ? nd : nb) += hist[v];
    (v <= t ? sd : sb) += static_cast<uint64_t>(v) * hist[v];
  }
  *a = static_cast<unsigned __int128>(sd) * sd * nb + static_cast<unsigned __int128>(sb) * sb * nd;
  *d = static_cast<unsigned __int128>(nd) * nb;
}

// Compares rvk and OpenCV on one W x H plane (stride = W).
Outcome compare(const std::vector<uint8_t>& y, int w, int h, const std::string& what) {
  SCOPED_TRACE(what);
  rvk_otsu_result r;
  r.struct_size = sizeof r;
  EXPECT_EQ(rvk_otsu_plane(y.data(), w, w, h, nullptr, &r), RVK_OK);
  const cv::Mat src(h, w, CV_8UC1, const_cast<uint8_t*>(y.data()));
  cv::Mat dst;
  const double tcv = cv::threshold(src, dst, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  uint32_t hist[256];
  EXPECT_EQ(rvk_histogram(y.data(), w, w, h, nullptr, hist), RVK_OK);
  int distinct = 0;
  for (uint32_t c : hist) distinct += c != 0;
  if (distinct < 2) {
    EXPECT_EQ(r.found, 0);
    EXPECT_EQ(r.threshold, -1);
    EXPECT_EQ(tcv, 0.0);  // OpenCV reports 0 when there is nothing to split
    return {true, true, false};
  }
  EXPECT_EQ(r.found, 1);
  const int t = r.threshold, tc = static_cast<int>(tcv);
  EXPECT_EQ(static_cast<double>(tc), tcv);
  bool same_split = true;
  for (int v = std::min(t, tc) + 1; v <= std::max(t, tc); ++v) same_split &= hist[v] == 0;
  if (!same_split) {
    // Only acceptable as OpenCV's float tie-break of an exact tie, rvk taking the lower t.
    EXPECT_LE(w * h, 1 << 21);
    unsigned __int128 a1, d1, a2, d2;
    score(hist, t, &a1, &d1);
    score(hist, tc, &a2, &d2);
    EXPECT_TRUE(a1 * d2 == a2 * d1) << "not a tie: rvk t=" << t << " OpenCV t=" << tc;
    EXPECT_LT(t, tc);
    return {false, false, true};
  }
  size_t diff = 0;
  for (int i = 0; i < w * h; ++i) diff += dst.data[i] != (y[static_cast<size_t>(i)] > t ? 255 : 0);
  EXPECT_EQ(diff, 0u) << "rvk t=" << t << " OpenCV t=" << tc;
  // rvk's t is the lowest of its split: the largest value of the dark class.
  EXPECT_GT(hist[t], 0u);
  return {same_split, t == tc, false};
}

TEST(OtsuOpenCV, RealFramesYPlane) {
  RVK_REQUIRE_SHARED_DATA();
  const auto frames = rvk_test::real_frames();
  ASSERT_FALSE(frames.empty());
  int same_t = 0;
  for (const auto& f : frames) {
    std::vector<uint8_t> y(static_cast<size_t>(f.width) * f.height);
    for (size_t i = 0; i < y.size(); ++i) y[i] = f.yuyv[2 * i];
    const Outcome o = compare(y, f.width, f.height, f.name);
    same_t += o.same_t;
    EXPECT_FALSE(o.opencv_tie_break) << f.name;
    EXPECT_TRUE(o.same_t) << f.name << ": same split, OpenCV reports another t of the gap";
  }
  std::printf("[ info ] %d of %zu real frames: identical threshold\n", same_t, frames.size());
}

TEST(OtsuOpenCV, RandomImages) {
  std::mt19937 rng(12);
  int same_t = 0, n = 0, ties = 0;
  for (int iter = 0; iter < 400; ++iter) {
    const int w = 1 + static_cast<int>(rng() % 400), h = 1 + static_cast<int>(rng() % 300);
    std::vector<uint8_t> y(static_cast<size_t>(w) * h);
    const int kind = iter % 5;
    // One draw per declarator (constructor arguments are evaluated in an unspecified order).
    const double dark_mean = 60.0 + rng() % 40, dark_sigma = 5.0 + rng() % 20;
    const double bright_mean = 150.0 + rng() % 60, bright_sigma = 5.0 + rng() % 30;
    std::normal_distribution<double> dark(dark_mean, dark_sigma), bright(bright_mean, bright_sigma);
    const int levels = 2 + static_cast<int>(rng() % 5);
    for (auto& v : y) {
      double x;
      switch (kind) {
        case 0: x = static_cast<double>(rng() % 256); break;                      // uniform
        case 1: x = rng() % 3 ? dark(rng) : bright(rng); break;                   // bimodal
        case 2: x = static_cast<double>(rng() % levels * (255 / levels)); break;  // few levels
        case 3: x = static_cast<double>(100 + rng() % 8); break;                  // narrow
        default: x = rng() % 50 == 0 ? 255.0 : static_cast<double>(rng() % 30); break;  // sparse
      }
      v = static_cast<uint8_t>(x < 0 ? 0 : x > 255 ? 255 : x);
    }
    const Outcome o = compare(
        y, w, h,
        "random kind " + std::to_string(kind) + " " + std::to_string(w) + "x" + std::to_string(h));
    same_t += o.same_t;
    ties += o.opencv_tie_break;
    ++n;
  }
  std::printf(
      "[ info ] %d of %d random images: identical threshold; %d exact ties broken "
      "upwards by OpenCV's rounding; the rest: same split\n",
      same_t, n, ties);
}

// The symmetric three-level image found by RandomImages: 0 x6766, 85 x6664, 170 x6766 scores
// exactly the same at t = 0 and t = 85; rvk takes 0 (SPEC: lowest t), OpenCV 4.6 takes 85.
TEST(OtsuOpenCV, SymmetricExactTie) {
  std::vector<uint8_t> y;
  y.insert(y.end(), 6766, 0);
  y.insert(y.end(), 6664, 85);
  y.insert(y.end(), 6766, 170);
  const Outcome o = compare(y, 198, 102, "symmetric tie");
  EXPECT_TRUE(o.opencv_tie_break || o.same_t);
  rvk_otsu_result r;
  r.struct_size = sizeof r;
  ASSERT_EQ(rvk_otsu_plane(y.data(), 198, 198, 102, nullptr, &r), RVK_OK);
  EXPECT_EQ(r.threshold, 0);
}

TEST(OtsuOpenCV, ConstantImages) {
  for (int v : {0, 1, 128, 255}) {
    std::vector<uint8_t> y(64 * 48, static_cast<uint8_t>(v));
    compare(y, 64, 48, "constant " + std::to_string(v));
  }
}

}  // namespace
#endif  // RVK_WITH_ORACLES
