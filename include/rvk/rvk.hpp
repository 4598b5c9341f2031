/* rvk.hpp: a header-only C++17 layer over the C ABI of rvk.h. No symbols of its own: every
 * function is inline and calls the rvk_* functions, so it works with any librvk of the same
 * ABI version (shared or static).
 *
 *   rvk::plane<const uint8_t> frame{yuyv, 2 * w, w, h};     // data, stride (bytes), width, height
 *   rvk::ball_table table = rvk::ball_table::generate_preset(RVK_BALL_GRID_BHUMAN2016);
 *   rvk::split(frame, {gray_plane, cls_plane});            // throws rvk::error on a bad status
 *   std::error_code ec;
 *   rvk::split(frame, {gray_plane, cls_plane}, nullptr, RVK_FORMAT_YUYV, ec);  // or: no throw
 *
 * Errors: every function comes twice. Without a trailing std::error_code& it throws rvk::error
 * (a std::system_error: code() in rvk::error_category(), status() the RVK_ERR_* value, what()
 * the status text and rvk_last_error_detail()). With one it throws nothing and sets the code
 * (cleared on success); read rvk::last_error_detail() right after for the why.
 * Planes: rvk::plane<T> is a view (pointer, stride in bytes, width and height in pixels) of
 * pixels the caller owns; rvk::span<T> a view of a contiguous array (pointer and count), made
 * from a pointer and a count, a C array, std::array or std::vector.
 * Owners: rvk::ball_table (rvk_ball_table*, move-only) and rvk::hcl_table (the cells, the bit
 * widths and the class set) free what they hold.
 */
#ifndef RVK_RVK_HPP
#define RVK_RVK_HPP

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

#include "rvk/rvk.h"

namespace rvk {

// ---- errors --------------------------------------------------------------------------------

/* The category of rvk statuses: value() is the RVK_ERR_* code, message() rvk_status_string. */
class status_category : public std::error_category {
 public:
  const char* name() const noexcept override { return "rvk"; }
  std::string message(int status) const override { return rvk_status_string(status); }
};

inline const std::error_category& error_category() noexcept {
  static const status_category category;
  return category;
}

inline std::error_code make_error_code(int32_t status) noexcept {
  return status < 0 ? std::error_code(status, error_category()) : std::error_code();
}

/* What the last failing rvk call on this thread found wrong ("" if nothing recorded). */
inline std::string last_error_detail() { return rvk_last_error_detail(); }

/* A negative status as an exception: what() is "<status text> (<detail>)". */
class error : public std::system_error {
 public:
  explicit error(int32_t status, std::string detail = last_error_detail())
      : std::system_error(make_error_code(status),
                          detail.empty() ? std::string() : "(" + detail + ")"),
        status_(status),
        detail_(std::move(detail)) {}
  int32_t status() const noexcept { return status_; }
  const std::string& detail() const noexcept { return detail_; }

 private:
  int32_t status_;
  std::string detail_;
};

namespace detail {
/* Throws rvk::error for a negative status (the throwing overloads). */
inline void check(int32_t status) {
  if (status < 0) throw error(status);
}
/* Sets ec from a status (the std::error_code overloads). */
inline void check(int32_t status, std::error_code& ec) noexcept { ec = make_error_code(status); }
/* Runs an std::error_code overload, f(ec), and throws rvk::error if it set ec: each throwing
 * overload is this around its error_code twin. */
template <class F>
decltype(auto) or_throw(F&& f) {
  std::error_code ec;
  if constexpr (std::is_void<decltype(f(ec))>::value) {
    f(ec);
    check(ec.value());
  } else {
    auto r = f(ec);
    check(ec.value());
    return r;
  }
}
}  // namespace detail

/* Throws rvk::error for a negative status of any C function: rvk::check(rvk_set_isa(...)). */
inline void check(int32_t status) { detail::check(status); }

// ---- views ---------------------------------------------------------------------------------

/* A view of count contiguous T (C++17 has no std::span). */
template <class T>
class span {
 public:
  constexpr span() noexcept = default;
  constexpr span(T* data, size_t count) noexcept : data_(data), size_(count) {}
  template <size_t N>
  constexpr span(T (&array)[N]) noexcept : data_(array), size_(N) {}  // NOLINT: implicit on purpose
  template <class C, class = decltype(std::declval<C&>().data()),
            class = decltype(std::declval<C&>().size())>
  constexpr span(C& container) noexcept
      : data_(container.data()), size_(container.size()) {}  // NOLINT
  constexpr T* data() const noexcept { return data_; }
  constexpr size_t size() const noexcept { return size_; }
  constexpr bool empty() const noexcept { return size_ == 0; }
  constexpr T& operator[](size_t i) const noexcept { return data_[i]; }
  constexpr T* begin() const noexcept { return data_; }
  constexpr T* end() const noexcept { return data_ + size_; }

