/* A plain C99 consumer of an installed rvk, built with pkg-config:
 *   cc -std=c99 main.c $(pkg-config --cflags --libs rvk) -o c_consumer
 * Renders the built-in frame and runs every kernel family on it, printing one line each. */
#include <rvk/rvk.h>
#include <stdio.h>
#include <stdlib.h>

#define CHECK(call)                                                      \
  do {                                                                   \
    int32_t st_ = (call);                                                \
    if (st_ != RVK_OK) {                                                 \
      fprintf(stderr, "%s failed: %s\n", #call, rvk_status_string(st_)); \
      return 1;                                                          \
    }                                                                    \
  } while (0)

int main(void) {
  enum { W = 320, H = 240 };
  static uint8_t frame[W * H * 2], gray[W * H], cls[W * H], grad[W * H * 2], hcl[W * H];
  static uint32_t hist[256];
  rvk_otsu_result otsu;
  rvk_ball_table* table = NULL;
  rvk_ball_grid grid;
  rvk_ball_candidate cand;
  rvk_ball_check_result check;
  rvk_rect roi;
  int64_t table_bytes = 0;
  uint8_t* hcl_table;
  uint32_t patterns = 0;
  long counts[4] = {0, 0, 0, 0};
  int i;
  if (rvk_abi_version() != RVK_ABI_VERSION) {
    fprintf(stderr, "ABI mismatch: header %d, library %d\n", RVK_ABI_VERSION,
            (int)rvk_abi_version());
    return 1;
  }
  printf("rvk %s, split uses %s\n", rvk_version_string(),
         rvk_isa_name(rvk_selected_isa(RVK_KERNEL_SPLIT)));
  CHECK(rvk_render_demo_frame(W, H, frame, 2 * W));
  CHECK(rvk_yuv422_split(frame, 2 * W, W, H, RVK_FORMAT_YUYV, NULL, gray, W, cls, W, NULL, 0, NULL,
                         0));
  for (i = 0; i < W * H; ++i) counts[cls[i] & 3]++;
  printf("split: none %ld white %ld black %ld field %ld\n", counts[0], counts[1], counts[2],
         counts[3]);

  /* HCL: a 6/6/6-bit table with the default classes, applied to the frame. */
  CHECK(rvk_hcl_table_size(6, 6, 6, &table_bytes));
  hcl_table = (uint8_t*)malloc((size_t)table_bytes);
  if (!hcl_table) return 1;
  CHECK(rvk_hcl_table_build(NULL, 6, 6, 6, 0, hcl_table, table_bytes));
  CHECK(
      rvk_hcl_apply(frame, 2 * W, W, H, RVK_FORMAT_YUYV, hcl_table, table_bytes, 6, 6, 6, hcl, W));
  printf("hcl: class of the centre pixel %d\n", hcl[(H / 2) * W + W / 2]);
  free(hcl_table);

  /* CNS of the whole frame and of one region. */
  CHECK(rvk_cns(gray, W, W, H, NULL, grad, 2 * W));
  roi.x = 100;
  roi.y = 80;
  roi.width = 64;
  roi.height = 64;
  CHECK(rvk_cns_rois(gray, W, W, H, NULL, &roi, 1, grad, 2 * W));
  printf("cns: (gx, gy) at the centre (%d, %d)\n", grad[(H / 2) * 2 * W + W] - 128,
         grad[(H / 2) * 2 * W + W + 1] - 128);

  /* Histogram and Otsu. */
  CHECK(rvk_histogram(gray, W, W, H, NULL, hist));
  otsu.struct_size = sizeof otsu;
  CHECK(rvk_otsu_plane(gray, W, W, H, NULL, &otsu));
  printf("otsu: found %d, threshold %d, means %.1f / %.1f\n", (int)otsu.found, (int)otsu.threshold,
         otsu.mean_dark, otsu.mean_bright);

  /* Ball table (procedural ball, B-Human's 2016 grid) and a check of one candidate. */
  CHECK(rvk_ball_table_create(&table));
  grid.struct_size = sizeof grid;
  CHECK(rvk_ball_grid_preset(RVK_BALL_GRID_BHUMAN2016, &grid));
  CHECK(rvk_ball_table_generate(table, NULL, &grid, 0, NULL, NULL));
  CHECK(rvk_ball_table_count(table, &patterns));
  cand.cx = 130.0 * W / 640 - 0.5;
  cand.cy = 420.0 * H / 480 - 0.5;
  cand.radius = 40.0 * H / 480;
  check.struct_size = sizeof check;
  CHECK(rvk_ball_check(gray, W, W, H, table, &cand, NULL, &check));
  printf("ball: table of %u patterns; candidate verdict %d, pattern 0x%05x\n", (unsigned)patterns,
         (int)check.verdict, (unsigned)check.pattern);
  rvk_ball_table_destroy(table);
  return 0;
}
