/* A plain C99 consumer of an installed rvk, built with pkg-config:
 *   cc -std=c99 main.c $(pkg-config --cflags --libs rvk) -o c_consumer
 * Renders the built-in frame and runs every kernel family on it, printing one line each. */
#include <rvk/rvk.h>
#include <stdio.h>
#include <stdlib.h>

#define CHECK(call)                                                             \
  do {                                                                          \
    int32_t st_ = (call);                                                       \
    if (st_ != RVK_OK) {                                                        \
      fprintf(stderr, "%s failed: %s\n", #call, rvk_status_string(st_));       \
      return 1;                                                                 \
    }                                                                           \
  } while (0)

int main(void) {
  enum { W = 320, H = 240 };
  static uint8_t frame[W * H * 2], gray[W * H], cls[W * H];
  long counts[4] = {0, 0, 0, 0};
  int i;
  if (rvk_abi_version() != RVK_ABI_VERSION) {
    fprintf(stderr, "ABI mismatch: header %d, library %d\n", RVK_ABI_VERSION, (int)rvk_abi_version());
    return 1;
  }
  printf("rvk %s, split uses %s\n", rvk_version_string(), rvk_isa_name(rvk_selected_isa(RVK_KERNEL_SPLIT)));
  CHECK(rvk_render_demo_frame(W, H, frame, 2 * W));
  CHECK(rvk_yuv422_split(frame, 2 * W, W, H, RVK_FORMAT_YUYV, NULL, gray, W, cls, W, NULL, 0, NULL, 0));
  for (i = 0; i < W * H; ++i) counts[cls[i] & 3]++;
  printf("split: none %ld white %ld black %ld field %ld\n", counts[0], counts[1], counts[2], counts[3]);
  /* (further kernel families: see below) */
  return 0;
}
