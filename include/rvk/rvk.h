/*
 * rvk - robot vision kernels: the whole public C ABI.
 *
 * Copyright (c) 2026, the rvk developers. BSD-3-Clause (see LICENSE).
 *
 * Conventions that hold for every function below (SPEC §0):
 *
 *  - Planes are (const) uint8_t* data, int64_t stride in bytes, int32_t width, int32_t height.
 *    stride >= width * bytes-per-pixel; strides are never negative. Any alignment.
 *    A plane must be able to exist: its last byte, data + (height-1)*stride + width*bpp - 1,
 *    must lie below the highest user-space address of the platform, else
 *    RVK_ERR_SIZE_OVERFLOW (checked with the strides, before any overlap check). The bound:
 *    x86-64 2^56 (5-level paging), or 2^47 on a processor without 5-level paging (no CPUID
 *    LA57; detected once); AArch64 2^52; other targets the end of the pointer range. Pointer
 *    tag bits the hardware ignores (AArch64 top byte, x86 LAM bits 62:57) are not counted.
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
 *    struct_size must be 4 (struct_size alone: all defaults) or a multiple of the struct's
 *    alignment (4, or 8 for structs holding doubles or pointers, so that it never ends inside
 *    a field), at most sizeof(the struct this header declares): a smaller (older) struct gets defaults for the fields
 *    it lacks; a larger one is refused with RVK_ERR_BAD_STRUCT_SIZE, since this library cannot
 *    know what its extra fields mean. Structs without meaningful defaults (rvk_camera,
 *    rvk_ball_texture) must have exactly their size.
 *  - Structs the library fills (the *_default functions, rvk_ball_grid_preset,
 *    rvk_ball_table_info_get and the result structs) are sized by the caller, never by the
 *    library: set struct_size first (`rvk_cns_params p; p.struct_size = sizeof p;` and then
 *    rvk_cns_params_default(&p), clean under -Wall -Wextra in C and C++; an initializer such
 *    as `= {sizeof p}` trips -Wmissing-field-initializers); the library writes only the fields
 *    inside that size (an older, smaller struct gets the fields it has), never writes
 *    struct_size itself, and refuses a struct_size outside the rule above with
 *    RVK_ERR_BAD_STRUCT_SIZE, writing nothing. So a newer library never writes past an older
 *    caller's struct.
 *  - Re-entrant and thread-safe. Kernels do not allocate, start threads or keep state; the only
 *    global state is the one-time CPU detection and the ISA restriction (rvk_set_isa).
 *  - Floating-point environment: every function that uses floating point (split, CNS, HCL
 *    build and planes, the Otsu functions, the ball check, ball-table generation and load)
 *    runs, checks included, in the default environment (round to nearest, exceptions masked,
 *    no flush-to-zero / denormals-are-zero: MXCSR and the x87 control word on x86, FPCR on
 *    AArch64) and restores the caller's on return, so results do not depend on the caller's
 *    rounding mode or FTZ/DAZ setting. Threads the library starts do the same.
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
#define RVK_ERR_NULL_POINTER (-1)      /* a required pointer is NULL */
#define RVK_ERR_BAD_SIZE (-2)          /* width or height <= 0, or a count out of range */
#define RVK_ERR_STRIDE_TOO_SMALL (-3)  /* stride < width * bytes per pixel (or negative) */
#define RVK_ERR_ODD_WIDTH (-4)         /* width must be even (4:2:2 input) */
#define RVK_ERR_SIZE_OVERFLOW (-5)     /* (height-1)*stride + width*bpp beyond the address space */
#define RVK_ERR_BAD_PARAM (-6)         /* a parameter is out of its documented range */
#define RVK_ERR_BAD_STRUCT_SIZE (-7)   /* struct_size is not one this library accepts */
#define RVK_ERR_CORRUPT_DATA (-8)      /* serialized data fails its checksum or is malformed */
#define RVK_ERR_INCOMPATIBLE_DATA (-9) /* serialized data of another version / sample set */
#define RVK_ERR_UNSUPPORTED_ISA (-10)  /* ISA not compiled in, or not supported by this CPU */
#define RVK_ERR_BUFFER_TOO_SMALL (-11) /* a caller-provided buffer is too small */
#define RVK_ERR_NO_OUTPUT (-12)        /* every output pointer is NULL */
#define RVK_ERR_OVERLAP (-13)          /* an output overlaps the input or another output */
#define RVK_ERR_BAD_FORMAT (-14)       /* unknown pixel format constant */
#define RVK_ERR_OUT_OF_MEMORY (-15) /* an allocating (non per-frame) function ran out of memory */
#define RVK_ERR_IO (-16)            /* a file could not be read or written */
#define RVK_ERR_CANCELLED (-17)     /* a long operation was cancelled by its progress callback */

/* A short, static, English name of a status code ("RVK_ERR_ODD_WIDTH: width must be even").
 * Never NULL; unknown codes give "unknown rvk status". */
RVK_API const char* rvk_status_string(int32_t status);

/* What the last failing rvk call on this thread found wrong, in one English sentence that
 * begins with the function's name: the argument, its value and the allowed range (e.g.
 * "rvk_yuv422_split: params->field_hue_min = 300, allowed 0 ... 255"), for file I/O the path and
 * the errno text ("rvk_ball_table_load_file: cannot open \"t.rvkball\": No such file or
 * directory"), for serialized data the check that failed ("rvk_hcl_table_load: buf: checksum
 * mismatch"). Per thread, valid until this thread's next rvk call. Every function that returns a
 * status (all but rvk_abi_version, rvk_get_isa) records one: it clears it when it starts, so after
 * RVK_OK it is "" or names that call with no complaint. Read it right after the failing call:
 * it names the function, so another function's detail is recognisable. Never NULL; not freed. */
RVK_API const char* rvk_last_error_detail(void);

/* ============================================================================================
 * Version and ISA introspection
 * ============================================================================================ */

/* "MAJOR.MINOR.PATCH" of the library actually loaded. */
RVK_API const char* rvk_version_string(void);
/* RVK_ABI_VERSION of the library actually loaded (compare with the header's to detect a mismatch). */
RVK_API int32_t rvk_abi_version(void);

/* Instruction-set paths. Bit values, so that sets can be returned as masks. */
#define RVK_ISA_AUTO 0     /* for rvk_set_isa: no restriction */
#define RVK_ISA_PORTABLE 1 /* plain C++, the reference; always present */
#define RVK_ISA_SSSE3 2    /* x86: SSSE3 (NAO V5/V6 Atom; B-Human's "SSE3") */
#define RVK_ISA_AVX2 4     /* x86: AVX2 (no FMA) */
#define RVK_ISA_NEON 8     /* AArch64: Advanced SIMD */
#define RVK_ISA_AVX512 16  /* x86: AVX-512 F/BW/VL (no FMA), OS zmm state; off-robot only */

/* Lower-case name ("portable", "ssse3", "avx2", "avx512", "neon", "auto"); "unknown" otherwise. */
RVK_API const char* rvk_isa_name(int32_t isa);
/* Mask of the ISA paths compiled into this library. */
RVK_API uint32_t rvk_isas_compiled(void);
/* Mask of the compiled ISA paths this CPU (and OS, via XGETBV for AVX state) can run. */
RVK_API uint32_t rvk_isas_supported(void);

/* Restrict every kernel to ISA paths no wider than `isa` (RVK_ISA_PORTABLE, _SSSE3, _AVX2,
 * _AVX512, _NEON), or lift the restriction with RVK_ISA_AUTO. A kernel uses its widest path that
 * is compiled, supported by the CPU and allowed; the rank is portable < ssse3 < avx2 < avx512
 * and portable < neon (a kernel without an AVX-512 path runs its AVX2 path under "avx512"). Returns RVK_ERR_UNSUPPORTED_ISA (and changes nothing) if `isa` is not in
 * rvk_isas_supported(), RVK_ERR_BAD_PARAM for an unknown value.
 *
 * The initial restriction comes from the environment variable RVK_ISA ("portable", "ssse3",
 * "avx2", "avx512", "neon" or "auto"), read once at the first call into the library; an unknown or
 * unsupported value there is ignored (no restriction).
 *
 * Thread safety: the restriction is one atomic value. A kernel call reads it once at its start,
 * so a concurrent rvk_set_isa never mixes two paths inside one call (and all paths give the
 * same bytes anyway). */
RVK_API int32_t rvk_set_isa(int32_t isa);
/* The current restriction: RVK_ISA_AUTO or one ISA bit. */
RVK_API int32_t rvk_get_isa(void);

/* Kernel identifiers for rvk_selected_isa. */
#define RVK_KERNEL_SPLIT 1      /* rvk_yuv422_split */
#define RVK_KERNEL_HCL_BUILD 2  /* rvk_hcl_table_build */
#define RVK_KERNEL_HCL_APPLY 3  /* rvk_hcl_apply */
#define RVK_KERNEL_HCL_PLANES 4 /* rvk_hcl_planes */
#define RVK_KERNEL_CNS 5        /* rvk_cns, rvk_cns_rois */
#define RVK_KERNEL_HISTOGRAM 6  /* rvk_histogram (and the Otsu functions over planes) */
#define RVK_KERNEL_BALL_TABLE 7 /* rvk_ball_table_generate */
#define RVK_KERNEL_BALL_CHECK 8 /* rvk_ball_check */

/* The ISA path (one RVK_ISA_* bit) that `kernel` would use now, or RVK_ERR_BAD_PARAM. */
RVK_API int32_t rvk_selected_isa(int32_t kernel);
/* Mask of the ISA paths `kernel` has in this build (RVK_ISA_PORTABLE always; AND it with
 * rvk_isas_supported() for the ones this CPU can run), or RVK_ERR_BAD_PARAM. */
RVK_API int32_t rvk_kernel_isas(int32_t kernel);

/* ============================================================================================
 * Common types
 * ============================================================================================ */

/* A rectangle of pixels: columns [x, x + width), rows [y, y + height). Whether a rectangle is
 * clipped to the image or must lie inside it is said by each function that takes one. */
typedef struct rvk_rect {
  int32_t x;      /* left column */
  int32_t y;      /* top row */
  int32_t width;  /* columns */
  int32_t height; /* rows */
} rvk_rect;