 private:
  T* data_ = nullptr;
  size_t size_ = 0;
};

/* A view of a plane of pixels: data, stride in bytes between rows, width and height in pixels
 * (the bytes per pixel are the function's: 2 for packed 4:2:2, 1 for gray and classes, 2 for
 * CNS output). A default plane (data nullptr) is an output that is not wanted. */
template <class T>
struct plane {
  T* data = nullptr;
  int64_t stride = 0;
  int32_t width = 0;
  int32_t height = 0;

  constexpr plane() noexcept = default;
  constexpr plane(T* d, int64_t s, int32_t w, int32_t h) noexcept
      : data(d), stride(s), width(w), height(h) {}
  /* A writable plane viewed as read-only. */
  template <class U,
            class = std::enable_if_t<std::is_same<const U, T>::value && !std::is_same<U, T>::value>>
  constexpr plane(const plane<U>& p) noexcept
      : data(p.data), stride(p.stride), width(p.width), height(p.height) {}
  /* The plane over a caller's buffer of height rows of stride bytes (e.g. a std::vector). */
  template <class C>
  static plane over(C& buffer, int64_t stride, int32_t width, int32_t height) noexcept {
    return plane(buffer.data(), stride, width, height);
  }
  constexpr T* row(int32_t y) const noexcept { return data + y * stride; }
};

using const_plane = plane<const uint8_t>;
using mut_plane = plane<uint8_t>;

// ---- parameter structs, sized and filled ---------------------------------------------------

/* A struct the library fills, sized for this header (struct_size set, the rest zero). */
template <class T>
T sized() noexcept {
  T v{};
  v.struct_size = sizeof v;
  return v;
}
/* A sized struct filled by its rvk_*_default function: rvk::filled(rvk_split_params_default). */
template <class T>
T filled(int32_t (*fill)(T*)) {
  T v = sized<T>();
  detail::check(fill(&v));
  return v;
}
inline rvk_split_params split_defaults() { return filled(rvk_split_params_default); }
inline rvk_cns_params cns_defaults() { return filled(rvk_cns_params_default); }
inline rvk_ball_check_params ball_check_defaults() { return filled(rvk_ball_check_params_default); }
inline rvk_hcl_classes hcl_default_classes() { return filled(rvk_hcl_classes_default); }

// ---- §1 split --------------------------------------------------------------------------------

/* The outputs of split(): any of them may be left default (not wanted), at least one given. */
struct split_outputs {
  mut_plane gray, cls, saturation, hue;
};

inline void split(const_plane src, const split_outputs& out, const rvk_split_params* params,
                  int32_t format, std::error_code& ec) noexcept {
  detail::check(
      rvk_yuv422_split(src.data, src.stride, src.width, src.height, format, params, out.gray.data,
                       out.gray.stride, out.cls.data, out.cls.stride, out.saturation.data,
                       out.saturation.stride, out.hue.data, out.hue.stride),
      ec);
}
inline void split(const_plane src, const split_outputs& out,
                  const rvk_split_params* params = nullptr, int32_t format = RVK_FORMAT_YUYV) {
  return detail::or_throw([&](std::error_code& ec) { return split(src, out, params, format, ec); });
}

// ---- §3 CNS ----------------------------------------------------------------------------------

inline void cns(const_plane gray, mut_plane dst, const rvk_cns_params* params,
                std::error_code& ec) noexcept {
  detail::check(
      rvk_cns(gray.data, gray.stride, gray.width, gray.height, params, dst.data, dst.stride), ec);
}
inline void cns(const_plane gray, mut_plane dst, const rvk_cns_params* params = nullptr) {
  return detail::or_throw([&](std::error_code& ec) { return cns(gray, dst, params, ec); });
}
inline void cns_rois(const_plane gray, span<const rvk_rect> rois, mut_plane dst,
                     const rvk_cns_params* params, std::error_code& ec) noexcept {
  if (rois.size() > INT32_MAX) return detail::check(RVK_ERR_BAD_SIZE, ec);
  detail::check(rvk_cns_rois(gray.data, gray.stride, gray.width, gray.height, params, rois.data(),
                             static_cast<int32_t>(rois.size()), dst.data, dst.stride),
                ec);
}
inline void cns_rois(const_plane gray, span<const rvk_rect> rois, mut_plane dst,
                     const rvk_cns_params* params = nullptr) {
  return detail::or_throw(
      [&](std::error_code& ec) { return cns_rois(gray, rois, dst, params, ec); });
}

// ---- §4 histogram and Otsu -------------------------------------------------------------------

using histogram_t = std::array<uint32_t, 256>;

inline histogram_t histogram(const_plane gray, const rvk_rect* rect, std::error_code& ec) noexcept {
  histogram_t h{};
  detail::check(rvk_histogram(gray.data, gray.stride, gray.width, gray.height, rect, h.data()), ec);
  return h;
}
inline histogram_t histogram(const_plane gray, const rvk_rect* rect = nullptr) {
  return detail::or_throw([&](std::error_code& ec) { return histogram(gray, rect, ec); });
}
inline rvk_otsu_result otsu(const_plane gray, const rvk_rect* rect, std::error_code& ec) noexcept {
  rvk_otsu_result r = sized<rvk_otsu_result>();
  detail::check(rvk_otsu_plane(gray.data, gray.stride, gray.width, gray.height, rect, &r), ec);
  return r;
}
inline rvk_otsu_result otsu(const_plane gray, const rvk_rect* rect = nullptr) {
  return detail::or_throw([&](std::error_code& ec) { return otsu(gray, rect, ec); });
}

// ---- §2 HCL table (owner) --------------------------------------------------------------------

/* An HCL class table: the cells (2^(bits_y + bits_u + bits_v) bytes), the bit widths and the
 * class set it was built from. Copyable (it is a std::vector) and movable. */
class hcl_table {
 public:
  /* rvk_hcl_table_build: classes nullptr = the default set; threads 0 = all cores. */
  static hcl_table build(const rvk_hcl_classes* classes, int32_t bits_y, int32_t bits_u,
                         int32_t bits_v, int32_t threads, std::error_code& ec) {
    hcl_table t;
    int64_t bytes = 0;
    detail::check(rvk_hcl_table_size(bits_y, bits_u, bits_v, &bytes), ec);
    if (ec) return t;
    t.cells_.resize(static_cast<size_t>(bytes));
    detail::check(
        rvk_hcl_table_build(classes, bits_y, bits_u, bits_v, threads, t.cells_.data(), bytes), ec);
    if (ec) return hcl_table();
    t.bits_ = {bits_y, bits_u, bits_v};
    t.classes_ = classes ? *classes : hcl_default_classes();
    return t;
  }
  static hcl_table build(const rvk_hcl_classes* classes = nullptr, int32_t bits_y = 8,
                         int32_t bits_u = 8, int32_t bits_v = 8, int32_t threads = 0) {
    return detail::or_throw(
        [&](std::error_code& ec) { return build(classes, bits_y, bits_u, bits_v, threads, ec); });
  }

