// Reads back the motion records of a vcrf G-code program, for the tests: every G0/G1 line with its
// modal axis words filled in from the lines before.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "vcrf/post/kinematics.h"

namespace vcrf::test {

struct GcodeMotion {
  int g = 0;  ///< 0 or 1
  MachineAxes axes;
  double feed = 0;  ///< modal F (with G93: 1 / minutes of this block)
  bool inverse_time = false;  ///< G93 in force
};

inline std::vector<GcodeMotion> read_gcode_motions(const std::string& program) {
  std::vector<GcodeMotion> out;
  GcodeMotion state;
  std::istringstream lines(program);
  std::string line;
  while (std::getline(lines, line)) {
    if (line == "G93") state.inverse_time = true;
    if (line == "G94") state.inverse_time = false;
    if (line.rfind("G0 ", 0) != 0 && line.rfind("G1 ", 0) != 0) continue;
    std::istringstream words(line);
    std::string w;
    while (words >> w) {
      const double v = std::stod(w.substr(1));
      switch (w[0]) {
        case 'G': state.g = static_cast<int>(v); break;
        case 'X': state.axes.x = v; break;
        case 'Y': state.axes.y = v; break;
        case 'Z': state.axes.z = v; break;
        case 'A':
        case 'B': state.axes.tilt_deg = v; break;
        case 'C': state.axes.c_deg = v; break;
        case 'F': state.feed = v; break;
        default: break;
      }
    }
    out.push_back(state);
  }
  return out;
}

/// The G1 records only: with no rapid feed in the machine file, the feed moves.
inline std::vector<GcodeMotion> cutting_motions(const std::string& program) {
  std::vector<GcodeMotion> cuts;
  for (const GcodeMotion& m : read_gcode_motions(program))
    if (m.g == 1) cuts.push_back(m);
  return cuts;
}

}  // namespace vcrf::test