/* ============================================================================================
 * One frame, step by step
 * ============================================================================================
 *
 * What a robot's vision thread does with each W x H camera frame (YUYV, 2*W bytes per row),
 * with every buffer and its size. Allocate once, reuse per frame; every call returns a status
 * (check it: rvk_status_string(st), rvk_last_error_detail() say what is wrong).
 *
 *   Once, at start-up:
 *     int64_t hcl_bytes;                                     the HCL table: 2^(6+6+6) bytes
 *     rvk_hcl_table_size(6, 6, 6, &hcl_bytes);
 *     uint8_t* hcl = malloc(hcl_bytes);
 *     rvk_hcl_table_build(NULL, 6, 6, 6, 0, hcl, hcl_bytes); default classes, all cores
 *     rvk_ball_table* balls;                                 the pattern table (library-owned)
 *     rvk_ball_table_create(&balls);
 *     rvk_ball_table_load_file(balls, "balls.rvkball");     or rvk_ball_table_generate(...)
 *     uint8_t gray[W*H], cls[W*H], ids[W*H], grad[2*W*H];    stride W (grad: 2*W)
 *
 *   Per frame:
 *   1. Split: gray and colour class (field / white / black / none).
 *        rvk_yuv422_split(yuyv, 2*W, W, H, RVK_FORMAT_YUYV, NULL,
 *                         gray, W, cls, W, NULL, 0, NULL, 0);
 *   2. HCL apply: a class id (1 ... 15, 0 = none) per pixel from the table.
 *        rvk_hcl_apply(yuyv, 2*W, W, H, RVK_FORMAT_YUYV, hcl, hcl_bytes, 6, 6, 6, ids, W);
 *   3. CNS in rectangles around the ball candidates (from the detector's own blob search
 *      over cls / ids): (gx+128, gy+128) byte pairs, written only inside the rectangles.
 *        rvk_rect rois[N] = {{cx - r - 2, cy - r - 2, 2*r + 5, 2*r + 5}, ...};
 *        rvk_cns_rois(gray, W, W, H, NULL, rois, N, grad, 2*W);
 *   4. Ball check of each candidate (centre and radius refined from the gradients).
 *        rvk_ball_candidate c = {cx, cy, r};
 *        rvk_ball_check_result res;
 *        res.struct_size = sizeof res;
 *        rvk_ball_check(gray, W, W, H, balls, &c, NULL, &res);
 *        res.verdict == RVK_BALL_ACCEPTED: a ball.
 *
 *   At exit: rvk_ball_table_destroy(balls); free(hcl).
 *
 * Output buffers: every buffer an rvk function writes, and its size (W, H: the frame's width
 * and height in pixels; strides in bytes, each at least the row size shown; the library
 * writes only the bytes listed, never padding between rows):
 *
 *   function                        output: size
 *   rvk_yuv422_split                gray, cls, saturation, hue: W x H bytes each
 *   rvk_hcl_table_size              bytes: one int64_t (= 2^(bits_y+bits_u+bits_v))
 *   rvk_hcl_table_build             table: 2^(bits_y+bits_u+bits_v) bytes (table_bytes >= it)
 *   rvk_hcl_apply                   dst: W x H bytes
 *   rvk_hcl_planes                  h, c, l: W x H bytes each
 *   rvk_hcl_table_save              buf: 128 + 2^(bits_y+bits_u+bits_v) bytes; written: one int64_t
 *   rvk_hcl_table_load              table: 2^(bits_y+bits_u+bits_v) bytes; classes: one
 *                                   rvk_hcl_classes; bits_y, bits_u, bits_v: one int32_t each
 *   rvk_cns, rvk_cns_rois           dst: 2*W x H bytes (W pairs per row; rois: only inside)
 *   rvk_histogram                   hist: 256 uint32_t (1024 bytes)
 *   rvk_histogram_with_scratch      hist: 256 uint32_t; scratch: rvk_histogram_scratch_bytes()
 *   rvk_otsu_histogram, rvk_otsu_plane, rvk_otsu_samples
 *                                   result: one rvk_otsu_result (up to its struct_size)
 *   rvk_otsu_plane_with_scratch     result: one rvk_otsu_result; scratch: rvk_histogram_scratch_bytes()
 *   rvk_ball_sample_points          xyz: 60 doubles (20 x, y, z)
 *   rvk_ball_table_create           out: one rvk_ball_table* (free with rvk_ball_table_destroy)
 *   rvk_ball_table_count            count: one uint32_t
 *   rvk_ball_table_contains         found: one int32_t
 *   rvk_ball_table_contains_batch   found: count bytes (one per pattern)
 *   rvk_ball_table_bits             bits: 131072 bytes (2^20 bits)
 *   rvk_ball_table_info_get         info: one rvk_ball_table_info (up to its struct_size)
 *   rvk_ball_table_save             buf: RVK_BALL_TABLE_BYTES (131728) bytes; written: one int64_t
 *   rvk_ball_check, rvk_ball_check_camera
 *                                   result: one rvk_ball_check_result (up to its struct_size)
 *   rvk_ball_check_batch, rvk_ball_check_camera_batch
 *                                   results: count rvk_ball_check_result, each results[0].struct_size
 *   rvk_split_params_default, rvk_cns_params_default, rvk_ball_check_params_default,
 *   rvk_hcl_classes_default, rvk_ball_grid_preset
 *                                   params, classes, grid: the struct, up to its struct_size
 *   rvk_render_demo_frame           dst: 2*W x H bytes (YUYV)
 *   rvk_ball_fit_grid_count         count: one int64_t
 *   rvk_ball_fit, rvk_contour_fit, rvk_ball_fit_camera
 *                                   result: one rvk_ball_fit_result (up to its struct_size); grid
 *                                   (NULL-able): rvk_ball_fit_grid_count uint16_t (contour:
 *                                   (2S+1)^2; camera: steps * (2S+1)^2)
 *   rvk_ball_fit_batch              results: count rvk_ball_fit_result, each results[0].struct_size
 *   rvk_ball_fit_camera_params_default, rvk_ball_detect_params_default
 *                                   params: the struct, up to its struct_size
 *   rvk_ball_detect_plan            fit: one rvk_ball_fit_candidate; rect: one rvk_rect
 *   rvk_ball_detect_scratch_bytes   bytes: one int64_t (= 2*W*H)
 *   rvk_ball_detect                 result: one rvk_ball_detect_result (up to its struct_size);
 *                                   scratch: rvk_ball_detect_scratch_bytes() (contents undefined)
 *   rvk_ball_detect_batch           results: count rvk_ball_detect_result, each
 *                                   results[0].struct_size; scratch: as rvk_ball_detect
 *
 * (scripts/gen_api_docs.py checks that every writable pointer parameter of every RVK_API
 * function, other than rvk_ball_table handles and callback user data, is named in this table.)
 */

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

/* Sets the fields inside params->struct_size (set by the caller, see the top of this header) to
 * the defaults above (checked by eye on real NAO frames).
 * Errors: RVK_ERR_NULL_POINTER, RVK_ERR_BAD_STRUCT_SIZE. */
RVK_API int32_t rvk_split_params_default(rvk_split_params* params);

/* The split itself: formula, outputs and errors as described at the top of this section. */
RVK_API int32_t rvk_yuv422_split(const uint8_t* src, int64_t src_stride, int32_t width,
                                 int32_t height, int32_t format, const rvk_split_params* params,
                                 uint8_t* gray, int64_t gray_stride, uint8_t* cls,
                                 int64_t cls_stride, uint8_t* saturation, int64_t saturation_stride,
                                 uint8_t* hue, int64_t hue_stride);

/* ============================================================================================
 * §2 HCL colourfulness look-up table
 * ============================================================================================ */

/* The HCL colour model (hue, colourfulness, lightness) classifies camera colours by table
 * look-up. The table is indexed by YUV and folds the conversion in. Typical use:
 *
 *   rvk_hcl_classes cs; rvk_hcl_classes_default(&cs);     (or fill your own boxes)
 *   int64_t n; rvk_hcl_table_size(6, 6, 6, &n);             (n bytes, caller-owned)
 *   rvk_hcl_table_build(&cs, 6, 6, 6, 0, table, n);          (once per slider move)
 *   rvk_hcl_apply(frame, stride, w, h, RVK_FORMAT_YUYV, table, n, 6, 6, 6, cls, w);  (per frame)
 *
 * The table is a plain caller-owned byte array (no handle, no allocation in the per-frame
 * path); its bit widths travel beside it as three int32_t.
 *
 * Exact per-colour definition (SPEC §2), for channel values Y, U, V in 0 ... 255:
 *   u = U - 128, v = V - 128, ">>" a floor shift, clamp to [0, 255]:
 *   R = clamp(Y + ((91881*v + 32768) >> 16))
 *   G = clamp(Y + ((-22554*u - 46802*v + 32768) >> 16))
 *   B = clamp(Y + ((116130*u + 32768) >> 16))                (full-range BT.601, JFIF)
 *   mx = max(R, G, B), mn = min(R, G, B), d = mx - mn
 *   L = (mx + mn + 1) >> 1
 *   C = round(sqrt(R^2 + G^2 + B^2 - RG - GB - BR))          (0 ... 255, never a tie)
 *   H = 0 if d == 0; else t = G - B if mx == R, 2d + B - R if mx == G (and not R),
 *       4d + R - G otherwise; t += 6d if t < 0; H = floor((256t + 3d) / (6d)) mod 256
 *       (the quotient reaches 256 just below 360 degrees, which the mod makes 0)
 *       (HSL hue, 256 = 360 degrees, red 0, yellow 43, green 85, blue 171; never a tie)
 *   class = id of the first class (in array order) whose three ranges contain (H, C, L);
 *           0 if none. All ranges are inclusive; the H range wraps through 0 when
 *           h_min > h_max (H >= h_min || H <= h_max); C and L ranges need min <= max.
 *
 * Table layout: bits_y, bits_u, bits_v in 1 ... 8 each, sum <= 24; 2^(bits_y+bits_u+bits_v)
 * bytes; the cell of (Y, U, V) is
 *   ((Y >> (8 - bits_y)) << (bits_u + bits_v)) | ((U >> (8 - bits_u)) << bits_v) | (V >> (8 - bits_v))
 * and each cell holds the class of its centre, channel value (i << (8 - b)) + ((1 << (8 - b)) >> 1).
 * With 8/8/8 bits every colour is its own cell (16 MiB).
 *
 * Every path (portable, SSSE3, AVX2, AVX-512, NEON) gives the same bytes; the SIMD paths use
 * float square root and division only where the result is provably exact (checked on all 2^24
 * colours).
 */

#define RVK_HCL_MAX_CLASSES 15
#define RVK_HCL_FORMAT_VERSION 1 /* the save format written by this library */

/* Class ids of rvk_hcl_classes_default (white, black and field match RVK_CLASS_* of §1). */
#define RVK_HCL_CLASS_WHITE 1
#define RVK_HCL_CLASS_BLACK 2
#define RVK_HCL_CLASS_FIELD 3
#define RVK_HCL_CLASS_ORANGE 4
#define RVK_HCL_CLASS_YELLOW 5

/* One class: a box in H, C, L. Every bound is 0 ... 255 and inclusive. */
typedef struct rvk_hcl_class {
  int32_t id;           /* 1 ... 15 (several boxes may share an id) */
  int32_t h_min, h_max; /* wraps through 0 when h_min > h_max */
  int32_t c_min, c_max; /* c_min <= c_max */
  int32_t l_min, l_max; /* l_min <= l_max */
} rvk_hcl_class;

/* A class set: classes[0 ... count-1], tested in that order (first match wins).
 * As an input, struct_size must be a multiple of 4, at most sizeof(rvk_hcl_classes) and at
 * least offsetof(rvk_hcl_classes, classes) + count * sizeof(rvk_hcl_class) (entries beyond count
 * are ignored and need not exist); a NULL class-set pointer means rvk_hcl_classes_default. As an
 * output (rvk_hcl_table_load) struct_size must be sizeof(rvk_hcl_classes); unused entries are
 * zeroed. */
typedef struct rvk_hcl_classes {
  uint32_t struct_size; /* sizeof(rvk_hcl_classes) */
  int32_t count;        /* 0 ... RVK_HCL_MAX_CLASSES */
  rvk_hcl_class classes[RVK_HCL_MAX_CLASSES];
} rvk_hcl_classes;

/* Fills a caller's class set with the default one: classes->struct_size (set by the caller) must
 * be a multiple of 4, at least offsetof(rvk_hcl_classes, classes) + 5 * sizeof(rvk_hcl_class)
 * and at most sizeof(rvk_hcl_classes); count = 5, the five entries below, and any further
 * entries inside struct_size zeroed (struct_size itself is not written). In this order
 * (generic ranges, not tuned to any frame set):
 *   RVK_HCL_CLASS_WHITE  H 0...255  C 0...30   L 140...255
 *   RVK_HCL_CLASS_BLACK  H 0...255  C 0...30   L 0...60
 *   RVK_HCL_CLASS_FIELD  H 50...120 C 16...255 L 16...220   (70 ... 169 degrees: greens)
 *   RVK_HCL_CLASS_ORANGE H 5...30   C 60...255 L 40...230   (7 ... 42 degrees)
 *   RVK_HCL_CLASS_YELLOW H 31...50  C 60...255 L 60...245   (44 ... 70 degrees)
 * Errors: RVK_ERR_NULL_POINTER, RVK_ERR_BAD_STRUCT_SIZE. */
