// ISA selection: CPU detection (once, race-free), the RVK_ISA restriction, and the rule that
// picks one path per kernel. Compiled for the baseline only.
#ifndef RVK_KERNELS_DISPATCH_DISPATCH_H
#define RVK_KERNELS_DISPATCH_DISPATCH_H

#include <cstdint>

#include "rvk/rvk.h"

namespace rvk {

// Mask of the RVK_ISA_* paths compiled into this build.
uint32_t compiled_isas();
// Mask of compiled paths this CPU and OS can run (detected once; thread-safe).
uint32_t supported_isas();
// Current restriction (RVK_ISA_AUTO or one ISA bit); the first call reads RVK_ISA.
int32_t isa_limit();
// Sets the restriction; returns an RVK status.
int32_t set_isa_limit(int32_t isa);
// The highest user-space address a process can have on this platform, plus one: planes whose
// last byte lies at or beyond it cannot exist and are refused (RVK_ERR_SIZE_OVERFLOW).
//   x86-64:  2^56 (5-level paging; the whole canonical lower half). On a processor without
//            5-level paging (no CPUID LA57) user_address_end() is 2^47, the 4-level bound.
//   AArch64: 2^52 (52-bit virtual addresses, FEAT_LVA).
//   others:  no bound beyond the pointer width.
// Addresses are compared without their tag bits (untagged_address).
#if defined(__x86_64__)
constexpr uintptr_t kUserAddressEnd = uintptr_t{1} << 56;
#elif defined(__aarch64__)
constexpr uintptr_t kUserAddressEnd = uintptr_t{1} << 52;
#else
constexpr uintptr_t kUserAddressEnd = UINTPTR_MAX;
#endif
uintptr_t user_address_end();  // kUserAddressEnd, or lower on this CPU (detected once)

// The address of p without the bits the hardware ignores in user pointers: the top byte on
// AArch64 (TBI, used by MTE and HWASan tags), bits 62:57 on x86-64 (Intel LAM_U57).
inline uintptr_t untagged_address(const void* p) {
  const uintptr_t a = reinterpret_cast<uintptr_t>(p);
#if defined(__x86_64__)
  return a & ~(uintptr_t{0x3F} << 57);
#elif defined(__aarch64__)
  return a & ((uintptr_t{1} << 56) - 1);
#else
  return a;
#endif
}

// Rank used for "no wider than": portable 0, ssse3 1, avx2 2, avx512 3, neon 1.
int isa_rank(int32_t isa);

// The widest ISA bit in `kernel_paths` (the paths a kernel implements) that is compiled,
// supported and allowed by the current restriction. Portable is always present.
int32_t pick_isa(uint32_t kernel_paths);

// A kernel's per-ISA implementations; a null entry means "no such path".
template <class Fn>
struct IsaTable {
  Fn portable;
  Fn ssse3;
  Fn avx2;
  Fn neon;
  Fn avx512;

  uint32_t paths() const {
    return RVK_ISA_PORTABLE | (ssse3 ? RVK_ISA_SSSE3 : 0u) | (avx2 ? RVK_ISA_AVX2 : 0u) |
           (neon ? RVK_ISA_NEON : 0u) | (avx512 ? RVK_ISA_AVX512 : 0u);
  }
  Fn get(int32_t isa) const {
    switch (isa) {
      case RVK_ISA_SSSE3: return ssse3;
      case RVK_ISA_AVX2: return avx2;
      case RVK_ISA_NEON: return neon;
      case RVK_ISA_AVX512: return avx512;
      default: return portable;
    }
  }
  // The implementation to use for this call, and which ISA that is.
  Fn select(int32_t* isa_out = nullptr) const {
    const int32_t isa = pick_isa(paths());
    if (isa_out) *isa_out = isa;
    return get(isa);
  }
};

// The library's default floating-point environment for a scope, the caller's restored at its
// end: on x86 MXCSR and the x87 control word (round to nearest, exceptions masked, no FTZ/DAZ,
// 64-bit x87 precision), on AArch64 FPCR (round to nearest, no FZ/FZ16, no default NaN, no
// alternate handling). Every entry point that uses floating point (the ball check, Otsu's means,
// ball-table generation and load, the split, CNS, HCL build and planes) holds one from before
// its first floating-point operation (its parameter checks included) to its return, so results
// never depend on the caller's mode. Per thread: threads the library starts hold their own.
class ScopedDefaultFloatEnv {
 public:
  ScopedDefaultFloatEnv();
  ~ScopedDefaultFloatEnv();
  ScopedDefaultFloatEnv(const ScopedDefaultFloatEnv&) = delete;
  ScopedDefaultFloatEnv& operator=(const ScopedDefaultFloatEnv&) = delete;

 private:
  uint64_t saved_;
};

}  // namespace rvk

// Declares `name` in each ISA namespace that this build compiles; use in an ISA-family header.
#define RVK_DECLARE_ALL_ISAS(decl) \
  namespace portable {             \
  decl;                            \
  }                                \
  namespace ssse3 {                \
  decl;                            \
  }                                \
  namespace avx2 {                 \
  decl;                            \
  }                                \
  namespace neon {                 \
  decl;                            \
  }                                \
  namespace avx512 {               \
  decl;                            \
  }

// Builds an IsaTable entry list {portable::f, ssse3::f or nullptr, ...} from compile options.
#if defined(RVK_HAVE_SSSE3)
#define RVK_IF_SSSE3(x) x
#else
#define RVK_IF_SSSE3(x) nullptr
#endif
#if defined(RVK_HAVE_AVX2)
#define RVK_IF_AVX2(x) x
#else
#define RVK_IF_AVX2(x) nullptr
#endif
#if defined(RVK_HAVE_NEON)
#define RVK_IF_NEON(x) x
#else
#define RVK_IF_NEON(x) nullptr
#endif
#if defined(RVK_HAVE_AVX512)
#define RVK_IF_AVX512(x) x
#else
#define RVK_IF_AVX512(x) nullptr
#endif
// Every path of a kernel family: portable, SSSE3, AVX2, NEON and AVX-512.
#define RVK_ISA_TABLE(fn)                                                                \
  {                                                                                      \
    portable::fn, RVK_IF_SSSE3(ssse3::fn), RVK_IF_AVX2(avx2::fn), RVK_IF_NEON(neon::fn), \
        RVK_IF_AVX512(avx512::fn)                                                        \
  }
// A family without an AVX-512 path (yet): AVX-512 machines run its AVX2 path.
#define RVK_ISA_TABLE_NO_AVX512(fn) \
  { portable::fn, RVK_IF_SSSE3(ssse3::fn), RVK_IF_AVX2(avx2::fn), RVK_IF_NEON(neon::fn), nullptr }

#endif  // RVK_KERNELS_DISPATCH_DISPATCH_H
