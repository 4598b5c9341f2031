// The split row loop of the SSSE3 and AVX2 paths, written once: whole blocks straight from the
// row, the last partial block through a zero-padded stack copy (exactly the needed output bytes
// are copied out), and split_row, which picks the block's instantiation from the wanted planes
// once per row. Only the block width and the block itself differ between the two ISAs.
//
// Included by kernels/{ssse3,avx2}/split.cc inside namespace rvk::<isa>, after
// `using namespace simd;`, so it compiles with that ISA's flags. Requires from the including
// file: <cstring>, kernels/common/split.h, V (the vector type), kBlockBytes, Out, Consts,
// make_consts<kSat, kHue, kCls>(p) and
//   template <bool kSat, bool kHue, bool kCls> void block(const uint8_t*, const Consts&, const Out&);
// Defines split_row in the including namespace.

namespace {

template <bool kSat, bool kHue, bool kCls>
void row(const uint8_t* src, int32_t width, const SplitRowParams& p, Out o) {
  const Consts c = make_consts<kSat, kHue, kCls>(p);
  const int64_t bytes = 2 * static_cast<int64_t>(width);
  int64_t i = 0;
  for (; i + kBlockBytes <= bytes; i += kBlockBytes) {
    block<kSat, kHue, kCls>(src + i, c, o);
    if ((!kSat && !kHue && !kCls) || o.gray) o.gray += kBlockBytes / 2;
    if (kCls) o.cls += kBlockBytes / 2;
    if (kSat) o.sat += kBlockBytes / 2;
    if (kHue) o.hue += kBlockBytes / 2;
  }
  if (i == bytes) return;
  // Tail: the same body on a zero-padded copy, then exactly the needed output bytes.
  const size_t rest = static_cast<size_t>(bytes - i), px = rest / 2;
  alignas(sizeof(V)) uint8_t in[kBlockBytes] = {};
  alignas(sizeof(V)) uint8_t tmp[4][kBlockBytes / 2];
  std::memcpy(in, src + i, rest);
  const Out t{o.gray ? tmp[0] : nullptr, o.cls ? tmp[1] : nullptr, o.sat ? tmp[2] : nullptr,
              o.hue ? tmp[3] : nullptr};
  block<kSat, kHue, kCls>(in, c, t);
  if (o.gray) std::memcpy(o.gray, tmp[0], px);
  if (o.cls) std::memcpy(o.cls, tmp[1], px);
  if (o.sat) std::memcpy(o.sat, tmp[2], px);
  if (o.hue) std::memcpy(o.hue, tmp[3], px);
}

}  // namespace

void split_row(const uint8_t* src, int32_t width, const SplitRowParams& p, uint8_t* gray,
               uint8_t* cls, uint8_t* sat, uint8_t* hue) {
  const Out o{gray, cls, sat, hue};
  // The output set is tested once per row; gray only runs nothing but the shuffle-and-store.
  // kHue only when the hue plane is wanted (the class reads the hue without storing it).
  if (cls && sat)
    return hue ? row<true, true, true>(src, width, p, o) : row<true, false, true>(src, width, p, o);
  if (cls)
    return hue ? row<false, true, true>(src, width, p, o)
               : row<false, false, true>(src, width, p, o);
  if (sat)
    return hue ? row<true, true, false>(src, width, p, o)
               : row<true, false, false>(src, width, p, o);
  if (hue) return row<false, true, false>(src, width, p, o);
  if (gray) row<false, false, false>(src, width, p, o);
}

