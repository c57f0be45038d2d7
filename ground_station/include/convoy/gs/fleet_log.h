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

/// How a LogWriter opens its file.
enum class LogMode {
  kCreate,  ///< a new log: the file is created or truncated, the header written
  kAppend,  ///< go on with the log there (a restarted ground station); new if there is none
};

/// Appends records to a log file; flushes every 256 records, on flush() and on close.
class LogWriter {
 public:
  /// Opens path as `mode` says and writes the header of a new log. Appending, the existing
  /// log is read first: one that does not parse, or was written for another mission or fleet
  /// size, is refused (std::runtime_error naming the path) and left as it was; a last record
  /// cut short by a writer killed mid-write is cut off (cut_bytes()) before the new records.
  /// Throws std::runtime_error naming the path when it cannot be opened.
  LogWriter(const std::string& path, const convoy::log::LogHeader& header,
            LogMode mode = LogMode::kCreate);
  /// Bytes of a torn last record cut off when appending (0: none).
  std::size_t cut_bytes() const { return cut_bytes_; }
  /// Records already in the log when appending (its header included).
  std::uint64_t appended_to() const { return appended_to_; }
  ~LogWriter();
  void write(const fleet::FleetMessage& message, double received_sim_s);
  /// Hands what is buffered to the OS: a writer killed after it loses nothing of it.
  void flush();
  void close();
  std::uint64_t records() const { return records_; }

 private:
  void write_record(const convoy::log::FleetRecord& record);
  std::string path_;
  std::ofstream out_;
  std::uint64_t records_ = 0;
  std::size_t cut_bytes_ = 0;
  std::uint64_t appended_to_ = 0;
};

struct LoggedMessage {
  double received_sim_s = 0.0;
  fleet::FleetMessage message;
};

struct FleetLog {
  convoy::log::LogHeader header;
  std::vector<LoggedMessage> messages;
  bool truncated = false;       ///< the file ended inside a record (a writer killed mid-write)
  std::size_t whole_bytes = 0;  ///< where the last whole record ends
  std::uint64_t records = 0;    ///< whole records read, the header included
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
