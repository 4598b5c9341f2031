/*
 * rvk - robot vision kernels: the whole public C ABI.
 *
 * Copyright (c) 2026, the rvk developers. BSD-3-Clause (see LICENSE).
 *
 * Conventions that hold for every function below (SPEC §0):
 *
 *  - Planes are (const) uint8_t* data, int64_t stride in bytes, int32_t width, int32_t height.
 *    stride >= width * bytes-per-pixel; strides are never negative. Any alignment.
 *  - Argument order: src, src_stride, width, height, [format], [params], then (dst, dst_stride)
 *    pairs. A kernel reads only bytes [row, row + width * bpp) of each of its height rows and
 *    writes only those bytes of its outputs: never a byte more, in either direction.
 *  - Outputs a kernel can skip are NULL-able (their stride is then ignored); at least one output
 *    must be given.
 *  - Every entry point returns int32_t status: RVK_OK (0) or a negative RVK_ERR_* code. On an
 *    error nothing is written to any output. Arguments are checked in this order: pointers,
 *    sizes, strides, parameters, overlap.
 *  - Input and output planes must not overlap (RVK_ERR_OVERLAP): outputs are computed in one
 *    pass and an in-place call would read bytes it had already written.
 *  - Parameter structs begin with uint32_t struct_size. A NULL params pointer means defaults.
 *    struct_size must be a multiple of 4, at least 4 and at most sizeof(the struct this header
 *    declares): a smaller (older) struct gets defaults for the fields it lacks; a larger one is
 *    refused with RVK_ERR_BAD_STRUCT_SIZE, since this library cannot know what its extra fields
 *    mean.
 *  - Re-entrant and thread-safe. Kernels do not allocate, start threads or keep state; the only
 *    global state is the one-time CPU detection and the ISA restriction (rvk_set_isa).
 *  - Floating-point environment: on x86 the SIMD paths set MXCSR to its default (round to
 *    nearest, no FTZ/DAZ) for the duration of a call and restore the caller's value, so results
 *    do not depend on the caller's rounding mode.
 *  - Only fixed-width integer types, double and plain structs cross this ABI; constants are
 *    #defined int32_t values.
 */
#ifndef RVK_RVK_H
#define RVK_RVK_H

#include <stddef.h>
#include <stdint.h>

#include "rvk/rvk_version.h"

#if defined(_WIN32) && defined(RVK_BUILDING_SHARED)
#define RVK_API __declspec(dllexport)
#elif defined(__GNUC__) || defined(__clang__)
#define RVK_API __attribute__((visibility("default")))
#else
#define RVK_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* ============================================================================================
 * Status codes
 * ============================================================================================ */

#define RVK_OK 0
#define RVK_ERR_NULL_POINTER (-1)       /* a required pointer is NULL */
#define RVK_ERR_BAD_SIZE (-2)           /* width or height <= 0, or a count out of range */
#define RVK_ERR_STRIDE_TOO_SMALL (-3)   /* stride < width * bytes per pixel (or negative) */
#define RVK_ERR_ODD_WIDTH (-4)          /* width must be even (4:2:2 input) */
#define RVK_ERR_SIZE_OVERFLOW (-5)      /* (height-1)*stride + width*bpp does not fit the address space */
#define RVK_ERR_BAD_PARAM (-6)          /* a parameter is out of its documented range */
#define RVK_ERR_BAD_STRUCT_SIZE (-7)    /* struct_size is not one this library accepts */
#define RVK_ERR_CORRUPT_DATA (-8)       /* serialized data fails its checksum or is malformed */
#define RVK_ERR_INCOMPATIBLE_DATA (-9)  /* serialized data of another version / sample set */
#define RVK_ERR_UNSUPPORTED_ISA (-10)   /* ISA not compiled in, or not supported by this CPU */
#define RVK_ERR_BUFFER_TOO_SMALL (-11)  /* a caller-provided buffer is too small */
#define RVK_ERR_NO_OUTPUT (-12)         /* every output pointer is NULL */
#define RVK_ERR_OVERLAP (-13)           /* an output overlaps the input or another output */
#define RVK_ERR_BAD_FORMAT (-14)        /* unknown pixel format constant */
#define RVK_ERR_OUT_OF_MEMORY (-15)     /* an allocating (non per-frame) function ran out of memory */
#define RVK_ERR_IO (-16)                /* a file could not be read or written */

/* A short, static, English name of a status code ("RVK_ERR_ODD_WIDTH: width must be even").
 * Never NULL; unknown codes give "unknown rvk status". */
RVK_API const char* rvk_status_string(int32_t status);

/* ============================================================================================
 * Version and ISA introspection
 * ============================================================================================ */

