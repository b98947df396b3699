// The skid map as the shells keep it (skid_map_file.hpp): an atomic, checked write that leaves the
// previous file on any failure (a missing folder, a full disk mid-write), and the content hash.

#include <gtest/gtest.h>

#include <dirent.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "vfo/estimation/skid_map_file.hpp"
#include "vfo/estimation/skid_memory.hpp"

namespace vfo {
namespace {

// A memory of 1 m × 1 m that learned along a line, `laps` times, the last pass still under way.
SkidMemory learned(int laps, double value = 0.02) {
  LearningParams small;
  small.enabled = true;
  small.extent = 1.0;
  SkidMemory m(small, 0.0, 0.0);
  double odometer = 0.0;
  for (int lap = 0; lap < laps; ++lap) {
    for (int k = 0; k < 60; ++k) {
      m.update(Eigen::Vector3d(0.01 * k, -0.3 + 0.01 * k, 0.1), Eigen::Vector2d(value * k, -0.01), 0.01,
               odometer += 0.01);
    }
    odometer += 1.0;
  }
  return m;
}

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh empty folder under the test temp dir.
std::string folder(const std::string& name) {
  const std::string dir = ::testing::TempDir() + name;
  std::remove((dir + "/map.txt").c_str());
  ::rmdir(dir.c_str());
  ::mkdir(dir.c_str(), 0755);
  return dir;
}

std::vector<std::string> entries(const std::string& dir) {
  std::vector<std::string> names;
  if (DIR* d = ::opendir(dir.c_str())) {
    while (const dirent* e = ::readdir(d)) {
      const std::string n = e->d_name;
      if (n != "." && n != "..") names.push_back(n);
    }
    ::closedir(d);
  }
  return names;
}

TEST(SkidMapFile, WritesWhatSaveWritesAndLeavesNoTemporary) {
  const SkidMemory m = learned(2);
  const std::string dir = folder("skid_map_ok");
  const std::string path = dir + "/map.txt";
  const MapSaveResult r = save_map_atomically(m, path);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.error, "");
  const std::string reference = ::testing::TempDir() + "skid_map_reference.txt";
  m.save(reference);
  EXPECT_EQ(read(path), read(reference));
  EXPECT_GT(read(path).size(), 1000u);  // the learned corners are in it, not only the header
  EXPECT_EQ(entries(dir), std::vector<std::string>{"map.txt"});
  // And over an existing file: replaced by the new map.
  const SkidMemory more = learned(3, 0.03);
  ASSERT_TRUE(save_map_atomically(more, path).ok);
  more.save(reference);
  EXPECT_EQ(read(path), read(reference));
  EXPECT_EQ(entries(dir), std::vector<std::string>{"map.txt"});
  std::remove(reference.c_str());
}

TEST(SkidMapFile, AFailedWriteNamesTheFileAndKeepsThePreviousOne) {
  const SkidMemory m = learned(2);
  const std::string missing = ::testing::TempDir() + "no_such_folder_for_maps/map.txt";
  MapSaveResult r = save_map_atomically(m, missing);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("cannot write the skid map '" + missing + "' (the previous file is kept)"),
            std::string::npos) << r.error;
  EXPECT_EQ(r.error.find('\n'), std::string::npos);  // one line
  EXPECT_NE(map_path_problem(missing).find("does not exist"), std::string::npos);

  // The target a non-empty folder: the rename fails, the temporary is removed, the folder stays.
  const std::string dir = folder("skid_map_target_is_folder");
  const std::string target = dir + "/map.txt";
  ::mkdir(target.c_str(), 0755);
  std::ofstream(target + "/keep") << "x";
  r = save_map_atomically(m, target);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("cannot rename"), std::string::npos) << r.error;
  EXPECT_EQ(entries(dir), std::vector<std::string>{"map.txt"});
  EXPECT_EQ(read(target + "/keep"), "x");
  EXPECT_NE(map_path_problem(target).find("is a folder"), std::string::npos);
  std::remove((target + "/keep").c_str());
  ::rmdir(target.c_str());
  EXPECT_EQ(map_path_problem(target), "");
}

// A full disk mid-write, as a file-size limit (RLIMIT_FSIZE: writes past it fail with EFBIG):
// the map is cut short in the temporary, the check catches it, the previous map is untouched.
TEST(SkidMapFile, ADiskFullMidWriteKeepsThePreviousMap) {
  const std::string dir = folder("skid_map_disk_full");
  const std::string path = dir + "/map.txt";
  ASSERT_TRUE(save_map_atomically(learned(1), path).ok);
  const std::string before = read(path);
  const SkidMemory bigger = learned(3, 0.05);
  std::string full_text;
  {
    const std::string reference = ::testing::TempDir() + "skid_map_bigger.txt";
    bigger.save(reference);
    full_text = read(reference);
    std::remove(reference.c_str());
  }
  ASSERT_NE(full_text, before);
  // Less than the new map, whatever the stream's buffer: some of the write fails.
  const rlim_t limit = static_cast<rlim_t>(full_text.size() / 2);
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = limit;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const MapSaveResult r = save_map_atomically(bigger, path);
  ::setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("the previous file is kept"), std::string::npos) << r.error;
  EXPECT_EQ(read(path), before);
  EXPECT_EQ(entries(dir), std::vector<std::string>{"map.txt"});
  // With room again the same call succeeds.
  ASSERT_TRUE(save_map_atomically(bigger, path).ok);
  EXPECT_EQ(read(path), full_text);
}

TEST(SkidMapFile, HashIsTheContentsAndSurvivesTheFile) {
  const SkidMemory m = learned(2);
  const std::string path = ::testing::TempDir() + "skid_map_hash.txt";
  ASSERT_TRUE(save_map_atomically(m, path).ok);
  LearningParams p = m.params();
  p.map_file = path;
  const SkidMemory loaded(p, 0.0, 0.0);
  EXPECT_NE(memory_hash(m), 0);
  EXPECT_EQ(memory_hash(loaded), memory_hash(m));
  EXPECT_NE(memory_hash(learned(2, 0.021)), memory_hash(m));  // another value
  EXPECT_NE(memory_hash(learned(3)), memory_hash(m));         // another weight
  EXPECT_EQ(memory_hash(learned(0)), 0);                      // nothing learned
  std::remove(path.c_str());
}

}  // namespace
}  // namespace vfo
