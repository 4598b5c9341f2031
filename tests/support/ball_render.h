// A renderer of the SPEC §5 procedural ball (white with 12 black pentagons) into a gray image,
// for the ball-check tests. Written independently of the library's surface code.
#ifndef RVK_TESTS_SUPPORT_BALL_RENDER_H
#define RVK_TESTS_SUPPORT_BALL_RENDER_H

#include <cstdint>

namespace rvk_test {

// True iff the unit direction p (ball coordinates) lies inside one of the 12 black spherical
// pentagons of the truncated icosahedron of SPEC §5.
bool procedural_ball_black(const double p[3]);

// Rotation matrix Rx(a)·Ry(b)·Rz(c), angles in radians, row-major.
void rotation_xyz(double a, double b, double c, double m[9]);

struct BallRenderParams {
  double cx = 0, cy = 0,
         radius = 10;  // pixels; pixel (x, y) covers [x-0.5, x+0.5) x [y-0.5, y+0.5)
  double rot[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};  // M: the visible point p (camera axes, x right,
                                                // y down, z forward) shows surface(M·p)
  double white = 220, black = 30;               // gray levels at the top of the ball
  double bottom_gain = 0.5;  // brightness factor at the bottom (1 at the top, linear in
                             // the height -y over the ball)
  int supersample = 4;       // subsamples per axis per pixel (antialiasing)
  double noise_sigma = 0;    // Gaussian noise added to ball pixels
  uint32_t seed = 1;
};

// Orthographic render (the image model of the check): the disc of the ball over whatever is in
// the image (pixels partly covered are blended with the background), noise on covered pixels.
void render_ball(uint8_t* gray, int64_t stride, int32_t width, int32_t height,
                 const BallRenderParams& p);

}  // namespace rvk_test

#endif
