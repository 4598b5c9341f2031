// Tests of the test support itself: a hash that is wrong or a guard page that is not there would
// make every golden and page-end test meaningless.
#include <gtest/gtest.h>

#include "tests/support/frames.h"
#include "tests/support/page_buffer.h"
#include "tests/support/sha256.h"

namespace rvk_test {
namespace {

TEST(Sha256, KnownAnswers) {  // FIPS 180-4 examples
  EXPECT_EQ(sha256_hex("abc", 3),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("", 0), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  const char* m = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
  EXPECT_EQ(sha256_hex(m, 56), "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(GuardedRowDeathTest, TouchingPastTheEndFaults) {
  EXPECT_DEATH(
      {
        GuardedRow r(100);
        volatile uint8_t* p = r.data();
        p[99] = 1;
        p[100] = 1;
      },
      "");
  EXPECT_DEATH(
      {
        GuardedRow r(4096, true);
        volatile uint8_t* p = r.data();
        p[-1] = 1;
      },
      "");
}

TEST(GuardedPlaneDeathTest, RowsEndAtGuardPages) {
  EXPECT_DEATH(
      {
        GuardedPlane pl(37, 3, GuardedPlane::kEndAtPage);
        volatile uint8_t* p = pl.row(1);
        p[36] = 1;
        p[37] = 1;
      },
      "");
  EXPECT_DEATH(
      {
        GuardedPlane pl(37, 3, GuardedPlane::kStartAtPage);
        volatile uint8_t* p = pl.row(2);
        p[0] = 1;
        p[-1] = 1;
      },
      "");
}

TEST(Frames, SizeFromName) {
  int32_t w = 0, h = 0;
  EXPECT_TRUE(parse_size_from_name("naoth_tests_4602_640x480.yuyv", &w, &h));
  EXPECT_EQ(w, 640);
  EXPECT_EQ(h, 480);
  EXPECT_FALSE(parse_size_from_name("htwk_benchmark_image.yuv422", &w, &h));
}

}  // namespace
}  // namespace rvk_test
