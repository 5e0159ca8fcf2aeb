// The water's first row round a body at set-up (body_setup.hpp, WaterClearance): it stands dx/2
// off faces on the lattice's cell planes, and from dx/2 to dx off faces that miss them or lie at
// an angle to them (set-up moves out to dx/2 what the count keeps nearer). The set-up note
// reports how much of it is uneven and warns, unless the scene settles, where that will jolt
// the body.
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "case_runner.hpp"
#include "flotsam/run/simulation.hpp"

namespace flotsam::testing_cases {
namespace {

struct ClearanceNote {
  long uneven = -1, first_row = -1;  // -1: no note for the body
  bool warns = false;     // it says the water will jolt the body
  bool settles = false;   // it says the water closes in while the body is held
};

// The 0.05 m square of rising-square-2d (dx = 0.005 m, 10 spacings across), its centre at
// `position`.
ClearanceNote square_note(const std::string& position, const std::string& settle = "0",
                          const std::string& degrees = "0") {
  const std::string turned = "{axis: [0, 1, 0], angle: " + degrees + "}";
  const Scene scene = load_scene(kSource / "tests" / "data" / "rising-square-2d.yaml",
                                 {{"bodies.0.position", position},
                                  {"time.settle", settle},
                                  {"bodies.0.orientation", turned}});
  const Simulation sim(scene);
  const std::regex starts("body 'square': ([0-9]+) of the ([0-9]+) fluid particles next to it");
  ClearanceNote out;
  for (const std::string& note : sim.model().setup_notes) {
    std::smatch m;
    if (!std::regex_search(note, m, starts)) continue;
    out.uneven = std::stol(m[1]);
    out.first_row = std::stol(m[2]);
    out.warns = note.find("jolts") != std::string::npos;
    out.settles = note.find("even out while it is held") != std::string::npos;
  }
  return out;
}

// Faces on cell planes (x = 0.275 and 0.325 m, z = 0.175 and 0.225 m): 40 particles at dx/2 in
// front of the faces and 4 at sqrt(2) dx/2 off the corners, all even.
TEST(WaterClearance, AlignedFacesHaveTheFirstRowHalfASpacingAway) {
  const ClearanceNote note = square_note("[0.3, 0.2]");
  EXPECT_EQ(note.first_row, 44);
  EXPECT_EQ(note.uneven, 0);
  EXPECT_FALSE(note.warns);
}

// Moved 0.4 dx in x and z: the first rows stand 0.9 dx from the left and bottom faces (20
// particles, uneven) and, moved out from 0.1 dx, dx/2 from the right and top ones (the square's
// 100 cells of water are the 100 particles inside); the note warns.
TEST(WaterClearance, FacesOffTheCellPlanesLeaveAnUnevenRowAndTheNoteWarns) {
  const ClearanceNote note = square_note("[0.302, 0.202]");
  EXPECT_GE(note.uneven, 20);
  EXPECT_LE(note.uneven, 24);
  EXPECT_TRUE(note.warns);
}

// At 15 deg to the lattice the first row stands anywhere from dx/2 to dx off the faces: about
// half of what stood from 0 to dx is moved out to dx/2, and of the rest, spread evenly, half is
// beyond 0.75 dx: a quarter of the row is uneven, and the note warns.
TEST(WaterClearance, FacesAtAnAngleLeaveAnUnevenRowAndTheNoteWarns) {
  const ClearanceNote note = square_note("[0.3, 0.2]", "0", "15");
  ASSERT_GT(note.first_row, 30);
  EXPECT_NEAR(static_cast<double>(note.uneven) / static_cast<double>(note.first_row), 0.25, 0.1);
  EXPECT_TRUE(note.warns);
}

// With time.settle the note says the row evens out while the body is held.
TEST(WaterClearance, ASceneThatSettlesIsToldTheRowEvensOutWhileHeld) {
  const ClearanceNote note = square_note("[0.302, 0.202]", "0.1");
  EXPECT_GE(note.uneven, 20);
  EXPECT_FALSE(note.warns);
  EXPECT_TRUE(note.settles);
}

}  // namespace
}  // namespace flotsam::testing_cases
