#include "vfo/estimation/skid_map_file.hpp"
#include "vfo/util/fnv1a.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>

namespace vfo {

namespace {

// A name beside `path` no other writer uses: .<name>.tmp-<pid>-<n>.
std::string temporary_beside(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  const std::size_t name = path.rfind('/') + 1;  // 0 for a bare name (npos + 1)
  return path.substr(0, name) + "." + path.substr(name) + ".tmp-" + std::to_string(static_cast<long>(::getpid())) +
         "-" + std::to_string(counter.fetch_add(1));
}

std::string errno_text() { return std::strerror(errno); }

// The folder holding `path` ("." for a bare name, "/" at the root).
std::string folder_of(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

// Empty when `written` holds exactly `memory` (grid, every corner's W and S/W bit for bit).
std::string differs(const SkidMemory& memory, const SkidMemory& written) {
  if (written.cells() != memory.cells() || written.heading_bins() != memory.heading_bins() ||
      written.centre_x() != memory.centre_x() || written.centre_y() != memory.centre_y() ||
      written.cell_size() != memory.cell_size()) {
    return "its grid reads back different";
  }
  for (int ih = 0; ih < memory.heading_bins(); ++ih) {
    for (int iy = 0; iy < memory.cells(); ++iy) {
      for (int ix = 0; ix < memory.cells(); ++ix) {
        if (written.weight(ix, iy, ih) != memory.weight(ix, iy, ih) ||
            written.mean(ix, iy, ih) != memory.mean(ix, iy, ih)) {
          return "corner (" + std::to_string(ix) + ", " + std::to_string(iy) + ", " + std::to_string(ih) +
                 ") reads back different (cut short?)";
        }
      }
    }
  }
  return {};
}

// Writes, syncs and checks the temporary; the cause of a failure, else empty.
std::string write_checked(const SkidMemory& memory, const std::string& tmp) {
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) return "cannot create the temporary '" + tmp + "': " + errno_text();
  ::close(fd);
  try {
    memory.save(tmp);
  } catch (const std::exception& e) {
    return e.what();
  }
  const int rd = ::open(tmp.c_str(), O_RDONLY | O_CLOEXEC);
  if (rd < 0) return "cannot reopen the temporary '" + tmp + "': " + errno_text();
  const bool synced = ::fsync(rd) == 0;
  const std::string sync_error = synced ? std::string() : errno_text();
  ::close(rd);
  if (!synced) return "fsync of '" + tmp + "' failed: " + sync_error;
  LearningParams params = memory.params();
  params.map_file.clear();
  params.extent = params.cell_size;  // the smallest grid: load() replaces it
  params.heading_bins = 1;
  try {
    SkidMemory written(params, 0.0, 0.0);
    written.load(tmp);
    return differs(memory, written);
  } catch (const std::exception& e) {
    return std::string("the written file does not read back: ") + e.what();
  }
}

}  // namespace

std::string map_path_problem(const std::string& path) {
  if (path.empty()) return "no file name";
  const std::string folder = folder_of(path);
  struct stat st {};
  if (::stat(folder.c_str(), &st) != 0) return "its folder '" + folder + "' does not exist";
  if (!S_ISDIR(st.st_mode)) return "'" + folder + "' is not a folder";
  if (::access(folder.c_str(), W_OK | X_OK) != 0) return "its folder '" + folder + "' is not writable";
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) return "'" + path + "' is a folder";
  return {};
}

MapSaveResult save_map_atomically(const SkidMemory& memory, const std::string& path) noexcept {
  MapSaveResult result;
  try {
    if (path.empty()) {
      result.error = "cannot write the skid map: no file name";
      return result;
    }
    const std::string tmp = temporary_beside(path);
    std::string cause = write_checked(memory, tmp);
    if (cause.empty() && std::rename(tmp.c_str(), path.c_str()) != 0) {
      cause = "cannot rename '" + tmp + "' to it: " + errno_text();
    }
    if (!cause.empty()) {
      std::remove(tmp.c_str());
      result.error = "cannot write the skid map '" + path + "' (the previous file is kept): " + cause;
      return result;
    }
    // The rename itself reaches the disk with the folder (best effort: some file systems refuse).
    const int dir = ::open(folder_of(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
      ::fsync(dir);
      ::close(dir);
    }
    result.ok = true;
  } catch (const std::exception& e) {  // only std::bad_alloc can get here
    result.ok = false;
    result.error = std::string("cannot write the skid map: ") + e.what();
  }
  return result;
}

std::int64_t memory_hash(const SkidMemory& memory) noexcept {
  Fnv1a64 h;
  bool any = false;
  for (int ih = 0; ih < memory.heading_bins(); ++ih) {
    for (int iy = 0; iy < memory.cells(); ++iy) {
      for (int ix = 0; ix < memory.cells(); ++ix) {
        const double w = memory.weight(ix, iy, ih);
        if (!(w > 0.0)) continue;
        const Eigen::Vector2d m = memory.mean(ix, iy, ih);
        const int index[3] = {ix, iy, ih};
        const double values[3] = {w, m[0], m[1]};
        h.add(index, sizeof index);
        h.add(values, sizeof values);
        any = true;
      }
    }
  }
  if (!any) return 0;
  const double grid[3] = {memory.centre_x(), memory.centre_y(), memory.cell_size()};
  const int sizes[2] = {memory.cells(), memory.heading_bins()};
  h.add(grid, sizeof grid);
  h.add(sizes, sizeof sizes);
  return static_cast<std::int64_t>(h.value());
}

}  // namespace vfo
