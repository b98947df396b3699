#pragma once
/// @file
/// The skid memory's map file as the shells keep it (`[learning] save_file`): written atomically
/// and checked, so that a crash or a full disk mid-write never leaves half a map where the robot's
/// map was, and a hash of a memory's content that says whether two memories hold the same map.
/// File I/O: for the shells (vfo-station's driver, the simulation's end of run), never per step.

#include <cstdint>
#include <string>

#include "vfo/estimation/skid_memory.hpp"

namespace vfo {

/// What save_map_atomically() did.
struct MapSaveResult {
  bool ok = false;
  std::string error;  ///< one line naming the file and the cause (empty when ok)
};

/// Writes `memory`'s map (SkidMemory::save's format) to `path` atomically: into a new temporary
/// file beside it (same folder: the rename cannot cross file systems), flushed to disk (fsync),
/// read back and compared with the memory corner by corner (a write cut short by a full disk is
/// caught even where the stream did not report it), then renamed over `path`. On any failure the
/// temporary is removed and `path` is left as it was (the previous map, or no file). The file gets
/// the mode 0666 less the umask, like any file the program creates. Never throws.
MapSaveResult save_map_atomically(const SkidMemory& memory, const std::string& path) noexcept;

/// Why a map cannot be saved at `path`, checked before a run so that an hour of learning is not
/// lost to a typo: its folder missing, not a folder or not writable, or `path` a folder. Empty: it
/// can (a full disk shows only when writing).
std::string map_path_problem(const std::string& path);

/// FNV-1a 64 of a memory's content: its grid and, for every corner of weight W > 0, its index, W
/// and value S/W (bit patterns; the pass under way counted as SkidMemory::save writes it). Equal
/// for a memory and the memory loaded from its saved map; 0 for a memory that holds nothing.
std::int64_t memory_hash(const SkidMemory& memory) noexcept;

}  // namespace vfo
