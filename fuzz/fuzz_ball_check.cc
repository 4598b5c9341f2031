// Fuzzes rvk_ball_check(_batch) and rvk_ball_check_camera(_batch): plane sizes and strides,
// candidates and camera fields as raw doubles (NaN, inf, huge, negative), params, result
// struct_size, batch counts. Batch results must equal the single calls.
#include <rvk/rvk.h>

#include <cstring>

#include "fuzz/fuzz_input.h"

namespace {
rvk_ball_table* table() { return rvk_fuzz::patterned_table(); }
double value(rvk_fuzz::Input& in, double scale, double offset) {
  return rvk_fuzz::real_value(in, scale, offset);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  rvk_fuzz::Input in(data, size);
  const int32_t w = in.size(), h = in.size();
  const int64_t ss = in.stride(w);
  const uint8_t mode = in.take<uint8_t>();
  rvk_ball_check_params p;
  p.struct_size = sizeof p;
  rvk_ball_check_params_default(&p);
  if (mode & 1) {
    p.brightness_bonus = value(in, 4, 1.5);
    p.min_contrast = value(in, 1, 0.4);
  }
  if (mode & 2) p.struct_size = in.take<uint8_t>();
  const uint32_t rsize = (mode & 4) ? in.take<uint8_t>() : sizeof(rvk_ball_check_result);
  const rvk_camera cam = rvk_fuzz::camera(in, mode & 8, mode & 16);
  constexpr int kMax = 4;
  rvk_ball_candidate c2[kMax];
  rvk_ball_candidate_3d c3[kMax];
  for (int k = 0; k < kMax; ++k) {
    c2[k] = {value(in, 400, 100), value(in, 400, 100), value(in, 100, 20)};
    c3[k] = {value(in, 2, 0), value(in, 2, 0), value(in, 5, 3), value(in, 0.2, 0.05)};
  }
  const int32_t count = (mode & 32) ? in.take<int8_t>() : in.take<uint8_t>() % (kMax + 1);
  rvk_fuzz::Plane gray(w, h, ss, 1);
  const size_t bytes = gray.bytes;
  in.fill(gray.ptr(), bytes);
  in.pick_isa();
  const rvk_ball_check_params* pp = (mode & 64) ? nullptr : &p;
  const int32_t n = count > kMax ? kMax : count;
  // Exactly-sized result arrays of n elements of rsize bytes (>= 4 so struct_size fits).
  const uint32_t esize = rsize < 4 ? 4 : rsize;
  for (int model = 0; model < 2; ++model) {
    rvk_fuzz::Buffer batch(esize * (n > 0 ? n : 1)), single(esize);
    std::memcpy(batch.ptr(), &rsize, 4);
    const int32_t sb =
        model == 0
            ? rvk_ball_check_batch(gray.ptr(), ss, w, h, table(), c2, n, pp,
                                   reinterpret_cast<rvk_ball_check_result*>(batch.ptr()))
            : rvk_ball_check_camera_batch(gray.ptr(), ss, w, h, table(), &cam, c3, n, pp,
                                          reinterpret_cast<rvk_ball_check_result*>(batch.ptr()));
    if (sb == RVK_OK && n > 0 && !bytes) __builtin_trap();
    for (int32_t k = 0; k < n; ++k) {
      std::memset(single.ptr(), 0, esize);
      std::memcpy(single.ptr(), &rsize, 4);
      auto* r = reinterpret_cast<rvk_ball_check_result*>(single.ptr());
      const int32_t s1 =
          model == 0 ? rvk_ball_check(gray.ptr(), ss, w, h, table(), &c2[k], pp, r)
                     : rvk_ball_check_camera(gray.ptr(), ss, w, h, table(), &cam, &c3[k], pp, r);
      if (sb == RVK_OK &&
          (s1 != RVK_OK ||
           std::memcmp(single.ptr() + 4, batch.ptr() + k * esize + 4, esize - 4) != 0))
        __builtin_trap();
      if (s1 == RVK_OK && esize >= 8 && (r->verdict < 0 || r->verdict > 4)) __builtin_trap();
    }
  }
  return 0;
}