RVK_API int32_t rvk_hcl_classes_default(rvk_hcl_classes* classes);

/* *bytes = 2^(bits_y + bits_u + bits_v), the size of a table.
 * Errors: RVK_ERR_NULL_POINTER (bytes), RVK_ERR_BAD_PARAM (a width outside 1 ... 8 or sum > 24). */
RVK_API int32_t rvk_hcl_table_size(int32_t bits_y, int32_t bits_u, int32_t bits_v, int64_t* bytes);

/* Builds the table: writes all 2^(bits_y+bits_u+bits_v) cells at table[0 ...] (bytes beyond
 * are untouched). classes NULL = rvk_hcl_classes_default.
 * threads: 1 ... 64 worker threads, or 0 = one per online core (std::thread::
 * hardware_concurrency, at most 64); never more than 2^bits_y (one Y slab per task). This is the
 * only rvk function that starts threads (joined before it returns) and allocates: three int16
 * arrays of max(2^(bits_u+bits_v), 64) entries. If a thread cannot be started its share runs on
 * the calling thread (same bytes). The result does not depend on threads or on the ISA.
 * Errors, in this order: RVK_ERR_NULL_POINTER (table), RVK_ERR_BAD_PARAM (bit widths),
 * RVK_ERR_BUFFER_TOO_SMALL (table_bytes < the table size), RVK_ERR_BAD_STRUCT_SIZE (not a
 * multiple of 4, below offsetof(rvk_hcl_classes, classes) or above sizeof), RVK_ERR_BAD_PARAM
 * (count outside 0 ... RVK_HCL_MAX_CLASSES), RVK_ERR_BAD_STRUCT_SIZE (the count entries do not
 * fit in struct_size: the size rule depends on count, so count is read first), RVK_ERR_BAD_PARAM
 * (an id or a bound out of range, c_min > c_max or l_min > l_max, threads outside 0 ... 64), RVK_ERR_OVERLAP (the class set lies inside the table),
 * RVK_ERR_OUT_OF_MEMORY (nothing written then). */
RVK_API int32_t rvk_hcl_table_build(const rvk_hcl_classes* classes, int32_t bits_y, int32_t bits_u,
                                    int32_t bits_v, int32_t threads, uint8_t* table,
                                    int64_t table_bytes);

/* Class plane of a 4:2:2 image (RVK_FORMAT_YUYV / _UYVY, width even): dst(x, y) = table[cell of
 * (Y of that pixel, U and V of its pair)], the cell index as in the layout above. No threads,
 * no allocation. table must hold at least 2^(bits_y+bits_u+bits_v) bytes (only those are read).
 * Errors: RVK_ERR_NULL_POINTER (src, table, dst), RVK_ERR_BAD_SIZE, RVK_ERR_ODD_WIDTH,
 * RVK_ERR_STRIDE_TOO_SMALL (src_stride < 2*width, dst_stride < width), RVK_ERR_SIZE_OVERFLOW,
 * RVK_ERR_BAD_FORMAT, RVK_ERR_BAD_PARAM (bit widths), RVK_ERR_BUFFER_TOO_SMALL (table_bytes),
 * RVK_ERR_OVERLAP (dst overlaps src or the table). */
RVK_API int32_t rvk_hcl_apply(const uint8_t* src, int64_t src_stride, int32_t width, int32_t height,
                              int32_t format, const uint8_t* table, int64_t table_bytes,
                              int32_t bits_y, int32_t bits_u, int32_t bits_v, uint8_t* dst,
                              int64_t dst_stride);

/* Per-pixel H, C, L planes of a 4:2:2 image (each pixel with its own Y and its pair's U, V),
 * exactly the formulas above, for calibration tools. Each output W x H uint8, NULL-able (at
 * least one). Portable path only (rvk_selected_isa(RVK_KERNEL_HCL_PLANES) says so).
 * Errors: RVK_ERR_NULL_POINTER (src), RVK_ERR_NO_OUTPUT, RVK_ERR_BAD_SIZE, RVK_ERR_ODD_WIDTH,
 * RVK_ERR_STRIDE_TOO_SMALL, RVK_ERR_SIZE_OVERFLOW, RVK_ERR_BAD_FORMAT, RVK_ERR_OVERLAP. */
RVK_API int32_t rvk_hcl_planes(const uint8_t* src, int64_t src_stride, int32_t width,
                               int32_t height, int32_t format, uint8_t* h, int64_t h_stride,
                               uint8_t* c, int64_t c_stride, uint8_t* l, int64_t l_stride);

/* Serialises a table with its bit widths and class set into buf (format version 1, little
 * endian, 128 + 2^(bits_y+bits_u+bits_v) bytes):
 *   0   "RVKHCL" (6 bytes), uint16 format version (1)
 *   8   uint8 bits_y, bits_u, bits_v, class count
 *   12  15 x 7 uint8: id, h_min, h_max, c_min, c_max, l_min, l_max (unused entries 0)
 *   117 3 reserved bytes (0), 120 uint32 cell count, 124 the cells
 *   end uint32 CRC-32 (IEEE 802.3: reflected 0xEDB88320, init and final xor 0xFFFFFFFF) of
 *       every byte before it
 * buf NULL: only *written = the size needed (buf_bytes ignored). The class set is stored as
 * given (classes NULL = the default set); the cells are not rebuilt or compared with it.
 * Errors, in this order: RVK_ERR_NULL_POINTER (table, written), RVK_ERR_BAD_PARAM (bit
 * widths), RVK_ERR_BUFFER_TOO_SMALL (table_bytes < the table size), RVK_ERR_BAD_STRUCT_SIZE,
 * RVK_ERR_BAD_PARAM (class set, or a cell > 15), RVK_ERR_BUFFER_TOO_SMALL (buf_bytes < the size
 * needed; the one error that writes an output: *written = the size needed, as in query mode),
 * RVK_ERR_OVERLAP (buf overlaps the table, the class set or *written). */
RVK_API int32_t rvk_hcl_table_save(const rvk_hcl_classes* classes, int32_t bits_y, int32_t bits_u,
                                   int32_t bits_v, const uint8_t* table, int64_t table_bytes,
                                   uint8_t* buf, int64_t buf_bytes, int64_t* written);

/* Parses and verifies a saved table. The whole buffer is checked (size, checksum, every field)
 * before anything is written; every output is NULL-able: all NULL just verifies; table NULL
 * gives the bit widths (and class set) so the caller can size the table, then call again.
 * bytes must be exactly the saved size (trailing bytes are an error).
 * "Every field" means: only what rvk_hcl_table_save can write is accepted (bit widths 1 ... 8
 * with sum <= 24, cell count 2^sum, class count <= 15, each class as rvk_hcl_table_build
 * accepts it, unused entries and reserved bytes zero, every cell <= 15).
 * The CRC-32 is an integrity check, not authenticity: a forged table with a valid checksum and
 * fields in range is accepted by design.
 * Errors: RVK_ERR_NULL_POINTER (buf), RVK_ERR_INCOMPATIBLE_DATA (not starting with "RVKHCL",
 * or another format version), RVK_ERR_CORRUPT_DATA (bytes <= 0, truncated, wrong length,
 * checksum mismatch, a field out of range), RVK_ERR_BAD_STRUCT_SIZE (classes->struct_size),
 * RVK_ERR_BUFFER_TOO_SMALL (table_bytes < the stored table size), RVK_ERR_OVERLAP (an output
 * overlaps buf or another output). */
RVK_API int32_t rvk_hcl_table_load(const uint8_t* buf, int64_t bytes, rvk_hcl_classes* classes,
                                   int32_t* bits_y, int32_t* bits_u, int32_t* bits_v,
                                   uint8_t* table, int64_t table_bytes);

/* ============================================================================================
 * §3 Contrast-normalised Sobel (CNS)
 * ============================================================================================ */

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

/* Sets the fields inside params->struct_size (set by the caller) to the default, min_contrast
 * = 10. Errors: RVK_ERR_NULL_POINTER, RVK_ERR_BAD_STRUCT_SIZE. */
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
RVK_API int32_t rvk_cns_rois(const uint8_t* src, int64_t src_stride, int32_t width, int32_t height,
                             const rvk_cns_params* params, const rvk_rect* rects,
                             int32_t rect_count, uint8_t* dst, int64_t dst_stride);

/* ============================================================================================
 * §4 Histogram and Otsu threshold
 * ============================================================================================ */

/* Histogram of a gray plane, or of the rectangle `rect` of it (NULL = the whole plane):
 * hist[v] = number of pixels of value v, v = 0 ... 255. Every entry of hist is written.
 * Reads only bytes [x, x + rect.width) of rows y ... y + rect.height - 1 (all rows and bytes of
 * the plane if rect is NULL). The plane itself must still be a valid plane (stride, overflow).
 *
 * The rectangle is not clipped: it must lie inside the plane (x >= 0, y >= 0,
 * x + width <= plane width, y + height <= plane height), else RVK_ERR_BAD_PARAM; a negative
 * rect width or height is RVK_ERR_BAD_PARAM, a zero one counts nothing (hist all zero).
 * The counted region must have at most UINT32_MAX pixels (RVK_ERR_SIZE_OVERFLOW otherwise), so
 * every count and their sum fit uint32_t. Counts are counts: every ISA path gives the same.
 *
 * Errors: RVK_ERR_NULL_POINTER (src, hist), RVK_ERR_BAD_SIZE (width or height <= 0),
 * RVK_ERR_STRIDE_TOO_SMALL, RVK_ERR_SIZE_OVERFLOW (plane span, or region > UINT32_MAX pixels),
 * RVK_ERR_BAD_PARAM (rect), RVK_ERR_OVERLAP (hist overlaps the plane). */
RVK_API int32_t rvk_histogram(const uint8_t* src, int64_t src_stride, int32_t width, int32_t height,
                              const rvk_rect* rect, uint32_t hist[256]);

/* Otsu threshold (SPEC §4). For the values of a histogram, plane (rectangle) or sample list:
 * dark = values <= t, bright = values > t. Among the t in [0, 254] for which both classes are
 * non-empty, t maximises
 *     S_dark^2 / n_dark + S_bright^2 / n_bright
 * (n = count, S = sum of the values of a class; equivalently the between-class variance), the
 * values compared EXACTLY (integer cross-multiplication, no floating point); ties go to the
 * lowest t. So t is always a value that occurs, the largest of the dark class, and threshold
 * images b(x) = (v(x) > t) equal OpenCV's cv::threshold(THRESH_BINARY | THRESH_OTSU) (which
 * uses the same rule in double precision and may report another t of the same split, inside a
 * gap of empty bins, or differ on exact float near-ties).
 *
 * With fewer than two distinct values (including no values at all) there is no threshold:
 * found = 0, threshold = -1, every value counts as dark (count_dark = n, mean_dark = their
 * mean, or 0 if n = 0), count_bright = 0, mean_bright = 0. This is not an error (RVK_OK).
 * Means are the exact integer sums divided by the counts in double (correctly rounded).
 *
 * The result struct: the caller sets struct_size (a multiple of 4 in
 * [4, sizeof(rvk_otsu_result)], else RVK_ERR_BAD_STRUCT_SIZE); the library writes every field
 * that lies wholly inside struct_size (an older, smaller struct gets the fields it has) and
 * never writes struct_size itself. On an error nothing is written. */
typedef struct rvk_otsu_result {
  uint32_t struct_size;  /* set by the caller: sizeof(rvk_otsu_result) */
  int32_t found;         /* 1 = threshold exists, 0 = fewer than two distinct values */
  int32_t threshold;     /* t in [0, 254] if found, else -1 */
  uint32_t count_dark;   /* values <= t (no threshold: all values) */
  uint32_t count_bright; /* values > t (no threshold: 0) */
  double mean_dark;      /* sum_dark / count_dark (0 if count_dark is 0) */
  double mean_bright;    /* sum_bright / count_bright (0 if count_bright is 0) */
} rvk_otsu_result;

