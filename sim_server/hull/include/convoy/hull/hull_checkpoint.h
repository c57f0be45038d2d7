#pragma once
// What a sim server needs to carry on after it is killed and restarted: every hull's state and
// command and the step count (the environment is replayed from its seed, HullFleet::restore).
// Written after every control step, so a restarted server resumes at the last time it
// published and the agents' clock never goes back.
//
// On disk: magic, version, hull count, the fleet's fingerprint (which mission it belongs to),
// step counts, the separation so far, per hull 8 + 2 doubles, then an FNV-1a checksum of all that,
// in this machine's byte order (a checkpoint is read where it was written). A torn, altered or
// foreign file is refused with a message naming the file and what is wrong, never half-used.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "convoy/hull/heron_hull.h"

namespace convoy::hull {

class HullFleet;

struct HullCheckpoint {
  std::uint64_t fingerprint = 0;   ///< of the fleet it was taken from (checkpoint_fingerprint)
  std::uint64_t steps = 0;         ///< physics steps since t = 0
  std::uint64_t control_step = 0;  ///< the sim server's control period count
  /// The run's closest approach of two hulls and collisions so far (what the server watches),
  /// so a resumed server reports the whole run.
  double min_separation_m = 0.0;
  std::uint64_t collisions = 0;
  std::vector<HullState> states;
  std::vector<ThrusterCommand> commands;
};

/// The checkpoint of `fleet` now.
HullCheckpoint take_checkpoint(const HullFleet& fleet, std::uint64_t fingerprint,
                               std::uint64_t control_step);

/// A fingerprint of what makes two runs the same world: hull names and start poses, the
/// environment's seed and parameters, the physics step. `description` is the caller's text of
/// those (the same text gives the same fingerprint).
std::uint64_t checkpoint_fingerprint(std::string_view description);

std::string encode_checkpoint(const HullCheckpoint& checkpoint);

/// Parses `bytes` read from `source` (named in errors). Throws std::runtime_error naming the
/// source and the fault: too short, not a checkpoint, other version, checksum mismatch (torn or
/// altered), a fingerprint other than `fingerprint` (another mission), a hull count other than
/// `hulls`, or a state that is not finite.
HullCheckpoint decode_checkpoint(std::string_view bytes, const std::string& source,
                                 std::uint64_t fingerprint, std::size_t hulls);

/// The checkpoint file a sim server keeps: each write() replaces the contents in one
/// pwrite (the size is fixed for a fleet), so a killed process leaves the last whole one.
class CheckpointFile {
 public:
  /// Opens (creating) `path` for writing; throws std::runtime_error naming it on failure.
  explicit CheckpointFile(const std::string& path);
  ~CheckpointFile();
  CheckpointFile(const CheckpointFile&) = delete;
  CheckpointFile& operator=(const CheckpointFile&) = delete;

  /// Replaces the file's contents; false (and counted) if the write failed.
  bool write(const HullCheckpoint& checkpoint);
  std::uint64_t write_failures() const { return write_failures_; }

  /// The contents of `path`, or none if it does not exist (throws if it cannot be read).
  static std::optional<std::string> read(const std::string& path);

 private:
  std::string path_;
  int fd_ = -1;
  bool truncated_ = false;
  std::uint64_t write_failures_ = 0;
};

}  // namespace convoy::hull