  /* rvk_hcl_apply: the class id of every pixel of a packed 4:2:2 frame into dst (W x H). */
  void apply(const_plane src, mut_plane dst, int32_t format, std::error_code& ec) const noexcept {
    detail::check(rvk_hcl_apply(src.data, src.stride, src.width, src.height, format, cells_.data(),
                                static_cast<int64_t>(cells_.size()), bits_[0], bits_[1], bits_[2],
                                dst.data, dst.stride),
                  ec);
  }
  void apply(const_plane src, mut_plane dst, int32_t format = RVK_FORMAT_YUYV) const {
    return detail::or_throw([&](std::error_code& ec) { return apply(src, dst, format, ec); });
  }

  span<const uint8_t> cells() const noexcept {
    return span<const uint8_t>(cells_.data(), cells_.size());
  }
  const std::array<int32_t, 3>& bits() const noexcept { return bits_; }
  const rvk_hcl_classes& classes() const noexcept { return classes_; }
  bool empty() const noexcept { return cells_.empty(); }

 private:
  std::vector<uint8_t> cells_;
  std::array<int32_t, 3> bits_{{0, 0, 0}};
  rvk_hcl_classes classes_{};
};

// ---- §5 ball table (owner) and ball check ------------------------------------------------------

/* Owns an rvk_ball_table (destroyed with it); move-only. A default-made one is empty (no
 * patterns); native() hands the handle to C functions. */
class ball_table {
 public:
  ball_table() { detail::check(rvk_ball_table_create(&t_)); }
  explicit ball_table(std::error_code& ec) noexcept {
    detail::check(rvk_ball_table_create(&t_), ec);
  }
  ~ball_table() { rvk_ball_table_destroy(t_); }
  ball_table(ball_table&& o) noexcept : t_(o.t_) { o.t_ = nullptr; }
  ball_table& operator=(ball_table&& o) noexcept {
    if (this != &o) {
      rvk_ball_table_destroy(t_);
      t_ = o.t_;
      o.t_ = nullptr;
    }
    return *this;
  }
  ball_table(const ball_table&) = delete;
  ball_table& operator=(const ball_table&) = delete;

