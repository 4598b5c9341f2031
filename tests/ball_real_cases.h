// The real-frame cases shared by the ball check and ball detection tests: per frame of
// ../shared/data/real the balls (README positions) and >= 20 hand-picked non-ball spots, and the
// table of B-Human's ball texture on B-Human's 2016 grid (generated once per test binary).
#ifndef RVK_TESTS_BALL_REAL_CASES_H
#define RVK_TESTS_BALL_REAL_CASES_H

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "rvk/rvk.h"
#include "tests/ball_table_reference.h"
#include "tests/support/frames.h"
#include "tests/support/isa.h"

namespace ball_real {

struct Spot {
  double x, y, r;
  const char* what;
  bool expect_found = true;  // balls only: the documented outcome with the defaults
};

struct FrameCase {
  const char* file;
  std::vector<Spot> balls;
  std::vector<Spot> spots;
};

inline const std::vector<FrameCase>& cases() {
  static const std::vector<FrameCase> c = {
      {"htwk_ChinaTest2015GAB03B_AnyBallTest3_00049806_U_640x480.yuyv",
       {{22, 217, 22, "ball at the left edge (its samples reach x = 6: inside)"}},
       {{120, 97, 10, "centre circle meets the halfway line"},
        {148, 106, 10, "rightmost point of the centre circle"},
        {60, 122, 8, "centre circle arc"},
        {20, 125, 8, "centre circle arc, left"},
        {220, 84, 8, "halfway line"},
        {40, 100, 8, "halfway line, left"},
        {270, 80, 8, "far end of the halfway line"},
        {80, 110, 15, "field between circle and line"},
        {300, 300, 20, "field"},
        {200, 200, 15, "field"},
        {400, 400, 30, "field, dark"},
        {500, 150, 12, "field"},
        {100, 300, 25, "field"},
        {80, 220, 20, "field right of the ball"},
        {600, 350, 30, "field"},
        {350, 130, 10, "field"},
        {320, 455, 15, "field, bottom"},
        {300, 60, 12, "arena railing"},
        {450, 40, 10, "arena boards"},
        {200, 20, 15, "spectators, dark"},
        {515, 8, 6, "blue object at the top"},
        {625, 222, 6, "white object at the right edge"}}},
      {"htwk_ChinaTest2015GAB03B_AnyBallTest3_00070111_U_640x480.yuyv",
       {{543, 295, 17, "ball at the right"}},
       {{364, 135, 8, "left goal post"},
        {470, 150, 8, "right goal post"},
        {420, 111, 8, "goal crossbar"},
        {367, 108, 8, "goal corner"},
        {472, 180, 8, "right post base"},
        {478, 215, 8, "centre circle meets the halfway line"},
        {520, 228, 8, "centre circle arc"},
        {620, 245, 8, "centre circle arc, right"},
        {400, 218, 8, "halfway line"},
        {100, 217, 8, "side line"},
        {150, 196, 10, "side line meets the halfway line"},
        {300, 350, 20, "field"},
        {100, 400, 25, "field"},
        {450, 260, 12, "field"},
        {600, 400, 25, "field"},
        {500, 300, 17, "field left of the ball"},
        {150, 45, 6, "hall light"},
        {580, 70, 6, "hall light"},
        {100, 110, 15, "spectators"},
        {300, 130, 12, "white wall behind the goal"},
        {250, 100, 10, "dark background"},
        {290, 70, 10, "person"}}},
      {"htwk_GO2018G5C_MrBurns_00312222_U_640x480.yuyv",
       {{285, 85, 16, "small ball at a robot's feet"}},
       {{452, 205, 12, "white field cross"},
        {200, 95, 15, "robot feet, left"},
        {230, 105, 12, "robot foot"},
        {240, 40, 15, "robot leg"},
        {210, 60, 20, "robot, left"},
        {590, 110, 25, "robot torso, right"},
        {580, 185, 20, "robot feet, right"},
        {575, 70, 15, "robot shoulder, right"},
        {500, 40, 15, "robot at the top right"},
        {440, 20, 12, "goal net"},
        {380, 107, 8, "field line"},
        {520, 128, 8, "field line, right"},
        {400, 70, 8, "field line, top"},
        {100, 40, 8, "field line, top left"},
        {305, 96, 10, "line next to the ball"},
        {300, 300, 30, "field"},
        {350, 330, 30, "field in shadow"},
        {100, 200, 20, "field"},
        {500, 420, 30, "field"},
        {150, 140, 15, "field"},
        {600, 280, 25, "field"},
        {320, 140, 15, "field below the ball"}}},
      {"naoth_OUTDOOR5-bottom_18795_640x480.yuyv",
       {{194.15, 117.9, 40.4, "ball, COCO box [152.9, 78.4, 82.5, 79.0]"}},
       {{80, 250, 30, "field"},
        {100, 60, 25, "field"},
        {200, 350, 25, "field"},
        {60, 420, 20, "field"},
        {240, 200, 20, "field"},
        {30, 150, 25, "field, left"},
        {140, 300, 40, "field"},
        {110, 120, 30, "field left of the ball"},
        {450, 300, 40, "robot body"},
        {500, 100, 40, "robot body"},
        {300, 230, 30, "robot body edge"},
        {290, 120, 20, "robot body edge, top"},
        {330, 40, 25, "robot body edge, top"},
        {420, 180, 30, "dark crease of the robot body"},
        {350, 370, 25, "crease, lower"},
        {560, 420, 40, "robot body"},
        {400, 400, 30, "robot body"},
        {600, 220, 30, "robot body, right"},
        {380, 250, 20, "robot body"},
        {520, 330, 60, "robot body, large candidate"},
        {170, 455, 15, "robot foot at the bottom"},
        {330, 470, 10, "robot at the bottom edge"}}},
      {"naoth_tests_4602_640x480.yuyv",
       {},
       {{200, 215, 25, "black toe cap, left foot"},
        {430, 200, 25, "black toe cap, right foot"},
        {160, 225, 30, "toe cap edge"},
        {120, 300, 40, "white foot, left"},
        {520, 300, 40, "white foot, right"},
        {230, 330, 30, "foot crease"},
        {610, 280, 15, "screw on the right foot"},
        {60, 220, 25, "left foot edge"},
        {480, 190, 20, "right foot top edge"},
        {290, 390, 15, "left foot tip"},
        {360, 380, 15, "right foot tip"},
        {400, 250, 25, "foot / grass boundary"},
        {150, 410, 15, "black shadow under the feet"},
        {300, 450, 20, "jersey"},
        {570, 430, 30, "black patch on the jersey"},
        {40, 60, 30, "other robot's foot, top left"},
        {540, 30, 20, "other robot's foot, top right"},
        {300, 120, 30, "grass"},
        {150, 120, 25, "grass"},
        {480, 120, 25, "grass"},
        {250, 60, 20, "grass"},
        {320, 280, 20, "grass between the feet"}}},
      {"runswift2019_Image1_640x480.yuyv",
       // Known miss with the defaults: this evenly lit, over-exposed JPEG ball has white at 255
       // and black pentagons at Y = 70...110, so the bonus (x2.5 at the equator) lifts the
       // black samples to 190...255 and step 4 rejects it (low contrast: mean_dark 168,
       // mean_bright 255 at the nominal candidate). Not tuned away (SPEC defaults).
       {{348, 230, 58, "close ball", false}},
       {{565, 200, 20, "thick white line"},
        {535, 300, 20, "thick white line"},
        {520, 350, 25, "line edge"},
        {600, 100, 15, "line edge, top"},
        {625, 70, 10, "white at the top right"},
        {470, 410, 30, "line-end blob"},
        {380, 465, 12, "foot / jersey at the bottom"},
        {500, 470, 8, "jersey at the bottom"},
        {600, 455, 15, "white at the bottom right"},
        {150, 150, 50, "field"},
        {150, 350, 50, "field"},
        {400, 100, 40, "field"},
        {250, 400, 40, "field"},
        {450, 300, 30, "field between ball and line"},
        {620, 300, 20, "field right of the line"},
        {300, 30, 20, "field, top"},
        {230, 230, 58, "field left of the ball"},
        {100, 450, 20, "field"},
        {40, 40, 30, "field, top left"},
        {480, 180, 25, "field"},
        {60, 250, 40, "field, left"},
        {200, 60, 30, "field, top"}}},
      {"htwk_benchmark_image_640x480.yuyv",
       {},
       {{338, 410, 12, "T junction of two lines"},
        {340, 330, 10, "vertical line"},
        {335, 450, 12, "vertical line, near"},
        {150, 408, 10, "horizontal line"},
        {343, 275, 8, "far end of the line"},
        {150, 230, 10, "goal post"},
        {140, 195, 8, "goal crossbar corner"},
        {80, 230, 15, "goal net"},
        {290, 240, 15, "sponsor board"},
        {540, 280, 30, "sponsor board, right"},
        {460, 260, 12, "board edge"},
        {625, 305, 13, "black round logo on a white board"},
        {230, 65, 8, "ceiling light"},
        {80, 65, 8, "ceiling light"},
        {190, 180, 15, "person in red"},
        {380, 210, 20, "spectators"},
        {520, 110, 20, "screen"},
        {385, 140, 12, "green sign"},
        {150, 330, 25, "field"},
        {500, 420, 30, "field"},
        {100, 450, 15, "field"},
        {250, 300, 20, "field"}}},
      {"dnt_4VGA_000001_1280x960.yuyv",
       {},
       {{645, 617, 20, "penalty cross"},
        {645, 617, 35, "penalty cross, larger candidate"},
        {140, 390, 15, "goal-area corner, left"},
        {1150, 400, 15, "goal-area corner, right"},
        {640, 397, 12, "goal-area line"},
        {190, 370, 12, "goal-area side line"},
        {640, 352, 10, "goal line"},
        {380, 350, 20, "left post base on the goal line"},
        {900, 345, 20, "right post base"},
        {375, 200, 20, "yellow post"},
        {640, 45, 15, "yellow crossbar"},
        {810, 110, 25, "black chair mesh"},
        {220, 250, 30, "backpack"},
        {720, 200, 35, "black jacket"},
        {60, 150, 30, "shelf"},
        {500, 60, 20, "monitor"},
        {700, 280, 15, "white floor"},
        {1000, 290, 15, "floor with cables"},
        {1200, 330, 20, "cables"},
        {300, 700, 50, "field"},
        {900, 800, 60, "field"},
        {640, 500, 40, "field"}}},
      {"dnt_straightwalk_000005_320x240.yuyv",
       {},
       {{155, 176, 8, "penalty cross"},
        {155, 176, 12, "penalty cross, larger candidate"},
        {160, 107, 5, "centre mark"},
        {80, 107, 6, "centre circle meets the halfway line, left"},
        {240, 108, 6, "centre circle meets the halfway line, right"},
        {160, 130, 6, "centre circle, bottom"},
        {160, 94, 6, "centre circle, top"},
        {20, 107, 5, "halfway line"},
        {300, 110, 5, "halfway line, right"},
        {160, 87, 4, "far penalty mark"},
        {100, 75, 5, "goal-area line"},
        {30, 80, 5, "touch line"},
        {122, 50, 5, "yellow post, left"},
        {200, 50, 5, "yellow post, right"},
        {160, 28, 5, "yellow crossbar"},
        {160, 22, 10, "person in red"},
        {260, 40, 12, "printer"},
        {60, 40, 12, "desks, dark"},
        {80, 200, 20, "field"},
        {250, 190, 20, "field"},
        {160, 150, 8, "field"},
        {40, 150, 15, "field"}}},
      {"berlinunited_green-src_640x480.yuyv",
       {},
       {{420, 100, 20, "goal post"},
        {425, 160, 15, "goal post base on the line"},
        {350, 125, 12, "line crossing"},
        {500, 200, 10, "diagonal line"},
        {580, 255, 10, "diagonal line, right"},
        {205, 45, 10, "goal-area corner"},
        {100, 50, 8, "line, top"},
        {190, 190, 25, "robot arm"},
        {300, 300, 25, "dark robot joint"},
        {220, 240, 20, "robot knee"},
        {420, 380, 25, "robot leg"},
        {520, 430, 25, "robot foot"},
        {120, 240, 20, "robot hand"},
        {270, 380, 25, "robot"},
        {380, 380, 15, "dark joint"},
        {475, 375, 12, "white stripes on the robot"},
        {60, 350, 30, "field"},
        {560, 150, 30, "field"},
        {300, 200, 20, "field"},
        {100, 130, 20, "field"},
        {40, 90, 20, "legs at the top left, dark"},
        {540, 40, 20, "dark background"}}},
  };
  return c;
}

inline const rvk_ball_table* texture_table() {
  static rvk_ball_table* table = [] {
    rvk_ball_table* t = nullptr;
    ball_ref::Texture tex;
    const std::string path = rvk_test::shared_dir() + "/data/real/texture/bhuman_textures-ball.png";
    if (!ball_ref::load_png_red(path, &tex)) return t;
    EXPECT_EQ(rvk_ball_table_create(&t), RVK_OK);
    rvk_ball_texture texture{sizeof(rvk_ball_texture), tex.w, tex.h, 0, tex.gray.data(), tex.w};
    const char* env = std::getenv("RVK_BALL_CHECK_FULL_TABLE");
    const bool full = env && env[0] == '1';
    rvk_ball_grid grid;
    grid.struct_size = sizeof grid;
    EXPECT_EQ(
        rvk_ball_grid_preset(full ? RVK_BALL_GRID_FULL_1DEG : RVK_BALL_GRID_BHUMAN2016, &grid),
        RVK_OK);
    EXPECT_EQ(
        rvk_ball_table_generate(t, &texture, &grid, rvk_test::test_threads(2), nullptr, nullptr),
        RVK_OK);
    uint32_t count = 0;
    EXPECT_EQ(rvk_ball_table_count(t, &count), RVK_OK);
    EXPECT_EQ(count, full ? 4604u : 9608u);
    std::printf("[ball check] table: B-Human texture, %s grid, %u patterns\n",
                full ? "full 1-degree" : "2016 (-60...60 step 2, blur)", count);
    return t;
  }();
  return table;
}

}  // namespace ball_real

#endif  // RVK_TESTS_BALL_REAL_CASES_H