/* Otsu on a 256-bin histogram. The counts must sum to at most UINT32_MAX
 * (RVK_ERR_SIZE_OVERFLOW otherwise). Errors: RVK_ERR_NULL_POINTER (hist, result),
 * RVK_ERR_SIZE_OVERFLOW, RVK_ERR_BAD_STRUCT_SIZE, RVK_ERR_OVERLAP (result overlaps hist). */
RVK_API int32_t rvk_otsu_histogram(const uint32_t hist[256], rvk_otsu_result* result);

/* Otsu on a gray plane or a rectangle of it: rvk_histogram (same rules, same errors with
 * result in place of hist) followed by rvk_otsu_histogram, without a histogram in memory. */
RVK_API int32_t rvk_otsu_plane(const uint8_t* src, int64_t src_stride, int32_t width,
                               int32_t height, const rvk_rect* rect, rvk_otsu_result* result);

/* The same histogram and Otsu results through a caller's scratch buffer: a 256 KiB table that
 * counts two adjacent pixels per increment, 1.25x to 1.75x faster than rvk_histogram on real
 * camera frames of 640x480 and 1280x960 (measured on a shared Zen 4 and on an Intel Xeon; flat
 * images ~2x; noise of two random levels ~0.85x, slower). Regions under 98 304 pixels are
 * counted as rvk_histogram does, without the scratch. No allocation, nothing kept between calls:
 *
 *   rvk_histogram_scratch_bytes(): the bytes of scratch these functions need (262208 in this
 *     version; always ask, it may change). Never fails.
 *   rvk_histogram_with_scratch(): rvk_histogram (same rules, same output, same errors, in the
 *     same order; RVK_ERR_NULL_POINTER also for scratch), then RVK_ERR_BUFFER_TOO_SMALL
 *     (scratch_bytes < rvk_histogram_scratch_bytes(), even for a region that would not use
 *     it), RVK_ERR_OVERLAP (the first rvk_histogram_scratch_bytes() bytes of scratch overlap
 *     the plane or hist).
 *   rvk_otsu_plane_with_scratch(): rvk_otsu_plane likewise (result in place of hist).
 *
 * scratch: any alignment, any content on entry; the library reads and writes only its first
 * rvk_histogram_scratch_bytes() bytes and leaves them unspecified. One buffer per concurrent
 * call (a buffer may not be shared by two threads at once). On an error scratch is untouched. */
RVK_API int64_t rvk_histogram_scratch_bytes(void);
RVK_API int32_t rvk_histogram_with_scratch(const uint8_t* src, int64_t src_stride, int32_t width,
                                           int32_t height, const rvk_rect* rect, uint32_t hist[256],
                                           void* scratch, int64_t scratch_bytes);
RVK_API int32_t rvk_otsu_plane_with_scratch(const uint8_t* src, int64_t src_stride, int32_t width,
                                            int32_t height, const rvk_rect* rect,
                                            rvk_otsu_result* result, void* scratch,
                                            int64_t scratch_bytes);

/* Otsu on a list of `count` values (the ball check uses 20). count 0 is valid (no threshold;
 * samples may then be NULL). Errors: RVK_ERR_NULL_POINTER (result; samples when count != 0),
 * RVK_ERR_BAD_SIZE (count < 0), RVK_ERR_BAD_STRUCT_SIZE, RVK_ERR_OVERLAP (result overlaps the
 * samples). */
RVK_API int32_t rvk_otsu_samples(const uint8_t* samples, int32_t count, rvk_otsu_result* result);

/* ============================================================================================
 * §5 Ball-pattern table and ball check
 * ============================================================================================ */

/* ---- Ball-pattern table (SPEC §5) ---------------------------------------------------------
 *
 * Sample points: rvk_ball_sample_points() returns the 20 unit vectors of SPEC §5 (camera axes:
 * x right, y down, z forward; the cap faces the camera). A pattern is 20 bits, sample 0 in bit
 * 19 ... sample 19 in bit 0 (bits = (bits << 1) | white_i); 1 = white.
 *
 * A table is an opaque set of patterns: 2^20 bits (128 KiB) plus the parameters it was
 * generated with. Tables are created by rvk_ball_table_create, filled by generate, load or
 * insert, and are safe to read (count, contains, save) from any number of threads at once;
 * writing (generate, load, insert, clear) needs exclusive access.
 *
 * Surfaces:
 *  - texture == NULL: the built-in procedural truncated icosahedron. Orientation (ball
 *    coordinates, before the rotation M): the 12 black pentagons are centred on the icosahedron
 *    vertices normalize(0, ±1, ±φ), normalize(±1, ±φ, 0), normalize(±φ, 0, ±1), φ = (1+√5)/2.
 *    The corners of the pentagon around vertex c are normalize(2c + n) for its five neighbours
 *    n (the vertices at the minimal distance 2 from c in the unnormalised coordinates). A
 *    direction p is black iff for some vertex c, p is on c's side (dot > 0) of every great
 *    circle through two consecutive corners (corners ordered around c), dot = n.x·p.x + n.y·p.y +
 *    n.z·p.z with the edge normal n = corner_e × corner_e+1 (sign chosen so n·c > 0). Points
 *    exactly on an edge (dot == 0) are white. With M = identity the vertices (0, ±1, -φ)/|.|
 *    lie above and below sample 13 = (0, 0, -1), which sees white (the middle of the edge
 *    between two hexagons); sample 11 (y = -0.38) is black (inside the pentagon around
 *    (0, -1, -φ)).
 *  - texture != NULL: a caller's equirectangular 8-bit gray image (any size, white iff the
 *    byte is >= 128), read exactly as SPEC §5: lon = atan2(p.x, p.z); p' = p rotated by -lon
 *    about y, i.e. p'.z = sin(lon)·p.x + cos(lon)·p.z; lat = atan2(p.y, p'.z) + π/2;
 *    col = int((lon + π)·W / (2π)) mod W, row = int(lat·H / π) mod H (int() truncates).
 *    Row 0 is the texture's first row (lat 0, the -y pole); column 0 starts at lon = -π.
 */

#define RVK_BALL_SAMPLE_COUNT 20
#define RVK_BALL_PATTERN_BITS 20
#define RVK_BALL_PATTERN_COUNT 1048576 /* 2^20 */
#define RVK_BALL_MAX_BLUR 32           /* capacity of rvk_ball_grid's offset list */

/* Writes the 20 sample points as x0, y0, z0, x1, ... (60 doubles) into xyz.
 * Errors: RVK_ERR_NULL_POINTER. */
RVK_API int32_t rvk_ball_sample_points(double* xyz);

typedef struct rvk_ball_table rvk_ball_table;

/* Allocates an empty table (no pattern; generation parameters "none") into *out.
 * Errors: RVK_ERR_NULL_POINTER (out), RVK_ERR_OUT_OF_MEMORY (then *out is left unchanged). */
RVK_API int32_t rvk_ball_table_create(rvk_ball_table** out);
/* Frees a table; NULL is accepted and ignored. */
RVK_API void rvk_ball_table_destroy(rvk_ball_table* table);
/* Removes every pattern and resets the generation parameters to "none". */
RVK_API int32_t rvk_ball_table_clear(rvk_ball_table* table);
/* Adds one pattern (for tools and tests); the generation parameters become "edited"
 * (RVK_BALL_SURFACE_EDITED). Errors: RVK_ERR_NULL_POINTER, RVK_ERR_BAD_PARAM (pattern >= 2^20). */
RVK_API int32_t rvk_ball_table_insert(rvk_ball_table* table, uint32_t pattern);
/* Number of patterns in the set. Errors: RVK_ERR_NULL_POINTER (table or count). */
RVK_API int32_t rvk_ball_table_count(const rvk_ball_table* table, uint32_t* count);
/* *found = 1 if pattern is in the set, else 0.
 * Errors: RVK_ERR_NULL_POINTER (table or found), RVK_ERR_BAD_PARAM (pattern >= 2^20). */
RVK_API int32_t rvk_ball_table_contains(const rvk_ball_table* table, uint32_t pattern,
                                        int32_t* found);
/* found[i] = 1 if patterns[i] is in the set, else 0, for i < count. count == 0 is allowed
 * (nothing read or written; the pointers may then be NULL). patterns and found must not
 * overlap. Errors: RVK_ERR_NULL_POINTER, RVK_ERR_BAD_SIZE (count < 0), RVK_ERR_BAD_PARAM (some
 * pattern >= 2^20; nothing written), RVK_ERR_OVERLAP. */
RVK_API int32_t rvk_ball_table_contains_batch(const rvk_ball_table* table, const uint32_t* patterns,
                                              int32_t count, uint8_t* found);
/* Copies the whole set as 2^20 bits (131072 bytes): bit (p & 7) of byte (p >> 3) is pattern p.
 * Errors: RVK_ERR_NULL_POINTER, RVK_ERR_BUFFER_TOO_SMALL (bytes < 131072; nothing written). */
RVK_API int32_t rvk_ball_table_bits(const rvk_ball_table* table, uint8_t* bits, int64_t bytes);

/* A caller's ball texture: 8-bit gray, white iff >= 128. struct_size must be exactly
 * sizeof(rvk_ball_texture) (a texture has no defaults). */
typedef struct rvk_ball_texture {
  uint32_t struct_size; /* sizeof(rvk_ball_texture) */
  int32_t width;        /* >= 1 */
  int32_t height;       /* >= 1 */
  int32_t reserved;     /* 0 */
  const uint8_t* data;  /* row 0 first */
  int64_t stride;       /* bytes between rows, >= width */
} rvk_ball_texture;

/* The rotation grid: every M = Rx(a)·Ry(b)·Rz(c) with, per axis,
 *   n = floor((max - min) / step + 1e-9) + 1 values, angle_i = min + i·step (degrees, double,
 *   i = 0 ... n-1, no accumulation), radians = deg · π / 180 (evaluated as (deg · π) / 180).
 * So -60 ... 60 step 2 has 61 values (-60 ... +60 inclusive), -180 ... 179 step 1 has 360.
 * Blur: for each grid rotation (a, b, c) with pattern P and each of the blur_count offset pairs
 * k, N = pattern of Rx(a + blur_da_deg[k])·Ry(b + blur_db_deg[k])·Rz(c) (the angles added in
 * degrees, then converted); P & N and P | N are inserted and P itself is not (blur_count == 0:
 * P is inserted). B-Human's 2016 grid uses the 25 pairs (da, db), da, db in {-5,-3,-1,1,3}
 * (that reproduces the SPEC's 9608 patterns; see rvk_ball_grid_preset).
 * Limits: every value finite, |angle| <= 3600, step > 0, min <= max, n <= 100000 per axis, the
 * total number of rotations (1 + blur_count) · na · nb · nc <= 2^40. */
typedef struct rvk_ball_grid {
  uint32_t struct_size; /* sizeof(rvk_ball_grid) */
  int32_t blur_count;   /* 0 ... RVK_BALL_MAX_BLUR */
  double a_min_deg, a_max_deg, a_step_deg;
  double b_min_deg, b_max_deg, b_step_deg;
  double c_min_deg, c_max_deg, c_step_deg;
  double blur_da_deg[RVK_BALL_MAX_BLUR];
  double blur_db_deg[RVK_BALL_MAX_BLUR];
} rvk_ball_grid;

#define RVK_BALL_GRID_FULL_1DEG 1  /* a, b, c: -180 ... 179 step 1, no blur (4604 patterns) */
#define RVK_BALL_GRID_BHUMAN2016 2 /* a, b, c: -60 ... 60 step 2, 25 blur pairs (9608) */