/* "MAJOR.MINOR.PATCH" of the library actually loaded. */
RVK_API const char* rvk_version_string(void);
/* RVK_ABI_VERSION of the library actually loaded (compare with the header's to detect a mismatch). */
RVK_API int32_t rvk_abi_version(void);

/* Instruction-set paths. Bit values, so that sets can be returned as masks. */
#define RVK_ISA_AUTO 0       /* for rvk_set_isa: no restriction */
#define RVK_ISA_PORTABLE 1   /* plain C++, the reference; always present */
#define RVK_ISA_SSSE3 2      /* x86: SSSE3 (NAO V5/V6 Atom; B-Human's "SSE3") */
#define RVK_ISA_AVX2 4       /* x86: AVX2 (no FMA) */
#define RVK_ISA_NEON 8       /* AArch64: Advanced SIMD */

/* Lower-case name ("portable", "ssse3", "avx2", "neon", "auto"); "unknown" otherwise. */
RVK_API const char* rvk_isa_name(int32_t isa);
/* Mask of the ISA paths compiled into this library. */
RVK_API uint32_t rvk_isas_compiled(void);
/* Mask of the compiled ISA paths this CPU (and OS, via XGETBV for AVX state) can run. */
RVK_API uint32_t rvk_isas_supported(void);

/* Restrict every kernel to ISA paths no wider than `isa` (RVK_ISA_PORTABLE, _SSSE3, _AVX2,
 * _NEON), or lift the restriction with RVK_ISA_AUTO. A kernel uses its widest path that is
 * compiled, supported by the CPU and allowed; the rank is portable < ssse3 < avx2 and
 * portable < neon. Returns RVK_ERR_UNSUPPORTED_ISA (and changes nothing) if `isa` is not in
 * rvk_isas_supported(), RVK_ERR_BAD_PARAM for an unknown value.
 *
 * The initial restriction comes from the environment variable RVK_ISA ("portable", "ssse3",
 * "avx2", "neon" or "auto"), read once at the first call into the library; an unknown or
 * unsupported value there is ignored (no restriction).
 *
 * Thread safety: the restriction is one atomic value. A kernel call reads it once at its start,
 * so a concurrent rvk_set_isa never mixes two paths inside one call (and all paths give the
 * same bytes anyway). */
RVK_API int32_t rvk_set_isa(int32_t isa);
/* The current restriction: RVK_ISA_AUTO or one ISA bit. */
RVK_API int32_t rvk_get_isa(void);

/* Kernel identifiers for rvk_selected_isa. */
#define RVK_KERNEL_SPLIT 1          /* rvk_yuv422_split */
#define RVK_KERNEL_HCL_BUILD 2      /* rvk_hcl_table_build */
#define RVK_KERNEL_HCL_APPLY 3      /* rvk_hcl_apply */
#define RVK_KERNEL_HCL_PLANES 4     /* rvk_hcl_planes */
#define RVK_KERNEL_CNS 5            /* rvk_cns, rvk_cns_rois */
#define RVK_KERNEL_HISTOGRAM 6      /* rvk_histogram (and the Otsu functions over planes) */
#define RVK_KERNEL_BALL_TABLE 7     /* rvk_ball_table_generate */
#define RVK_KERNEL_BALL_CHECK 8     /* rvk_ball_check */

/* The ISA path (one RVK_ISA_* bit) that `kernel` would use now, or RVK_ERR_BAD_PARAM. */
RVK_API int32_t rvk_selected_isa(int32_t kernel);

/* ============================================================================================
 * §1 YUV 4:2:2 split: gray + colour class (+ saturation, hue) — B-Human's "YHS2"
 * ============================================================================================
 *
 * Input: packed 4:2:2, width in pixels (must be even), 2 bytes per pixel.
 *   RVK_FORMAT_YUYV: bytes Y0 U Y1 V (YUY2, what the NAO's V4L2 driver delivers)
 *   RVK_FORMAT_UYVY: bytes U Y0 V Y1
 * Pixels 2k and 2k+1 of a row share U and V. Let u = U - 128, v = V - 128, r = u*u + v*v.
 *
 * Outputs, each W x H uint8 with its own stride, each NULL-able (at least one given):
 *   gray(x, y)       = Y of that pixel.
 *   saturation(x, y) = 0 if Y == 0, else min(255, round(256 * sqrt(2r) / Y)); exactly: the
 *                      largest s in [0, 255] with s == 0 or ((2s - 1) * Y)^2 <= 524288 * r.
 *                      (No value lies on .5, so "round" is unambiguous.)
 *   hue(x, y)        = 0 if u == v == 0, else round(atan2(v, u) * 128 / pi) mod 256
 *                      (256 = 360 degrees, from +U towards +V; exact, never a tie).
 *   class(x, y)      = RVK_CLASS_* below, from the exact saturation and hue (whether or not
 *                      those planes are written):
 *                        coloured := saturation >= max_non_color_saturation
 *                        not coloured: WHITE if Y >= black_white_delimiter, else BLACK
 *                        coloured:     FIELD if hue in [field_hue_min, field_hue_max]
 *                                      (wrapping through 0 when min > max:
 *                                       hue >= min || hue <= max), else NONE
 * One pass over the input produces every requested output.
 *
 * Errors: RVK_ERR_NULL_POINTER (src), RVK_ERR_NO_OUTPUT, RVK_ERR_BAD_SIZE (width or height
 * <= 0), RVK_ERR_ODD_WIDTH, RVK_ERR_STRIDE_TOO_SMALL (src_stride < 2*width, an output stride
 * < width), RVK_ERR_SIZE_OVERFLOW, RVK_ERR_BAD_FORMAT, RVK_ERR_BAD_STRUCT_SIZE,
 * RVK_ERR_BAD_PARAM (a parameter outside its range), RVK_ERR_OVERLAP.
 */

