// The bad-input matrix (tests/support/bad_input.h) of the histogram and Otsu, with and without
// caller scratch.
#include "tests/support/bad_input.h"

namespace rvk_test {
namespace {

using namespace bad_input;  // the matrix vocabulary: Env, Case, run_cases, W, H, kHuge, ...

TEST(BadInputMatrix, HistogramAndOtsu) {
  static auto res = [](Env& e, uint32_t size = sizeof(rvk_otsu_result)) {
    put(&e.arena, 0, size);
    return reinterpret_cast<rvk_otsu_result*>(e.out());
  };
  static auto hist_out = [](Env& e) { return reinterpret_cast<uint32_t*>(e.out(4096)); };
  // Scratch for the *_with_scratch variants, inside the arena (at an odd offset: any alignment).
  static const int64_t kScratch = rvk_histogram_scratch_bytes();
  constexpr size_t kScratchAt = 200001;
  ASSERT_LE(kScratchAt + static_cast<size_t>(kScratch), size_t{1} << 19);
  static auto scratch = [](Env& e) { return static_cast<void*>(e.out(kScratchAt)); };
  run_cases({
    CASE("hist NULL src", RVK_ERR_NULL_POINTER,
         RUN(rvk_histogram(nullptr, W, W, H, nullptr, hist_out(e)))),
        CASE("hist NULL hist", RVK_ERR_NULL_POINTER,
             RUN(rvk_histogram(e.gray.data(), W, W, H, nullptr, nullptr))),
        CASE("hist zero width", RVK_ERR_BAD_SIZE,
             RUN(rvk_histogram(e.gray.data(), W, 0, H, nullptr, hist_out(e)))),
        CASE("hist negative height", RVK_ERR_BAD_SIZE,
             RUN(rvk_histogram(e.gray.data(), W, W, -1, nullptr, hist_out(e)))),
        CASE("hist short stride", RVK_ERR_STRIDE_TOO_SMALL,
             RUN(rvk_histogram(e.gray.data(), W - 1, W, H, nullptr, hist_out(e)))),
        CASE("hist overflow", RVK_ERR_SIZE_OVERFLOW,
             RUN(rvk_histogram(e.gray.data(), kHuge, W, H, nullptr, hist_out(e)))),
        CASE("hist region > UINT32_MAX pixels", RVK_ERR_SIZE_OVERFLOW,
             RUN(rvk_histogram(e.gray.data(), 65536, 65536, 65537, nullptr, hist_out(e)))),
        CASE("hist rect x -1", RVK_ERR_BAD_PARAM, const rvk_rect r{-1, 0, 2, 2};
             RUN(rvk_histogram(e.gray.data(), W, W, H, &r, hist_out(e)))),
        CASE("hist rect beyond right", RVK_ERR_BAD_PARAM, const rvk_rect r{7, 0, 2, 2};
             RUN(rvk_histogram(e.gray.data(), W, W, H, &r, hist_out(e)))),
        CASE("hist rect beyond bottom", RVK_ERR_BAD_PARAM, const rvk_rect r{0, 3, 2, 2};
             RUN(rvk_histogram(e.gray.data(), W, W, H, &r, hist_out(e)))),
        CASE("hist rect width -1", RVK_ERR_BAD_PARAM, const rvk_rect r{2, 0, -1, 2};
             RUN(rvk_histogram(e.gray.data(), W, W, H, &r, hist_out(e)))),
        CASE("hist rect x+w overflows int32", RVK_ERR_BAD_PARAM,
             const rvk_rect r{INT32_MAX, 0, INT32_MAX, 1};
             RUN(rvk_histogram(e.gray.data(), W, W, H, &r, hist_out(e)))),
        CASE("hist overlaps plane", RVK_ERR_OVERLAP,
             std::memcpy(e.out(), e.gray.data(), e.gray.size());
             RUN(rvk_histogram(e.out(), W, W, H, nullptr, reinterpret_cast<uint32_t*>(e.out(16))))),
        CASE("otsu_hist NULL hist", RVK_ERR_NULL_POINTER, auto* rp = res(e);
             RUN(rvk_otsu_histogram(nullptr, rp))),
        CASE("otsu_hist NULL result", RVK_ERR_NULL_POINTER,
             RUN(rvk_otsu_histogram(e.hist.data(), nullptr))),
        CASE("otsu_hist sum > UINT32_MAX", RVK_ERR_SIZE_OVERFLOW,
             e.hist[0] = e.hist[255] = 0x80000000u;
             auto* rp = res(e); RUN(rvk_otsu_histogram(e.hist.data(), rp))),
        CASE("otsu_hist struct_size 0", RVK_ERR_BAD_STRUCT_SIZE, auto* rp = res(e, 0);
             RUN(rvk_otsu_histogram(e.hist.data(), rp))),
        CASE("otsu_hist struct_size 6", RVK_ERR_BAD_STRUCT_SIZE, auto* rp = res(e, 6);
             RUN(rvk_otsu_histogram(e.hist.data(), rp))),
        CASE("otsu_hist struct_size larger", RVK_ERR_BAD_STRUCT_SIZE,
             auto* rp = res(e, sizeof(rvk_otsu_result) + 8);
             RUN(rvk_otsu_histogram(e.hist.data(), rp))),
        CASE("otsu_hist result inside hist", RVK_ERR_OVERLAP,
             std::memcpy(e.out(), e.hist.data(), 1024);
             put(&e.arena, 512, uint32_t{sizeof(rvk_otsu_result)});
             RUN(rvk_otsu_histogram(reinterpret_cast<uint32_t*>(e.out()),
                                    reinterpret_cast<rvk_otsu_result*>(e.out(512))))),
        CASE("otsu_plane NULL src", RVK_ERR_NULL_POINTER, auto* rp = res(e);
             RUN(rvk_otsu_plane(nullptr, W, W, H, nullptr, rp))),
        CASE("otsu_plane NULL result", RVK_ERR_NULL_POINTER,
             RUN(rvk_otsu_plane(e.gray.data(), W, W, H, nullptr, nullptr))),
        CASE("otsu_plane zero height", RVK_ERR_BAD_SIZE, auto* rp = res(e);
             RUN(rvk_otsu_plane(e.gray.data(), W, W, 0, nullptr, rp))),
        CASE("otsu_plane short stride", RVK_ERR_STRIDE_TOO_SMALL, auto* rp = res(e);
             RUN(rvk_otsu_plane(e.gray.data(), 0, W, H, nullptr, rp))),
        CASE("otsu_plane overflow", RVK_ERR_SIZE_OVERFLOW, auto* rp = res(e);
             RUN(rvk_otsu_plane(e.gray.data(), kHuge, W, H, nullptr, rp))),
        CASE("otsu_plane rect outside", RVK_ERR_BAD_PARAM, const rvk_rect r{0, 0, W + 1, 1};
             auto* rp = res(e); RUN(rvk_otsu_plane(e.gray.data(), W, W, H, &r, rp))),
        CASE("otsu_plane struct_size 2", RVK_ERR_BAD_STRUCT_SIZE, auto* rp = res(e, 2);
             RUN(rvk_otsu_plane(e.gray.data(), W, W, H, nullptr, rp))),
        CASE("otsu_plane result inside plane", RVK_ERR_OVERLAP,
             std::memcpy(e.out(), e.gray.data(), e.gray.size());
             put(&e.arena, 8, uint32_t{sizeof(rvk_otsu_result)}); RUN(rvk_otsu_plane(
                 e.out(), W, W, H, nullptr, reinterpret_cast<rvk_otsu_result*>(e.out(8))))),
        // The scratch variants: rvk_histogram's / rvk_otsu_plane's errors first, then scratch
        // (in the arena, so an error must leave it untouched too).
        CASE("hist_scratch NULL src", RVK_ERR_NULL_POINTER,
             RUN(rvk_histogram_with_scratch(nullptr, W, W, H, nullptr, hist_out(e), scratch(e),
                                            kScratch))),
        CASE("hist_scratch NULL hist", RVK_ERR_NULL_POINTER,
             RUN(rvk_histogram_with_scratch(e.gray.data(), W, W, H, nullptr, nullptr, scratch(e),
                                            kScratch))),
        CASE("hist_scratch NULL scratch", RVK_ERR_NULL_POINTER,
             RUN(rvk_histogram_with_scratch(e.gray.data(), W, W, H, nullptr, hist_out(e), nullptr,
                                            kScratch))),
        CASE("hist_scratch zero width", RVK_ERR_BAD_SIZE,
             RUN(rvk_histogram_with_scratch(e.gray.data(), W, 0, H, nullptr, hist_out(e),
                                            scratch(e), kScratch))),
        CASE("hist_scratch short stride", RVK_ERR_STRIDE_TOO_SMALL,
             RUN(rvk_histogram_with_scratch(e.gray.data(), W - 1, W, H, nullptr, hist_out(e),
                                            scratch(e), kScratch))),
        CASE("hist_scratch overflow", RVK_ERR_SIZE_OVERFLOW,
             RUN(rvk_histogram_with_scratch(e.gray.data(), kHuge, W, H, nullptr, hist_out(e),
                                            scratch(e), kScratch))),
        CASE("hist_scratch rect beyond right", RVK_ERR_BAD_PARAM, const rvk_rect r{7, 0, 2, 2};
             RUN(rvk_histogram_with_scratch(e.gray.data(), W, W, H, &r, hist_out(e), scratch(e),
                                            kScratch))),
        CASE("hist_scratch scratch too small", RVK_ERR_BUFFER_TOO_SMALL,
             RUN(rvk_histogram_with_scratch(e.gray.data(), W, W, H, nullptr, hist_out(e),
                                            scratch(e), kScratch - 1))),
        CASE("hist_scratch negative scratch size", RVK_ERR_BUFFER_TOO_SMALL,
             RUN(rvk_histogram_with_scratch(e.gray.data(), W, W, H, nullptr, hist_out(e),
                                            scratch(e), -1))),
        CASE("hist_scratch hist inside scratch", RVK_ERR_OVERLAP,
             RUN(rvk_histogram_with_scratch(e.gray.data(), W, W, H, nullptr,
                                            reinterpret_cast<uint32_t*>(e.out(kScratchAt + 4096)),
                                            scratch(e), kScratch))),
        CASE("hist_scratch plane inside scratch", RVK_ERR_OVERLAP,
             RUN(rvk_histogram_with_scratch(e.out(kScratchAt + 64), W, W, H, nullptr, hist_out(e),
                                            scratch(e), kScratch))),
        CASE("otsu_scratch NULL src", RVK_ERR_NULL_POINTER, auto* rp = res(e);
             RUN(rvk_otsu_plane_with_scratch(nullptr, W, W, H, nullptr, rp, scratch(e), kScratch))),
        CASE("otsu_scratch NULL result", RVK_ERR_NULL_POINTER,
             RUN(rvk_otsu_plane_with_scratch(e.gray.data(), W, W, H, nullptr, nullptr, scratch(e),
                                             kScratch))),
        CASE("otsu_scratch NULL scratch", RVK_ERR_NULL_POINTER, auto* rp = res(e);
             RUN(rvk_otsu_plane_with_scratch(e.gray.data(), W, W, H, nullptr, rp, nullptr,
                                             kScratch))),
        CASE("otsu_scratch zero height", RVK_ERR_BAD_SIZE, auto* rp = res(e);
             RUN(rvk_otsu_plane_with_scratch(e.gray.data(), W, W, 0, nullptr, rp, scratch(e),
                                             kScratch))),
        CASE("otsu_scratch struct_size 2", RVK_ERR_BAD_STRUCT_SIZE, auto* rp = res(e, 2);
             RUN(rvk_otsu_plane_with_scratch(e.gray.data(), W, W, H, nullptr, rp, scratch(e),
                                             kScratch))),
        CASE("otsu_scratch scratch too small", RVK_ERR_BUFFER_TOO_SMALL, auto* rp = res(e);
             RUN(rvk_otsu_plane_with_scratch(e.gray.data(), W, W, H, nullptr, rp, scratch(e), 0))),
        CASE("otsu_scratch result inside scratch", RVK_ERR_OVERLAP,
             put(&e.arena, kScratchAt + 128, uint32_t{sizeof(rvk_otsu_result)});
             RUN(rvk_otsu_plane_with_scratch(
                 e.gray.data(), W, W, H, nullptr,
                 reinterpret_cast<rvk_otsu_result*>(e.out(kScratchAt + 128)), scratch(e),
                 kScratch))),
        CASE("otsu_samples NULL result", RVK_ERR_NULL_POINTER,
             RUN(rvk_otsu_samples(e.gray.data(), 20, nullptr))),
        CASE("otsu_samples NULL samples", RVK_ERR_NULL_POINTER, auto* rp = res(e);
             RUN(rvk_otsu_samples(nullptr, 20, rp))),
        CASE("otsu_samples count -1", RVK_ERR_BAD_SIZE, auto* rp = res(e);
             RUN(rvk_otsu_samples(e.gray.data(), -1, rp))),
        CASE("otsu_samples struct_size larger", RVK_ERR_BAD_STRUCT_SIZE, auto* rp = res(e, 1 << 20);
             RUN(rvk_otsu_samples(e.gray.data(), 20, rp))),
        CASE("otsu_samples result inside samples", RVK_ERR_OVERLAP,
             std::memcpy(e.out(), e.gray.data(), 20);
             put(&e.arena, 16, uint32_t{sizeof(rvk_otsu_result)});
             RUN(rvk_otsu_samples(e.out(), 20, reinterpret_cast<rvk_otsu_result*>(e.out(16))))),
  });
}

}  // namespace
}  // namespace rvk_test