/* Sets the fields inside grid->struct_size (set by the caller) to a preset above (unused blur
 * entries 0). Errors: RVK_ERR_NULL_POINTER, RVK_ERR_BAD_PARAM (unknown preset),
 * RVK_ERR_BAD_STRUCT_SIZE. */
RVK_API int32_t rvk_ball_grid_preset(int32_t preset, rvk_ball_grid* grid);

/* Progress callback: fraction in [0, 1], non-decreasing, called from the calling thread only
 * (at the start, about every 1% and at the end). Returning non-zero cancels the generation. */
typedef int32_t (*rvk_progress_fn)(void* user, double fraction);

/* Replaces the table's set with the patterns of `grid` on the surface (texture, or the
 * procedural model when texture is NULL), and records the parameters. grid NULL = the 1° preset.
 * threads: worker threads, 0 = all cores (std::thread::hardware_concurrency), 1 = the calling
 * thread only, at most 256. The result is exactly the set of the straightforward
 * double-precision generator (M = (Rx·Ry)·Rz as 3×3 products summed in index order, p = M·s_i
 * summed in index order, the surface rule above with libm sin/cos/atan2), whatever the thread
 * count or ISA: the fast path decides each sample with a bounded-error approximation and falls
 * back to that exact arithmetic whenever it is within a safety margin of a cell/edge boundary.
 * The libm is the one the library is linked with (glibc 2.36 here); only rotations that put
 * a sample exactly on a cell edge can depend on its last-bit rounding of sin/cos/atan2.
 * Verified (tests/ball_table_generate_test.cc, bench/ball_table_bench.cc) on B-Human's texture:
 * the 1° preset gives exactly 4604 patterns, the 2016 preset 9608, both the reference's sets.
 * Speed: the row kernel runs 2 (portable, SSE2) or 4 (avx2) c values per vector; blur rows of
 * each distinct (a + da, b + db) pair are computed once and reused when the whole cache (rows,
 * their index and angle lists: at most (1 + blur_count) * na * nb * (100 + 4 * nc') bytes,
 * nc' = nc rounded up to a multiple of 4) fits 256 MiB, else recomputed per use. Memory
 * besides the cache: 128 KiB per thread, 8 * nc' bytes per thread, 16 * nc' bytes, a copy of
 * the texture at one byte per texel, and the grid's axis values; on a
 * texture grid without blur that is a full circle on every axis (like the 1° preset) only
 * |b| <= 90° is generated, since Rx(a+180°)·Ry(180°-b)·Rz(c+180°) is the same rotation: a
 * rotation's twin is evaluated (exactly) only when one of its samples was near a cell edge or a
 * pole, where the two matrices' last-bit differences could matter.
 * Tolerance of blurred tables (procedural 2016 preset, tested on 200 000 random rotations in
 * [-61°, 61°]^3, i.e. within half a step of the grid): at most 1 in 20 000 such rotations has a
 * pattern outside the table, and that pattern is one sample from a table pattern. This is a
 * measured property, not a guarantee: c is not blurred.
 * Rounding: the function runs in the default floating-point environment whatever the
 * caller's (see the top of this header; in every thread it uses).
 * This function allocates and starts threads (it is a table builder, not a per-frame kernel).
 * Errors: RVK_ERR_NULL_POINTER (table), RVK_ERR_BAD_STRUCT_SIZE, RVK_ERR_BAD_SIZE (texture
 * width/height < 1), RVK_ERR_NULL_POINTER (texture data), RVK_ERR_STRIDE_TOO_SMALL,
 * RVK_ERR_SIZE_OVERFLOW, RVK_ERR_BAD_PARAM (grid outside its limits, threads < 0 or > 256,
 * texture reserved != 0), RVK_ERR_OUT_OF_MEMORY, RVK_ERR_CANCELLED. On any error the table is
 * unchanged. */
RVK_API int32_t rvk_ball_table_generate(rvk_ball_table* table, const rvk_ball_texture* texture,
                                        const rvk_ball_grid* grid, int32_t threads,
                                        rvk_progress_fn progress, void* user);

/* What a table was made from. */
#define RVK_BALL_SURFACE_NONE 0       /* empty / cleared */
#define RVK_BALL_SURFACE_PROCEDURAL 1 /* generated from the procedural model */
#define RVK_BALL_SURFACE_TEXTURE 2    /* generated from a texture */
#define RVK_BALL_SURFACE_EDITED 3     /* patterns inserted by hand (after or without generation) */

typedef struct rvk_ball_table_info {
  uint32_t struct_size; /* sizeof(rvk_ball_table_info) */
  int32_t surface;      /* RVK_BALL_SURFACE_* */
  uint32_t pattern_count;
  int32_t texture_width; /* 0 unless surface == TEXTURE */
  int32_t texture_height;
  int32_t reserved;
  uint64_t texture_hash; /* FNV-1a 64 of the binarised texture (1 byte 0/1 per texel, rows) */
  uint64_t sample_hash;  /* FNV-1a 64 of the 60 sample doubles (little-endian IEEE bytes) */
  rvk_ball_grid grid;    /* the grid used (zeros unless generated) */
} rvk_ball_table_info;

/* Fills the fields inside info->struct_size (set by the caller). Errors: RVK_ERR_NULL_POINTER,
 * RVK_ERR_BAD_STRUCT_SIZE. */
RVK_API int32_t rvk_ball_table_info_get(const rvk_ball_table* table, rvk_ball_table_info* info);

/* Serialized format (version 1), all integers little-endian, doubles as IEEE-754 bits:
 *   0  char[8]  magic "RVKBALL\0"
 *   8  u32      format version (1)
 *   12 u32      header bytes (the offset of the bit set)
 *   16 u32      sample count (20)
 *   20 u32      bit order (1 = sample 0 in bit 19, bit p&7 of byte p>>3 is pattern p)
 *   24 u64      sample hash (FNV-1a 64 of the 60 sample doubles)
 *   32 u32      pattern count
 *   36 i32      surface kind; 40 i32 texture width; 44 i32 texture height; 48 u64 texture hash
 *   56 i32      blur_count; 60 u32 reserved (0)
 *   64 f64[9]   a/b/c min, max, step; 136 f64[32] blur da; 392 f64[32] blur db
 *   648 u8[131072] the bit set
 *   131720 u64  FNV-1a 64 of all preceding bytes
 * Total RVK_BALL_TABLE_BYTES = 131728 bytes.
 * Load checks, in this order: at least 8 bytes and the magic, then the version
 * (RVK_ERR_INCOMPATIBLE_DATA: not an rvk ball table, or another format version); exactly
 * RVK_BALL_TABLE_BYTES bytes, the checksum, the header size (RVK_ERR_CORRUPT_DATA); sample
 * count, bit order and sample hash (RVK_ERR_INCOMPATIBLE_DATA: a table made for other sample
 * points); pattern count == population of the set, reserved == 0 and every parameter field
 * one that this library's writer can produce (RVK_ERR_CORRUPT_DATA), by surface kind:
 *   NONE: no pattern, texture fields and the whole grid (bytes 56 ... 647) zero;
 *   PROCEDURAL: >= 1 pattern, texture fields zero, a grid rvk_ball_table_generate accepts
 *     (its limits above: blur_count 0 ... 32, finite, |angle| <= 3600, 0 < step, min <= max,
 *     n <= 100000 per axis, <= 2^40 rotations) with the offsets beyond blur_count zero;
 *   TEXTURE: as PROCEDURAL, with texture width and height in 1 ... 2^24;
 *   EDITED: >= 1 pattern and either no texture fields and no grid (patterns inserted into an
 *     empty table) or the fields of a PROCEDURAL or TEXTURE table (inserted after generation).
 * A buffer shorter than 8 bytes, or shorter than 24 with the right magic, is CORRUPT. On any
 * error the destination table is unchanged.
 * The checksum is an integrity check (it catches truncation, bit rot and editing accidents),
 * not authenticity: anyone can write a table with a valid checksum, and a forged table whose
 * fields are all in range is accepted by design. Load tables only from sources you trust as
 * much as the code that uses them. */
#define RVK_BALL_TABLE_BYTES 131728

/* Writes the table (RVK_BALL_TABLE_BYTES bytes) into buf and sets *written to that size.
 * buf NULL (then buf_bytes is ignored): *written = RVK_BALL_TABLE_BYTES, nothing else.
 * Errors: RVK_ERR_NULL_POINTER (table or written), RVK_ERR_BUFFER_TOO_SMALL (buf_bytes <
 * RVK_BALL_TABLE_BYTES; *written is then set to the size needed and buf untouched),
 * RVK_ERR_OVERLAP (buf overlaps the table or *written). */
RVK_API int32_t rvk_ball_table_save(const rvk_ball_table* table, uint8_t* buf, int64_t buf_bytes,
                                    int64_t* written);
/* Replaces the table's set and parameters with the serialized ones.
 * Errors: RVK_ERR_NULL_POINTER, RVK_ERR_BAD_SIZE (bytes < 0), RVK_ERR_OVERLAP (buf inside the
 * table object), RVK_ERR_CORRUPT_DATA, RVK_ERR_INCOMPATIBLE_DATA (see the format). Extra bytes
 * after the table are refused (CORRUPT). */
RVK_API int32_t rvk_ball_table_load(rvk_ball_table* table, const uint8_t* buf, int64_t bytes);
/* The same through a file.
 * save_file writes the whole table into a new temporary file in path's directory (a unique
 * name ".rvk-tmp-<pid>-<n>-<random>", created exclusively and never through a symlink), fsyncs
 * it and renames it over path: readers see the old file or the new one, never a part;
 * concurrent saves to one path each succeed (the last rename wins); a symlink at path is
 * replaced itself (its target is not written). On a failure only that temporary is removed:
 * the library never removes or truncates a file it did not create. The new file gets mode
 * 0666 & ~umask.
 * load_file opens path without blocking and reads it only if it is a regular file (a FIFO,
 * device, directory or socket is RVK_ERR_IO, at once); at most RVK_BALL_TABLE_BYTES + 1
 * bytes are read.
 * Errors: as above, RVK_ERR_IO (cannot create/open/read/write/fsync/rename, not a regular
 * file; also an empty path), RVK_ERR_OUT_OF_MEMORY. */
RVK_API int32_t rvk_ball_table_save_file(const rvk_ball_table* table, const char* path);
RVK_API int32_t rvk_ball_table_load_file(rvk_ball_table* table, const char* path);

