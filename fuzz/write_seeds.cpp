// Writes the seed corpus of the fuzz targets (fuzz/corpus/<target>/) from the vfo_lcm C++ types
// and the station fuzzer's framing (station_fuzzer.cpp): a clean circle run, START/STOP and
// COMPENSATION commands in it, a dropped frame and a utime jump. Run once; the files are committed.
// It also writes the station's regression inputs (fuzz/regressions/station/), the frames that
// crashed or poisoned the station before its frame guard.
//   write_seeds <dir of fuzz/corpus/station> <dir of fuzz/regressions/station>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "lcm_fixtures.hpp"
#include "vfo_lcm/station_command_t.hpp"
#include "vfo_lcm/vision_pose_t.hpp"

namespace {

using vfo::test::circle_frame;

template <typename T>
void append(std::vector<std::uint8_t>& out, const T& message, int kind, int step_ms) {
  const std::vector<std::uint8_t> bytes = vfo::test::encode(message);
  out.push_back(static_cast<std::uint8_t>(kind | (step_ms << 2)));
  out.push_back(static_cast<std::uint8_t>(bytes.size()));
  out.insert(out.end(), bytes.begin(), bytes.end());
}

vfo_lcm::station_command_t command(std::int8_t c) {
  vfo_lcm::station_command_t m{};
  m.utime = vfo::test::kBaseUtime;
  m.command = c;
  return m;
}

void write(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                              static_cast<std::streamsize>(bytes.size()));
  std::printf("%s (%zu bytes)\n", path.c_str(), bytes.size());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: write_seeds <corpus dir> <regressions dir>\n");
    return 2;
  }
  const std::string dir = argv[1];
  std::vector<std::uint8_t> run, commands, faults;
  for (int k = 0; k < 32; ++k) append(run, circle_frame(k), 0, 16);
  for (int k = 0; k < 16; ++k) {
    if (k == 4) append(commands, command(vfo_lcm::station_command_t::STOP), 1, 1);
    if (k == 8) append(commands, command(vfo_lcm::station_command_t::START), 1, 1);
    if (k == 10) append(commands, command(vfo_lcm::station_command_t::COMPENSATION_OFF), 1, 1);
    if (k == 12) append(commands, command(vfo_lcm::station_command_t::COMPENSATION_ON), 1, 1);
    append(commands, circle_frame(k), 0, 16);
  }
  for (int k = 0; k < 16; ++k) {
    vfo_lcm::vision_pose_t f = circle_frame(k, k != 5);
    if (k == 9) f.utime += 3600LL * 1000000;  // a far-future frame
    append(faults, f, 0, k == 12 ? 63 : 16);
  }
  write(dir + "/circle_run", run);
  write(dir + "/commands", commands);
  write(dir + "/dropped_and_future", faults);

  const std::string reg = argv[2];
  // First frame θ = 0, x = −8.19e306: the error and the law overflowed to Inf/NaN.
  std::vector<std::uint8_t> huge;
  vfo_lcm::vision_pose_t f0 = circle_frame(0);
  f0.theta = 0.0;
  f0.x = -8.19e306;
  append(huge, f0, 0, 16);
  for (int k = 1; k < 8; ++k) append(huge, circle_frame(k), 0, 16);
  write(reg + "/first_frame_huge_x", huge);
  // A far-future utime after a good start: it must not lock the station out.
  std::vector<std::uint8_t> future;
  for (int k = 0; k < 8; ++k) append(future, circle_frame(k), 0, 16);
  vfo_lcm::vision_pose_t ff = circle_frame(8);
  ff.utime = INT64_MAX - 1;
  append(future, ff, 0, 16);
  for (int k = 9; k < 24; ++k) append(future, circle_frame(k), 0, 16);
  write(reg + "/far_future_utime", future);
  return 0;
}
