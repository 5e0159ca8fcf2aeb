// Set-up's limits and notes on a scene (setup_limits.hpp): here, what a box fluid block loses to
// its cell-centred lattice.
#include "flotsam/run/setup_limits.hpp"

#include <gtest/gtest.h>

#include <string>

namespace flotsam {
namespace {

const Vec3 kDown(0.0, 0.0, -9.81);
const SourceLocation kBlock{"scene.yaml", 13, 5, "fluid_blocks.0"};

// A block of whole spacings loses nothing, and set-up says nothing.
TEST(BlockShortfall, WholeSpacingsGiveNoNote) {
  EXPECT_EQ(
      block_shortfall_note(Box{Vec3(0, 0, 0), Vec3(0.148, 0.14, 0.132)}, 0.004, 3, kDown, kBlock),
      "");
}

// The sinking cube's 131 mm of water at dx = 4 mm is 32.75 spacings: 32 rows, a surface 3 mm
// low; and its 150 mm side is 37.5 spacings: the water stops 2 mm short of the far wall.
TEST(BlockShortfall, APartCellIsNamedWithTheWaterItCosts) {
  const std::string note =
      block_shortfall_note(Box{Vec3(0, 0, 0), Vec3(0.15, 0.14, 0.131)}, 0.004, 3, kDown, kBlock);
  EXPECT_NE(note.find("scene.yaml:13:5"), std::string::npos) << note;
  EXPECT_NE(note.find("its height, 0.131 m, is 32.75 spacings"), std::string::npos) << note;
  EXPECT_NE(note.find("stands 0.003 m below the block's top at z = 0.131 m"), std::string::npos)
      << note;
  EXPECT_NE(note.find("its x side, 0.15 m, is 37.5 spacings"), std::string::npos) << note;
  EXPECT_NE(note.find("0.002 m short of its face at x = 0.15 m"), std::string::npos) << note;
  EXPECT_EQ(note.find("y side"), std::string::npos) << note;
}

// In 2D the y extent is not a side of the lattice.
TEST(BlockShortfall, TwoDimensionalBlocksIgnoreY) {
  EXPECT_EQ(
      block_shortfall_note(Box{Vec3(0, 0, 0), Vec3(0.2, 0.0013, 0.1)}, 0.005, 2, kDown, kBlock),
      "");
}

}  // namespace
}  // namespace flotsam
