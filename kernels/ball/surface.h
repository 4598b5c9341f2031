// Ball surfaces of SPEC §5: the procedural truncated icosahedron and caller textures, with the
// exact (reference) per-direction colour rule. Compiled for the baseline only.
#ifndef RVK_KERNELS_BALL_SURFACE_H
#define RVK_KERNELS_BALL_SURFACE_H

#include <cstdint>
#include <vector>

namespace rvk {
namespace ball {

// A binarised equirectangular texture: white[row * width + col] = 1 iff the byte >= 128.
struct TextureSurface {
  int32_t width = 0, height = 0;
  std::vector<uint8_t> white;
  uint64_t hash = 0;  // FNV-1a 64 of `white` (what a saved table records)
};

// Exact texture rule (SPEC §5, the reference arithmetic):
//   lon = atan2(x, z); pz = sin(lon)·x + cos(lon)·z   (p rotated by -lon about y)
//   lat = atan2(y, pz) + π/2
//   col = int((lon + π)·W / (2π)) mod W, row = int(lat·H / π) mod H
// Returns the texel's flag.
bool texture_white_exact(const TextureSurface& t, double x, double y, double z);

// The procedural model: pentagon k (k < 12) is centred on icosahedron vertex centre[k] and
// bounded by 5 great circles with inward normals normal[k][e] (corners in angular order).
// A direction is black iff all 5 dots of some pentagon are > 0 (dot = nx·x + ny·y + nz·z,
// summed in that order). Pentagons 2j and 2j+1 are antipodal (centre[2j+1] = -centre[2j]).
struct ProceduralSurface {
  double centre[12][3];
  double normal[12][5][3];
};

// The one procedural model (built once, thread-safe).
const ProceduralSurface& procedural_surface();

// Exact procedural rule over all 12 pentagons (the straightforward test).
bool procedural_white_exact(const ProceduralSurface& s, double x, double y, double z);

// The same result with 6 + 5 dot products: only the pentagon of the nearest vertex can
// contain p (each pentagon lies strictly inside its vertex's Voronoi cell, far from the others,
// so the other pentagons' tests are negative by a wide margin, and near a Voronoi boundary both
// candidates are white by a wide margin). The 5 dots are computed exactly as in the exact rule.
bool procedural_white_fast(const ProceduralSurface& s, double x, double y, double z);

}  // namespace ball
}  // namespace rvk

#endif  // RVK_KERNELS_BALL_SURFACE_H
