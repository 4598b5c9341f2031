// Status names, version and ISA introspection of the C ABI.
#include "kernels/api/error_detail.h"
#include "kernels/dispatch/dispatch.h"
#include "rvk/rvk.h"

extern "C" {

RVK_API const char* rvk_status_string(int32_t status) {
  switch (status) {
    case RVK_OK: return "RVK_OK: success";
    case RVK_ERR_NULL_POINTER: return "RVK_ERR_NULL_POINTER: a required pointer is NULL";
    case RVK_ERR_BAD_SIZE:
      return "RVK_ERR_BAD_SIZE: a size or count is zero, negative or out of range";
    case RVK_ERR_STRIDE_TOO_SMALL:
      return "RVK_ERR_STRIDE_TOO_SMALL: a stride is smaller than a row";
    case RVK_ERR_ODD_WIDTH: return "RVK_ERR_ODD_WIDTH: width must be even";
    case RVK_ERR_SIZE_OVERFLOW:
      return "RVK_ERR_SIZE_OVERFLOW: the plane size overflows the address space";
    case RVK_ERR_BAD_PARAM: return "RVK_ERR_BAD_PARAM: a parameter is out of range";
    case RVK_ERR_BAD_STRUCT_SIZE: return "RVK_ERR_BAD_STRUCT_SIZE: struct_size is not accepted";
    case RVK_ERR_CORRUPT_DATA: return "RVK_ERR_CORRUPT_DATA: data is damaged or malformed";
    case RVK_ERR_INCOMPATIBLE_DATA:
      return "RVK_ERR_INCOMPATIBLE_DATA: data is of another version or kind";
    case RVK_ERR_UNSUPPORTED_ISA:
      return "RVK_ERR_UNSUPPORTED_ISA: ISA not compiled in or not supported by this CPU";
    case RVK_ERR_BUFFER_TOO_SMALL: return "RVK_ERR_BUFFER_TOO_SMALL: a buffer is too small";
    case RVK_ERR_NO_OUTPUT: return "RVK_ERR_NO_OUTPUT: no output was requested";
    case RVK_ERR_OVERLAP: return "RVK_ERR_OVERLAP: an output overlaps an input or another output";
    case RVK_ERR_BAD_FORMAT: return "RVK_ERR_BAD_FORMAT: unknown pixel format";
    case RVK_ERR_OUT_OF_MEMORY: return "RVK_ERR_OUT_OF_MEMORY: out of memory";
    case RVK_ERR_IO: return "RVK_ERR_IO: a file could not be read or written";
    case RVK_ERR_CANCELLED: return "RVK_ERR_CANCELLED: cancelled by the progress callback";
    default: return "unknown rvk status";
  }
}

RVK_API const char* rvk_version_string(void) { return RVK_VERSION_STRING; }

RVK_API int32_t rvk_abi_version(void) { return RVK_ABI_VERSION; }

RVK_API const char* rvk_isa_name(int32_t isa) {
  switch (isa) {
    case RVK_ISA_AUTO: return "auto";
    case RVK_ISA_PORTABLE: return "portable";
    case RVK_ISA_SSSE3: return "ssse3";
    case RVK_ISA_AVX2: return "avx2";
    case RVK_ISA_NEON: return "neon";
    case RVK_ISA_AVX512: return "avx512";
    default: return "unknown";
  }
}

RVK_API uint32_t rvk_isas_compiled(void) { return rvk::compiled_isas(); }

RVK_API uint32_t rvk_isas_supported(void) { return rvk::supported_isas(); }

RVK_API int32_t rvk_set_isa(int32_t isa) {
  rvk::detail_begin("rvk_set_isa");
  const int32_t st = rvk::set_isa_limit(isa);
  return rvk::fail_if(
      st,
      "isa = %d (%s), allowed RVK_ISA_AUTO (0) or one RVK_ISA_* bit of rvk_isas_supported() = 0x%x",
      isa, rvk_isa_name(isa), static_cast<unsigned>(rvk_isas_supported()));
}

RVK_API int32_t rvk_get_isa(void) { return rvk::isa_limit(); }

}  // extern "C"
