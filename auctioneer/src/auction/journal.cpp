#include "iq/auction/journal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace iq::auction {

namespace {

std::array<std::uint32_t, 256> MakeTable() {
  std::array<std::uint32_t, 256> t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[i] = c;
  }
  return t;
}

constexpr std::size_t kHeader = 21;  // "J1 " + 8 hex + ' ' + 8 hex + ' '

bool ParseHex8(const char* p, std::uint32_t& v) {
  v = 0;
  for (int i = 0; i < 8; ++i) {
    const char c = p[i];
    int d;
    if (c >= '0' && c <= '9') d = c - '0';
    else if (c >= 'a' && c <= 'f') d = c - 'a' + 10;
    else return false;
    v = (v << 4) | static_cast<std::uint32_t>(d);
  }
  return true;
}

std::string SysError(const std::string& what, const std::string& path) {
  return what + " " + path + ": " + std::strerror(errno);
}

}  // namespace

std::uint32_t Crc32(const void* data, std::size_t size) {
  static const auto table = MakeTable();
  std::uint32_t c = 0xFFFFFFFFu;
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) c = table[(c ^ p[i]) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

std::string FrameRecord(const nlohmann::json& record) {
  if (!record.is_object()) throw std::invalid_argument("a journal record is a JSON object");
  const std::string body = record.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  char head[kHeader + 1];
  std::snprintf(head, sizeof head, "J1 %08x %08x ", static_cast<unsigned>(body.size()),
                static_cast<unsigned>(Crc32(body.data(), body.size())));
  std::string line(head, kHeader);
  line += body;
  line += '\n';
  return line;
}

JournalRead ReadJournal(const std::string& path) {
  JournalRead r;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (::access(path.c_str(), F_OK) != 0) return r;
    throw std::runtime_error(SysError("cannot read the journal", path));
  }
  r.exists = true;
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string data = ss.str();
  r.file_bytes = data.size();
  std::size_t off = 0;
  std::size_t n = 0;
  while (off < data.size()) {
    ++n;
    const std::size_t left = data.size() - off;
    const char* p = data.data() + off;
    std::string why;
    std::uint32_t len = 0, crc = 0;
    if (left < kHeader) {
      why = std::memcmp(p, "J1 ", std::min<std::size_t>(left, 3)) == 0 ? "torn (the file ends inside the record's frame)"
                                                                     : "garbage (no record frame)";
    } else if (std::memcmp(p, "J1 ", 3) != 0 || p[11] != ' ' || p[20] != ' ' || !ParseHex8(p + 3, len) ||
               !ParseHex8(p + 12, crc)) {
      why = "garbage (no record frame)";
    } else if (left < kHeader + len + 1) {
      why = "torn (the file ends inside the record: " + std::to_string(left) + " of " +
            std::to_string(kHeader + len + 1) + " bytes)";
    } else if (p[kHeader + len] != '\n') {
      why = "bad length (no end of line after " + std::to_string(len) + " bytes)";
    } else if (Crc32(p + kHeader, len) != crc) {
      why = "bad CRC";
    } else {
      auto j = nlohmann::json::parse(p + kHeader, p + kHeader + len, nullptr, false);
      if (j.is_discarded() || !j.is_object()) why = "bad JSON (CRC matches)";
      else {
        r.records.push_back(std::move(j));
        off += kHeader + len + 1;
        r.good_bytes = off;
        continue;
      }
    }
    r.bad_record = n;
    r.problem = "record " + std::to_string(n) + " at byte " + std::to_string(off) + ": " + why + " (" +
                std::to_string(data.size() - off) + " bytes from there dropped)";
    break;
  }
  return r;
}

JournalWriter::JournalWriter(const std::string& path, std::optional<std::uint64_t> truncate_to, bool sync)
    : path_(path), sync_(sync) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(SysError("cannot open the journal", path));
  if (truncate_to) {
    if (::ftruncate(fd_, static_cast<off_t>(*truncate_to)) != 0 || (sync_ && ::fsync(fd_) != 0)) {
      const std::string e = SysError("cannot truncate the journal", path);
      ::close(fd_);
      throw std::runtime_error(e);
    }
  }
}

JournalWriter::~JournalWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void JournalWriter::Append(const nlohmann::json& record) {
  const std::string line = FrameRecord(record);
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t w = ::write(fd_, line.data() + done, line.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) throw std::runtime_error(SysError("cannot append to the journal", path_));
    done += static_cast<std::size_t>(w);
  }
  if (sync_ && ::fdatasync(fd_) != 0) throw std::runtime_error(SysError("cannot sync the journal", path_));
  ++appended_;
}

}  // namespace iq::auction
