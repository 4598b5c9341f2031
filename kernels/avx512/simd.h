// The AVX-512 primitives (compiled with -mavx512f -mavx512bw -mavx512vl -mno-fma only; never
// reached on a NAO: dispatch offers AVX-512 only when CPUID reports F, BW and VL and XGETBV says
// the OS saves the opmask and zmm state). 64-byte vectors; byte shuffles, packs and unpacks work
// inside each 128-bit lane, as on AVX2.
#ifndef RVK_KERNELS_AVX512_SIMD_H
#define RVK_KERNELS_AVX512_SIMD_H

#include <immintrin.h>

#include <cstdint>

namespace rvk {
namespace avx512 {

// The primitive layer of this ISA: every kernel's block math and row loop is written once in
// kernels/common/ as templates over a primitive struct (template <class S>), and each ISA file
// instantiates it with its own Simd. All x86 Simd structs have the same members with the same
// semantics (64-byte vectors); what only one ISA can do is a documented primitive whose operation
// order the exactness proofs rely on. Members are static and inline; the struct's name is
// per ISA namespace, so no inline symbol is shared between objects compiled with different
// flags.
struct Simd {
  // ---- core: loads, stores, lane arithmetic shared by several kernels ----
  // (end core)

  // ---- split (kernels/common/split_kernel.h) ----
  // (end split)

  // ---- hcl (kernels/common/hcl_kernel.h) ----
  // (end hcl)

  // ---- cns (kernels/common/cns_kernel.h) ----
  // (end cns)

  // ---- histogram (kernels/common/histogram_kernel.h) ----
  // (end histogram)

  // ---- ball table (kernels/ball/row_kernel.h) ----
  // (end ball table)

  // ---- ball fit (kernels/common/ball_fit_kernel.h) ----
  // (end ball fit)
};

}  // namespace avx512
}  // namespace rvk

#endif  // RVK_KERNELS_AVX512_SIMD_H
