// CPU detection (CPUID + XGETBV on x86, NEON as baseline on AArch64), done once, race-free
// (a function-local static), and the RVK_ISA restriction.
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <initializer_list>

#include "kernels/dispatch/dispatch.h"

#if defined(__x86_64__) || defined(__i386__)
#include <cpuid.h>
#define RVK_DISPATCH_X86 1
#endif

namespace rvk {
namespace {

#if defined(RVK_DISPATCH_X86)
uint64_t read_xcr0() {
  uint32_t eax = 0, edx = 0;
  // xgetbv with ecx = 0; encoded as bytes so that no -mxsave is needed in a baseline file.
  __asm__ volatile(".byte 0x0f, 0x01, 0xd0" : "=a"(eax), "=d"(edx) : "c"(0));
  return (static_cast<uint64_t>(edx) << 32) | eax;
}

uint32_t detect_cpu() {
  uint32_t mask = RVK_ISA_PORTABLE;
  unsigned eax = 0, ebx = 0, ecx = 0, edx = 0;
  if (!__get_cpuid(0, &eax, &ebx, &ecx, &edx)) return mask;
  const unsigned max_leaf = eax;
  if (!__get_cpuid(1, &eax, &ebx, &ecx, &edx)) return mask;
  const bool sse2 = (edx >> 26) & 1;
  const bool ssse3 = (ecx >> 9) & 1;
  const bool osxsave = (ecx >> 27) & 1;
  const bool avx = (ecx >> 28) & 1;
  if (sse2 && ssse3) mask |= RVK_ISA_SSSE3;
  if (max_leaf >= 7 && osxsave && avx && (mask & RVK_ISA_SSSE3)) {
    // The OS must save XMM and YMM state (XCR0 bits 1 and 2) for AVX to be usable.
    const uint64_t xcr0 = read_xcr0();
    const bool ymm_state = (xcr0 & 0x6) == 0x6;
    __cpuid_count(7, 0, eax, ebx, ecx, edx);
    const bool avx2 = (ebx >> 5) & 1;
    if (ymm_state && avx2) mask |= RVK_ISA_AVX2;
    // AVX-512 F (ebx bit 16), BW (30) and VL (31), and the OS saving the opmask registers and
    // both halves of the zmm state (XCR0 bits 5, 6 and 7) besides XMM and YMM.
    const bool zmm_state = (xcr0 & 0xE6) == 0xE6;
    const bool avx512 = ((ebx >> 16) & 1) && ((ebx >> 30) & 1) && ((ebx >> 31) & 1);
    if ((mask & RVK_ISA_AVX2) && zmm_state && avx512) mask |= RVK_ISA_AVX512;
  }
  return mask;
}
#elif defined(__aarch64__)
uint32_t detect_cpu() { return RVK_ISA_PORTABLE | RVK_ISA_NEON; }
#else
uint32_t detect_cpu() { return RVK_ISA_PORTABLE; }
#endif

// The end of the user address space (see dispatch.h). x86-64: 2^56 (5-level paging), lowered to
// 2^47 when the processor has no 5-level paging (CPUID.(EAX=7,ECX=0):ECX[16], LA57), since no
// canonical user address can lie above 2^47 then.
uintptr_t detect_address_end() {
#if defined(__x86_64__)
  unsigned eax = 0, ebx = 0, ecx = 0, edx = 0;
  if (__get_cpuid(0, &eax, &ebx, &ecx, &edx) && eax >= 7) {
    __cpuid_count(7, 0, eax, ebx, ecx, edx);
    if (!((ecx >> 16) & 1)) return uintptr_t{1} << 47;
  }
  return kUserAddressEnd;
#else
  return kUserAddressEnd;
#endif
}

int32_t parse_isa_name(const char* s) {
  if (!s) return RVK_ISA_AUTO;
  if (!std::strcmp(s, "portable")) return RVK_ISA_PORTABLE;
  if (!std::strcmp(s, "ssse3")) return RVK_ISA_SSSE3;
  if (!std::strcmp(s, "avx2")) return RVK_ISA_AVX2;
  if (!std::strcmp(s, "neon")) return RVK_ISA_NEON;
  if (!std::strcmp(s, "avx512")) return RVK_ISA_AVX512;
  return RVK_ISA_AUTO;  // "auto", empty or unknown: no restriction
}

struct State {
  uint32_t supported;
  std::atomic<int32_t> limit;
  uintptr_t address_end;
  State()
      : supported(detect_cpu() & compiled_isas()),
        limit(RVK_ISA_AUTO),
        address_end(detect_address_end()) {
    const int32_t env = parse_isa_name(std::getenv("RVK_ISA"));
    if (env != RVK_ISA_AUTO && (supported & static_cast<uint32_t>(env))) limit.store(env);
  }
};

State& state() {
  static State s;  // C++11: initialised exactly once, thread-safe
  return s;
}

}  // namespace

uint32_t compiled_isas() {
  uint32_t m = RVK_ISA_PORTABLE;
#if defined(RVK_HAVE_SSSE3)
  m |= RVK_ISA_SSSE3;
#endif
#if defined(RVK_HAVE_AVX2)
  m |= RVK_ISA_AVX2;
#endif
#if defined(RVK_HAVE_NEON)
  m |= RVK_ISA_NEON;
#endif
#if defined(RVK_HAVE_AVX512)
  m |= RVK_ISA_AVX512;
#endif
  return m;
}

uint32_t supported_isas() { return state().supported; }

uintptr_t user_address_end() { return state().address_end; }

int32_t isa_limit() { return state().limit.load(std::memory_order_relaxed); }

int isa_rank(int32_t isa) {
  switch (isa) {
    case RVK_ISA_PORTABLE: return 0;
    case RVK_ISA_SSSE3: return 1;
    case RVK_ISA_NEON: return 1;
    case RVK_ISA_AVX2: return 2;
    case RVK_ISA_AVX512: return 3;
    default: return 1000;  // AUTO: no limit
  }
}

int32_t set_isa_limit(int32_t isa) {
  if (isa != RVK_ISA_AUTO && isa != RVK_ISA_PORTABLE && isa != RVK_ISA_SSSE3 &&
      isa != RVK_ISA_AVX2 && isa != RVK_ISA_NEON && isa != RVK_ISA_AVX512)
    return RVK_ERR_BAD_PARAM;
  State& s = state();
  if (isa != RVK_ISA_AUTO && !(s.supported & static_cast<uint32_t>(isa)))
    return RVK_ERR_UNSUPPORTED_ISA;
  s.limit.store(isa, std::memory_order_relaxed);
  return RVK_OK;
}

int32_t pick_isa(uint32_t kernel_paths) {
  const State& s = state();
  const int limit_rank = isa_rank(s.limit.load(std::memory_order_relaxed));
  const uint32_t usable = kernel_paths & s.supported;
  int32_t best = RVK_ISA_PORTABLE;
  for (int32_t isa : {RVK_ISA_SSSE3, RVK_ISA_NEON, RVK_ISA_AVX2, RVK_ISA_AVX512}) {
    if ((usable & static_cast<uint32_t>(isa)) && isa_rank(isa) <= limit_rank &&
        isa_rank(isa) > isa_rank(best))
      best = isa;
  }
  return best;
}

#if defined(RVK_DISPATCH_X86)
// MXCSR (SSE: every float and double operation of an x86-64 build) and the x87 control word
// (long double, and any libm code that uses the x87 unit): both to their power-on defaults,
// 0x1F80 (round to nearest, exceptions masked, no FTZ/DAZ) and 0x037F (round to nearest,
// 64-bit precision, exceptions masked). Each register is written only when it differs.
ScopedDefaultFloatEnv::ScopedDefaultFloatEnv() {
  uint32_t csr = 0;
  uint16_t cw = 0;
  __asm__ volatile("stmxcsr %0" : "=m"(csr));
  __asm__ volatile("fnstcw %0" : "=m"(cw));
  saved_ = csr | static_cast<uint64_t>(cw) << 32;
  if (csr != 0x1F80u) {
    uint32_t def = 0x1F80u;
    __asm__ volatile("ldmxcsr %0" : : "m"(def));
  }
  if (cw != 0x037Fu) {
    uint16_t def = 0x037Fu;
    __asm__ volatile("fldcw %0" : : "m"(def));
  }
}
ScopedDefaultFloatEnv::~ScopedDefaultFloatEnv() {
  uint32_t csr = static_cast<uint32_t>(saved_);
  uint16_t cw = static_cast<uint16_t>(saved_ >> 32);
  if (csr != 0x1F80u) __asm__ volatile("ldmxcsr %0" : : "m"(csr));
  if (cw != 0x037Fu) __asm__ volatile("fldcw %0" : : "m"(cw));
}
#elif defined(__aarch64__)
ScopedDefaultFloatEnv::ScopedDefaultFloatEnv() {
  uint64_t fpcr = 0;
  __asm__ volatile("mrs %0, fpcr" : "=r"(fpcr));
  saved_ = fpcr;
  // Default: round to nearest (RMode, bits 23:22), no flush-to-zero (FZ, bit 24; FZ16, bit 19),
  // no default NaN (DN, bit 25), no FEAT_AFP alternate handling (FIZ, AH, NEP: bits 0 ... 2;
  // RES0, so already clear, on processors without it).
  const uint64_t def = fpcr & ~((3ull << 22) | (1ull << 24) | (1ull << 25) | (1ull << 19) | 7ull);
  if (def != fpcr) __asm__ volatile("msr fpcr, %0" : : "r"(def));
}
ScopedDefaultFloatEnv::~ScopedDefaultFloatEnv() {
  uint64_t cur = 0;
  __asm__ volatile("mrs %0, fpcr" : "=r"(cur));
  if (cur != saved_) __asm__ volatile("msr fpcr, %0" : : "r"(saved_));
}
#else
ScopedDefaultFloatEnv::ScopedDefaultFloatEnv() : saved_(0) {}
ScopedDefaultFloatEnv::~ScopedDefaultFloatEnv() {}
#endif

}  // namespace rvk