/* ---- Ball check (SPEC §5, steps 1-5) ------------------------------------------------------
 *
 * Decides whether a candidate circle shows the black/white ball: 20 samples on the cap of the
 * ball that faces the camera, brightened towards the bottom, split by Otsu, checked for
 * contrast, and their black/white pattern looked up in a ball-pattern table.
 *
 * Step 1, place the samples (s_i = (x_i, y_i, z_i), rvk_ball_sample_points; all arithmetic in
 * IEEE double, evaluated exactly in the order written, no fused multiply-add):
 *  - Image model (rvk_ball_candidate: centre cx, cy and radius r in pixels):
 *      px_i = floor((cx + r*x_i) + 0.5),  py_i = floor((cy + r*y_i) + 0.5),  h_i = -y_i.
 *  - Camera model (rvk_camera + rvk_ball_candidate_3d: ball centre t = (x, y, z) in camera
 *    coordinates, x right, y down, z forward, and the ball radius, in the same length unit):
 *      the cap is turned towards the viewing ray by R = Rx(alpha)·Ry(beta),
 *      beta = atan2(t.x, t.z), alpha = -atan2(t.y, t.z) (SPEC §5; Rx, Ry right-handed). The
 *      library evaluates the sines and cosines without trigonometric calls (t.z > 0):
 *        cb = t.z / sqrt(t.x*t.x + t.z*t.z),  sb = t.x / sqrt(t.x*t.x + t.z*t.z),
 *        ca = t.z / sqrt(t.y*t.y + t.z*t.z),  sa = -t.y / sqrt(t.y*t.y + t.z*t.z),
 *        R = [[cb, 0, sb], [sa*sb, ca, -sa*cb], [-ca*sb, sa, ca*cb]]   (= Rx(alpha)·Ry(beta)).
 *      d_i = R·s_i (each component summed in index order: R[k][0]*x + R[k][1]*y + R[k][2]*z),
 *      P_i = t + radius*d_i (per component: t.k + radius*d_i.k),
 *      px_i = floor((fx*(P.x/P.z) + cx) + 0.5),  py_i = floor((fy*(P.y/P.z) + cy) + 0.5),
 *      h_i = U[6]*d.x + U[7]*d.y + U[8]*d.z: the height of the sample over the ball centre in
 *      the upright frame, over the radius, where U = cam_to_upright maps camera vectors to
 *      the upright frame (v_up = U·v_cam, row-major) and the upright frame has z UP (against
 *      gravity); its x and y (horizontal, e.g. x forward, y left) do not matter here.
 *      Example: a level camera has U = {0,0,1, -1,0,0, 0,-1,0} (upright x = camera z,
 *      y = -camera x, z = -camera y), so h_i = -d_i.y; a ball on the optical axis (t.x = t.y =
 *      0) then has R = I and the same h_i as the image model. (R turns the cap centre exactly
 *      onto -t when t.x = 0 or t.y = 0, otherwise close to it: within 2.3 degrees for balls
 *      up to 30 degrees left/right and 24 degrees up/down of the optical axis, 10 degrees at
 *      45/45. This is SPEC §5's rotation, kept as specified.)
 *    A sample whose P.z <= 0 (behind the camera) is outside.
 *  Every sample must lie in the image, 0 <= px_i < width and 0 <= py_i < height, else the
 *  verdict is RVK_BALL_REJECT_OUTSIDE. (The samples reach 0.71 r left/right, 0.71 r up and
 *  0.38 r down of the centre, so a ball cut a little by the border is still checked.)
 * Step 2, brightness with bonus: with I_i = gray[py_i * stride + px_i],
 *      b_i = min(255, floor(I_i * (1 + (1 - h_i) * bonus)))   (double; order as written).
 *  bonus 1.5: x1 at the top of the ball, x2.5 at the equator, x4 at the bottom.
 * Step 3, Otsu over b_0 ... b_19 exactly as rvk_otsu_samples (dark <= t < bright, exact
 *  comparison, lowest t on ties). Fewer than two distinct values: RVK_BALL_REJECT_NO_THRESHOLD.
 * Step 4, contrast: mean_dark = floor(sum_dark / n_dark), mean_bright = floor(sum_bright /
 *  n_bright) (integers); rejected (RVK_BALL_REJECT_LOW_CONTRAST) unless
 *      (double)(mean_bright - mean_dark) / (double)mean_bright >= min_contrast.
 *  mean_bright >= 1 always (every bright value is > t >= 0), so there is no division by 0.
 * Step 5, pattern: bit i is white_i = (b_i > t), bits = (bits << 1) | white_i (sample 0 in bit
 *  19); accepted iff the pattern is in the table, else RVK_BALL_REJECT_PATTERN.
 *
 * Only the 20 bytes at the sample pixels are read from the plane (the plane must still be a
 * valid plane: stride, size overflow). Portable C++ only (RVK_KERNEL_BALL_CHECK always reports
 * RVK_ISA_PORTABLE): 20 samples per candidate leave nothing for SIMD lanes to win. No
 * allocation, no state; safe to call from many threads on one table. A rejection is RVK_OK
 * with verdict != RVK_BALL_ACCEPTED.
 */

#define RVK_BALL_ACCEPTED 0
#define RVK_BALL_REJECT_OUTSIDE 1      /* step 1: a sample outside the image (or behind camera) */
#define RVK_BALL_REJECT_NO_THRESHOLD 2 /* step 3: fewer than two distinct brightness values */
#define RVK_BALL_REJECT_LOW_CONTRAST 3 /* step 4: (mean_bright - mean_dark) / mean_bright too low */
#define RVK_BALL_REJECT_PATTERN 4      /* step 5: the pattern is not in the table */

typedef struct rvk_ball_check_params {
  uint32_t struct_size;    /* sizeof(rvk_ball_check_params) */
  double brightness_bonus; /* default 1.5; finite, 0 ... 1000 */
  double min_contrast;     /* default 0.4; any finite value (<= 0: never rejects, > 1: always) */
} rvk_ball_check_params;

/* Sets the fields inside params->struct_size (set by the caller) to the defaults above.
 * Errors: RVK_ERR_NULL_POINTER, RVK_ERR_BAD_STRUCT_SIZE. */
RVK_API int32_t rvk_ball_check_params_default(rvk_ball_check_params* params);

/* Image-model candidate, pixels (finite; radius > 0). Pixel centres are at integer coordinates:
 * pixel (x, y) covers [x - 0.5, x + 0.5) x [y - 0.5, y + 0.5). */
typedef struct rvk_ball_candidate {
  double cx, cy; /* ball centre in the image */
  double radius; /* ball radius in pixels */
} rvk_ball_candidate;

/* Pinhole camera (no distortion): pixel = (fx*X/Z + cx, fy*Y/Z + cy) for a point (X, Y, Z) in
 * camera coordinates (x right, y down, z forward). struct_size must be sizeof(rvk_camera)
 * (every field is required). fx, fy finite and > 0; cx, cy finite; cam_to_upright finite and a
 * rotation: every entry of U·U^T - I within 1e-4 in magnitude and det(U) > 0, else
 * RVK_ERR_BAD_PARAM. */
typedef struct rvk_camera {
  uint32_t struct_size;     /* sizeof(rvk_camera) */
  uint32_t reserved;        /* 0 */
  double fx, fy;            /* focal lengths, pixels */
  double cx, cy;            /* principal point, pixels */
  double cam_to_upright[9]; /* row-major rotation, camera -> upright frame (z up), see above */
} rvk_camera;

/* Camera-model candidate: ball centre in camera coordinates (x right, y down, z forward) and
 * the ball radius in the same unit (e.g. metres). Finite; z > 0; radius > 0. */
typedef struct rvk_ball_candidate_3d {
  double x, y, z;
  double radius;
} rvk_ball_candidate_3d;

/* The outcome of one check. The caller sets struct_size (a multiple of 4 in
 * [4, sizeof(rvk_ball_check_result)], else RVK_ERR_BAD_STRUCT_SIZE); the library writes bytes
 * [4, struct_size) (every field inside; an older, smaller struct gets the fields it has) and
 * never writes struct_size itself. Fields a rejection did not reach have fixed values:
 *  - px, py: always written; saturated to the int32 range; INT32_MIN for a sample behind
 *    the camera.
 *  - brightness: b_i when every sample is inside, else all 0.
 *  - threshold: Otsu's t when it exists, else -1. mean_dark, mean_bright: the step-4 means when
 *    a threshold exists, else -1.
 *  - pattern: the step-5 pattern whenever a threshold exists (also for a low-contrast
 *    rejection, for overlays), else 0. */
typedef struct rvk_ball_check_result {
  uint32_t struct_size; /* set by the caller: sizeof(rvk_ball_check_result) */
  int32_t verdict;      /* RVK_BALL_ACCEPTED or the RVK_BALL_REJECT_* of the rejecting step */
  uint32_t pattern;     /* 20-bit pattern (sample 0 in bit 19), see above */
  int32_t threshold;    /* Otsu t over the 20 brightness values, or -1 */
  int32_t mean_dark;    /* floor mean of the values <= t, or -1 */
  int32_t mean_bright;  /* floor mean of the values > t, or -1 */
  uint8_t brightness[RVK_BALL_SAMPLE_COUNT]; /* b_i (step 2) */
  int32_t px[RVK_BALL_SAMPLE_COUNT];         /* sample pixel columns (step 1) */
  int32_t py[RVK_BALL_SAMPLE_COUNT];         /* sample pixel rows */
} rvk_ball_check_result;

/* Checks one image-model candidate on the gray plane (1 byte per pixel). params NULL =
 * defaults (read by the struct_size rule of this header).
 * Errors, in this order: RVK_ERR_NULL_POINTER (gray, table, candidate, result), RVK_ERR_BAD_SIZE
 * (width or height <= 0), RVK_ERR_STRIDE_TOO_SMALL (stride < width), RVK_ERR_SIZE_OVERFLOW,
 * RVK_ERR_BAD_STRUCT_SIZE (params, result), RVK_ERR_BAD_PARAM (bonus not in [0, 1000] or NaN,
 * min_contrast not finite, a candidate field not finite, radius <= 0), RVK_ERR_OVERLAP (result
 * overlaps the plane, the candidate or the params). Nothing is written on an error. */
RVK_API int32_t rvk_ball_check(const uint8_t* gray, int64_t stride, int32_t width, int32_t height,
                               const struct rvk_ball_table* table,
                               const rvk_ball_candidate* candidate,
                               const rvk_ball_check_params* params, rvk_ball_check_result* result);

/* The same for count candidates: results[k] is exactly rvk_ball_check of candidates[k]. The
 * results array holds count elements of results[0].struct_size bytes each (so an older,
 * smaller struct works); every element gets bytes [4, struct_size) written, no element's
 * struct_size is written or read except results[0]'s. count == 0 is OK and touches nothing
 * (candidates and results may then be NULL). Every candidate is validated before anything is
 * written. Errors: as rvk_ball_check, plus RVK_ERR_BAD_SIZE (count < 0), RVK_ERR_SIZE_OVERFLOW
 * (the results array does not fit the address space), RVK_ERR_OVERLAP (results overlap the
 * plane, the candidates or the params). */
RVK_API int32_t rvk_ball_check_batch(const uint8_t* gray, int64_t stride, int32_t width,
                                     int32_t height, const struct rvk_ball_table* table,
                                     const rvk_ball_candidate* candidates, int32_t count,
                                     const rvk_ball_check_params* params,
                                     rvk_ball_check_result* results);

/* Camera model: as rvk_ball_check, with the samples placed by the camera model above.
 * Errors: as rvk_ball_check, plus RVK_ERR_NULL_POINTER (camera), RVK_ERR_BAD_STRUCT_SIZE
 * (camera->struct_size != sizeof(rvk_camera), checked with the other struct sizes, before any
 * parameter value), RVK_ERR_BAD_PARAM (camera fields, see
 * rvk_camera; candidate not finite, z <= 0, radius <= 0), RVK_ERR_OVERLAP (also the camera). */
RVK_API int32_t rvk_ball_check_camera(const uint8_t* gray, int64_t stride, int32_t width,
                                      int32_t height, const struct rvk_ball_table* table,
                                      const rvk_camera* camera,
                                      const rvk_ball_candidate_3d* candidate,
                                      const rvk_ball_check_params* params,
                                      rvk_ball_check_result* result);

/* Batch of the camera model, with the rules of rvk_ball_check_batch. */
RVK_API int32_t rvk_ball_check_camera_batch(const uint8_t* gray, int64_t stride, int32_t width,
                                            int32_t height, const struct rvk_ball_table* table,
                                            const rvk_camera* camera,
                                            const rvk_ball_candidate_3d* candidates, int32_t count,
                                            const rvk_ball_check_params* params,
                                            rvk_ball_check_result* results);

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

