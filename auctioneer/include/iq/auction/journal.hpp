#pragma once
/// @file
/// The auctioneer's journal (issue 15, item 4): an fsync'd append-only file of state changes,
/// one record a line, each framed by its length and CRC-32 so that a torn or corrupt record is
/// found and the records before it are kept:
///
///     J1 <length: 8 hex digits> <CRC-32 of the JSON: 8 hex digits> <JSON object>\n
///
/// `length` is the JSON's size in bytes (the line is "J1 " + 18 + length + 1 bytes). A record is
/// good when its frame is complete, its length and CRC match and its JSON parses to an object.
/// The reader stops at the first bad record: a torn tail (the file ends inside a record: a crash
/// while writing), a bad CRC, or garbage. What it read up to there is the state to resume from;
/// the problem names the record number (1-based) and its byte offset. Why a file and not SQLite:
/// see docs/auction_journal.md (one write + fdatasync per change, no new dependency, readable
/// with `cut -d' ' -f4-`, and torn-tail handling is ten lines that the tests cover byte by byte).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace iq::auction {

/// CRC-32 (IEEE 802.3, the zlib/PNG polynomial, reflected): Crc32("123456789") == 0xCBF43926.
std::uint32_t Crc32(const void* data, std::size_t size);

/// The framed line of one record (with its newline). `record` must be a JSON object.
std::string FrameRecord(const nlohmann::json& record);

/// What ReadJournal found.
struct JournalRead {
  bool exists{false};                    ///< the file was there
  std::vector<nlohmann::json> records;   ///< the good records, in order
  std::uint64_t good_bytes{0};           ///< offset just after the last good record
  std::uint64_t file_bytes{0};
  /// Empty when every byte belongs to a good record; else "record N at byte O: WHY (B bytes
  /// from there dropped)".
  std::string problem;
  std::size_t bad_record{0};             ///< N of the problem (0: none)
};

/// Reads `path`. A missing file is no error (exists = false). Throws std::runtime_error when the
/// file exists but cannot be read. O(file size).
JournalRead ReadJournal(const std::string& path);

/// Where the auctioneer appends its records.
class JournalSink {
 public:
  virtual ~JournalSink() = default;
  /// Appends one record durably before returning; throws std::runtime_error if it cannot.
  virtual void Append(const nlohmann::json& record) = 0;
};

/// The journal file, opened for appending. Each Append is one write(2) of the framed record
/// followed by fdatasync(2) (unless `sync` is false: tests), so a record that Append returned
/// from survives a kill -9 or a power cut, and a crash inside Append leaves at most a torn tail.
class JournalWriter : public JournalSink {
 public:
  /// Opens `path` (created if absent). With `truncate_to`, the file is first cut to that many
  /// bytes (JournalRead::good_bytes: the bad tail goes). Throws std::runtime_error on failure.
  explicit JournalWriter(const std::string& path, std::optional<std::uint64_t> truncate_to = std::nullopt,
                         bool sync = true);
  ~JournalWriter() override;
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;

  void Append(const nlohmann::json& record) override;
  std::int64_t appended() const { return appended_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_{-1};
  bool sync_{true};
  std::int64_t appended_{0};
};

}  // namespace iq::auction