  /* rvk_ball_table_generate on a grid preset (RVK_BALL_GRID_*), the procedural ball (texture
   * nullptr) or a caller's texture; threads 0 = all cores. */
  static ball_table generate_preset(int32_t preset, const rvk_ball_texture* texture,
                                    int32_t threads, std::error_code& ec) noexcept {
    ball_table t(ec);
    if (ec) return t;
    rvk_ball_grid grid = sized<rvk_ball_grid>();
    detail::check(rvk_ball_grid_preset(preset, &grid), ec);
    if (!ec)
      detail::check(rvk_ball_table_generate(t.t_, texture, &grid, threads, nullptr, nullptr), ec);
    return t;
  }
  static ball_table generate_preset(int32_t preset = RVK_BALL_GRID_FULL_1DEG,
                                    const rvk_ball_texture* texture = nullptr,
                                    int32_t threads = 0) {
    return detail::or_throw(
        [&](std::error_code& ec) { return generate_preset(preset, texture, threads, ec); });
  }
  static ball_table load_file(const std::string& path, std::error_code& ec) noexcept {
    ball_table t(ec);
    if (!ec) detail::check(rvk_ball_table_load_file(t.t_, path.c_str()), ec);
    return t;
  }
  static ball_table load_file(const std::string& path) {
    return detail::or_throw([&](std::error_code& ec) { return load_file(path, ec); });
  }
  void save_file(const std::string& path, std::error_code& ec) const noexcept {
    detail::check(rvk_ball_table_save_file(t_, path.c_str()), ec);
  }
  void save_file(const std::string& path) const {
    detail::check(rvk_ball_table_save_file(t_, path.c_str()));
  }

  void insert(uint32_t pattern) { detail::check(rvk_ball_table_insert(t_, pattern)); }
  uint32_t count() const {
    uint32_t n = 0;
    detail::check(rvk_ball_table_count(t_, &n));
    return n;
  }
  bool contains(uint32_t pattern) const {
    int32_t found = 0;
    detail::check(rvk_ball_table_contains(t_, pattern, &found));
    return found != 0;
  }

  /* rvk_ball_check of one image-model candidate (params nullptr = defaults). */
  rvk_ball_check_result check(const_plane gray, const rvk_ball_candidate& candidate,
                              const rvk_ball_check_params* params,
                              std::error_code& ec) const noexcept {
    rvk_ball_check_result r = sized<rvk_ball_check_result>();
    detail::check(
        rvk_ball_check(gray.data, gray.stride, gray.width, gray.height, t_, &candidate, params, &r),
        ec);
    return r;
  }
  rvk_ball_check_result check(const_plane gray, const rvk_ball_candidate& candidate,
                              const rvk_ball_check_params* params = nullptr) const {
    return detail::or_throw(
        [&](std::error_code& ec) { return check(gray, candidate, params, ec); });
  }

  rvk_ball_table* native() const noexcept { return t_; }

 private:
  rvk_ball_table* t_ = nullptr;
};

}  // namespace rvk

#endif  // RVK_RVK_HPP