/* ============================================================================================
 * §7 Ball contour fit and one-call ball detection
 * ============================================================================================
 *
 * A ball candidate from a detector's scan (a rough centre and size) is rarely centred on the
 * ball. The fit finds the circle whose outline best matches the CNS edges (§3) around it; the
 * detection runs CNS on just the pixels the fit needs, the fit, and the ball check (§5) at the
 * fitted circle. Integer arithmetic only: every ISA path gives identical results. (The method
 * follows B-Human's contour matcher; their saturation and rounding quirks are not reproduced.)
 *
 * Coded contour: K points (ox, oy, nx, ny), integer offsets from the centre and normals with
 * |nx| + |ny| <= 128.
 * Response of a contour at an integer centre p on a CNS image (gx = byte 2x - 128, gy = byte
 * 2x+1 - 128 of a CNS row; pixels outside the image read as gx = gy = 0):
 *   v_k  = gx(p + o_k) * nx_k + gy(p + o_k) * ny_k                (|v_k| <= 16 384)
 *   R(p) = sum_k floor(v_k^2 / 65536)                              (each term <= 4 096)
 *   D    = sum_k floor((nx_k^2 + ny_k^2) / 4)
 *   Q(p) = min(65535, floor(65535 * R(p) / D))                     (the response, 0 ... 65535)
 * Q/65535 is about the mean of (g . n^)^2 / 128^2 along the outline, so B-Human's thresholds
 * 0.25 / 0.55 carry over as Q = 16384 / 36044. A perfect step edge of height h >> sigma under
 * the whole outline gives about (104.5/128)^2 = 0.67, i.e. Q ~ 43 700.
 *
 * Circle contour C(r), integer radius 2 <= r <= 512 (image model):
 *   K(r) = 16 for r < 6, 32 for r < 12, 64 otherwise; point k uses j = k*64/K;
 *   T[j] = round(16384 cos(2 pi j / 64)) as the SPEC's literal integers (16384, 16305, 16069,
 *   15679, 15137, 14449, 13623, 12665, 11585, 10394, 9102, 7723, 6270, 4756, 3196, 1606, 0 for
 *   j = 0 ... 16, signs following cosine), S[j] = T[(j + 48) mod 64] (sine);
 *   rnd(a) = sign(a) * ((|a| + 8192) >> 14) (halves away from zero);
 *   ox = rnd(r*T[j]), oy = rnd(r*S[j]) (y grows downwards), nx = rnd(90*T[j]), ny = rnd(90*S[j]).
 *   So max |nx| + |ny| = 128, D = 32 380 / 64 764 / 129 572 for K = 16 / 32 / 64.
 *
 * Search: Q for every radius r = radius_min ... radius_max and every centre (x0 + dx, y0 + dy),
 * dx, dy in [-S, S] (S = half_window); the best is the maximum Q, ties to the smallest r, then
 * the smallest dy, then the smallest dx.
 * Refinement (sub-pixel, integer): at the best (x*, y*, r*) with response q0, per axis x, y, r,
 * q- and q+ are the responses one step below and above, measured (outside the window if need
 * be; an r step outside [2, 512] gives delta_r = 0; the x and y steps use C(r*)).
 * den = q- - 2*q0 + q+; if den < 0, delta = round(8 * (q- - q+) / den) (exact rational, halves
 * away from zero) clamped to [-8, 8], else delta = 0. Result in 1/16 px: x16 = 16*x* + delta_x,
 * y16 = 16*y* + delta_y, radius16 = 16*r* + delta_r; and q0 (the response measured at the
 * integer best, no interpolated score).
 *
 * Q grid (optional output): Q of every evaluated (r, dy, dx) as uint16, r-major, then dy, then
 * dx: grid[((r - radius_min) * (2S+1) + (dy + S)) * (2S+1) + (dx + S)];
 * (radius_max - radius_min + 1) * (2S+1)^2 entries (rvk_ball_fit_grid_count).
 *
 * ISA: the response row runs on RVK_KERNEL_BALL_FIT's path (portable, SSSE3 pmaddubsw on the
 * CNS bytes with a normal pair, then - 128 (nx + ny), pmulhw(v, v) = floor(v^2 / 65536) exactly;
 * AVX2 the same on 16 centres; NEON widening multiplies); every path gives the same R.
 * Every function below: no allocation, no state, thread-safe; reads only the CNS pixels inside
 * the image (whole pixels); nothing written on an error. Working memory is on the stack: about
 * 64 KiB (a 4096-point contour buffer and 4096 responses; the camera fit adds its contours).
 */

#define RVK_KERNEL_BALL_FIT 9 /* rvk_ball_fit*, rvk_contour_fit, the fit of rvk_ball_detect */

/* Limits of the fit. */
#define RVK_BALL_FIT_MIN_RADIUS 2
#define RVK_BALL_FIT_MAX_RADIUS 512
#define RVK_BALL_FIT_MAX_HALF_WINDOW 255
#define RVK_CONTOUR_MAX_POINTS 4096
#define RVK_BALL_FIT_MAX_COORD 16777216 /* |x0|, |y0| of a candidate centre (2^24) */

/* An image-model fit candidate (plain data, used in arrays like rvk_rect: no struct_size).
 * 2 <= radius_min <= radius_max <= 512, 0 <= half_window <= 255, |x|, |y| <= 2^24; the centre
 * may lie outside the image (pixels outside read as 0). */
typedef struct rvk_ball_fit_candidate {
  int32_t x, y;                   /* candidate centre (x0, y0), integer pixels */
  int32_t radius_min, radius_max; /* searched radii, pixels, step 1 */
  int32_t half_window;            /* S: centres x0 - S ... x0 + S, y0 - S ... y0 + S */
} rvk_ball_fit_candidate;

/* The outcome of one fit. The caller sets struct_size (a multiple of 4 in
 * [4, sizeof(rvk_ball_fit_result)]); the library writes bytes [4, struct_size) only.
 * Camera model (rvk_ball_fit_camera): radius / radius16 are the distance step s (see there). */
typedef struct rvk_ball_fit_result {
  uint32_t struct_size; /* set by the caller: sizeof(rvk_ball_fit_result) */
  int32_t x, y;         /* integer best centre x*, y* */
  int32_t radius;       /* integer best radius r* (camera model: the best step s*) */
  int32_t x16, y16;     /* refined centre, 1/16 px: 16 x* + delta_x, 16 y* + delta_y */
  int32_t radius16;     /* refined radius, 1/16 px: 16 r* + delta_r (camera: 16 s* + delta_s) */
  int32_t response;     /* Q at the integer best, 0 ... 65535 */
} rvk_ball_fit_result;

/* *count = (radius_max - radius_min + 1) * (2 * half_window + 1)^2, the Q grid entries of
 * rvk_ball_fit for this candidate (at most 511 * 511 * 511).
 * Errors: RVK_ERR_NULL_POINTER, RVK_ERR_BAD_PARAM (candidate outside its limits). */
RVK_API int32_t rvk_ball_fit_grid_count(const rvk_ball_fit_candidate* candidate, int64_t* count);

/* Fits C(r) around one candidate on a CNS image the caller computed (rvk_cns or rvk_cns_rois
 * over at least the pixels the search reads: x0 - S - 1 - radius_max ... x0 + S + 1 + radius_max,
 * likewise in y; pixels outside the image read as 0, CNS bytes of other pixels are read as they
 * are). cns: 2 bytes per pixel, cns_stride >= 2 * width. grid NULL-able (then grid_count is
 * ignored), else it receives the Q grid above and grid_count must be >= rvk_ball_fit_grid_count.
 * Errors, in this order: RVK_ERR_NULL_POINTER (cns, candidate, result), RVK_ERR_BAD_SIZE
 * (width or height <= 0), RVK_ERR_STRIDE_TOO_SMALL, RVK_ERR_SIZE_OVERFLOW,
 * RVK_ERR_BAD_STRUCT_SIZE (result), RVK_ERR_BAD_PARAM (candidate), RVK_ERR_BUFFER_TOO_SMALL
 * (grid_count), RVK_ERR_OVERLAP (result or grid overlaps the CNS plane, the candidate or each
 * other). */
RVK_API int32_t rvk_ball_fit(const uint8_t* cns, int64_t cns_stride, int32_t width, int32_t height,
                             const rvk_ball_fit_candidate* candidate, rvk_ball_fit_result* result,
                             uint16_t* grid, int64_t grid_count);

/* The same for count candidates (no grid): results[k] is exactly rvk_ball_fit of candidates[k].
 * The results array holds count elements of results[0].struct_size bytes each; count == 0 is
 * OK and touches nothing (candidates and results may then be NULL). Every candidate is
 * validated before anything is written. Errors: as rvk_ball_fit, plus RVK_ERR_BAD_SIZE
 * (count < 0), RVK_ERR_SIZE_OVERFLOW (the results array does not fit the address space). */
RVK_API int32_t rvk_ball_fit_batch(const uint8_t* cns, int64_t cns_stride, int32_t width,
                                   int32_t height, const rvk_ball_fit_candidate* candidates,
                                   int32_t count, rvk_ball_fit_result* results);

/* A caller's coded contour (its own model): count points, offsets[2k] = ox_k, offsets[2k+1] =
 * oy_k, normals[2k] = nx_k, normals[2k+1] = ny_k. Searched like C(r) above at the centres
 * (x0 + dx, y0 + dy), dx, dy in [-half_window, half_window], without a radius axis: result->x,
 * y, x16, y16 and response as above, radius = radius16 = 0 (no r refinement). half_window 0
 * gives the response at (x0, y0) alone (and its x / y refinement). grid NULL-able: (2S+1)^2
 * entries, dy-major. Bounds (RVK_ERR_BAD_PARAM otherwise): 1 <= count <= RVK_CONTOUR_MAX_POINTS,
 * |nx| + |ny| <= 128 for every point, D >= 1 (some normal with nx^2 + ny^2 >= 4), offsets any
 * int16, 0 <= half_window <= 255, |x0|, |y0| <= 2^24.
 * Errors, in this order: RVK_ERR_NULL_POINTER (cns, offsets, normals, result), RVK_ERR_BAD_SIZE
 * (width or height <= 0, count < 1 or > RVK_CONTOUR_MAX_POINTS), RVK_ERR_STRIDE_TOO_SMALL,
 * RVK_ERR_SIZE_OVERFLOW, RVK_ERR_BAD_STRUCT_SIZE (result), RVK_ERR_BAD_PARAM (the bounds),
 * RVK_ERR_BUFFER_TOO_SMALL (grid_count < (2S+1)^2), RVK_ERR_OVERLAP (result or grid overlaps an
 * input or each other). */
RVK_API int32_t rvk_contour_fit(const uint8_t* cns, int64_t cns_stride, int32_t width,
                                int32_t height, const int16_t* offsets, const int8_t* normals,
                                int32_t count, int32_t x0, int32_t y0, int32_t half_window,
                                rvk_ball_fit_result* result, uint16_t* grid, int64_t grid_count);

/* ---- Camera-model fit (SPEC §7, second step) -----------------------------------------------
 *
 * The ball (radius rho) centred at P = (x, y, z) in camera coordinates (rvk_ball_candidate_3d,
 * rvk_camera's pinhole model of §5; all arithmetic IEEE double, only + - * / sqrt, evaluated as
 * written, no contraction: identical everywhere). Requires P.z > rho (the whole ball in front).
 *   rho_img = fx * rho / sqrt(|P|^2 - rho^2)        (the projected radius of a ball on the axis)
 *   (X0, Y0) = (floor(fx * (P.x/P.z) + cx + 0.5), floor(fy * (P.y/P.z) + cy + 0.5)), the rounded
 *     projection of P: the search centre of every step.
 * Distance step s (integer, step_min ... step_max): P_s = P * (1 + s / rho_img) (per component;
 * s > 0 moves the ball away, about 1 px less image radius per step). Its contour:
 *   L2 = |P_s|^2, f = 1 - rho^2 / L2, rim centre C = P_s * f, rim radius a = rho * sqrt(f);
 *   p = P_s / sqrt(L2); u = e_x - p.x * p (camera x made orthogonal to P_s), u /= |u|;
 *   v = p x u (for P on the optical axis: u = x, v = y, as the image model);
 *   K = K(floor(fx * rho / sqrt(L2 - rho^2) + 0.5)) by the rule of C(r) (that rounded image
 *   radius must lie in [2, 512]); rim point k = C + a * (T[j] * u + S[j] * v) / 16384, j = k*64/K;
 *   projected: q_k = (fx * (Q.x/Q.z) + cx, fy * (Q.y/Q.z) + cy);
 *   normal: n = perpendicular (d.y, -d.x) of d = q_{k+1} - q_{k-1} (indices mod K), negated if
 *   n . (q_k - q_P) < 0 (q_P the unrounded projection of P: pointing away from the centre),
 *   nx, ny = round(90 * n / |n|) (halves away from zero);
 *   offsets ox = floor((q_k.x - X0) + 0.5), oy = floor((q_k.y - Y0) + 0.5) (|.| <= 8192).
 * Search and refinement as above over (s, dy, dx) with the one contour per step shifted in the
 * image (ties to the smallest s, then dy, then dx); delta_s = 0 when s* - 1 or s* + 1 lies
 * outside [step_min, step_max] (those contours are not built). Result: x, y = (X0 + dx*, Y0 + dy*),
 * radius = s*, radius16 = 16 s* + delta_s. The refined ball: image shift (x16/16 - X0, y16/16 -
 * Y0) of the projection, distance P * (1 + (radius16/16) / rho_img).
 * (B-Human searches 6 px steps, then 3 px in the refinement; here the steps are 1 px.)
 */
