#pragma once
// The ground station's fleet log: every fleet sample it receives, as protobuf FleetRecords
// (idl/convoy_log.proto), length-delimited in one file, headed by a LogHeader. Pure code over
// the core's fleet messages: no middleware.

#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "convoy/behaviours/params.h"
#include "convoy/fleet/messages.h"
#include "convoy/fleet/sanitize.h"
#include "convoy_log.pb.h"

namespace convoy::gs {

convoy::log::FleetRecord to_record(const fleet::FleetMessage& message, double received_sim_s);
/// The fleet message in a record; false for the header (or an empty record).
bool from_record(const convoy::log::FleetRecord& record, fleet::FleetMessage& out);

/// Appends records to a new file; flushes every `flush_every` records and on close.
class LogWriter {
 public:
  /// Creates (truncates) path and writes the header. Throws std::runtime_error naming the
  /// path when it cannot be opened.
  LogWriter(const std::string& path, const convoy::log::LogHeader& header);
  ~LogWriter();
  void write(const fleet::FleetMessage& message, double received_sim_s);
  void close();
  std::uint64_t records() const { return records_; }

 private:
  void write_record(const convoy::log::FleetRecord& record);
  std::string path_;
  std::ofstream out_;
  std::uint64_t records_ = 0;
};

struct LoggedMessage {
  double received_sim_s = 0.0;
  fleet::FleetMessage message;
};

struct FleetLog {
  convoy::log::LogHeader header;
  std::vector<LoggedMessage> messages;
  bool truncated = false;  ///< the file ended inside a record (a writer killed mid-write)
  /// Records dropped as a receiver drops such samples (fleet::sanitize, or a non-finite
  /// receive time): a log is a file, and files get corrupted or edited.
  fleet::RejectCounters rejected;
};

/// The policy a log header names: the typed field, else the text of an older log. Throws
/// std::runtime_error naming the value when it names no policy.
behaviours::Policy header_policy(const convoy::log::LogHeader& header);
void set_header_policy(convoy::log::LogHeader& header, behaviours::Policy policy);

/// Reads a whole log. A missing file, a file without a header or a corrupt record throws
/// std::runtime_error naming the file and the record number; a last record cut short is
/// dropped and flagged `truncated`; records a receiver would drop are dropped and counted.
FleetLog read_log(const std::string& path);
/// The same over the bytes of a log; errors name `source` as read_log's name the path.
FleetLog parse_log(const std::string& bytes, const std::string& source);

}  // namespace convoy::gs
