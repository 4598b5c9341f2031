// SSSE3 YUV 4:2:2 split (SPEC §1), bit-identical to the portable path: the block math and row
// loop of kernels/common/split_kernel.h over this ISA's primitives (kernels/ssse3/simd.h, section
// "split"). One block is 32 input bytes = 16 pixels = 8 pixel pairs; the last partial block is
// staged through stack buffers. SSSE3 only (no SSE4.1): no packusdw, pminsd, pblendvb, pinsrd;
// 16-bit and float SSE2 ops. This comment holds the exactness proofs of every x86 path (AVX2
// and AVX-512 run the same template; only the vector width and the primitives differ).
//
// Per pair, hue and Q = floor(sqrt(524288 r)) depend on (U, V) alone: they come from the
// per-pair table split_math::kPairTable (exact, generated at compile time; entry = hue << 24 |
// min(Q, 131071) << 7). SSSE3 has no gather: per block eight pextrw, eight scalar loads and six
// unpacks (Simd::lookup). No division and no square root (divps costs ~37-70 cycles per vector on the NAO's
// Atom, rcpps a few):
//  * hue: the entry's top byte.
//  * saturation = min(255, floor(x)), x = (Q + Y) / 2Y = Q / 2Y + 1/2 (kernels/common/split.h),
//    as trunc(fl(128 Q * rcp_nr(256 Y)) + (1/2 + 2^-10)): 128 Q (the entry masked) and 256 Y (a
//    byte shuffle) are exact floats, rcp_nr's relative error is below 5.3 * 2^-24 (Simd::rcp_nr), the
//    product adds one rounding, so for x <= 257 the quotient is within 6.3 * 2^-24 * 256.5 <
//    9.7e-5 of Q/2Y; the sum (< 512) rounds by at most 2^-15: x'' lies in [x + 8.5e-4,
//    x + 1.2e-3]. A non-integer x (denominator 2Y <= 510) is at least 1/510 = 1.96e-3 below the
//    next integer, so trunc(x'') = floor(x); x > 257 gives x'' > 256, which saturates to 255
//    like floor(x). Y = 0: rcp_nr(0) = 0 * inf = NaN, converted to INT32_MIN, which the
//    saturating pack turns into 0.
//  * class: coloured iff s >= T. With the saturation plane at hand, a byte compare. Without
//    it, for 1 <= T <= 255 and D = 2T - 1: s >= T iff Y >= 1 and ((2T - 1) Y)^2 <= 524288 r,
//    iff Y >= 1 and D Y <= Q (Q is the integer root), iff Y >= 1 and Y <= m, m = min(255,
//    floor(Q / D)) per pair, so "uncoloured" is the byte test Y - 1 >= m (mod 256; Y = 0 wraps
//    to 255 >= every m). m = trunc(min(255, fl(128 Q * c))) with c = colour_m_factor(T) in
//    [1/128D, (1 + 2^-23)/128D] (kernels/common/split.h): an integer Q/D = k gives a product
//    >= k (rounding is monotone, k is a float); a non-integer Q/D is at least 1/D >= 1/509
//    below the next integer k + 1 <= 256, and the product exceeds Q/D by at most 256 * 2^-22 <
//    1/509; Q/D >= 256 gives >= 256, clamped to 255. T = 256: c = 0, m = 0, nothing coloured;
//    T = 0: everything coloured (sat_keep).
//  * field: the hue byte against the range, as in the portable path.
#include "kernels/common/split_kernel.h"
#include "kernels/ssse3/simd.h"

namespace rvk {
namespace ssse3 {

void split_row(const uint8_t* src, int32_t width, const SplitRowParams& p, uint8_t* gray,
               uint8_t* cls, uint8_t* sat, uint8_t* hue) {
  split_kernel::split_row_impl<Simd>(src, width, p, gray, cls, sat, hue);
}

}  // namespace ssse3
}  // namespace rvk