#define RVK_FORMAT_YUYV 1
#define RVK_FORMAT_UYVY 2

#define RVK_CLASS_NONE 0  /* coloured, not field */
#define RVK_CLASS_WHITE 1 /* uncoloured, Y >= black_white_delimiter */
#define RVK_CLASS_BLACK 2 /* uncoloured, Y < black_white_delimiter */
#define RVK_CLASS_FIELD 3 /* coloured, hue in the field range */

typedef struct rvk_split_params {
  uint32_t struct_size;             /* sizeof(rvk_split_params) */
  int32_t max_non_color_saturation; /* 0 ... 256, default 40: coloured iff saturation >= it */
  int32_t black_white_delimiter;    /* 0 ... 256, default 110: WHITE iff Y >= it */
  int32_t field_hue_min;            /* 0 ... 255, default 140 */
  int32_t field_hue_max;            /* 0 ... 255, default 215 (min > max wraps through 0) */
} rvk_split_params;

/* Fills *params with struct_size = sizeof(rvk_split_params) and the defaults above (checked by
 * eye on real NAO frames). RVK_ERR_NULL_POINTER if params is NULL. */
RVK_API int32_t rvk_split_params_default(rvk_split_params* params);

RVK_API int32_t rvk_yuv422_split(const uint8_t* src, int64_t src_stride, int32_t width,
                                 int32_t height, int32_t format, const rvk_split_params* params,
                                 uint8_t* gray, int64_t gray_stride, uint8_t* cls,
                                 int64_t cls_stride, uint8_t* saturation, int64_t saturation_stride,
                                 uint8_t* hue, int64_t hue_stride);

/* ============================================================================================
 * §2 HCL colourfulness look-up table
 * ============================================================================================ */

/* (HCL section: declarations go here.) */


/* ============================================================================================
 * §3 Contrast-normalised Sobel (CNS)
 * ============================================================================================ */

/* (CNS section: declarations go here.) */
/*
 * Input: gray plane I (1 byte per pixel). Output: 2 bytes per pixel, interleaved
 * (gx + 128, gy + 128): byte 2x of an output row is gx + 128, byte 2x + 1 is gy + 128.
 *
 * Interior pixel (1 <= x <= W-2, 1 <= y <= H-2), over its 3x3 neighbourhood (rows y-1..y+1):
 *   sx = sum Kx*I, Kx = [[-1 0 1], [-2 0 2], [-1 0 1]]  (> 0 when brightness grows rightwards)
 *   sy = sum Ky*I, Ky = Kx transposed                  (> 0 when it grows downwards)
 *   S1 = sum w*I, S2 = sum w*I^2, w = [1 2 1]^T [1 2 1]
 *   V  = 16*S2 - S1^2 + 256*sigma^2, sigma = min_contrast      (0 <= V <= 20 808 000)
 *   g(s) = 0 if V == 0, else sign(s) * min(127, k), k the largest integer >= 0 with k == 0 or
 *          (2k-1)^2 * V <= 131072 * s^2; that is round(|s| * sqrt(32768 / V)), halves away
 *          from zero, computed exactly (every ISA gives the same bytes; no approximate
 *          reciprocal square root survives uncorrected).
 *   gx = g(sx), gy = g(sy).
 * This is B-Human's (sqrt(2)/16) * Sobel / sqrt(Var3x3 + sigma^2) at scale 128. A horizontal
 * ramp of slope a gives gx = round(128a / sqrt(a^2 + 2 sigma^2)); the two pixels beside a
 * vertical step of height h give gx = round(4h * sqrt(32768 / (48h^2 + 256 sigma^2))) (104 for
 * h = 255, sigma = 10; 0.82 of full scale when h >> sigma); flat areas give 0.
 * Border pixels (x == 0, x == W-1, y == 0 or y == H-1) are (128, 128); an image of width or
 * height 1 or 2 is all border.
 *
 * Parameters: min_contrast in 0 ... 255 (default 10). With 0, V == 0 on perfectly flat
 * neighbourhoods and g is 0 there.
 */