typedef struct rvk_ball_fit_camera_params {
  uint32_t struct_size; /* sizeof(rvk_ball_fit_camera_params) */
  int32_t half_window;  /* S, 0 ... 255, default 4 */
  int32_t step_min;     /* default -3 */
  int32_t step_max;     /* default 3; step_min <= step_max, step_max - step_min <= 63 */
} rvk_ball_fit_camera_params;

/* Sets the fields inside params->struct_size (set by the caller) to the defaults above.
 * Errors: RVK_ERR_NULL_POINTER, RVK_ERR_BAD_STRUCT_SIZE. */
RVK_API int32_t rvk_ball_fit_camera_params_default(rvk_ball_fit_camera_params* params);

/* Camera-model fit of one candidate on a caller's CNS image. params NULL = defaults. grid
 * NULL-able: (step_max - step_min + 1) * (2S+1)^2 entries, step-major, then dy, then dx.
 * Errors, in this order: RVK_ERR_NULL_POINTER (cns, camera, candidate, result),
 * RVK_ERR_BAD_SIZE, RVK_ERR_STRIDE_TOO_SMALL, RVK_ERR_SIZE_OVERFLOW, RVK_ERR_BAD_STRUCT_SIZE
 * (camera != sizeof(rvk_camera), params, result), RVK_ERR_BAD_PARAM (camera fields as for
 * rvk_ball_check_camera; candidate not finite, radius <= 0, z <= radius; params outside their
 * ranges; a step whose contour is invalid: rounded image radius outside [2, 512], P_s.z <= rho or
 * an offset beyond 8192 px), RVK_ERR_BUFFER_TOO_SMALL (grid_count), RVK_ERR_OVERLAP. */
RVK_API int32_t rvk_ball_fit_camera(const uint8_t* cns, int64_t cns_stride, int32_t width,
                                    int32_t height, const rvk_camera* camera,
                                    const rvk_ball_candidate_3d* candidate,
                                    const rvk_ball_fit_camera_params* params,
                                    rvk_ball_fit_result* result, uint16_t* grid,
                                    int64_t grid_count);

/* ---- One-call ball detection ----------------------------------------------------------------
 *
 * Candidate in, verdict out: for each rough image-model candidate (rvk_ball_candidate: cx, cy,
 * radius, finite, radius > 0, |cx|, |cy| <= 2^24):
 *  1. Fit candidate: x0 = floor(cx + 0.5), y0 = floor(cy + 0.5);
 *     S = min(max_half_window, ceil(radius * window_percent / 100));
 *     radius_min = max(2, floor(radius * (100 - radius_percent) / 100)),
 *     radius_max = min(512, max(radius_min, ceil(radius * (100 + radius_percent) / 100)))
 *     (double arithmetic as written; a radius below 2 or above 512 is clamped into the range).
 *  2. CNS (§3, sigma = cns_min_contrast) of exactly the rectangle the search reads, x0 - S - 1 -
 *     radius_max ... x0 + S + 1 + radius_max (+ 15 columns on the right for the vector lanes)
 *     and likewise in y, clipped to the image, into the caller's scratch (rvk_cns_rois).
 *  3. The fit (rvk_ball_fit on that CNS), with its refinement.
 *  4. If the response is below min_response: verdict RVK_BALL_REJECT_WEAK_FIT, no check.
 *  5. The ball check (§5, rvk_ball_check with brightness_bonus and check_min_contrast) at the
 *     fitted circle (x16/16, y16/16, radius16/16).
 *  6. If that rejects and recheck_steps > 0: the check at radius16/16 * (1 - 0.05 k), k = 1 ...
 *     recheck_steps, each at the fitted centre and then shifted by (-1, 0), (+1, 0), (0, -1),
 *     (0, +1) px; the first accepted circle wins (k, then that centre order). A ball's black
 *     pattern is best sampled a little inside its edge, where the fitted outline of a small or
 *     blurred ball can be a pixel too big (measured on real NAO frames: it recovers small and
 *     noisy balls, with about 0.3 % false accepts at random non-ball spots and none at 220
 *     hand-picked ones; tests/ball_detect_real_test.cc).
 *  The result has the fit, the check's verdict (RVK_BALL_ACCEPTED or the rejecting step), its
 *  pattern, threshold and means, and the circle they belong to: the accepted one, else the
 *  fitted circle (check_index: 0 the fitted circle, 1 + 5 (k - 1) + c for recheck k at centre c,
 *  -1 when no check ran).
 *
 * Scratch: the CNS plane of the frame, rvk_ball_detect_scratch_bytes(width, height) = 2 * width
 * * height bytes (always ask), any alignment and content; only the rectangles above are written,
 * and their content afterwards is unspecified. One buffer per concurrent call. The gray plane is
 * read only at the rectangles' pixels (and one pixel around them, inside the image) and the 20
 * sample pixels of each check.
 */

#define RVK_BALL_REJECT_WEAK_FIT 5 /* rvk_ball_detect: the fit's response is below min_response */

typedef struct rvk_ball_detect_params {
  uint32_t struct_size;      /* sizeof(rvk_ball_detect_params) */
  int32_t cns_min_contrast;  /* sigma of §3, 0 ... 255, default 10 */
  int32_t window_percent;    /* half-window, percent of the radius guess, 0 ... 200, default 70 */
  int32_t max_half_window;   /* 0 ... 255, default 64 */
  int32_t radius_percent;    /* radius range +-, percent of the guess, 0 ... 90, default 25 */
  int32_t min_response;      /* Q below this: RVK_BALL_REJECT_WEAK_FIT; 0 ... 65536, default 0 */
  int32_t recheck_steps;     /* 0 ... 8, default 3 (radii x0.95, 0.90, 0.85) */
  int32_t reserved;          /* 0 */
  double brightness_bonus;   /* §5, default 1.5; 0 ... 1000 */
  double check_min_contrast; /* §5 min_contrast, default 0.4; finite */
} rvk_ball_detect_params;

/* The outcome of one detection (struct_size rule of rvk_ball_fit_result). */
typedef struct rvk_ball_detect_result {
  uint32_t struct_size;       /* set by the caller: sizeof(rvk_ball_detect_result) */
  int32_t verdict;            /* RVK_BALL_ACCEPTED, RVK_BALL_REJECT_* (1 ... 4) or _WEAK_FIT (5) */
  int32_t x, y, radius;       /* the fit: integer best */
  int32_t x16, y16, radius16; /* the fit: refined, 1/16 px */
  int32_t response;           /* the fit: Q at the integer best */
  int32_t check_index;        /* which circle the check fields belong to (see above), -1: none */
  uint32_t pattern; /* the check's 20-bit pattern, threshold and means (rvk_ball_check_result) */
  int32_t threshold;
  int32_t mean_dark;
  int32_t mean_bright;
  double cx, cy, checked_radius; /* the checked circle (0 when no check ran) */
} rvk_ball_detect_result;

/* Sets the fields inside params->struct_size (set by the caller) to the defaults above.
 * Errors: RVK_ERR_NULL_POINTER, RVK_ERR_BAD_STRUCT_SIZE. */
RVK_API int32_t rvk_ball_detect_params_default(rvk_ball_detect_params* params);

/* Steps 1 and 2 of rvk_ball_detect for one candidate, without running them: the fit candidate
 * (step 1) into *fit and the CNS rectangle (step 2, not clipped to any image: rvk_cns_rois clips)
 * into *rect, {x0 - reach, y0 - reach, 2 reach + 1 + 15, 2 reach + 1}, reach = S + 1 + radius_max.
 * For callers that compute CNS themselves (rvk_cns_rois, then rvk_ball_fit) or draw it.
 * params NULL = defaults. Either output NULL-able, not both.
 * Errors: RVK_ERR_NULL_POINTER (candidate), RVK_ERR_NO_OUTPUT, RVK_ERR_BAD_STRUCT_SIZE (params),
 * RVK_ERR_BAD_PARAM (params or candidate as for rvk_ball_detect). */
RVK_API int32_t rvk_ball_detect_plan(const rvk_ball_candidate* candidate,
                                     const rvk_ball_detect_params* params,
                                     rvk_ball_fit_candidate* fit, rvk_rect* rect);

/* *bytes = the scratch rvk_ball_detect needs for a width x height gray plane (2 * width * height).
 * Errors: RVK_ERR_NULL_POINTER, RVK_ERR_BAD_SIZE (width or height <= 0). */
RVK_API int32_t rvk_ball_detect_scratch_bytes(int32_t width, int32_t height, int64_t* bytes);

/* Detects one candidate (steps above). params NULL = defaults.
 * Errors, in this order: RVK_ERR_NULL_POINTER (gray, table, candidate, scratch, result),
 * RVK_ERR_BAD_SIZE (width or height <= 0), RVK_ERR_STRIDE_TOO_SMALL, RVK_ERR_SIZE_OVERFLOW,
 * RVK_ERR_BAD_STRUCT_SIZE (params, result), RVK_ERR_BAD_PARAM (a parameter outside its range,
 * reserved != 0, a candidate field not finite, radius <= 0, |cx| or |cy| > 2^24),
 * RVK_ERR_BUFFER_TOO_SMALL (scratch_bytes < rvk_ball_detect_scratch_bytes), RVK_ERR_OVERLAP
 * (scratch overlaps the gray plane, the table, the candidate, the params or the result; the
 * result overlaps the plane, the table, the candidate or the params). */
RVK_API int32_t rvk_ball_detect(const uint8_t* gray, int64_t stride, int32_t width, int32_t height,
                                const struct rvk_ball_table* table,
                                const rvk_ball_candidate* candidate,
                                const rvk_ball_detect_params* params, void* scratch,
                                int64_t scratch_bytes, rvk_ball_detect_result* result);

/* The same for count candidates: results[k] is exactly rvk_ball_detect of candidates[k] (one
 * candidate after the other through the same scratch). The results array holds count elements
 * of results[0].struct_size bytes each; count == 0 is OK and touches nothing (candidates and
 * results may then be NULL). Every candidate is validated before anything is written.
 * Errors: as rvk_ball_detect, plus RVK_ERR_BAD_SIZE (count < 0), RVK_ERR_SIZE_OVERFLOW (the
 * results array does not fit the address space). */
RVK_API int32_t rvk_ball_detect_batch(const uint8_t* gray, int64_t stride, int32_t width,
                                      int32_t height, const struct rvk_ball_table* table,
                                      const rvk_ball_candidate* candidates, int32_t count,
                                      const rvk_ball_detect_params* params, void* scratch,
                                      int64_t scratch_bytes, rvk_ball_detect_result* results);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* RVK_RVK_H */
