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
 * Every path (portable, SSSE3, AVX2) gives the same bytes; the SIMD paths use float square
 * root and division only where the result is provably exact (checked on all 2^24 colours).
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

/* Fills *classes with struct_size = sizeof(rvk_hcl_classes) and the default set, in this order
 * (generic ranges, not tuned to any frame set):
 *   RVK_HCL_CLASS_WHITE  H 0...255  C 0...30   L 140...255
 *   RVK_HCL_CLASS_BLACK  H 0...255  C 0...30   L 0...60
 *   RVK_HCL_CLASS_FIELD  H 50...120 C 16...255 L 16...220   (70 ... 169 degrees: greens)
 *   RVK_HCL_CLASS_ORANGE H 5...30   C 60...255 L 40...230   (7 ... 42 degrees)
 *   RVK_HCL_CLASS_YELLOW H 31...50  C 60...255 L 60...245   (44 ... 70 degrees)
 * RVK_ERR_NULL_POINTER if classes is NULL. */
RVK_API int32_t rvk_hcl_classes_default(rvk_hcl_classes* classes);

/* *bytes = 2^(bits_y + bits_u + bits_v), the size of a table.
 * Errors: RVK_ERR_NULL_POINTER (bytes), RVK_ERR_BAD_PARAM (a width outside 1 ... 8 or sum > 24). */
RVK_API int32_t rvk_hcl_table_size(int32_t bits_y, int32_t bits_u, int32_t bits_v, int64_t* bytes);

/* Builds the table: writes all 2^(bits_y+bits_u+bits_v) cells at table[0 ...] (bytes beyond
 * are untouched). classes NULL = rvk_hcl_classes_default.
 * threads: 1 ... 64 worker threads, or 0 = one per online core (std::thread::
 * hardware_concurrency, at most 64); never more than 2^bits_y (one Y slab per task). This is the
 * only rvk function that starts threads (joined before it returns) and allocates: three int16
 * arrays of max(2^(bits_u+bits_v), 32) entries. If a thread cannot be started its share runs on
 * the calling thread (same bytes). The result does not depend on threads or on the ISA.
 * Errors, in this order: RVK_ERR_NULL_POINTER (table), RVK_ERR_BAD_PARAM (bit widths),
 * RVK_ERR_BUFFER_TOO_SMALL (table_bytes < the table size), RVK_ERR_BAD_STRUCT_SIZE,
 * RVK_ERR_BAD_PARAM (count, an id or a bound out of range, c_min > c_max or l_min > l_max,
 * threads outside 0 ... 64), RVK_ERR_OVERLAP (the class set lies inside the table),
 * RVK_ERR_OUT_OF_MEMORY (nothing written then). */
RVK_API int32_t rvk_hcl_table_build(const rvk_hcl_classes* classes, int32_t bits_y,
                                    int32_t bits_u, int32_t bits_v, int32_t threads,
                                    uint8_t* table, int64_t table_bytes);

/* Class plane of a 4:2:2 image (RVK_FORMAT_YUYV / _UYVY, width even): dst(x, y) = table[cell of
 * (Y of that pixel, U and V of its pair)], the cell index as in the layout above. No threads,
 * no allocation. table must hold at least 2^(bits_y+bits_u+bits_v) bytes (only those are read).
 * Errors: RVK_ERR_NULL_POINTER (src, table, dst), RVK_ERR_BAD_SIZE, RVK_ERR_ODD_WIDTH,
 * RVK_ERR_STRIDE_TOO_SMALL (src_stride < 2*width, dst_stride < width), RVK_ERR_SIZE_OVERFLOW,
 * RVK_ERR_BAD_FORMAT, RVK_ERR_BAD_PARAM (bit widths), RVK_ERR_BUFFER_TOO_SMALL (table_bytes),
 * RVK_ERR_OVERLAP (dst overlaps src or the table). */
RVK_API int32_t rvk_hcl_apply(const uint8_t* src, int64_t src_stride, int32_t width,
                              int32_t height, int32_t format, const uint8_t* table,
                              int64_t table_bytes, int32_t bits_y, int32_t bits_u, int32_t bits_v,
                              uint8_t* dst, int64_t dst_stride);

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
RVK_API int32_t rvk_hcl_table_save(const rvk_hcl_classes* classes, int32_t bits_y,
                                   int32_t bits_u, int32_t bits_v, const uint8_t* table,
                                   int64_t table_bytes, uint8_t* buf, int64_t buf_bytes,
                                   int64_t* written);

/* Parses and verifies a saved table. The whole buffer is checked (size, checksum, every field)
 * before anything is written; every output is NULL-able: all NULL just verifies; table NULL
 * gives the bit widths (and class set) so the caller can size the table, then call again.
 * bytes must be exactly the saved size (trailing bytes are an error).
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