typedef struct rvk_cns_params {
  uint32_t struct_size; /* sizeof(rvk_cns_params) */
  int32_t min_contrast; /* sigma, 0 ... 255, default 10 (gray levels) */
} rvk_cns_params;

/* A rectangle of pixels: columns [x, x + width), rows [y, y + height). */
typedef struct rvk_rect {
  int32_t x;
  int32_t y;
  int32_t width;
  int32_t height;
} rvk_rect;

/* Fills *params with struct_size = sizeof(rvk_cns_params) and min_contrast = 10.
 * RVK_ERR_NULL_POINTER if params is NULL. */
RVK_API int32_t rvk_cns_params_default(rvk_cns_params* params);

/* The whole image: writes every output pixel (2 * width bytes of each of height rows of dst;
 * dst_stride in bytes >= 2 * width). params NULL = defaults.
 * Errors: RVK_ERR_NULL_POINTER (src, dst), RVK_ERR_BAD_SIZE (width or height <= 0),
 * RVK_ERR_STRIDE_TOO_SMALL (src_stride < width, dst_stride < 2 * width),
 * RVK_ERR_SIZE_OVERFLOW, RVK_ERR_BAD_STRUCT_SIZE, RVK_ERR_BAD_PARAM (min_contrast outside
 * 0 ... 255), RVK_ERR_OVERLAP (src and dst planes overlap). */
RVK_API int32_t rvk_cns(const uint8_t* src, int64_t src_stride, int32_t width, int32_t height,
                        const rvk_cns_params* params, uint8_t* dst, int64_t dst_stride);

/* Regions of interest: dst is the full-frame output plane (same layout as for rvk_cns); for
 * each of the rect_count rectangles, clipped to the image, writes exactly the output pixels
 * inside it, with exactly the bytes rvk_cns writes there (border pixels included: a
 * rectangle touching the image border gets (128, 128) there). Every byte of dst outside all
 * rectangles is left untouched (also the padding between rows). Rectangles may overlap each
 * other (the bytes are the same), be empty or lie outside the image (nothing written for
 * them); rect_count 0 is valid (nothing written). Reads only the input rows and columns the
 * rectangles need (one pixel around each, inside the image).
 * Errors: RVK_ERR_NULL_POINTER (src, dst, or rects with rect_count > 0), RVK_ERR_BAD_SIZE
 * (width or height <= 0, rect_count < 0), RVK_ERR_STRIDE_TOO_SMALL, RVK_ERR_SIZE_OVERFLOW,
 * RVK_ERR_BAD_STRUCT_SIZE, RVK_ERR_BAD_PARAM (min_contrast outside 0 ... 255, a rectangle
 * with width < 0 or height < 0), RVK_ERR_OVERLAP (src or the rects array overlaps dst; checked
 * on the whole planes). On any error nothing is written. */
RVK_API int32_t rvk_cns_rois(const uint8_t* src, int64_t src_stride, int32_t width,
                             int32_t height, const rvk_cns_params* params, const rvk_rect* rects,
                             int32_t rect_count, uint8_t* dst, int64_t dst_stride);


/* ============================================================================================
 * §4 Histogram and Otsu threshold
 * ============================================================================================ */

/* (Histogram/Otsu section: declarations go here.) */


/* ============================================================================================
 * §5 Ball-pattern table and ball check
 * ============================================================================================ */

/* (Ball section: declarations go here.) */


/* ============================================================================================
 * Demo support
 * ============================================================================================ */

/* Renders rvk's built-in synthetic field frame (green carpet, white lines, a black-and-white
 * ball, a white robot-like shape) as YUYV into dst (2*width bytes per row). The picture scales
 * with the size; it is deterministic. width must be even, width and height >= 16.
 * Errors: RVK_ERR_NULL_POINTER, RVK_ERR_BAD_SIZE, RVK_ERR_ODD_WIDTH, RVK_ERR_STRIDE_TOO_SMALL,
 * RVK_ERR_SIZE_OVERFLOW. */
RVK_API int32_t rvk_render_demo_frame(int32_t width, int32_t height, uint8_t* dst,
                                      int64_t dst_stride);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* RVK_RVK_H */
