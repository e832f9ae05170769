#include "trackers/tracks.h"

#include <sstream>

#include <gtest/gtest.h>

namespace footfall {
namespace {

TEST(WriteTracksCsvTest, InterpolatesAtEvaluationFramesWithinEachTrack) {
  std::vector<Track> tracks(2);
  tracks[0].id = 7;
  tracks[0].samples = {{0.05, {0.0, 0.0}}, {0.25, {2.0, 0.0}}};
  tracks[1].id = 3;
  tracks[1].samples = {{0.2, {5.0, 5.0}}};
  std::ostringstream out;
  WriteTracksCsv(out, tracks, 10.0, 1.0);
  EXPECT_EQ(out.str(),
            "frame,t_s,id,x_m,y_m,vx_mps,vy_mps\n"
            "1,0.100000,7,0.5000,0.0000,10.0000,0.0000\n"
            "2,0.200000,3,5.0000,5.0000,0.0000,0.0000\n"
            "2,0.200000,7,1.5000,0.0000,10.0000,0.0000\n");
}

TEST(WriteTracksCsvTest, StopsAtTheRunDuration) {
  std::vector<Track> tracks(1);
  tracks[0].id = 1;
  tracks[0].samples = {{0.0, {0.0, 0.0}}, {10.0, {10.0, 0.0}}};
  std::ostringstream out;
  WriteTracksCsv(out, tracks, 1.0, 2.0);
  EXPECT_EQ(out.str(),
            "frame,t_s,id,x_m,y_m,vx_mps,vy_mps\n"
            "0,0.000000,1,0.0000,0.0000,1.0000,0.0000\n"
            "1,1.000000,1,1.0000,0.0000,1.0000,0.0000\n"
            "2,2.000000,1,2.0000,0.0000,1.0000,0.0000\n");
}

}  // namespace
}  // namespace footfall
